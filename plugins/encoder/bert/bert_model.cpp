#include "bert_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <unsupported/Eigen/SpecialFunctions>

#include "safetensors.h"

namespace lithe::plugins::bert {

namespace {

using Matrix = BertModel::Matrix;

int64_t positive(const nlohmann::json& j, const std::string& path, const char* key) {
  if (!j.contains(key)) throw std::runtime_error(path + ": missing key '" + key + "'");
  const auto& v = j.at(key);
  if (!v.is_number_integer() || v.get<int64_t>() <= 0)
    throw std::runtime_error(path + ": key '" + key + "' must be a positive integer, found " +
                             v.dump());
  return v.get<int64_t>();
}

void expect_string(const nlohmann::json& j, const std::string& path, const char* key,
                   const std::string& fallback, const std::string& supported) {
  const std::string v =
      j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : fallback;
  if (v != supported)
    throw std::runtime_error(path + ": " + key + " '" + v + "' is not supported (only '" +
                             supported + "')");
}

// Finds tensors under the names the published checkpoints use.
class TensorSource {
 public:
  TensorSource(SafetensorsFile& file, const std::vector<std::string>& prefixes) : file_(file) {
    for (const auto& p : prefixes)
      if (file.has(p + "embeddings.word_embeddings.weight")) prefix_ = p;
  }
  bool has(const std::string& name) const { return file_.has(prefix_ + name); }
  std::vector<float> read(const std::string& name, const std::vector<int64_t>& shape) {
    if (!has(name))
      throw std::runtime_error(file_.path() + ": no tensor '" + prefix_ + name +
                               "' (the config asks for it)");
    return file_.read(prefix_ + name, shape);
  }
  Matrix matrix(const std::string& name, int64_t rows, int64_t cols) {
    const std::vector<float> v = read(name, {rows, cols});
    return Eigen::Map<const Matrix>(v.data(), rows, cols);
  }
  Eigen::RowVectorXf vector(const std::string& name, int64_t n) {
    const std::vector<float> v = read(name, {n});
    return Eigen::Map<const Eigen::RowVectorXf>(v.data(), n);
  }
  BertModel::Linear linear(const std::string& name, int64_t out, int64_t in) {
    return {matrix(name + ".weight", out, in), vector(name + ".bias", out)};
  }
  BertModel::Norm norm(const std::string& name, int64_t n) {
    // Older checkpoints (the original BERT conversion) call LayerNorm's parameters gamma/beta.
    const bool legacy = !has(name + ".weight") && has(name + ".gamma");
    return {vector(name + (legacy ? ".gamma" : ".weight"), n).transpose(),
            vector(name + (legacy ? ".beta" : ".bias"), n).transpose()};
  }

 private:
  SafetensorsFile& file_;
  std::string prefix_;
};

BertModel::Linear stacked(std::vector<BertModel::Linear> parts) {
  BertModel::Linear s;
  Eigen::Index rows = 0;
  for (const auto& p : parts) rows += p.w.rows();
  s.w.resize(rows, parts[0].w.cols());
  s.b.resize(rows);
  Eigen::Index r = 0;
  for (const auto& p : parts) {
    s.w.middleRows(r, p.w.rows()) = p.w;
    s.b.segment(r, p.w.rows()) = p.b;
    r += p.w.rows();
  }
  return s;
}

void linear(const Matrix& x, const BertModel::Linear& l, Matrix& y,
            int8::QuantizedLinear::Scratch& scratch) {
  if (l.int8) {
    l.int8->apply(x, y, scratch);
    return;
  }
  if (l.fp32) {
    l.fp32->apply(x, y);
    return;
  }
  y.noalias() = x * l.w.transpose();
  y.rowwise() += l.b;
}

// The element-wise steps run through Eigen's packet math (vectorised erf and exp) in fixed
// chunks of 16 floats, the last partial chunk of a row through a padded copy: every element then
// takes the same instructions wherever it sits, and a reduction's order depends only on the
// row's length, so a row gives the same bits in any batch.
constexpr Eigen::Index kChunk = 16;
using Chunk = Eigen::Array<float, kChunk, 1>;
using ChunkD = Eigen::Array<double, kChunk, 1>;

// Calls f(chunk, offset, valid) on p[0, n) chunk by chunk (the tail's padding lanes hold pad).
template <typename F>
void each_chunk(const float* p, Eigen::Index n, float pad, F&& f) {
  Eigen::Index i = 0;
  for (; i + kChunk <= n; i += kChunk) f(Chunk(Eigen::Map<const Chunk>(p + i)), i, kChunk);
  if (i < n) {
    Chunk c = Chunk::Constant(pad);
    std::copy(p + i, p + n, c.data());
    f(c, i, n - i);
  }
}

// The same, storing what f returns (the padding lanes dropped).
template <typename F>
void chunked(float* p, Eigen::Index n, float pad, F&& f) {
  Eigen::Index i = 0;
  for (; i + kChunk <= n; i += kChunk) {
    Eigen::Map<Chunk> c(p + i);
    c = f(Chunk(c), i, kChunk);
  }
  if (i < n) {
    Chunk c = Chunk::Constant(pad);
    std::copy(p + i, p + n, c.data());
    const Chunk r = f(c, i, n - i);
    std::copy(r.data(), r.data() + (n - i), p + i);
  }
}

// Row by row; the sums in lanes of doubles.
void layer_norm(Matrix& x, const BertModel::Norm& n, double eps) {
  const Eigen::Index h = x.cols();
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    float* row = x.row(r).data();
    ChunkD acc = ChunkD::Zero();
    each_chunk(row, h, 0.0f,
               [&](const Chunk& c, Eigen::Index, Eigen::Index) { acc += c.cast<double>(); });
    const double mean = acc.sum() / static_cast<double>(h);
    acc.setZero();
    each_chunk(row, h, 0.0f, [&](const Chunk& c, Eigen::Index, Eigen::Index valid) {
      ChunkD d = c.cast<double>() - mean;
      d.tail(kChunk - valid).setZero();
      acc += d * d;
    });
    const double inv = 1.0 / std::sqrt(acc.sum() / static_cast<double>(h) + eps);
    chunked(row, h, 0.0f, [&](const Chunk& c, Eigen::Index at, Eigen::Index valid) -> Chunk {
      Chunk g = Chunk::Zero(), b = Chunk::Zero();
      std::copy(n.gamma.data() + at, n.gamma.data() + at + valid, g.data());
      std::copy(n.beta.data() + at, n.beta.data() + at + valid, b.data());
      return ((c.cast<double>() - mean) * inv).cast<float>() * g + b;
    });
  }
}

void gelu(Matrix& x) {
  const float k = static_cast<float>(M_SQRT1_2);
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    chunked(x.row(r).data(), x.cols(), 0.0f,
            [k](const Chunk& c, Eigen::Index, Eigen::Index) -> Chunk {
              return 0.5f * c * (1.0f + (c * k).erf());
            });
}

// Softmax of scale * s, row by row (scale > 0, so the row's maximum is found before scaling).
void softmax_rows(Matrix& s, float scale) {
  const float lowest = std::numeric_limits<float>::lowest();
  for (Eigen::Index r = 0; r < s.rows(); ++r) {
    float* row = s.row(r).data();
    Chunk top = Chunk::Constant(lowest);
    each_chunk(row, s.cols(), lowest,
               [&](const Chunk& c, Eigen::Index, Eigen::Index) { top = top.max(c); });
    const float t = top.maxCoeff();
    Chunk acc = Chunk::Zero();
    chunked(row, s.cols(), t, [&](const Chunk& c, Eigen::Index, Eigen::Index valid) -> Chunk {
      Chunk e = ((c - t) * scale).exp();
      e.tail(kChunk - valid).setZero();
      acc += e;
      return e;
    });
    const float sum = acc.sum();
    chunked(row, s.cols(), 0.0f,
            [sum](const Chunk& c, Eigen::Index, Eigen::Index) -> Chunk { return c / sum; });
  }
}

// Buffers attention() reuses from text to text.
struct Attention {
  Matrix q, k, v, s, c;
};

// One text's self-attention (its rows [start, start + len) of qkv: queries, keys and values side
// by side), head by head into ctx's rows; softmax(q k^T / sqrt(d)) v. On fp32_linear.h's kernel
// where it runs (keys and values packed per head, no copies), else Eigen's products on copies
// (so that a text's products see the same memory layout in any batch).
void attention(const Matrix& qkv, Eigen::Index start, Eigen::Index len, Eigen::Index heads,
               Matrix& ctx, Attention& a) {
  const Eigen::Index h = ctx.cols(), dh = h / heads, stride = qkv.cols();
  const float scale = 1.0f / std::sqrt(static_cast<float>(dh));
  const bool packed = fp32::default_kernel() == fp32::Kernel::Avx512;
  a.s.resize(len, len);
  for (Eigen::Index head = 0; head < heads; ++head) {
    const float* q = qkv.row(start).data() + head * dh;
    if (packed) {
      fp32::multiply(q, stride, len, fp32::Weights(q + h, len, dh, stride), nullptr, a.s.data(),
                     len);
    } else {
      a.q = qkv.block(start, head * dh, len, dh);
      a.k = qkv.block(start, h + head * dh, len, dh);
      a.s.noalias() = a.q * a.k.transpose();
    }
    softmax_rows(a.s, scale);
    float* c = ctx.row(start).data() + head * dh;
    if (packed) {
      fp32::multiply(a.s.data(), len, len, fp32::Weights::transposed(q + 2 * h, dh, len, stride),
                     nullptr, c, h);
    } else {
      a.v = qkv.block(start, 2 * h + head * dh, len, dh);
      a.c.noalias() = a.s * a.v;
      Eigen::Map<Matrix, 0, Eigen::OuterStride<>>(c, len, dh, Eigen::OuterStride<>(h)) = a.c;
    }
  }
}

// The blocks' linear layers in the layout of the kernel they run on (the weights as loaded are
// not used again), or as they are for Eigen.
void prepare(BertModel::Linear& l, Precision precision) {
  if (precision == Precision::Int8)
    l.int8 = std::make_shared<const int8::QuantizedLinear>(l.w, l.b);
  else if (fp32::default_kernel() == fp32::Kernel::Avx512)
    l.fp32 = std::make_shared<const fp32::PackedLinear>(l.w, l.b);
  else
    return;
  l.w = Matrix();
}

}  // namespace

BertConfig read_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the model config");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(path + ": not a JSON object");
  const std::string type = j.contains("model_type") && j["model_type"].is_string()
                               ? j["model_type"].get<std::string>()
                               : "";
  BertConfig c;
  if (type == "bert") {
    c.layout = BertConfig::Layout::Bert;
    c.hidden = positive(j, path, "hidden_size");
    c.layers = positive(j, path, "num_hidden_layers");
    c.heads = positive(j, path, "num_attention_heads");
    c.intermediate = positive(j, path, "intermediate_size");
    c.type_vocab = positive(j, path, "type_vocab_size");
    expect_string(j, path, "hidden_act", "gelu", "gelu");
    expect_string(j, path, "position_embedding_type", "absolute", "absolute");
    if (j.contains("layer_norm_eps")) {
      if (!j["layer_norm_eps"].is_number() || j["layer_norm_eps"].get<double>() <= 0)
        throw std::runtime_error(path + ": key 'layer_norm_eps' must be a positive number");
      c.layer_norm_eps = j["layer_norm_eps"].get<double>();
    }
  } else if (type == "distilbert") {
    c.layout = BertConfig::Layout::DistilBert;
    c.hidden = positive(j, path, "dim");
    c.layers = positive(j, path, "n_layers");
    c.heads = positive(j, path, "n_heads");
    c.intermediate = positive(j, path, "hidden_dim");
    expect_string(j, path, "activation", "gelu", "gelu");
  } else {
    throw std::runtime_error(path + ": model_type '" + type +
                             "' is not supported (valid: bert, distilbert)");
  }
  c.vocab_size = positive(j, path, "vocab_size");
  c.max_positions = positive(j, path, "max_position_embeddings");
  if (c.hidden % c.heads != 0)
    throw std::runtime_error(path + ": the hidden size " + std::to_string(c.hidden) +
                             " is not a multiple of the number of heads " +
                             std::to_string(c.heads));
  return c;
}

BertModel::BertModel(const std::string& safetensors_path, const BertConfig& config,
                     Precision precision)
    : config_(config) {
  SafetensorsFile file(safetensors_path);
  const bool is_bert = config.layout == BertConfig::Layout::Bert;
  TensorSource t(file, {"", is_bert ? "bert." : "distilbert."});
  const int64_t h = config.hidden, inter = config.intermediate;
  word_ = t.matrix("embeddings.word_embeddings.weight", config.vocab_size, h);
  position_ = t.matrix("embeddings.position_embeddings.weight", config.max_positions, h);
  token_type0_ =
      is_bert
          ? Eigen::RowVectorXf(
                t.matrix("embeddings.token_type_embeddings.weight", config.type_vocab, h).row(0))
          : Eigen::RowVectorXf::Zero(h);
  embedding_norm_ = t.norm("embeddings.LayerNorm", h);
  // A block's tensor names in each layout: block, query, key, value, attention output, its
  // LayerNorm, feed-forward in, out, its LayerNorm.
  static const std::array<const char*, 9> kBert = {
      "encoder.layer.",       "attention.self.query",   "attention.self.key",
      "attention.self.value", "attention.output.dense", "attention.output.LayerNorm",
      "intermediate.dense",   "output.dense",           "output.LayerNorm"};
  static const std::array<const char*, 9> kDistilBert = {
      "transformer.layer.", "attention.q_lin",   "attention.k_lin",
      "attention.v_lin",    "attention.out_lin", "sa_layer_norm",
      "ffn.lin1",           "ffn.lin2",          "output_layer_norm"};
  const auto& n = is_bert ? kBert : kDistilBert;
  for (int64_t i = 0; i < config.layers; ++i) {
    const std::string p = n[0] + std::to_string(i) + ".";
    Block b;
    b.qkv = stacked({t.linear(p + n[1], h, h), t.linear(p + n[2], h, h), t.linear(p + n[3], h, h)});
    b.out = t.linear(p + n[4], h, h);
    b.attention_norm = t.norm(p + n[5], h);
    b.up = t.linear(p + n[6], inter, h);
    b.down = t.linear(p + n[7], h, inter);
    b.output_norm = t.norm(p + n[8], h);
    for (Linear* l : {&b.qkv, &b.out, &b.up, &b.down}) prepare(*l, precision);
    blocks_.push_back(std::move(b));
  }
  if (is_bert && t.has("pooler.dense.weight")) pooler_ = t.linear("pooler.dense", h, h);
}

void BertModel::embed(const std::vector<std::vector<int32_t>>& texts, Pooling pooling,
                      float* out) const {
  const Eigen::Index h = config_.hidden, heads = config_.heads;
  std::vector<Eigen::Index> start;
  Eigen::Index total = 0;
  for (const auto& ids : texts) {
    if (ids.empty() || static_cast<int64_t>(ids.size()) > config_.max_positions)
      throw std::runtime_error("bert: a text of " + std::to_string(ids.size()) +
                               " tokens (the model takes 1 to " +
                               std::to_string(config_.max_positions) + ")");
    start.push_back(total);
    total += static_cast<Eigen::Index>(ids.size());
  }
  // Eigen's product treats tokens (the columns of the transposed product) in register blocks of
  // nr; a partial block takes another code path with other rounding, so pad to whole blocks.
  constexpr Eigen::Index nr = Eigen::internal::gebp_traits<float, float>::nr;
  const Eigen::Index rows = (total + nr - 1) / nr * nr;
  Matrix x = Matrix::Zero(rows, h);
  for (size_t t = 0; t < texts.size(); ++t) {
    for (size_t p = 0; p < texts[t].size(); ++p) {
      const int32_t id = texts[t][p];
      if (id < 0 || id >= config_.vocab_size)
        throw std::runtime_error("bert: token id " + std::to_string(id) +
                                 " outside the vocabulary");
      x.row(start[t] + static_cast<Eigen::Index>(p)) =
          word_.row(id) + position_.row(static_cast<Eigen::Index>(p)) + token_type0_;
    }
  }
  layer_norm(x, embedding_norm_, config_.layer_norm_eps);
  Matrix qkv(rows, 3 * h), ctx = Matrix::Zero(rows, h), y(rows, h), up(rows, config_.intermediate);
  int8::QuantizedLinear::Scratch scratch;
  Attention attend;
  for (const Block& b : blocks_) {
    linear(x, b.qkv, qkv, scratch);
    for (size_t t = 0; t < texts.size(); ++t)
      attention(qkv, start[t], static_cast<Eigen::Index>(texts[t].size()), heads, ctx, attend);
    linear(ctx, b.out, y, scratch);
    y += x;
    layer_norm(y, b.attention_norm, config_.layer_norm_eps);
    x.swap(y);
    linear(x, b.up, up, scratch);
    gelu(up);
    linear(up, b.down, y, scratch);
    y += x;
    layer_norm(y, b.output_norm, config_.layer_norm_eps);
    x.swap(y);
  }
  Eigen::RowVectorXf first;
  for (size_t t = 0; t < texts.size(); ++t) {
    Eigen::Map<Eigen::RowVectorXf> dst(out + static_cast<Eigen::Index>(t) * h, h);
    if (pooling == Pooling::Mean) {
      const auto len = static_cast<Eigen::Index>(texts[t].size());
      for (Eigen::Index col = 0; col < h; ++col) {
        double sum = 0;
        for (Eigen::Index r = 0; r < len; ++r) sum += x(start[t] + r, col);
        dst[col] = static_cast<float>(sum / static_cast<double>(len));
      }
    } else if (pooling == Pooling::ClsBeforePooler) {
      dst = x.row(start[t]);
    } else {
      first = x.row(start[t]);
      Eigen::RowVectorXf pooled = first * pooler_.w.transpose() + pooler_.b;
      for (Eigen::Index col = 0; col < h; ++col) dst[col] = std::tanh(pooled[col]);
    }
  }
}

}  // namespace lithe::plugins::bert
