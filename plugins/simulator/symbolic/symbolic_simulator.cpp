#include "symbolic_simulator.h"

#include "lithe/world/symbolic.h"

namespace lithe::plugins {

PluginInfo SymbolicSimulator::info() {
  std::vector<ParamSpec> params = world::Config::param_specs();
  for (auto& s : world::SymbolicConfig::param_specs()) params.push_back(std::move(s));
  return {"symbolic", "Symbolic household world", "1.2.0",
          "BEHAVIOR activities over logical predicates: seven primitives, text state, the "
          "paper's reward; millions of steps per second",
          std::move(params)};
}

SymbolicSimulator::SymbolicSimulator(const ActivityData& activity, const Params& params)
    : HouseholdSimulator(activity, world::Config::from_params(params),
                         world::symbolic_kinematics(world::SymbolicConfig::from_params(params))) {}

}  // namespace lithe::plugins

LITHE_SIMULATOR_PLUGIN(lithe::plugins::SymbolicSimulator)
