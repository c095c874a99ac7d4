// bert: BERT-family checkpoints as Hugging Face writes them (BERT, SimCSE, DistilBERT) on Eigen.
//
// A checkpoint folder holds config.json, vocab.txt, model.safetensors and optionally
// tokenizer_config.json (do_lower_case, strip_accents, tokenize_chinese_chars). Texts are
// tokenised as BertTokenizer does (wordpiece.h), run through the transformer (bert_model.h) in
// batches and pooled:
//   cls                the pooler's output, tanh(W h[CLS] + b) (BERT layout only)
//   cls_before_pooler  the last layer's [CLS] vector (SimCSE's evaluation default)
//   mean               the mean of the last layer over the text's tokens
//
// Parameters:
//   checkpoint  string  the checkpoint folder (required)
//   pooling     string  cls | cls_before_pooler | mean (default cls_before_pooler)
//   max_length  int     tokens per text with [CLS] and [SEP]; 0 = the model's limit (default 0)
//   normalize   bool    scale each vector to unit L2 norm (default false)
//   batch_size  int     texts per forward pass (default 32)
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_
#define LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_

#include <memory>
#include <string_view>

#include "bert_model.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/plugin.h"
#include "wordpiece.h"

namespace lithe::plugins {

class BertEncoder : public Encoder {
 public:
  static PluginInfo info();
  explicit BertEncoder(const Params& params);

  size_t dim() const override { return static_cast<size_t>(model_->config().hidden); }
  void encode(const std::string_view* texts, size_t n, float* out) override;

  const bert::WordPieceTokenizer& tokenizer() const { return *tokenizer_; }
  size_t max_length() const { return max_length_; }

 private:
  std::unique_ptr<bert::BertModel> model_;
  std::unique_ptr<bert::WordPieceTokenizer> tokenizer_;
  bert::Pooling pooling_;
  size_t max_length_;
  bool normalize_;
  size_t batch_size_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_
