#include "wordnet_encoder.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"

using lithe::Params;
using lithe::plugins::WordNet;
using lithe::plugins::WordNetEncoder;

namespace {

Params defaults(Params given = {}) {
  return Params::with_defaults(WordNetEncoder::info().params, given);
}

double cosine(const std::vector<float>& x, const std::vector<float>& y) {
  double s = 0, nx = 0, ny = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    s += double(x[i]) * y[i];
    nx += double(x[i]) * x[i];
    ny += double(y[i]) * y[i];
  }
  return nx > 0 && ny > 0 ? s / std::sqrt(nx * ny) : 0.0;
}

// WordNet 3.0 offsets, from /usr/share/wordnet/index.noun.
const char* kCabinet = "n02933112";  // cabinet.n.01
const char* kCrockery = "n03133538";

}  // namespace

TEST_CASE("wordnet encoder passes the encoder conformance suite", "[encoder][wordnet]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  auto enc = plugin.make_encoder("wordnet", defaults());
  auto report = lithe::testing::check_encoder(*enc);
  INFO(report.text());
  REQUIRE(report.ok());
}

TEST_CASE("wordnet: cup and bowl meet in their hypernyms where words share nothing",
          "[encoder][wordnet]") {
  WordNetEncoder enc(defaults());
  const auto cup = enc.concepts("cup");
  const auto bowl = enc.concepts("bowl");
  REQUIRE(cup.count(kCrockery));
  REQUIRE(bowl.count(kCrockery));
  const double cup_bowl = cosine(enc.encode_one("cup"), enc.encode_one("bowl"));
  const double cup_window = cosine(enc.encode_one("cup"), enc.encode_one("window"));
  INFO("cup~bowl " << cup_bowl << ", cup~window " << cup_window);
  REQUIRE(cup_bowl > cup_window + 0.05);
}

TEST_CASE("wordnet: object names go to their category's synset, inflections to base forms",
          "[encoder][wordnet]") {
  WordNetEncoder enc(defaults());
  const auto cabinet = enc.concepts("cabinet_12");
  REQUIRE(cabinet.at(kCabinet) == 1.0);  // first sense only, full weight
  REQUIRE(enc.concepts("electric_refrigerator_1").count("n03273913"));  // a collocation
  REQUIRE(enc.concepts("cabinets") == enc.concepts("cabinet"));         // rule: -s
  REQUIRE(enc.concepts("dishes") == enc.concepts("dish"));              // rule: -es
  REQUIRE(enc.concepts("mice").count("n02330245"));                     // exception list: mouse
  const auto washed = enc.concepts("washed");                           // verb rules: -ed
  for (const auto& [id, w] : enc.concepts("wash"))
    if (id[0] == 'v') REQUIRE(washed.count(id));
  REQUIRE(enc.concepts("qwzx") == std::map<std::string, double>{{"w:qwzx", 1.0}});
}

TEST_CASE("wordnet: fit weights concepts by IDF, the same on every fit", "[encoder][wordnet]") {
  WordNetEncoder enc(defaults());
  const auto before = enc.encode_one("the cup is inside the cabinet");
  std::vector<std::string_view> corpus = {"the cup is inside the cabinet",
                                          "the bowl is inside the cabinet", "the window is open"};
  enc.fit(corpus.data(), corpus.size());
  const auto after = enc.encode_one("the cup is inside the cabinet");
  REQUIRE(before != after);
  enc.fit(corpus.data(), corpus.size());
  REQUIRE(enc.encode_one("the cup is inside the cabinet") == after);
}

TEST_CASE("wordnet: a missing database is a clear error", "[encoder][wordnet]") {
  Params p;
  p.set("database", std::string("/nonexistent/wordnet"));
  try {
    WordNetEncoder enc(defaults(p));
    FAIL("no error");
  } catch (const std::exception& e) {
    REQUIRE_THAT(e.what(), Catch::Matchers::Contains("no WordNet database in '/nonexistent") &&
                               Catch::Matchers::Contains("wordnet-base") &&
                               Catch::Matchers::Contains("LITHE_WORDNET_DIR"));
  }
  setenv("LITHE_WORDNET_DIR", "/nonexistent/env", 1);
  REQUIRE_THROWS_WITH(WordNetEncoder(defaults()), Catch::Matchers::Contains("/nonexistent/env"));
  unsetenv("LITHE_WORDNET_DIR");
}
