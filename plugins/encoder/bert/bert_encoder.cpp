#include "bert_encoder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace lithe::plugins {

namespace fs = std::filesystem;

PluginInfo BertEncoder::info() {
  return {/*short_name=*/"bert",
          /*long_name=*/"BERT-family transformer (Hugging Face checkpoint)",
          /*version=*/"1.2.0",
          /*description=*/
          "BERT, SimCSE and DistilBERT checkpoints (config.json, vocab.txt, "
          "model.safetensors) with BertTokenizer's tokenisation, run in float32 (or int8 linear "
          "layers: precision).",
          /*params=*/table().specs()};
}

const ParamTable<BertEncoder::Config>& BertEncoder::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_string("checkpoint", "",
                       "checkpoint folder (config.json, vocab.txt, "
                       "model.safetensors)"),
          &Config::checkpoint);
    t.add(param_string("pooling", "cls_before_pooler",
                       "cls = pooler output, cls_before_pooler = last [CLS] vector, mean = mean "
                       "over the text's tokens",
                       {"cls", "cls_before_pooler", "mean"}),
          &Config::pooling,
          {bert::Pooling::Cls, bert::Pooling::ClsBeforePooler, bert::Pooling::Mean});
    t.add(param_int("max_length", 0, "tokens per text with [CLS] and [SEP]; 0 = the model's", 0,
                    1 << 20),
          &Config::max_length);
    t.add(param_bool("normalize", false, "scale every vector to unit L2 norm"), &Config::normalize);
    t.add(param_int("batch_size", 32, "texts per forward pass", 1, 4096), &Config::batch_size);
    t.add(param_string("precision", "fp32",
                       "fp32, or int8: the blocks' linear layers with int8 weights (per output "
                       "channel) and activations (per token), int32 sums",
                       {"fp32", "int8"}),
          &Config::precision, {bert::Precision::Fp32, bert::Precision::Int8});
    return t;
  }();
  return declared;
}

namespace {

bert::TokenizerOptions tokenizer_options(const fs::path& folder) {
  bert::TokenizerOptions o;
  const fs::path path = folder / "tokenizer_config.json";
  if (!fs::exists(path)) return o;
  std::ifstream in(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(path.string() + ": malformed JSON: " + e.what());
  }
  auto flag = [&](const char* key, bool& out) {
    if (!j.contains(key) || j[key].is_null()) return false;
    if (!j[key].is_boolean())
      throw InvalidArgument(path.string() + ": key '" + key + "' must be true or false");
    out = j[key].get<bool>();
    return true;
  };
  flag("do_lower_case", o.lower_case);
  flag("tokenize_chinese_chars", o.split_cjk);
  bool strip = false;
  if (flag("strip_accents", strip))
    o.accents =
        strip ? bert::TokenizerOptions::Accents::Strip : bert::TokenizerOptions::Accents::Keep;
  return o;
}

// Older Hugging Face folders hold only pytorch_model.bin, a pickle (reading one runs code, so the
// encoder never does): say how to convert it once.
void refuse_pickle_only(const fs::path& folder) {
  if (fs::exists(folder / "model.safetensors") || !fs::exists(folder / "pytorch_model.bin")) return;
  const std::string dir = folder.string();
  throw InvalidArgument(
      "bert: " + dir +
      " has pytorch_model.bin but no model.safetensors; convert it once with lithe's converter "
      "(Debian's python3-torch, no transformers): scripts/convert_pytorch_bin.py " +
      dir +
      " (installed: <prefix>/share/lithe/tools/bert/convert_pytorch_bin.py), or with "
      "transformers: python3 -c \"from transformers import AutoModel; "
      "AutoModel.from_pretrained('" +
      dir + "').save_pretrained('" + dir + "', safe_serialization=True)\"");
}

}  // namespace

BertEncoder::BertEncoder(const Params& p) : cfg_(table().read(p)) {
  const std::string& folder_name = cfg_.checkpoint;
  if (folder_name.empty())
    throw InvalidArgument(
        "bert: parameter 'checkpoint' is required: a folder with config.json, "
        "vocab.txt and model.safetensors");
  const fs::path folder(folder_name);
  if (!fs::is_directory(folder))
    throw InvalidArgument("bert: checkpoint '" + folder_name + "' is not a folder");
  refuse_pickle_only(folder);
  try {
    const bert::BertConfig config = bert::read_config((folder / "config.json").string());
    tokenizer_ = std::make_unique<bert::WordPieceTokenizer>((folder / "vocab.txt").string(),
                                                            tokenizer_options(folder));
    model_ = std::make_unique<bert::BertModel>((folder / "model.safetensors").string(), config,
                                               cfg_.precision);
  } catch (const std::runtime_error& e) {
    throw InvalidArgument(std::string("bert: ") + e.what());
  }
  if (cfg_.pooling == bert::Pooling::Cls && !model_->has_pooler())
    throw InvalidArgument("bert: pooling 'cls' needs a pooler, and " + folder_name +
                          " has none (DistilBERT never has one): use cls_before_pooler or mean");
  const auto limit = static_cast<size_t>(model_->config().max_positions);
  const size_t asked = cfg_.max_length;
  if (asked == 1 || asked > limit)
    throw InvalidArgument("bert: max_length " + std::to_string(asked) + " outside 2.." +
                          std::to_string(limit) + " (the model's max_position_embeddings)");
  max_length_ = asked == 0 ? limit : asked;
}

void BertEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  const size_t d = dim();
  std::vector<std::vector<int32_t>> ids;
  for (size_t first = 0; first < n; first += cfg_.batch_size) {
    const size_t count = std::min(cfg_.batch_size, n - first);
    ids.clear();
    for (size_t i = 0; i < count; ++i)
      ids.push_back(tokenizer_->encode(texts[first + i], max_length_));
    model_->embed(ids, cfg_.pooling, out + first * d);
  }
  if (!cfg_.normalize) return;
  for (size_t i = 0; i < n; ++i) {
    float* row = out + i * d;
    double norm = 0;
    for (size_t k = 0; k < d; ++k) norm += static_cast<double>(row[k]) * row[k];
    if (norm > 0)
      for (size_t k = 0; k < d; ++k) row[k] = static_cast<float>(row[k] / std::sqrt(norm));
  }
}

}  // namespace lithe::plugins

LITHE_ENCODER_PLUGIN(lithe::plugins::BertEncoder)
