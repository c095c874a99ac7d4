// A BERT-family transformer encoder (BERT and DistilBERT layouts of Hugging Face checkpoints)
// evaluated in float32 with Eigen (or the blocks' linear layers in int8: Precision): embeddings
// (word + position, + token type 0 for BERT) with LayerNorm, blocks of multi-head self-attention
// and a GELU (erf) feed-forward, each with a residual and post-LayerNorm, and BERT's tanh pooler.
//
// A batch is run as one matrix of all its texts' tokens, one after another (no padding), so the
// big products (QKV, output, feed-forward) see every token at once; attention runs per text on
// its own tokens, which is what the padding mask achieves in a padded batch. Every row is
// computed by the same arithmetic whatever else is in the batch (row counts padded to Eigen's
// register block, element-wise steps in fixed chunks per row), so a batch gives exactly the vectors
// single calls give.
#ifndef LITHE_PLUGINS_ENCODER_BERT_BERT_MODEL_H_
#define LITHE_PLUGINS_ENCODER_BERT_BERT_MODEL_H_

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fp32_linear.h"
#include "int8_linear.h"

namespace lithe::plugins::bert {

struct BertConfig {
  enum class Layout { Bert, DistilBert } layout = Layout::Bert;
  int64_t vocab_size = 0, hidden = 0, layers = 0, heads = 0, intermediate = 0;
  int64_t max_positions = 0, type_vocab = 0;
  double layer_norm_eps = 1e-12;
};

// Reads config.json of a checkpoint folder; errors name the file and the key.
BertConfig read_config(const std::string& path);

enum class Pooling { Cls, ClsBeforePooler, Mean };
// Int8: the blocks' linear layers (query/key/value, attention output, feed-forward in and out)
// in int8 (int8_linear.h); embeddings, LayerNorm, attention scores, softmax and the pooler in fp32.
enum class Precision { Fp32, Int8 };

class BertModel {
 public:
  // Loads model.safetensors against the config (names with or without the "bert." /
  // "distilbert." prefix, LayerNorm as weight/bias or gamma/beta; unused heads ignored).
  BertModel(const std::string& safetensors_path, const BertConfig& config,
            Precision precision = Precision::Fp32);

  const BertConfig& config() const { return config_; }
  bool has_pooler() const { return pooler_.w.size() > 0; }
  // One vector of config().hidden floats per text into out (row-major).
  void embed(const std::vector<std::vector<int32_t>>& texts, Pooling pooling, float* out) const;

  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Vector = Eigen::VectorXf;
  struct Linear {
    Matrix w;  // [out, in], as torch stores it (empty once packed or quantized)
    Eigen::RowVectorXf b;
    std::shared_ptr<const fp32::PackedLinear> fp32;     // set: the layer runs on fp32_linear.h
    std::shared_ptr<const int8::QuantizedLinear> int8;  // set: the layer runs in int8
  };
  struct Norm {
    Vector gamma, beta;
  };
  struct Block {
    Linear qkv, out, up, down;  // query, key and value stacked: one product instead of three
    Norm attention_norm, output_norm;
  };

 private:
  BertConfig config_;
  Matrix word_, position_;
  Eigen::RowVectorXf token_type0_;  // token type 0 (BERT); zero for DistilBERT
  Norm embedding_norm_;
  std::vector<Block> blocks_;
  Linear pooler_;
};

}  // namespace lithe::plugins::bert

#endif  // LITHE_PLUGINS_ENCODER_BERT_BERT_MODEL_H_
