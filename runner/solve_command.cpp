// lithe solve ACTIVITY: a shortest plan on the world model, executed in a simulator.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "activity_source.h"
#include "cli.h"
#include "lithe/study/activities.h"
#include "lithe/world/solve.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct SolveArgs {
  ActivitySource source;
  std::string activity;
  SimulatorChoice simulator{study::kDefaultSimulator, {}};
  uint64_t seed = 0;
  size_t max_expansions = world::PlanOptions{}.max_expansions;
  bool json = false;
};

// The JSON of a solution with what was solved: activity, simulator, seed.
nlohmann::json solve_json(const SolveArgs& args, const ActivityData& activity,
                          const world::Solution& s) {
  nlohmann::json j = world::solution_json(s);
  j.update({{"activity", activity.name}, {"simulator", args.simulator.name}, {"seed", args.seed}});
  return j;
}

// An activity the world cannot host: reported like a result, not a crash.
int unsupported(const SolveArgs& args, const ActivityData& activity, const world::Solution& s) {
  if (args.json)
    std::cout << solve_json(args, activity, s).dump(2) << "\n";
  else
    std::cout << "activity: " << activity.name << "  simulator: " << args.simulator.name
              << "  seed: " << args.seed << "\nunsupported: " << s.unsupported
              << "\nresult: unsupported\n";
  // An activity the world cannot host is an input problem (docs/cli.md), as for other commands.
  std::cerr << "error: activity '" << activity.name << "' is unsupported: " << s.unsupported
            << "\n";
  return kExitUsage;
}

void print_text(const SolveArgs& args, const ActivityData& activity, const world::Solution& s) {
  const world::PlanResult& plan = s.plan;
  const world::Execution& run = s.run;
  std::cout << "activity: " << activity.name << "  simulator: " << args.simulator.name
            << "  seed: " << args.seed << "\n";
  if (!plan.found) {
    std::cout << "no plan: " << plan.reason << " (" << plan.expanded << " states)\n"
              << "result: " << s.result() << "\n";
    return;
  }
  std::cout << "plan: " << plan.actions.size() << " actions ("
            << (plan.optimal ? "shortest" : "weighted search, not proven shortest") << ", "
            << plan.expanded << " states expanded)\n";
  for (size_t i = 0; i < plan.actions.size(); ++i)
    std::cout << "  " << (i + 1) << ". " << s.action_text(plan.actions[i]) << "\n";
  std::cout << "executed: " << run.actions.size() << " steps, " << run.failures
            << " failed and repaired" << (run.diverged ? ", diverged from the plan" : "")
            << (run.truncated ? ", truncated" : "") << "\n";
  for (const world::FailedStep& f : run.failed)
    std::cout << "  step " << f.step << ". " << s.action_text(f.action) << " failed (" << f.code
              << "): " << f.feedback << "\n";
  std::cout << "goal reached: " << (run.success ? "yes" : "no") << "\n";
  std::cout << "episode reward: " << run.reward;
  if (!plan.full_reward) std::cout << " (not the full reward: " << plan.reward_reason << ")";
  std::cout << "\nresult: " << s.result() << "\n";
}

int solve(Context& ctx, const SolveArgs& args) {
  const ActivityData activity = args.source.load(ctx, args.activity);
  world::PlanOptions options;
  options.max_expansions = args.max_expansions;
  options.full_reward = true;  // solve reports the episode reward: plan for all of it
  const world::Solution s = world::solve(
      activity, world_config(ctx, args.simulator),
      [&] { return make_simulator(ctx, args.simulator, activity); }, args.seed, options);
  for (const auto& n : s.notes) std::cerr << "note: " << n << "\n";
  if (!s.unsupported.empty()) return unsupported(args, activity, s);
  if (args.json) {
    std::cout << solve_json(args, activity, s).dump(2) << "\n";
  } else {
    print_text(args, activity, s);
  }
  return s.plan.found && s.run.success ? kExitOk : kExitRunFailure;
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
