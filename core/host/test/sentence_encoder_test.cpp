// Encoding a text by its sentences (lithe/host/sentence_encoder.h): where sentences end, the
// mean, one call for a batch's distinct sentences, and the registry's `text_unit`.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/host/sentence_encoder.h"
#include "lithe/testing/conformance.h"
#include "lithe/testing/switches.h"

using lithe::Encoder;
using lithe::host::SentenceEncoder;
using lithe::host::split_sentences;
using lithe::testing::LetterCountEncoder;
using Views = std::vector<std::string_view>;

namespace {

// Records every call's texts.
struct RecordingEncoder : LetterCountEncoder {
  std::vector<std::vector<std::string>> calls;
  void encode(const std::string_view* texts, size_t n, float* out) override {
    calls.emplace_back(texts, texts + n);
    LetterCountEncoder::encode(texts, n, out);
  }
};

std::vector<float> mean_of(Encoder& e, const Views& sentences) {
  std::vector<double> sum(e.dim());
  for (std::string_view s : sentences) {
    const auto v = e.encode_one(s);
    for (size_t k = 0; k < v.size(); ++k) sum[k] += v[k];
  }
  std::vector<float> out(e.dim());
  for (size_t k = 0; k < out.size(); ++k) out[k] = float(sum[k] / double(sentences.size()));
  return out;
}

}  // namespace

TEST_CASE("sentences: a full stop before a space or the end, or a line break, ends one",
          "[encoder][sentence]") {
  CHECK(split_sentences("cup_1 is inside cabinet_1. cabinet_1 is open.") ==
        Views{"cup_1 is inside cabinet_1.", "cabinet_1 is open."});
  CHECK(split_sentences("  a is b.   c is d.  ") == Views{"a is b.", "c is d."});
  // A description: the initial state, a line break, the goal (whose last sentence has no stop).
  CHECK(split_sentences("a is open.\nFor every cup, the cup is clean") ==
        Views{"a is open.", "For every cup, the cup is clean"});
  CHECK(split_sentences("put 2.5 cups in.x") == Views{"put 2.5 cups in.x"});  // no stop there
  CHECK(split_sentences("a.\n\n. b.") == Views{"a.", ".", "b."});
  CHECK(split_sentences("no stop at all") == Views{"no stop at all"});
  CHECK(split_sentences("") == Views{""});
  CHECK(split_sentences(" \n ") == Views{" \n "});  // nothing but space: the text itself
}

TEST_CASE("sentence encoder: a text's vector is the mean of its sentences' vectors",
          "[encoder][sentence]") {
  auto inner = std::make_unique<RecordingEncoder>();
  RecordingEncoder& calls = *inner;
  SentenceEncoder enc(std::move(inner));
  LetterCountEncoder letters;
  CHECK(enc.dim() == letters.dim());
  const std::string_view state = "cup_1 is inside cabinet_1. cabinet_1 is open. cup_1 is dusty.";
  CHECK(enc.encode_one(state) == mean_of(letters, split_sentences(state)));
  CHECK(enc.encode_one("one sentence.") == letters.encode_one("one sentence."));
  // A sentence said twice counts twice in the mean, but is encoded once.
  calls.calls.clear();
  CHECK(enc.encode_one("a is b. a is b. c is open.") ==
        mean_of(letters, {"a is b.", "a is b.", "c is open."}));
  REQUIRE(calls.calls.size() == 1);
  CHECK(calls.calls[0] == std::vector<std::string>{"a is b.", "c is open."});
}

TEST_CASE("sentence encoder: a batch's distinct sentences go in one call, rows as single calls",
          "[encoder][sentence]") {
  auto inner = std::make_unique<RecordingEncoder>();
  RecordingEncoder& calls = *inner;
  SentenceEncoder enc(std::move(inner));
  const Views texts{"a is b. c is d.", "c is d. e is f.", "a is b."};
  std::vector<float> batch(texts.size() * enc.dim());
  enc.encode(texts.data(), texts.size(), batch.data());
  REQUIRE(calls.calls.size() == 1);
  CHECK(calls.calls[0] == std::vector<std::string>{"a is b.", "c is d.", "e is f."});
  for (size_t i = 0; i < texts.size(); ++i) {
    const auto single = enc.encode_one(texts[i]);
    CHECK(std::equal(single.begin(), single.end(), batch.begin() + long(i * enc.dim())));
  }
  CHECK(lithe::testing::check_encoder(enc).ok());
}

TEST_CASE("sentence encoder: text_unit=sentence from the registry, cached or not, same bits",
          "[encoder][sentence]") {
  lithe::host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  const auto& specs = reg.find(lithe::Kind::Encoder, "hashing")->params();
  CHECK(
      std::any_of(specs.begin(), specs.end(), [](const auto& s) { return s.name == "text_unit"; }));
  lithe::Params sentence, uncached;
  sentence.set("text_unit", std::string("sentence"));
  uncached = sentence;
  uncached.set("cache_size", int64_t{0});
  auto whole = reg.make_encoder("hashing", {});
  auto by_sentence = reg.make_encoder("hashing", sentence);
  auto by_sentence_uncached = reg.make_encoder("hashing", uncached);
  const std::string_view state = "cup_1 is inside cabinet_1. cabinet_1 is open. cup_1 is dusty.";
  const auto expected = mean_of(*whole, split_sentences(state));
  CHECK(by_sentence->encode_one(state) == expected);
  CHECK(by_sentence->encode_one(state) == expected);  // now from the cache
  CHECK(by_sentence_uncached->encode_one(state) == expected);
  CHECK(by_sentence->encode_one(state) != whole->encode_one(state));
  CHECK_FALSE(by_sentence->has_sparse());
  // The cache under it is the host's, counting sentences: three misses, then three hits in each
  // of the two calls after the first.
  const auto* cache = lithe::host::encoder_cache(*by_sentence);
  REQUIRE(cache != nullptr);
  CHECK(cache->stats().misses == 3);
  CHECK(cache->stats().hits == 6);
  CHECK(lithe::host::encoder_cache(*by_sentence_uncached) == nullptr);
  lithe::Params wrong;
  wrong.set("text_unit", std::string("word"));
  try {
    reg.make_encoder("hashing", wrong);
    FAIL("text_unit=word was accepted");
  } catch (const lithe::Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("text_unit") && Catch::Contains("sentence"));
  }
}
