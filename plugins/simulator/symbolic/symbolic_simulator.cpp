#include "symbolic_simulator.h"

#include "lithe/world/symbolic.h"

namespace lithe::plugins {

PluginInfo SymbolicSimulator::info() {
  std::vector<ParamSpec> params = world::Config::table().specs();
  for (const auto& s : world::SymbolicConfig::table().specs()) params.push_back(s);
  return {"symbolic", "Symbolic household world", "1.2.0",
          "BEHAVIOR activities over logical predicates: seven primitives, text state, the "
          "paper's reward; millions of steps per second",
          std::move(params)};
}

SymbolicSimulator::SymbolicSimulator(const ActivityData& activity, const Params& params)
    : HouseholdSimulator(activity, world::Config::table().read(params),
                         world::symbolic_kinematics(world::SymbolicConfig::table().read(params))) {}

}  // namespace lithe::plugins

LITHE_SIMULATOR_PLUGIN(lithe::plugins::SymbolicSimulator)
