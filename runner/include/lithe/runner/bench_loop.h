// The simulator benchmark loop shared by `lithe bench simulator` and bench/world_bench (library
// lithe_bench_loop): it takes its actions from an ActionSource, so other load patterns (plan
// replay, latency distributions of one primitive) plug in next to the random one. Its CPU clocks
// are lithe/sdk/cpu_clock.h's (the ppo plugin times itself with them too).
#ifndef LITHE_RUNNER_BENCH_LOOP_H_
#define LITHE_RUNNER_BENCH_LOOP_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "lithe/sdk/simulator.h"

namespace lithe::runner {

// The next action, given the last step's result.
using ActionSource = std::function<lithe::Action(const StepResult&)>;

// Half the time an executable action (from the mask), otherwise any action: the mix a learner
// that is still exploring produces. Needs kObsMask in the observation parts.
ActionSource random_actions(const Spaces& spaces, uint64_t seed);

// Replays plans[k] in the k-th episode (modulo the number of plans), repairing failures as
// lithe solve does (world::PlanFollower). Once an episode leaves its plan (an action it
// foresaw is not executable, or the plan is used up), random actions (random_actions) are
// taken until the episode ends. Needs kObsFacts and kObsMask in the observation parts.
ActionSource plan_actions(const Spaces& spaces, std::vector<std::vector<lithe::Action>> plans,
                          uint64_t seed);

struct Measured {
  uint64_t steps = 0, episodes = 0, executable = 0;
  std::vector<double> place_seconds;  // wall clock of every executable PLACE_* step
  double seconds = 0;                 // wall clock
  double cpu_seconds =
      0;  // CPU time of the measuring thread: the per-core figure on a busy machine
  double steps_per_second() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0; }
  double steps_per_cpu_second() const {
    return cpu_seconds > 0 ? static_cast<double>(steps) / cpu_seconds : 0;
  }
};

// Runs `steps` steps from reset(seed), resetting with the next seed whenever an episode ends;
// with seed_cycle > 0 the episode seeds repeat: seed + episodes % seed_cycle.
Measured measure(Simulator& sim, const ActionSource& next, uint64_t steps, uint64_t seed,
                 uint32_t obs_parts, uint64_t seed_cycle = 0);

// Mean, median, 90th, 99th percentile and maximum of a sample (0 when empty).
struct Distribution {
  size_t count = 0;
  double mean = 0, p50 = 0, p90 = 0, p99 = 0, max = 0;
};
Distribution distribution(std::vector<double> sample);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_BENCH_LOOP_H_
