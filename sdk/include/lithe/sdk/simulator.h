// lithe SDK: simulators.
//
// A simulator runs episodes of one activity under Gymnasium's contract:
//
//   reset(seed, options)  -> observation + info            (terminated = truncated = false)
//   step(action)          -> observation, reward, terminated, truncated, info
//
// Actions are (primitive, object) pairs over the activity's objects without the agent:
// spaces() gives the sizes, names and the mapping to activity objects. The observation holds
// the state text and goal text (the paper's representation) and the structured facts behind
// them; info holds the mask of executable actions, whether the last action was executable,
// a one-line feedback, subgoal counts and success.
//
// Auto-reset is disabled: after terminated or truncated the caller must reset; step throws
// lithe::StateError until then. Same seed and same actions give the same trajectory.
//
// Writing a simulator plugin: derive from lithe::Simulator with a constructor
// `MySim(const lithe::ActivityData&, const lithe::Params&)` and a static info(), then
// LITHE_SIMULATOR_PLUGIN(MySim) (plugin.h). Run lithe::testing::check_simulator from its test.
#ifndef LITHE_SDK_SIMULATOR_H_
#define LITHE_SDK_SIMULATOR_H_

#include <cstdint>

#include "lithe/sdk/activity.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/types.h"

namespace lithe {

class Simulator {
 public:
  virtual ~Simulator() = default;

  // Sizes and names of the action space; constant for the life of the instance.
  virtual const Spaces& spaces() const = 0;

  // Starts an episode. `seed` fixes everything random in it; `options` are per-episode
  // settings the simulator documents (none are required). `obs_parts` (kObs* bits) says which
  // observation parts to compute; parts not asked for are left empty.
  // The returned reference stays valid until the next call on this instance.
  virtual const StepResult& reset(uint64_t seed, const Params& options = {},
                                  uint32_t obs_parts = kObsAll) = 0;

  // Applies one action. A non-executable action leaves the state unchanged and says so in
  // info (action_executable = false); an action outside the space throws InvalidArgument.
  virtual const StepResult& step(Action action, uint32_t obs_parts = kObsAll) = 0;

  // The plugin instance behind this object when it is a proxy for one: the bridge hands it
  // to learner plugins directly instead of wrapping the proxy again. Plugins leave it alone.
  virtual lithe_simulator_ref plugin_handle() const { return {nullptr, nullptr}; }
};

}  // namespace lithe

#endif  // LITHE_SDK_SIMULATOR_H_
