// The encoder cache shared by a study's runs (lithe/sdk/encoder_cache.h, handed out by the
// registry): a study with it gives bit for bit the results of the same study with every cache
// off, on two threads, while the runs really do share vectors.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lithe/study/run.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
namespace fs = std::filesystem;

namespace {

// A transfer study with ppo reading dense hashing vectors (so every state goes through the
// cache), `cache` the encoder's cache_size (0: no cache at all), `unit` its text_unit.
study::Spec cached_study(int cache, const std::string& unit) {
  return test::spec_from_yaml(
      "lithe: 1\nname: shared_cache\nseed: 3\nstudy: transfer\n"
      "activities: [locking_every_window, cleaning_microwave_oven]\n"
      "simulator: {name: symbolic}\n"
      "encoder: {name: hashing, dim: 24, cache_size: " +
          std::to_string(cache) + ", text_unit: " + unit +
          "}\n"
          "learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2, net_arch_pi: [16], "
          "net_arch_vf: [16], input: dense}\n"
          "train: {episodes: 6, runs: 2}\n"
          "transfer: {episodes: 4, windows: [2, 4], seeds: 1}\n"
          "analysis: {resamples: 50, head_episodes: 2}\nthreads: 2\n",
      "shared_cache.yaml", test::fixture_registry());
}

// What a run learnt and what the analysis made of it: every run's files (progress.csv without
// its clocks and cache counters), curves, summaries and matrices. Not the spec (cache_size is in
// it) nor results.json (its provenance holds the spec, its metrics the cache counters).
std::map<std::string, std::string> learnt(const fs::path& out) {
  std::map<std::string, std::string> kept;
  for (auto& [name, text] : test::result_files(out)) {
    const bool run_file = name.rfind("runs/", 0) == 0 || name.rfind("baseline/", 0) == 0 ||
                          name.rfind("transfer/", 0) == 0;
    const bool analysis =
        name == "curves.csv" || name.rfind("summary.", 0) == 0 || name.rfind("matrices/", 0) == 0;
    if (!run_file && !analysis) continue;
    kept[name] = name.size() >= 12 && name.compare(name.size() - 12, 12, "progress.csv") == 0
                     ? test::without_timings(text, {"time/", "encoder/"})
                     : text;
  }
  return kept;
}

}  // namespace

TEST_CASE("a study with the shared encoder cache gives the results of one with every cache off",
          "[study][cache][threads]") {
  // By sentence, the cache holds sentences' vectors and a text's is their mean (text_unit).
  const std::string unit = GENERATE(as<std::string>(), "text", "sentence");
  INFO("text_unit " << unit);
  const fs::path off = test::fresh_dir("shared_cache_off"), on = test::fresh_dir("shared_cache_on");
  study::RunOptions opt;
  opt.out = off;
  REQUIRE(study::run_study(cached_study(0, unit), test::fixture_registry(), opt).failures.empty());
  opt.out = on;
  REQUIRE(
      study::run_study(cached_study(4096, unit), test::fixture_registry(), opt).failures.empty());
  const auto want = learnt(off), got = learnt(on);
  REQUIRE(want.size() > 20);
  CHECK(got.size() == want.size());
  for (const auto& [name, text] : want) {
    INFO(name);
    REQUIRE(got.count(name) == 1);
    CHECK(got.at(name) == text);
  }
  // The runs shared vectors: a run found texts in the store that it had not encoded itself, and
  // results.json reports the cache per phase.
  const auto result = nlohmann::json::parse(
      test::slurp(on / "transfer/paper/cleaning_microwave_oven/locking_every_window/seed_0/"
                       "result.json"));
  const auto& shared = result.at("encoder_cache").at("shared");
  CHECK(shared.at("hits").get<uint64_t>() > 0);
  CHECK(shared.at("bytes").get<uint64_t>() > 0);
  const auto results = nlohmann::json::parse(test::slurp(on / "results.json"));
  const auto& phases = results["metrics"]["encoder_cache"]["policy"]["phases"];
  CHECK(phases["scratch"]["runs"].get<int>() > 0);
  CHECK(phases["transfer"]["hit_rate"].get<double>() > 0);
  CHECK(phases["transfer"]["max_bytes"].get<uint64_t>() > 0);
  fs::remove_all(off);
  fs::remove_all(on);
}
