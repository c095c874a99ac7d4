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

TEST_CASE("ppo with hashing learns locking_every_window in symbolic within 512 episodes",
          "[ppo][end_to_end]") {
  host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  const auto doc = host::load_yaml_string(
      "lithe: 1\n"
      "name: ppo_end_to_end\n"
      "seed: 0\n"
      "activities: [locking_every_window]\n"
      "simulator: {name: symbolic}\n"
      "encoder: {name: hashing, dim: 512}\n"
      "learner: {name: ppo}\n"
      "train: {episodes: 512, runs: 1}\n",
      "ppo_end_to_end.yaml");
  const fs::path out = fs::temp_directory_path() / "lithe_ppo_end_to_end";
  fs::remove_all(out);
  const study::Spec spec = study::load_spec(doc, reg);
  const study::StudyOutcome outcome = study::run_study(spec, reg, {out, nullptr});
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
