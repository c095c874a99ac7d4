// lithe solve ACTIVITY: a shortest plan on the world model, executed in a simulator.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "activity_source.h"
#include "cli.h"
#include "lithe/study/activities.h"
#include "lithe/world/planner.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct SolveArgs {
  ActivitySource source;
  std::string activity;
  SimulatorChoice simulator{"symbolic", {}};
  uint64_t seed = 0;
  size_t max_expansions = world::PlanOptions{}.max_expansions;
  bool json = false;
};

std::string action_text(const Spaces& s, lithe::Action a) {
  return s.primitive_names[static_cast<size_t>(a.primitive)] + "(" +
         s.object_names[static_cast<size_t>(a.object)] + ")";
}

// An activity the world cannot host: reported like a result, not a crash.
int unsupported(const SolveArgs& args, const ActivityData& activity, const std::string& why) {
  if (args.json) {
    std::cout << nlohmann::json{{"activity", activity.name}, {"simulator", args.simulator.name},
                                {"seed", args.seed},         {"result", "unsupported"},
                                {"plan_found", false},       {"reason", "unsupported: " + why},
                                {"goal_reached", false}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "activity: " << activity.name << "  simulator: " << args.simulator.name
              << "  seed: " << args.seed << "\nunsupported: " << why << "\nresult: unsupported\n";
  }
  // An activity the world cannot host is an input problem (docs/cli.md), as for other commands.
  std::cerr << "error: activity '" << activity.name << "' is unsupported: " << why << "\n";
  return kExitUsage;
}

// solved; unsolvable (a structural reason: no primitive sequence reaches the goal); unsolved
// (the search gave up, or the plan failed in the simulator).
std::string result_of(const world::PlanResult& plan, const world::Execution& run) {
  if (plan.found) return run.success ? "solved" : "unsolved";
  return plan.reason.rfind(world::kUnsolvable, 0) == 0 ? "unsolvable" : "unsolved";
}

int solve(Context& ctx, const SolveArgs& args) {
  const ActivityData activity = args.source.load(ctx, args.activity);
  std::unique_ptr<PlanningWorld> planning;
  try {
    check_categories(ctx, args.simulator, activity);
    planning = std::make_unique<PlanningWorld>(ctx, args.simulator, activity);
  } catch (const world::Unhostable& e) {
    return unsupported(args, activity, e.reason);
  }
  const world::World& model = planning->world();
  world::PlanOptions options;
  options.max_expansions = args.max_expansions;
  const world::PlanResult plan = world::plan(model, args.seed, options);
  auto sim = make_simulator(ctx, args.simulator, activity);
  const Spaces& s = sim->spaces();
  world::Execution run;
  if (plan.found) run = world::execute(*sim, args.seed, plan.actions);

  if (args.json) {
    nlohmann::json j{{"activity", activity.name},
                     {"simulator", args.simulator.name},
                     {"seed", args.seed},
                     {"result", result_of(plan, run)},
                     {"plan_found", plan.found},
                     {"plan_optimal", plan.optimal},
                     {"expanded", plan.expanded},
                     {"plan", nlohmann::json::array()},
                     {"plan_length", plan.actions.size()}};
    for (const lithe::Action& a : plan.actions) j["plan"].push_back(action_text(s, a));
    if (plan.found) {
      j["executed"] = nlohmann::json::array();
      for (const lithe::Action& a : run.actions) j["executed"].push_back(action_text(s, a));
      j["steps"] = run.actions.size();
      j["failures"] = run.failures;
      j["diverged"] = run.diverged;
      j["truncated"] = run.truncated;
      j["goal_reached"] = run.success;
      j["reward"] = run.reward;
    } else {
      j["reason"] = plan.reason;
      j["goal_reached"] = false;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "activity: " << activity.name << "  simulator: " << args.simulator.name
              << "  seed: " << args.seed << "\n";
    if (!plan.found) {
      std::cout << "no plan: " << plan.reason << " (" << plan.expanded << " states)\n"
                << "result: " << result_of(plan, run) << "\n";
      return kExitRunFailure;
    }
    std::cout << "plan: " << plan.actions.size() << " actions ("
              << (plan.optimal ? "shortest" : "weighted search, not proven shortest") << ", "
              << plan.expanded << " states expanded)\n";
    for (size_t i = 0; i < plan.actions.size(); ++i)
      std::cout << "  " << (i + 1) << ". " << action_text(s, plan.actions[i]) << "\n";
    std::cout << "executed: " << run.actions.size() << " steps, " << run.failures
              << " failed and repaired" << (run.diverged ? ", diverged from the plan" : "")
              << (run.truncated ? ", truncated" : "") << "\n";
    std::cout << "goal reached: " << (run.success ? "yes" : "no") << "\n";
    std::cout << "episode reward: " << run.reward << "\nresult: " << result_of(plan, run) << "\n";
  }
  return plan.found && run.success ? kExitOk : kExitRunFailure;
}

}  // namespace

void add_solve_command(CLI::App& app, Context& ctx, Action& run) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd = app.add_subcommand(
      "solve", "find a shortest plan for an activity on the world model and execute it");
  cmd->add_option("activity", args->activity, "activity name, e.g. storing_food")->required();
  add_simulator_options(cmd, args->simulator, "simulator plugin that executes the plan");
  args->source.add_to(cmd);
  add_seed_option(cmd, args->seed, "episode seed");
  cmd->add_option("--max-expansions", args->max_expansions, "give up after this many states")
      ->capture_default_str()
      ->check(whole_number(1));
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->callback([&ctx, &run, args] { run = [&ctx, args] { return solve(ctx, *args); }; });
}

}  // namespace lithe::runner
