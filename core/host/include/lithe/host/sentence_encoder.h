// An encoder that reads a text as its sentences: each sentence goes to the wrapped encoder on
// its own, and the text's vector is the mean of its sentences' vectors. The host adds the
// parameter `text_unit` (text | sentence) to every encoder and wraps it in one of these for
// `sentence`.
//
// Why: a state text is one sentence per fact, and a policy visits thousands of distinct states
// made of a few hundred distinct facts. Whole-text encoding runs a BERT-sized model once per
// distinct state (hours for the paper's study on two cores); sentence encoding runs it once per
// distinct fact, and the cache under this wrapper keeps each fact's vector for every state,
// run and thread. It is another representation, not an approximation of the whole-text one:
// the model never sees two facts together. Results are bit for bit those of the same
// configuration with every cache off (the mean runs in a fixed order, in double).
#ifndef LITHE_HOST_SENTENCE_ENCODER_H_
#define LITHE_HOST_SENTENCE_ENCODER_H_

#include <memory>
#include <string_view>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/sdk/params.h"

namespace lithe::host {

// The parameter the host adds to every encoder, and its values.
inline constexpr const char* kEncoderTextUnitParam = "text_unit";
ParamSpec encoder_text_unit_param();

// A text's sentences in order: a sentence ends with '.' before whitespace or the text's end,
// or with a line break; the whitespace between sentences is dropped, empty ones are skipped. A
// text without any is one sentence of its own (so "" stays "").
std::vector<std::string_view> split_sentences(std::string_view text);

class SentenceEncoder final : public Encoder {
 public:
  explicit SentenceEncoder(std::unique_ptr<Encoder> inner);

  size_t dim() const override { return inner_->dim(); }
  // The distinct sentences of all n texts go to the wrapped encoder in one call.
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool needs_fit() const override { return inner_->needs_fit(); }
  void fit(const std::string_view* texts, size_t n) override;  // on the texts' sentences

  Encoder& inner() { return *inner_; }
  const Encoder& inner() const { return *inner_; }

 private:
  std::unique_ptr<Encoder> inner_;
};

// The host's cache of an encoder it made (under a SentenceEncoder too), or null when it has none.
const CachedEncoder* encoder_cache(const Encoder& e);
CachedEncoder* encoder_cache(Encoder& e);

}  // namespace lithe::host

#endif  // LITHE_HOST_SENTENCE_ENCODER_H_
