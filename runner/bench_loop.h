// The simulator benchmark loop shared by `lithe bench simulator` and bench/world_bench: it
// takes its actions from an ActionSource, so other load patterns (plan replay, latency
// distributions of one primitive) plug in next to the random one.
#ifndef LITHE_RUNNER_BENCH_LOOP_H_
#define LITHE_RUNNER_BENCH_LOOP_H_

#include <cstdint>
#include <functional>

#include "lithe/sdk/simulator.h"

namespace lithe::runner {

// The next action, given the last step's result.
using ActionSource = std::function<lithe::Action(const StepResult&)>;

// Half the time an executable action (from the mask), otherwise any action: the mix a learner
// that is still exploring produces. Needs kObsMask in the observation parts.
ActionSource random_actions(const Spaces& spaces, uint64_t seed);

struct Measured {
  uint64_t steps = 0, episodes = 0, executable = 0;
  double seconds = 0;  // wall clock
  double cpu_seconds =
      0;  // CPU time of the measuring thread: the per-core figure on a busy machine
  double steps_per_second() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0; }
  double steps_per_cpu_second() const {
    return cpu_seconds > 0 ? static_cast<double>(steps) / cpu_seconds : 0;
  }
};

// Runs `steps` steps from reset(seed), resetting with the next seed whenever an episode ends.
Measured measure(Simulator& sim, const ActionSource& next, uint64_t steps, uint64_t seed,
                 uint32_t obs_parts);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_BENCH_LOOP_H_
