// hashing: the reference encoder. A signed feature-hashing bag of word n-grams.
//
// Text is lower-cased and split into words at every character that is not a letter or a digit
// (so "top_cabinet_47" gives "top", "cabinet", "47"); each n-gram of 1..ngrams words is hashed
// (FNV-1a, 64 bit, salted by `seed`) to one of `dim` buckets with a hash-derived sign, and the
// counts are optionally log-scaled and L2-normalised. Needs no fitting and no data files, is
// deterministic across machines, and has an exact sparse form. It is the baseline text
// representation; learned encoders plug in behind the same interface.
//
// Parameters: declared once in the .cpp (`lithe plugins`, docs/encoders.md's table).
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_
#define LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_

#include <cstdint>
#include <string_view>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/param_table.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

class HashingEncoder : public Encoder {
 public:
  static PluginInfo info();
  explicit HashingEncoder(const Params& params);

  size_t dim() const override { return cfg_.dim; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return true; }
  SparseVector encode_sparse(std::string_view text) override;

 private:
  // Bucket -> weight for one text, in increasing bucket order.
  void features(std::string_view text);
  struct Config {
    size_t dim;
    int ngrams;
    bool normalize, sublinear_tf;
    uint64_t seed;
  };
  static const ParamTable<Config>& table();
  const Config cfg_;
  std::vector<std::pair<uint32_t, float>> scratch_;
  std::vector<std::string_view> words_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_
