#include "bert_encoder.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lithe/host/test/isa_levels.h"
#include "lithe/host/test/plugin_under_test.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/testing/conformance.h"
#include "safetensors.h"

using lithe::Params;
using lithe::plugins::BertEncoder;
using lithe::plugins::bert::TokenizerOptions;
using lithe::plugins::bert::WordPieceTokenizer;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = BERT_FIXTURES;

Params params(const fs::path& checkpoint, const std::string& pooling, int64_t max_length = 0) {
  Params given;
  given.set("checkpoint", checkpoint.string());
  given.set("pooling", pooling);
  given.set("max_length", max_length);
  return Params::with_defaults(BertEncoder::info().params, given);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::vector<int32_t> ids(const std::string& text, size_t max_length = 32,
                         TokenizerOptions options = {}) {
  WordPieceTokenizer tok((kFixtures / "tiny_bert" / "vocab.txt").string(), options);
  return tok.encode(text, max_length);
}

using Ids = std::vector<int32_t>;

// A scratch copy of a fixture checkpoint, to break one thing in it; `tag` keeps the copies of
// tests that CTest runs at once apart.
fs::path scratch_copy(const std::string& model, const std::string& tag = "errors") {
  fs::path dir = fs::temp_directory_path() / ("lithe_bert_test_" + model + "_" + tag);
  fs::remove_all(dir);
  fs::copy(kFixtures / model, dir);
  return dir;
}

std::string load_error(const fs::path& checkpoint, const std::string& pooling = "mean") {
  try {
    BertEncoder enc(params(checkpoint, pooling));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// The largest difference of an element of out (a vector of dim floats per text) from the
// reference's rows.
double worst_gap(const std::vector<float>& out, const nlohmann::json& rows, size_t dim) {
  double worst = 0;
  for (size_t t = 0; t < rows.size(); ++t) {
    const auto want = rows[t].get<std::vector<float>>();
    REQUIRE(want.size() == dim);
    for (size_t k = 0; k < dim; ++k)
      worst = std::max(worst, std::fabs(double(out[t * dim + k]) - want[k]));
  }
  return worst;
}

}  // namespace

// Vocabulary of the fixtures (make_fixtures.py): [PAD]0 [UNK]1 [CLS]2 [SEP]3, the5 a6 is7
// cabinet13 bowl14 cup15 cafe24 un32 ##s33 ##es34 ##d41 ##2 44 _45 .46 !48 ?49 中54 文55 1:56
// ##x62 ab65 abc66.

TEST_CASE("bert tokenizer: lower-casing and accent stripping when uncased", "[encoder][bert]") {
  REQUIRE(ids("CUP Cup") == Ids{2, 15, 15, 3});
  REQUIRE(ids("Caf\u00e9") == Ids{2, 24, 3});
  REQUIRE(ids("Cafe\u0301") == Ids{2, 24, 3});  // a combining accent, composed by NFC first
  WordPieceTokenizer cased((kFixtures / "tiny_bert" / "vocab.txt").string(),
                           TokenizerOptions{false, TokenizerOptions::Accents::Default, true});
  REQUIRE(cased.basic_tokens("Caf\u00e9 CUP") == std::vector<std::string>{"Caf\u00e9", "CUP"});
  REQUIRE(cased.encode("CUP", 8) == Ids{2, 1, 3});
}

TEST_CASE("bert tokenizer: whitespace and control characters are cleaned up", "[encoder][bert]") {
  REQUIRE(ids(std::string("cup\t\n bowl\r", 11)) == Ids{2, 15, 14, 3});
  REQUIRE(ids(std::string("cu\0p", 4)) == Ids{2, 15, 3});           // NUL dropped
  REQUIRE(ids("cu\u200bp") == Ids{2, 15, 3});                       // format character dropped
  REQUIRE(ids("cup\u00a0bowl\u3000cup") == Ids{2, 15, 14, 15, 3});  // Unicode spaces split
  REQUIRE(ids("cup\x01\x7f") == Ids{2, 15, 3});                     // control characters
  REQUIRE(ids("\xff"
              "cup") == Ids{2, 15, 3});  // invalid UTF-8 becomes U+FFFD, which is dropped
}

TEST_CASE("bert tokenizer: punctuation and CJK characters are split off", "[encoder][bert]") {
  REQUIRE(ids("cup.bowl!") == Ids{2, 15, 46, 14, 48, 3});
  REQUIRE(ids("cup$") == Ids{2, 15, 1, 3});               // ASCII symbols count as punctuation
  REQUIRE(ids("cup\u3001bowl") == Ids{2, 15, 1, 14, 3});  // Unicode punctuation (Po)
  REQUIRE(ids("bowl_1") == Ids{2, 14, 45, 56, 3});
  REQUIRE(ids("\u4e2d\u6587cup") == Ids{2, 54, 55, 15, 3});
}

TEST_CASE("bert tokenizer: greedy longest-match-first WordPiece", "[encoder][bert]") {
  REQUIRE(ids("abc") == Ids{2, 66, 3});
  REQUIRE(ids("abcx") == Ids{2, 66, 62, 3});
  REQUIRE(ids("abd") == Ids{2, 65, 41, 3});
  REQUIRE(ids("cups dishes") == Ids{2, 15, 33, 23, 34, 3});
  REQUIRE(ids("cup22") == Ids{2, 15, 44, 44, 3});
}

TEST_CASE("bert tokenizer: [UNK] for unmatched or over-long words", "[encoder][bert]") {
  REQUIRE(ids("abq cup") == Ids{2, 1, 15, 3});  // "##q" matches nothing: the whole word
  REQUIRE(ids(std::string(101, 'a'), 200) == Ids{2, 1, 3});
  Ids hundred{2, 6};
  hundred.insert(hundred.end(), 99, 38);  // a ##a ##a ...
  hundred.push_back(3);
  REQUIRE(ids(std::string(100, 'a'), 200) == hundred);
}

TEST_CASE("bert tokenizer: [CLS] ... [SEP], truncation, special tokens kept", "[encoder][bert]") {
  REQUIRE(ids("") == Ids{2, 3});
  REQUIRE(ids("cup cup cup cup", 5) == Ids{2, 15, 15, 15, 3});
  REQUIRE(ids("cups cups", 4) == Ids{2, 15, 33, 3});  // truncation cuts between pieces
  REQUIRE(ids("cup [SEP] bowl") == Ids{2, 15, 3, 14, 3});
}

TEST_CASE("bert encoder: agrees with the PyTorch reference on both layouts and all poolings",
          "[encoder][bert]") {
  const nlohmann::json ref = read_json(kFixtures / "reference.json");
  const auto texts = ref["texts"].get<std::vector<std::string>>();
  const int64_t max_length = ref["max_length"];
  for (const auto& [model, entry] : ref["models"].items()) {
    for (const auto& [pooling, rows] : entry["embeddings"].items()) {
      INFO(model << " pooling " << pooling);
      BertEncoder enc(params(kFixtures / model, pooling, max_length));
      std::vector<std::string_view> views(texts.begin(), texts.end());
      std::vector<float> out(views.size() * enc.dim());
      enc.encode(views.data(), views.size(), out.data());
      for (size_t t = 0; t < texts.size(); ++t) {
        INFO("text " << t);
        REQUIRE(enc.tokenizer().encode(texts[t], enc.max_length()) == entry["ids"][t].get<Ids>());
      }
      CHECK(worst_gap(out, rows, enc.dim()) < 1e-4);
    }
  }
}

// Every ISA variant of the plugin this CPU runs (LITHE_ISA pins it; x86-64-v4 runs bert's own
// fp32 kernel, fp32_linear.h, the others Eigen's), without a cache: the fixtures against the
// PyTorch reference, and a batch of them against single calls.
TEST_CASE("bert encoder: every ISA variant agrees with the reference, batches with single calls",
          "[encoder][bert][isa]") {
  const nlohmann::json ref = read_json(kFixtures / "reference.json");
  const auto texts = ref["texts"].get<std::vector<std::string>>();
  const std::vector<std::string_view> views(texts.begin(), texts.end());
  for (const std::string& level : lithe::host::test::runnable_isa_levels()) {
    setenv("LITHE_ISA", level.c_str(), 1);
    const auto plugin = lithe::host::test::plugin_under_test();
    unsetenv("LITHE_ISA");
    for (const auto& [model, entry] : ref["models"].items())
      for (const auto& [pooling, rows] : entry["embeddings"].items()) {
        INFO(level << " " << model << " pooling " << pooling);
        Params p = params(kFixtures / model, pooling, ref["max_length"].get<int64_t>());
        p.set("cache_size", int64_t{0});
        auto enc = plugin.make_encoder("bert", p);
        const size_t dim = enc->dim();
        std::vector<float> out(views.size() * dim);
        enc->encode(views.data(), views.size(), out.data());
        CHECK(worst_gap(out, rows, dim) < 1e-4);
        for (size_t t = 0; t < texts.size(); ++t) {
          const auto one = enc->encode_one(texts[t]);
          REQUIRE(std::equal(one.begin(), one.end(), out.begin() + long(t * dim)));
        }
      }
  }
}

TEST_CASE("bert encoder passes the encoder conformance suite", "[encoder][bert]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  for (const char* model : {"tiny_bert", "tiny_distilbert"})
    for (const char* precision : {"fp32", "int8"}) {
      INFO(model << " " << precision);
      Params p = params(kFixtures / model, "mean");
      p.set("precision", std::string(precision));
      auto enc = plugin.make_encoder("bert", p);
      auto report = lithe::testing::check_encoder(*enc);
      INFO(report.text());
      REQUIRE(report.ok());
    }
}

TEST_CASE("bert encoder: a batch of mixed lengths gives exactly the single-call rows",
          "[encoder][bert]") {
  Params p = params(kFixtures / "tiny_bert", "cls");
  p.set("batch_size", int64_t{3});  // several forward passes in one call
  BertEncoder enc(p);
  std::vector<std::string_view> texts = {"cup",    "bowl_1 is inside cabinet_2 . ", "", "a a a a a",
                                         "window", "the cup is on top of the sink"};
  std::vector<float> batch(texts.size() * enc.dim());
  enc.encode(texts.data(), texts.size(), batch.data());
  for (size_t i = 0; i < texts.size(); ++i) {
    const auto one = enc.encode_one(texts[i]);
    REQUIRE(std::equal(one.begin(), one.end(), batch.begin() + long(i * enc.dim())));
  }
}

TEST_CASE("bert encoder: normalize gives unit vectors", "[encoder][bert]") {
  Params p = params(kFixtures / "tiny_distilbert", "mean");
  p.set("normalize", true);
  BertEncoder enc(p);
  double norm = 0;
  for (float x : enc.encode_one("the cup is inside the cabinet")) norm += double(x) * x;
  REQUIRE(std::fabs(norm - 1.0) < 1e-5);
}

TEST_CASE("bert encoder: clear errors for bad checkpoints", "[encoder][bert]") {
  using Catch::Matchers::Contains;
  REQUIRE_THAT(load_error(kFixtures / "no_such_model"), Contains("is not a folder"));
  REQUIRE_THAT(load_error(kFixtures / "tiny_distilbert", "cls"), Contains("needs a pooler"));

  const fs::path dir = scratch_copy("tiny_bert");
  const fs::path config = dir / "config.json", weights = dir / "model.safetensors";
  const nlohmann::json good_config = read_json(config);
  auto write_config = [&](const nlohmann::json& j) { std::ofstream(config) << j.dump(); };

  std::ofstream(config) << "{\"model_type\": \"bert\",";
  REQUIRE_THAT(load_error(dir), Contains("config.json: malformed JSON"));
  nlohmann::json c = good_config;
  c["model_type"] = "gpt2";
  write_config(c);
  REQUIRE_THAT(load_error(dir), Contains("model_type 'gpt2' is not supported (valid: bert"));
  c = good_config;
  c.erase("num_attention_heads");
  write_config(c);
  REQUIRE_THAT(load_error(dir), Contains("missing key 'num_attention_heads'"));
  c = good_config;
  c["hidden_size"] = 32;  // the tensors are 16 wide
  write_config(c);
  REQUIRE_THAT(load_error(dir), Contains("shape [89, 16], the config needs [89, 32]"));
  write_config(good_config);
  fs::remove(dir / "vocab.txt");
  REQUIRE_THAT(load_error(dir), Contains("vocab.txt: cannot open"));
  std::ofstream(dir / "vocab.txt") << "[PAD]\n[UNK]\n[SEP]\ncup\n";
  REQUIRE_THAT(load_error(dir), Contains("has no [CLS] token"));
  fs::copy_file(kFixtures / "tiny_bert" / "vocab.txt", dir / "vocab.txt",
                fs::copy_options::overwrite_existing);
  REQUIRE_THAT(load_error(dir), Contains("no error"));

  // The safetensors file: truncated, corrupt header, wrong dtype, missing.
  std::string bytes;
  {
    std::ifstream in(weights, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write_weights = [&](const std::string& b) {
    std::ofstream(weights, std::ios::binary | std::ios::trunc) << b;
  };
  write_weights(bytes.substr(0, bytes.size() - 100));
  REQUIRE_THAT(load_error(dir), Contains("outside the file"));
  write_weights(bytes.substr(0, 5));
  REQUIRE_THAT(load_error(dir), Contains("truncated: shorter than the 8-byte header length"));
  write_weights(bytes.substr(0, 40));
  REQUIRE_THAT(load_error(dir), Contains("corrupt or truncated header"));
  std::string corrupt = bytes;
  corrupt[8] = '[';  // the header's opening brace
  corrupt[9] = '{';
  write_weights(corrupt);
  REQUIRE_THAT(load_error(dir), Contains("corrupt header"));
  uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | uint8_t(bytes[size_t(i)]);
  nlohmann::json header = nlohmann::json::parse(bytes.substr(8, header_len));
  header["bert.embeddings.word_embeddings.weight"]["dtype"] = "I32";
  std::string text = header.dump();
  text.resize((text.size() + 7) / 8 * 8, ' ');
  std::string retyped(8, '\0');
  for (int i = 0; i < 8; ++i) retyped[size_t(i)] = char((text.size() >> (8 * i)) & 0xFF);
  write_weights(retyped + text + bytes.substr(8 + header_len));
  REQUIRE_THAT(load_error(dir), Contains("dtype I32 is not a float type"));
  fs::remove(weights);
  REQUIRE_THAT(load_error(dir), Contains("model.safetensors: cannot open"));
  // Only torch's pickle: the message names the converter and the one-line conversion.
  std::ofstream(dir / "pytorch_model.bin") << "a pickle";
  REQUIRE_THAT(load_error(dir), Contains("has pytorch_model.bin but no model.safetensors") &&
                                    Contains("scripts/convert_pytorch_bin.py " + dir.string()) &&
                                    Contains("save_pretrained("));
  fs::remove_all(dir);
}

namespace {

// The fixture's safetensors file split into header (JSON) and data, and put back together.
struct SafetensorsBytes {
  nlohmann::json header;
  std::string data;

  explicit SafetensorsBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    uint64_t len = 0;
    for (int i = 7; i >= 0; --i) len = (len << 8) | uint8_t(bytes[size_t(i)]);
    header = nlohmann::json::parse(bytes.substr(8, len));
    data = bytes.substr(8 + len);
  }
  void write(const fs::path& file) const {
    std::string text = header.dump();
    text.resize((text.size() + 7) / 8 * 8, ' ');
    std::string len(8, '\0');
    for (int i = 0; i < 8; ++i) len[size_t(i)] = char((text.size() >> (8 * i)) & 0xFF);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << len << text << data;
  }
};

}  // namespace

TEST_CASE("bert encoder: a tensor shape whose byte count overflows is refused before allocating",
          "[encoder][bert]") {
  using Catch::Matchers::Contains;
  const fs::path dir = scratch_copy("tiny_bert", "overflow"), weights = dir / "model.safetensors";
  const SafetensorsBytes good(weights);
  const std::string name = "bert.embeddings.word_embeddings.weight";
  for (const auto& shape : {nlohmann::json::array({(int64_t(1) << 60) + 89, 16}),
                            nlohmann::json::array({int64_t(1) << 62, int64_t(1) << 62}),
                            nlohmann::json::array({16, (int64_t(1) << 62) + 1})}) {
    SafetensorsBytes f = good;
    f.header[name]["shape"] = shape;
    f.write(weights);
    const std::string error = load_error(dir);
    CAPTURE(shape.dump());
    REQUIRE_THAT(error, Contains(weights.string()) && Contains("tensor '" + name + "'") &&
                            Contains("shape [") && Contains("needs more bytes than the"));
  }
  fs::remove_all(dir);
}

TEST_CASE("bert encoder: tensors over the same or overlapping bytes, or holes, are refused",
          "[encoder][bert]") {
  using Catch::Matchers::Contains;
  const fs::path dir = scratch_copy("tiny_bert", "overlap"), weights = dir / "model.safetensors";
  const SafetensorsBytes good(weights);
  // Two tensors of the same shape: the second pointed at the first's bytes, then half over them.
  const std::string a = "bert.encoder.layer.0.attention.self.query.weight";
  const std::string b = "bert.encoder.layer.0.attention.self.key.weight";
  REQUIRE(good.header[a]["shape"] == good.header[b]["shape"]);
  SafetensorsBytes same = good;
  same.header[b]["data_offsets"] = good.header[a]["data_offsets"];
  same.write(weights);
  REQUIRE_THAT(load_error(dir), Contains(weights.string()) && Contains("overlap") &&
                                    Contains("'" + a + "'") && Contains("'" + b + "'"));

  SafetensorsBytes shifted = good;
  const auto begin = good.header[a]["data_offsets"][0].get<uint64_t>();
  const auto end = good.header[a]["data_offsets"][1].get<uint64_t>();
  shifted.header[b]["data_offsets"] = {begin + (end - begin) / 2, end + (end - begin) / 2};
  shifted.write(weights);
  REQUIRE_THAT(load_error(dir), Contains("overlap"));

  SafetensorsBytes trailing = good;  // bytes no tensor claims
  trailing.data += std::string(64, '\0');
  trailing.write(weights);
  REQUIRE_THAT(load_error(dir), Contains("belong to no tensor"));

  good.write(weights);  // the rewritten original still loads
  REQUIRE_THAT(load_error(dir), Contains("no error"));
  fs::remove_all(dir);
}

TEST_CASE("bert encoder: the host shares a cache per checkpoint content, not per folder name",
          "[encoder][bert][cache]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  const fs::path dir = scratch_copy("tiny_distilbert", "cache");
  auto store_of = [&] {
    auto enc = plugin.make_encoder("bert", params(dir, "mean"));
    auto* cached = dynamic_cast<lithe::CachedEncoder*>(enc.get());
    REQUIRE(cached != nullptr);
    cached->encode_one("the cup is inside the cabinet");
    return cached->store();  // the registry keeps it
  };
  const lithe::EncodingStore* first = store_of();
  REQUIRE(first != nullptr);
  CHECK(store_of() == first);
  CHECK(first->stats().misses == 1);  // the second encoder took the first's vector
  CHECK(first->stats().hits == 1);
  // Other weights under the same folder name: another configuration, another store.
  SafetensorsBytes weights(dir / "model.safetensors");
  weights.data[weights.data.size() / 2] ^= 0x40;
  weights.write(dir / "model.safetensors");
  CHECK(store_of() != first);
  fs::remove_all(dir);
}

TEST_CASE("bert encoder: a value that happens to name a folder is not keyed by its content",
          "[encoder][bert][cache]") {
  // A study run from a folder holding its output folder "mean" (or "int8", "fp32"): pooling is
  // a value, not a path, so the folder's changing content must not give each run its own store.
  const auto plugin = lithe::host::test::plugin_under_test();
  const fs::path dir = fs::absolute(scratch_copy("tiny_distilbert", "value_names_folder"));
  const fs::path work = dir.parent_path() / "value_names_folder_work", back = fs::current_path();
  fs::create_directories(work / "mean");
  fs::current_path(work);
  auto store_of = [&] {
    auto enc = plugin.make_encoder("bert", params(dir, "mean"));
    auto* cached = dynamic_cast<lithe::CachedEncoder*>(enc.get());
    REQUIRE(cached != nullptr);
    return cached->store();
  };
  const lithe::EncodingStore* first = store_of();
  std::ofstream(work / "mean" / "episodes.csv") << "a run wrote this\n";
  const lithe::EncodingStore* second = store_of();
  fs::current_path(back);
  CHECK(second == first);
  fs::remove_all(work);
  fs::remove_all(dir);
}

namespace {

// The fixtures' texts through both precisions: the largest difference of an element and the
// smallest cosine between a text's two vectors.
struct Gap {
  double max_abs = 0, min_cosine = 1;
};

Gap precision_gap(const fs::path& model, const std::string& pooling) {
  const nlohmann::json ref = read_json(kFixtures / "reference.json");
  const auto texts = ref["texts"].get<std::vector<std::string>>();
  const std::vector<std::string_view> views(texts.begin(), texts.end());
  std::vector<std::vector<float>> out;
  size_t dim = 0;
  for (const char* precision : {"fp32", "int8"}) {
    Params p = params(model, pooling, ref["max_length"].get<int64_t>());
    p.set("precision", std::string(precision));
    BertEncoder enc(p);
    dim = enc.dim();
    out.emplace_back(views.size() * dim);
    enc.encode(views.data(), views.size(), out.back().data());
  }
  Gap gap;
  for (size_t t = 0; t < views.size(); ++t) {
    double dot = 0, a2 = 0, b2 = 0;
    for (size_t k = 0; k < dim; ++k) {
      const double a = out[0][t * dim + k], b = out[1][t * dim + k];
      gap.max_abs = std::max(gap.max_abs, std::fabs(a - b));
      dot += a * b, a2 += a * a, b2 += b * b;
    }
    gap.min_cosine = std::min(gap.min_cosine, dot / std::sqrt(a2 * b2));
  }
  return gap;
}

}  // namespace

TEST_CASE("bert encoder: precision int8 stays close to fp32 on the fixtures", "[encoder][bert]") {
  for (const auto& [model, pooling] :
       std::vector<std::pair<std::string, std::string>>{{"tiny_bert", "cls"},
                                                        {"tiny_bert", "mean"},
                                                        {"tiny_distilbert", "cls_before_pooler"},
                                                        {"tiny_distilbert", "mean"}}) {
    const Gap gap = precision_gap(kFixtures / model, pooling);
    INFO(model << " " << pooling << ": max abs " << gap.max_abs << ", min cosine "
               << gap.min_cosine);
    CHECK(gap.max_abs > 0);  // int8 really runs
    CHECK(gap.max_abs < 0.05);
    CHECK(gap.min_cosine > 0.999);
  }
}

TEST_CASE("bert encoder: int8 batches give exactly the single-call rows", "[encoder][bert]") {
  Params p = params(kFixtures / "tiny_bert", "mean");
  p.set("batch_size", int64_t{2});
  p.set("precision", std::string("int8"));
  BertEncoder enc(p);
  std::vector<std::string_view> texts = {"cup", "bowl_1 is inside cabinet_2 . ", "a a a a a",
                                         "the cup is on top of the sink"};
  std::vector<float> batch(texts.size() * enc.dim());
  enc.encode(texts.data(), texts.size(), batch.data());
  for (size_t i = 0; i < texts.size(); ++i) {
    const auto one = enc.encode_one(texts[i]);
    REQUIRE(std::equal(one.begin(), one.end(), batch.begin() + long(i * enc.dim())));
  }
}

TEST_CASE("bert encoder: an unknown precision is refused naming the valid ones",
          "[encoder][bert]") {
  using Catch::Matchers::Contains;
  Params given;  // as a spec gives it: the host checks it against the declared choices
  given.set("checkpoint", (kFixtures / "tiny_bert").string());
  given.set("precision", std::string("int4"));
  std::string error = "no error";
  try {
    lithe::host::test::plugin_under_test().make_encoder("bert", given);
  } catch (const std::exception& e) {
    error = e.what();
  }
  REQUIRE_THAT(error,
               Contains("precision") && Contains("int4") && Contains("fp32") && Contains("int8"));
}

TEST_CASE("bert encoder: two precisions never share cached vectors", "[encoder][bert][cache]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  const fs::path folder = fs::temp_directory_path() / "lithe_bert_test_precision_cache";
  fs::remove_all(folder);
  auto cached = [&](const std::string& precision, bool in_folder) {
    Params p = params(kFixtures / "tiny_distilbert", "mean");
    p.set("precision", precision);
    if (in_folder) p.set(lithe::kEncoderCacheFolderParam, folder.string());
    auto enc = plugin.make_encoder("bert", p);
    auto* c = dynamic_cast<lithe::CachedEncoder*>(enc.get());
    REQUIRE(c != nullptr);
    const std::vector<float> v = c->encode_one("the cup is inside the cabinet");
    return std::make_pair(c->store(), v);
  };
  for (bool in_folder : {false, true}) {
    INFO("cache folder " << in_folder);
    const auto [fp32, v32] = cached("fp32", in_folder);
    const auto [int8, v8] = cached("int8", in_folder);
    CHECK(fp32 != int8);
    CHECK(v32 != v8);  // each encoded its own vector
    CHECK(int8->stats().misses == 1);
    CHECK(cached("int8", in_folder).second == v8);
  }
  // One folder of vectors per configuration in the cache folder.
  CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 2);
  fs::remove_all(folder);
}
