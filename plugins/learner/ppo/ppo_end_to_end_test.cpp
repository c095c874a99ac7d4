// End to end: ppo with hashing learns a paper activity in the symbolic world through the study
// runner, within the paper's 512 episodes, and the run folder gets SB3's progress.csv.
// Runs in release only (scripts/sanitize.sh leaves it out: 30k PPO steps).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/host/yaml_params.h"
#include "lithe/study/run.h"

using namespace lithe;
namespace fs = std::filesystem;

namespace {

// One run of 512 episodes of `activity` with ppo (SB3's defaults plus `learner_extra`).
study::StudyOutcome train(const std::string& activity, const std::string& learner_extra,
                          const fs::path& out) {
  static host::Registry reg = [] {
    host::Registry r;
    r.scan({LITHE_PLUGIN_DIR});
    return r;
  }();
  const auto doc = host::load_yaml_string(
      "lithe: 1\n"
      "name: ppo_end_to_end\n"
      "seed: 0\n"
      "activities: [" +
          activity +
          "]\n"
          "simulator: {name: symbolic}\n"
          "encoder: {name: hashing, dim: 512}\n"
          "learner: {name: ppo" +
          learner_extra +
          "}\n"
          "train: {episodes: 512, runs: 1}\n",
      "ppo_end_to_end.yaml");
  fs::remove_all(out);
  return study::run_study(study::load_spec(doc, reg), reg, {out, nullptr});
}

}  // namespace

TEST_CASE("ppo with hashing learns locking_every_window in symbolic within 512 episodes",
          "[ppo][end_to_end]") {
  const fs::path out = fs::temp_directory_path() / "lithe_ppo_end_to_end";
  const study::StudyOutcome outcome = train("locking_every_window", "", out);
  REQUIRE(outcome.failures.empty());
  REQUIRE(outcome.summary.size() == 1);
  CHECK(outcome.summary[0].final_reward > 150);  // the paper: 196
  std::ifstream progress(out / "runs" / "locking_every_window" / "run_0" / "progress.csv");
  std::string header, row;
  REQUIRE(std::getline(progress, header));
  CHECK(header.find("rollout/ep_rew_mean") != std::string::npos);
  CHECK(header.find("train/approx_kl") != std::string::npos);
  int rows = 0;
  while (std::getline(progress, row)) ++rows;
  CHECK(rows >= 5);  // one per update: episodes shorten as it learns, ~9 rollouts of 2048
  fs::remove_all(out);
}

// Unmasked (the paper's setting) this activity stays near 50 within 512 episodes here (three
// seeds, n_steps 2048, 512 or 256, and ent_coef 0.01 tried); with the mask it is learnt
// (why: docs/ppo.md, "Known behaviour").
TEST_CASE("ppo with hashing and use_mask learns cleaning_microwave_oven in symbolic",
          "[ppo][end_to_end]") {
  const fs::path out = fs::temp_directory_path() / "lithe_ppo_end_to_end_microwave";
  const study::StudyOutcome outcome = train("cleaning_microwave_oven", ", use_mask: true", out);
  REQUIRE(outcome.failures.empty());
  REQUIRE(outcome.summary.size() == 1);
  CHECK(outcome.summary[0].final_reward > 150);  // the paper (unmasked): 189
  fs::remove_all(out);
}
