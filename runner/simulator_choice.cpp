#include "simulator_choice.h"

#include <iostream>

#include "lithe/host/yaml_params.h"
#include "lithe/world/solve.h"

namespace lithe::runner {

namespace {
Params checked_params(Context& ctx, const SimulatorChoice& choice) {
  const auto& lib = ctx.registry().get(Kind::Simulator, choice.name);
  return host::params_from_assignments(choice.params, lib.params(), lib.label());
}
}  // namespace

void add_simulator_options(CLI::App* cmd, SimulatorChoice& choice, const std::string& what) {
  cmd->add_option("--simulator", choice.name, what)->capture_default_str();
  cmd->add_option("--param", choice.params,
                  "a simulator parameter, e.g. --param max_steps=32 (lithe plugins lists them); "
                  "repeatable")
      ->type_name("NAME=VALUE");
}

std::unique_ptr<Simulator> make_simulator(Context& ctx, const SimulatorChoice& choice,
                                          const ActivityData& activity) {
  return ctx.registry().make_simulator(choice.name, checked_params(ctx, choice), activity);
}

world::Config world_config(Context& ctx, const SimulatorChoice& choice) {
  const auto& lib = ctx.registry().get(Kind::Simulator, choice.name);
  return world::household_config(
      Params::checked(lib.params(), checked_params(ctx, choice), lib.label()));
}

void check_categories(Context& ctx, const SimulatorChoice& choice, const ActivityData& activity) {
  std::vector<std::string> notes;
  const std::string why = world::hosting_problem(activity, world_config(ctx, choice), &notes);
  for (const auto& n : notes) std::cerr << "note: " << n << "\n";
  // The world's own reason, as the simulator would refuse the activity.
  if (!why.empty()) throw world::Unhostable(activity.name, why);
}

PlanningWorld::PlanningWorld(Context& ctx, const SimulatorChoice& choice,
                             const ActivityData& activity)
    : model_(std::make_unique<world::ConfiguredWorld>(activity, world_config(ctx, choice))) {}

}  // namespace lithe::runner
