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
// Parameters: declared once in the .cpp (`lithe plugins`, docs/encoders.md's table); checkpoint
// is required.
//
// Version history: 1.0.0 first version; 1.1.0 `precision` (int8 linear layers); 1.2.0 its own
// fp32 kernel in the x86-64-v4 variant (vectors differ from 1.1.0 there in the last bits).
#ifndef LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_
#define LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_

#include <memory>
#include <string>
#include <string_view>

#include "bert_model.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/param_table.h"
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
  struct Config {
    std::string checkpoint;
    bert::Pooling pooling = bert::Pooling::ClsBeforePooler;
    size_t max_length = 0;  // 0 = the model's max_position_embeddings
    bool normalize = false;
    size_t batch_size = 0;
    bert::Precision precision = bert::Precision::Fp32;
  };
  static const ParamTable<Config>& table();

  const Config cfg_;
  std::unique_ptr<bert::BertModel> model_;
  std::unique_ptr<bert::WordPieceTokenizer> tokenizer_;
  size_t max_length_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ENCODER_BERT_BERT_ENCODER_H_
