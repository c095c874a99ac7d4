// hashing: the reference encoder. A signed feature-hashing bag of word n-grams.
//
// Text is lower-cased and split into words at every character that is not a letter or a digit
// (so "top_cabinet_47" gives "top", "cabinet", "47"); each n-gram of 1..ngrams words is hashed
// (FNV-1a, 64 bit, salted by `seed`) to one of `dim` buckets with a hash-derived sign, and the
// counts are optionally log-scaled and L2-normalised. Needs no fitting and no data files, is
// deterministic across machines, and has an exact sparse form. It is the baseline text
// representation; learned encoders plug in behind the same interface.
//
// Parameters:
//   dim          int    number of buckets (default 512)
//   ngrams       int    longest word n-gram hashed, 1..3 (default 2)
//   normalize    bool   scale each vector to unit L2 norm (default true)
//   sublinear_tf bool   use 1 + log(count) instead of count (default true)
//   seed         int    hash salt; different seeds give different bucket layouts (default 0)
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_
#define LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_

#include <cstdint>
#include <string_view>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

class HashingEncoder : public Encoder {
 public:
  static PluginInfo info();
  explicit HashingEncoder(const Params& params);

  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return true; }
  SparseVector encode_sparse(std::string_view text) override;

 private:
  // Bucket -> weight for one text, in increasing bucket order.
  void features(std::string_view text);
  size_t dim_;
  int ngrams_;
  bool normalize_;
  bool sublinear_;
  uint64_t seed_;
  std::vector<std::pair<uint32_t, float>> scratch_;
  std::vector<std::string_view> words_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ENCODER_HASHING_HASHING_ENCODER_H_
