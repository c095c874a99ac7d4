// Sweeps: a grid's product, a random draw that is the same for the same seed, and every value
// checked like a plain spec's, the error naming the sweep key and the value's line.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "lithe/host/spec_error.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/sweep.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;

namespace {

const std::string kBase =
    "lithe: 1\n"
    "name: sw\n"
    "activities: [locking_every_window]\n"
    "simulator: {name: symbolic}\n"
    "encoder: {name: hashing, dim: 64}\n"
    "learner: {name: random}\n"
    "train: {episodes: 2, runs: 2}\n";

study::Sweep load(const std::string& sweep) {
  const std::string text = kBase + sweep;
  return study::load_sweep([&] { return host::load_yaml_string(text, "spec.yaml"); },
                           test::plugin_registry());
}

std::string error_of(const std::string& sweep) {
  try {
    load(sweep);
  } catch (const host::SpecError& e) {
    return e.what();
  }
  return "";
}

using Values = std::vector<std::vector<std::pair<std::string, std::string>>>;
Values expand(const std::string& sweep, uint64_t max = 1000) {
  return study::expand_sweep(host::load_yaml_string(kBase + sweep, "spec.yaml"), max);
}

}  // namespace

TEST_CASE("sweep: a grid is the product of the keys' values, the first key outermost",
          "[study][sweep]") {
  const study::Sweep sw = load(
      "sweep:\n"
      "  keys:\n"
      "    encoder.dim: [32, 64, 128]\n"
      "    learner.use_mask: [false, true]\n");
  REQUIRE(sw.settings.size() == 6);
  CHECK(sw.mode == "grid");
  CHECK(sw.run_count() == 12);  // 6 settings x train.runs 2
  std::set<std::pair<int64_t, bool>> seen;
  for (size_t i = 0; i < 6; ++i) {
    const study::Spec& s = sw.settings[i].spec;
    CHECK(sw.settings[i].folder == "settings/setting_" + std::to_string(i));
    CHECK(s.name == "sw.setting_" + std::to_string(i));
    const int64_t dim = s.encoder.params.get_int("dim");
    const bool mask = s.learner.params.get_bool("use_mask");
    CHECK(dim == std::vector<int64_t>{32, 32, 64, 64, 128, 128}[i]);
    CHECK(mask == (i % 2 == 1));
    CHECK(sw.settings[i].values[0].second == std::to_string(dim));
    seen.insert({dim, mask});
  }
  CHECK(seen.size() == 6);
}

TEST_CASE("sweep: a random draw is the same for the same seed, another for another",
          "[study][sweep]") {
  const std::string block =
      "sweep:\n"
      "  mode: random\n"
      "  samples: 8\n"
      "  seed: SEED\n"
      "  keys:\n"
      "    encoder.dim: {uniform: [16, 256]}\n"
      "    learner.use_mask: [false, true]\n"
      "    train.episodes: {log_uniform: [1.0, 4.0]}\n";
  auto with_seed = [&](int seed) {
    std::string b = block;
    b.replace(b.find("SEED"), 4, std::to_string(seed));
    return b;
  };
  const Values a = expand(with_seed(3)), again = expand(with_seed(3)), other = expand(with_seed(4));
  REQUIRE(a.size() == 8);
  CHECK(a == again);
  CHECK(a != other);
  std::set<std::string> dims;
  for (const auto& v : a) {
    const int64_t dim = std::stoll(v[0].second);  // an integer range draws integers
    CHECK(v[0].second.find('.') == std::string::npos);
    CHECK(dim >= 16);
    CHECK(dim <= 256);
    dims.insert(v[0].second);
    CHECK((v[1].second == "false" || v[1].second == "true"));
    const double episodes = std::stod(v[2].second);
    CHECK(episodes >= 1.0);
    CHECK(episodes <= 4.0);
  }
  CHECK(dims.size() > 1);
  // A float drawn for an int key is refused like a float written there, at the range's line.
  const std::string e = error_of(with_seed(3));
  CHECK_THAT(e, Catch::Contains("spec.yaml:15:") && Catch::Contains("sweep.keys.train.episodes") &&
                    Catch::Contains("train.episodes"));
}

TEST_CASE("sweep: a bad value or key is refused naming the sweep key and its line",
          "[study][sweep]") {
  // Line 10 is the list; the value -3 is the hashing encoder's dim out of its bounds.
  const std::string bad_value = error_of(
      "sweep:\n"
      "  keys:\n"
      "    encoder.dim: [64, -3]\n");
  CHECK_THAT(bad_value, Catch::Contains("spec.yaml:10:") &&
                            Catch::Contains("sweep.keys.encoder.dim: encoder.dim") &&
                            Catch::Contains("sweep setting 1: encoder.dim=-3"));
  const std::string bad_key = error_of(
      "sweep:\n"
      "  keys:\n"
      "    encoder.dimm: [64]\n");
  CHECK_THAT(bad_key, Catch::Contains("spec.yaml:10:") &&
                          Catch::Contains("sweep.keys.encoder.dimm") && Catch::Contains("dim"));
  CHECK_THAT(error_of("sweep:\n  keys:\n    seed: [1, 2]\n"),
             Catch::Contains("spec.yaml:10:5: sweep.keys.seed: 'seed' cannot be swept"));
  CHECK_THAT(error_of("sweep:\n  keys:\n    encoder.dim: {uniform: [8, 64]}\n"),
             Catch::Contains("needs mode: random"));
  CHECK_THAT(error_of("sweep:\n  mode: grd\n  keys:\n    encoder.dim: [8]\n"),
             Catch::Contains("sweep.mode") && Catch::Contains("grid"));
  CHECK_THAT(error_of("sweep:\n  mode: random\n  keys:\n    encoder.dim: [8]\n"),
             Catch::Contains("sweep.samples"));
  // A random draw may never pick a listed value: each is checked anyway.
  CHECK_THAT(error_of("sweep:\n  mode: random\n  samples: 1\n  keys:\n    encoder.dim: [64, 64, "
                      "64, 64, 64, 64, 0]\n"),
             Catch::Contains("sweep.keys.encoder.dim"));
  // The settings count into max_runs: 3 settings x 2 runs > 5.
  CHECK_THAT(error_of("max_runs: 5\nsweep:\n  keys:\n    encoder.dim: [8, 16, 32]\n"),
             Catch::Contains("sweep: the sweep plans 6 runs") && Catch::Contains("max_runs (5)"));
  // A grid too large to expand is refused before it is.
  CHECK_THROWS_WITH(expand("sweep:\n  keys:\n    encoder.dim: [8, 16, 32]\n    "
                           "learner.use_mask: [true, false]\n",
                           5),
                    Catch::Contains("more settings than max_runs (5)"));
}
