#include "hashing_encoder.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"

using lithe::Params;
using lithe::plugins::HashingEncoder;

namespace {
Params defaults(Params given = {}) {
  return Params::with_defaults(HashingEncoder::info().params, given);
}
}  // namespace

TEST_CASE("hashing encoder passes the encoder conformance suite", "[encoder][hashing]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  auto enc = plugin.make_encoder("hashing", defaults());
  auto report = lithe::testing::check_encoder(*enc);
  INFO(report.text());
  REQUIRE(report.ok());
}

TEST_CASE("hashing encoder: vectors are unit length and word order matters for bigrams",
          "[encoder][hashing]") {
  HashingEncoder enc(defaults());
  auto a = enc.encode_one("bowl_1 is inside cabinet_2");
  auto b = enc.encode_one("cabinet_2 is inside bowl_1");
  double norm = 0;
  for (float x : a) norm += x * x;
  REQUIRE(std::fabs(norm - 1.0) < 1e-5);
  REQUIRE(a != b);  // same words, different bigrams

  Params uni;
  uni.set("ngrams", int64_t{1});
  HashingEncoder bag(defaults(uni));
  REQUIRE(bag.encode_one("bowl_1 is inside cabinet_2") ==
          bag.encode_one("cabinet_2 is inside bowl_1"));
}

TEST_CASE("hashing encoder: similar texts are closer than unrelated ones", "[encoder][hashing]") {
  HashingEncoder enc(defaults());
  auto dot = [](const std::vector<float>& x, const std::vector<float>& y) {
    double s = 0;
    for (size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
    return s;
  };
  auto cup = enc.encode_one("cup_1 is inside cabinet_1. cup_2 is inside cabinet_1.");
  auto cup2 = enc.encode_one("cup_1 is inside cabinet_2. cup_2 is inside cabinet_2.");
  auto window = enc.encode_one("window_3 is open. the robot is in the bedroom.");
  REQUIRE(dot(cup, cup2) > dot(cup, window));
}

TEST_CASE("hashing encoder: the seed changes the bucket layout", "[encoder][hashing]") {
  Params s1;
  s1.set("seed", int64_t{1});
  HashingEncoder a(defaults()), b(defaults(s1));
  REQUIRE(a.encode_one("sink_1 is toggled on") != b.encode_one("sink_1 is toggled on"));
}
