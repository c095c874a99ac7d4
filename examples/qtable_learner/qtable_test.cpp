// The example's tests, with no test framework: lithe's learner conformance suite (transfer
// included), then a task with a known answer: on lithe's Switches the trained greedy policy
// switches on exactly the lights that are off, one step each, for every seed tried.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <lithe/testing/conformance.h>
#include <lithe/testing/switches.h>

#include "qtable.h"

namespace {

lithe::Params params(bool use_mask) {
  lithe::Params given;
  given.set("use_mask", use_mask);
  return lithe::Params::checked(QTableLearner::info().params, given, "qtable");
}

// Episodes the greedy policy plays optimally: success in as many steps as lights were off.
int optimal_episodes(QTableLearner& learner, lithe::Encoder& encoder, int seeds) {
  int optimal = 0;
  for (int seed = 1000; seed < 1000 + seeds; ++seed) {
    lithe::testing::Switches sim;
    const lithe::StepResult* r = &sim.reset(static_cast<uint64_t>(seed), {}, lithe::kObsAll);
    const int off = r->info.subgoals_total - r->info.subgoals_satisfied;
    int steps = 0;
    while (!r->terminated && !r->truncated) {
      r = &sim.step(learner.act(sim.spaces(), r->observation, r->info, encoder, true),
                    lithe::kObsAll);
      ++steps;
    }
    optimal += r->info.success && steps == off ? 1 : 0;
  }
  return optimal;
}

struct Quiet : lithe::TrainCallbacks {};

}  // namespace

int main() {
  lithe::testing::LetterCountEncoder encoder;
  lithe::testing::SwitchesSource envs;
  lithe::testing::LearnerCheck check;
  check.scratch_dir = std::filesystem::temp_directory_path().string();
  check.expect_transfer = true;
  lithe::Params half;
  half.set("value_scale", 0.5);
  check.transfer_options = {lithe::Params{}, half};
  auto report = lithe::testing::check_learner(
      [] { return std::make_unique<QTableLearner>(params(true)); }, envs, encoder, check);
  std::cout << report.text() << "\n";
  if (!report.ok()) return 1;

  // Without the mask, 26 of the 28 actions are not executable (-1 each) and switching a light
  // off loses 50: untrained, ties go to the lowest index, GRASP(light_1), which never works.
  QTableLearner learner(params(false));
  const int before = optimal_episodes(learner, encoder, 20);
  Quiet quiet;
  learner.train(envs, encoder, lithe::Budget{0, 1000}, quiet);
  const int after = optimal_episodes(learner, encoder, 20);
  std::printf(
      "switches: greedy policy optimal in %d of 20 episodes before training, %d after "
      "1000 episodes (%zu table entries)\n",
      before, after, learner.table_size());
  if (after != 20 || before != 0) return 1;
  return 0;
}
