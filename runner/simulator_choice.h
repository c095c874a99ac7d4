// What solve, bench and scene render share: a simulator chosen on the command line with its
// --param values, and the world model plans are made on, configured by the same values.
#ifndef LITHE_RUNNER_SIMULATOR_CHOICE_H_
#define LITHE_RUNNER_SIMULATOR_CHOICE_H_

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "lithe/sdk/simulator.h"
#include "lithe/world/world.h"

namespace lithe::runner {

struct SimulatorChoice {
  std::string name;
  std::vector<std::string> params;  // --param NAME=VALUE
};

// --simulator NAME (default: choice.name) and --param NAME=VALUE (repeatable).
void add_simulator_options(CLI::App* cmd, SimulatorChoice& choice, const std::string& what);

// The chosen simulator for `activity`, its --param values read strictly against its
// specification.
std::unique_ptr<Simulator> make_simulator(Context& ctx, const SimulatorChoice& choice,
                                          const ActivityData& activity);

// The shared world parameters (max_steps, grasp limits, category table, ...) the chosen
// simulator gets; defaults for those it does not declare.
world::Config world_config(Context& ctx, const SimulatorChoice& choice);

// Before anything runs: prints the notes on the activity's categories (overridden entries)
// and throws world::Unhostable with the world's reason (world::unhostable_reason: too many
// objects, or every category the chosen simulator's table lacks) or the table's load error.
void check_categories(Context& ctx, const SimulatorChoice& choice, const ActivityData& activity);

// The world model with the shared world parameters (max_steps, grasp limits, category table,
// ...) the chosen simulator got, so plans respect them; defaults for a simulator that does not
// declare them.
class PlanningWorld {
 public:
  PlanningWorld(Context& ctx, const SimulatorChoice& choice, const ActivityData& activity);
  const world::World& world() const { return model_->world(); }

 private:
  std::unique_ptr<world::ConfiguredWorld> model_;
};

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_SIMULATOR_CHOICE_H_
