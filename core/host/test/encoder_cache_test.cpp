// The host's encoder cache (lithe/sdk/encoder_cache.h) and the encoder conformance suite's
// own faults.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "lithe/host/registry.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/testing/conformance.h"
#include "lithe/testing/switches.h"

using lithe::CachedEncoder;
using lithe::Encoder;
using lithe::testing::LetterCountEncoder;

namespace {

// Counts the texts it is asked to encode.
struct CountingEncoder : LetterCountEncoder {
  size_t encoded = 0;
  void encode(const std::string_view* texts, size_t n, float* out) override {
    encoded += n;
    LetterCountEncoder::encode(texts, n, out);
  }
};

// dim 1, every text [1.0]: unit length and deterministic, but says nothing.
struct ConstantEncoder : Encoder {
  size_t dim() const override { return 1; }
  void encode(const std::string_view*, size_t n, float* out) override {
    std::fill(out, out + n, 1.0f);
  }
};

// Each fit adds to what the last one learnt.
struct AccumulatingFit : LetterCountEncoder {
  float seen = 0;
  bool needs_fit() const override { return true; }
  void fit(const std::string_view*, size_t n) override { seen += float(n); }
  void encode(const std::string_view* texts, size_t n, float* out) override {
    LetterCountEncoder::encode(texts, n, out);
    for (size_t i = 0; i < n; ++i) out[i * dim()] += seen;
  }
};

}  // namespace

TEST_CASE("conformance: an encoder that maps every text to one vector fails", "[conformance]") {
  ConstantEncoder constant;
  auto report = lithe::testing::check_encoder(constant);
  CHECK_FALSE(report.ok());
  CHECK_THAT(report.text(), Catch::Contains("different texts 0 and 1 gave identical encodings"));
  LetterCountEncoder letters;
  CHECK(lithe::testing::check_encoder(letters).ok());
}

TEST_CASE("conformance: an encoder whose fits accumulate fails", "[conformance]") {
  AccumulatingFit enc;
  auto report = lithe::testing::check_encoder(enc);
  CHECK_THAT(report.text(), Catch::Contains("fit twice on the same corpus gave another encoder"));
}

TEST_CASE("encoder cache: hits return the stored vectors, misses are encoded once, in one batch",
          "[encoder][cache]") {
  auto counting = std::make_unique<CountingEncoder>();
  CountingEncoder& inner = *counting;
  CachedEncoder cache(std::move(counting), 2);
  std::vector<std::string_view> texts = {"cup", "bowl", "cup"};
  std::vector<float> out(3 * cache.dim());
  cache.encode(texts.data(), texts.size(), out.data());
  CHECK(inner.encoded == 2);  // "cup" once
  CHECK(cache.stats().misses == 3);
  CHECK(cache.encode_one("bowl") == inner.encode_one("bowl"));
  CHECK(cache.stats().hits == 1);
  cache.encode_one("sink");  // capacity 2: the least recently used ("cup") goes
  inner.encoded = 0;
  cache.encode_one("cup");
  CHECK(inner.encoded == 1);
  CHECK(cache.stats().size == 2);
  CHECK(cache.stats().hit_rate() == Approx(1.0 / 6.0));
  REQUIRE(lithe::testing::check_encoder(cache).ok());
}

TEST_CASE("encoder cache: safe under concurrent callers", "[encoder][cache]") {
  CachedEncoder cache(std::make_unique<LetterCountEncoder>(), 8);
  LetterCountEncoder reference;
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 500; ++i) {
        const std::string text = "text " + std::to_string((i * 7 + t) % 20);
        if (cache.encode_one(text) != reference.encode_one(text)) ++wrong;
      }
    });
  for (auto& th : threads) th.join();
  CHECK(wrong == 0);
  CHECK(cache.stats().hits + cache.stats().misses == 2000);
  CHECK(cache.stats().size <= 8);
}

namespace {

// Not thread-safe, as a plugin's encoder need not be: notices being entered twice at once.
struct NotReentrant : LetterCountEncoder {
  std::atomic<int> inside{0}, overlaps{0};
  void enter() {
    if (inside.fetch_add(1) != 0) ++overlaps;
    std::this_thread::yield();  // widen the window a second caller would have
  }
  void encode(const std::string_view* texts, size_t n, float* out) override {
    enter();
    LetterCountEncoder::encode(texts, n, out);
    --inside;
  }
  bool needs_fit() const override { return true; }
  void fit(const std::string_view*, size_t) override {
    enter();
    --inside;
  }
};

}  // namespace

TEST_CASE(
    "encoder cache: batches, single texts and fits from many threads never overlap "
    "inside the wrapped encoder",
    "[encoder][cache][threads]") {
  auto owned = std::make_unique<NotReentrant>();
  NotReentrant& inner = *owned;
  CachedEncoder cache(std::move(owned), 16);
  LetterCountEncoder reference;
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 300; ++i) {
        // A batch with repeats and misses, checked row by row against the reference.
        std::vector<std::string> texts;
        for (int k = 0; k < 5; ++k) texts.push_back("t" + std::to_string((i * 3 + k * t) % 40));
        std::vector<std::string_view> views(texts.begin(), texts.end());
        std::vector<float> got(texts.size() * cache.dim()), want(got.size());
        cache.encode(views.data(), views.size(), got.data());
        reference.encode(views.data(), views.size(), want.data());
        if (got != want) ++wrong;
        if (t == 0 && i % 50 == 0) cache.fit(views.data(), views.size());  // clears the cache
      }
    });
  for (auto& th : threads) th.join();
  CHECK(wrong == 0);
  CHECK(inner.overlaps == 0);
  CHECK(cache.stats().size <= 16);
}

TEST_CASE("the registry makes and runs encoders from many threads at once",
          "[encoder][cache][threads]") {
  lithe::host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  const std::vector<std::string> texts = {"open the window", "a cup is on the table",
                                          "the microwave is closed"};
  std::vector<std::string_view> views(texts.begin(), texts.end());
  auto sequential = reg.make_encoder("hashing", {});
  std::vector<float> want(texts.size() * sequential->dim());
  sequential->encode(views.data(), views.size(), want.data());
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 40; ++i) {
        auto enc = reg.make_encoder("hashing", {});  // each thread its own instance
        std::vector<float> got(want.size());
        enc->encode(views.data(), views.size(), got.data());
        if (got != want) ++wrong;
      }
    });
  for (auto& th : threads) th.join();
  CHECK(wrong == 0);
}

TEST_CASE("encoder cache: every encoder the host makes has cache_size, 0 turns it off",
          "[encoder][cache]") {
  lithe::host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  const auto& specs = reg.find(lithe::Kind::Encoder, "hashing")->params();
  CHECK(std::any_of(specs.begin(), specs.end(),
                    [](const auto& s) { return s.name == "cache_size"; }));
  auto cached = reg.make_encoder("hashing", {});
  REQUIRE(dynamic_cast<CachedEncoder*>(cached.get()) != nullptr);
  lithe::Params off;
  off.set("cache_size", int64_t{0});
  CHECK(dynamic_cast<CachedEncoder*>(reg.make_encoder("hashing", off).get()) == nullptr);
}

TEST_CASE(
    "encoder cache: sharers of one store encode a text once between them, each counting "
    "its own view",
    "[encoder][cache]") {
  auto store = std::make_shared<lithe::EncodingStore>(LetterCountEncoder().dim(), 16);
  auto a_inner = std::make_unique<CountingEncoder>(), b_inner = std::make_unique<CountingEncoder>();
  CountingEncoder &a_count = *a_inner, &b_count = *b_inner;
  CachedEncoder a(std::move(a_inner), 16, store), b(std::move(b_inner), 16, store);
  LetterCountEncoder reference;
  CHECK(a.encode_one("cup") == reference.encode_one("cup"));
  CHECK(b.encode_one("cup") == reference.encode_one("cup"));  // from the store
  CHECK(a_count.encoded == 1);
  CHECK(b_count.encoded == 0);
  // Each counts against its own view, as without sharing: b's first "cup" is its miss.
  CHECK(a.stats().misses == 1);
  CHECK(b.stats().misses == 1);
  CHECK(b.encode_one("cup") == reference.encode_one("cup"));
  CHECK(b.stats().hits == 1);
  const auto s = store->stats();
  CHECK(s.misses == 1);  // encoded once
  CHECK(s.hits == 1);    // b's first "cup"
  CHECK(s.size == 1);
  CHECK(s.bytes == 3 + a.dim() * sizeof(float));
}

TEST_CASE("encoder cache: the registry shares a store per plugin, parameters and file content",
          "[encoder][cache]") {
  lithe::host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  auto store_of = [&](const lithe::Params& p) {
    auto enc = reg.make_encoder("hashing", p);
    auto* c = dynamic_cast<CachedEncoder*>(enc.get());
    REQUIRE(c != nullptr);
    c->encode_one("the cup is on the table");
    return c->store();
  };
  const lithe::Params none;
  lithe::Params wide;
  wide.set("dim", int64_t{64});
  CHECK(store_of(none) == store_of(none));
  CHECK(store_of(none) != store_of(wide));
  CHECK(store_of(none)->stats().hits >= 1);  // the second encoder found the first's vector
}

TEST_CASE(
    "encoder cache: a cache folder hands vectors to another process's store, safely under "
    "concurrent writers",
    "[encoder][cache]") {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / "lithe_encoder_cache_folder";
  fs::remove_all(folder);
  LetterCountEncoder reference;
  const size_t dim = reference.dim();
  // Eight stores (as eight processes would have) write the same texts into one folder at once.
  std::vector<std::thread> writers;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 8; ++t)
    writers.emplace_back([&] {
      lithe::EncodingStore store(dim, 64, folder.string());
      for (int i = 0; i < 40; ++i) {
        const std::string text = "the cup " + std::to_string(i);
        if (!store.find(text)) store.insert(text, reference.encode_one(text));
      }
      for (int i = 0; i < 40; ++i) {
        const std::string text = "the cup " + std::to_string(i);
        if (*store.find(text) != reference.encode_one(text)) ++wrong;
      }
    });
  for (auto& w : writers) w.join();
  CHECK(wrong == 0);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    CHECK(e.path().extension() == ".vec");  // no temporary left behind
    ++files;
  }
  CHECK(files == 40);
  // A fresh store (the next process) encodes nothing: every vector comes from the folder.
  auto inner = std::make_unique<CountingEncoder>();
  CountingEncoder& count = *inner;
  CachedEncoder later(std::move(inner), 64,
                      std::make_shared<lithe::EncodingStore>(dim, 64, folder.string()));
  for (int i = 0; i < 40; ++i) {
    const std::string text = "the cup " + std::to_string(i);
    CHECK(later.encode_one(text) == reference.encode_one(text));
  }
  CHECK(count.encoded == 0);
  CHECK(later.store()->stats().folder_hits == 40);
  // A file that is not the text's (a hash collision, a cut-short file) is a miss, not a vector.
  for (const auto& e : fs::directory_iterator(folder)) fs::resize_file(e.path(), 20);
  lithe::EncodingStore damaged(dim, 64, folder.string());
  CHECK(damaged.find("the cup 3") == nullptr);
  CHECK(damaged.stats().folder_hits == 0);
  fs::remove_all(folder);
}

TEST_CASE("encoder cache: the registry names a configuration's cache folder by its key",
          "[encoder][cache]") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "lithe_encoder_cache_root";
  fs::remove_all(root);
  lithe::Params p;
  p.set("cache_folder", root.string());
  {
    lithe::host::Registry first;  // one process
    first.scan({LITHE_PLUGIN_DIR});
    first.make_encoder("hashing", p)->encode_one("the bowl is in the sink");
  }
  lithe::host::Registry second;  // the next
  second.scan({LITHE_PLUGIN_DIR});
  auto enc = second.make_encoder("hashing", p);
  enc->encode_one("the bowl is in the sink");
  const auto* cached = dynamic_cast<CachedEncoder*>(enc.get());
  REQUIRE(cached != nullptr);
  CHECK(cached->store()->stats().folder_hits == 1);
  size_t configurations = 0;
  for (const auto& e : fs::directory_iterator(root)) {
    CHECK(e.path().filename().string().rfind("hashing-", 0) == 0);
    CHECK(fs::exists(e.path() / "configuration.txt"));
    ++configurations;
  }
  CHECK(configurations == 1);
  lithe::Params wide = p;  // other parameters: another folder
  wide.set("dim", int64_t{64});
  second.make_encoder("hashing", wide)->encode_one("the bowl is in the sink");
  CHECK(std::distance(fs::directory_iterator(root), fs::directory_iterator()) == 2);
  fs::remove_all(root);
}

namespace {

// Slow, so that sharers asking for the same text at once overlap; counts across instances.
struct SlowCounting : LetterCountEncoder {
  std::atomic<int>* encoded;
  bool fail = false;
  std::atomic<bool> entered{false};
  explicit SlowCounting(std::atomic<int>* count, bool fails = false)
      : encoded(count), fail(fails) {}
  void encode(const std::string_view* texts, size_t n, float* out) override {
    entered = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (fail) throw std::runtime_error("failed on purpose");
    *encoded += static_cast<int>(n);
    LetterCountEncoder::encode(texts, n, out);
  }
};

}  // namespace

TEST_CASE("encoder cache: sharers asking for one text at the same moment encode it once",
          "[encoder][cache][threads]") {
  auto store = std::make_shared<lithe::EncodingStore>(LetterCountEncoder().dim(), 16);
  std::atomic<int> encoded{0};
  std::vector<std::unique_ptr<CachedEncoder>> sharers;
  for (int t = 0; t < 4; ++t)
    sharers.push_back(
        std::make_unique<CachedEncoder>(std::make_unique<SlowCounting>(&encoded), 16, store));
  LetterCountEncoder reference;
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (auto& s : sharers)
    threads.emplace_back([&, enc = s.get()] {
      if (enc->encode_one("the same state") != reference.encode_one("the same state")) ++wrong;
    });
  for (auto& th : threads) th.join();
  CHECK(wrong == 0);
  CHECK(encoded == 1);
  CHECK(store->stats().misses == 1);
  CHECK(store->stats().hits == 3);

  // The one encoding fails: its claim is given up, and a sharer waiting for it encodes it.
  std::atomic<int> unused{0};
  auto failing_inner = std::make_unique<SlowCounting>(&unused, true);
  SlowCounting& failing_state = *failing_inner;
  CachedEncoder failing(std::move(failing_inner), 16, store);
  std::thread first([&] { CHECK_THROWS(failing.encode_one("another state")); });
  while (!failing_state.entered) std::this_thread::yield();  // it holds the claim now
  CHECK(sharers[0]->encode_one("another state") == reference.encode_one("another state"));
  first.join();
  CHECK(encoded == 2);
}
