// char_trigram: an example third-party encoder. Counts the character trigrams of the
// lower-cased text (with spaces marking word edges), hashes each into `dim` buckets and
// L2-normalises. Trigrams make "cabinet" and "cabinets" close, which word features do not.
#ifndef CHAR_TRIGRAM_H_
#define CHAR_TRIGRAM_H_

#include <lithe/sdk/plugin.h>

#include <string>

class CharTrigramEncoder : public lithe::Encoder {
 public:
  static lithe::PluginInfo info();
  explicit CharTrigramEncoder(const lithe::Params& params);
  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;

 private:
  size_t dim_;
};

#endif  // CHAR_TRIGRAM_H_
