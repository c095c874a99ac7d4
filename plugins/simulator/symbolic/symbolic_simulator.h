// symbolic: the fast household world. The shared world model (core/world, docs/world.md) with
// the symbolic backend: kinematic relations from logical rules, stochastic primitive outcomes.
// Millions of steps per second without text; the reference the physics backend agrees with.
//
// Parameters: those of every household simulator (world::Config::table(), core/world) and
// the symbolic outcomes' (grasp_success, place_success: world::SymbolicConfig::table()), each
// declared once (`lithe plugins`, docs/plugins.md's table).
//
// Reset options: none. Observation parts are honoured: without kObsText no text is rendered,
// without kObsFacts no facts are copied, without kObsMask no mask is computed.
//
// Version history: 1.0.0 first version. 1.1.0: the `categories` file adds to the built-in
// table instead of replacing it, and an activity's introduced categories are merged over both.
// 1.2.0: a failed step's reason code in its metrics (failure/<code>), parameters
// feedback_in_state and goal_semantics (both off by default: the same episodes as 1.1.0).
#ifndef LITHE_PLUGINS_SIMULATOR_SYMBOLIC_SYMBOLIC_SIMULATOR_H_
#define LITHE_PLUGINS_SIMULATOR_SYMBOLIC_SYMBOLIC_SIMULATOR_H_

#include "lithe/sdk/plugin.h"
#include "lithe/world/simulator.h"

namespace lithe::plugins {

class SymbolicSimulator : public world::HouseholdSimulator {
 public:
  static PluginInfo info();
  SymbolicSimulator(const ActivityData& activity, const Params& params);
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_SIMULATOR_SYMBOLIC_SYMBOLIC_SIMULATOR_H_
