// An activity solved by the planner: the world model with a simulator's shared parameters, a
// plan from the start of an episode that earns the full reward (planner.h), and that plan
// executed in the simulator. What `lithe solve` prints and a study records beside Table 1
// (docs/world.md, "Planner"; docs/analysis.md, "References").
#ifndef LITHE_WORLD_SOLVE_H_
#define LITHE_WORLD_SOLVE_H_

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"
#include "lithe/world/planner.h"
#include "lithe/world/world.h"

namespace lithe::world {

// The shared world parameters (Config::table()) among a simulator's parameters, defaults for
// those it does not declare.
Config household_config(const Params& simulator_params);

// Whether a simulator declares every shared world parameter: a household simulator, whose
// episodes the world model (and so the planner) reproduces.
bool declares_world(const std::vector<ParamSpec>& simulator_params);

// Why the world with `config` cannot host `activity`, "" when it can: its category table
// cannot be read, or unhostable_reason. The table's notes on overridden entries go to `notes`.
std::string hosting_problem(const ActivityData& activity, const Config& config,
                            std::vector<std::string>* notes = nullptr);

struct Solution {
  uint64_t seed = 0;
  std::string unsupported;         // the world cannot host the activity: why (nothing else is set)
  std::vector<std::string> notes;  // the category table's overrides
  PlanResult plan;
  Execution run;  // the plan executed (plan.found only)
  Spaces spaces;  // the simulator's, for the actions' names (plan.found only)
  // solved; unsolvable (no primitive sequence reaches the goal); unsolved (the search gave
  // up, or the plan failed in the simulator); unsupported.
  std::string result() const;
  std::string action_text(Action a) const;  // "grasp(apple_1)"
};

// Plans from the start of episode `seed` with `options` (full_reward as the caller sets it)
// and executes the plan in a simulator from `make` (made only when a plan is found). Throws
// what `make` and the simulator throw.
using SimulatorMaker = std::function<std::unique_ptr<Simulator>()>;
Solution solve(const ActivityData& activity, const Config& config, const SimulatorMaker& make,
               uint64_t seed, const PlanOptions& options);

// The solution as `lithe solve --json` prints it (without activity, simulator and seed): result,
// plan, executed steps, failures, reward, or the reason no plan was found.
nlohmann::json solution_json(const Solution& s);

}  // namespace lithe::world

#endif  // LITHE_WORLD_SOLVE_H_
