// lithe bench simulator: primitive steps per second of a simulator plugin, measured through
// the plugin boundary as learners use it (the loop is in lithe/runner/bench_loop.h).
#include <iostream>
#include <nlohmann/json.hpp>

#include "activity_source.h"
#include "cli.h"
#include "lithe/runner/bench_loop.h"
#include "lithe/study/activities.h"
#include "lithe/world/planner.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct BenchArgs {
  ActivitySource source;
  SimulatorChoice simulator{"symbolic", {}};
  std::string activity;
  uint64_t steps = 1000000;
  uint64_t seed = 0;
  bool text = false;
  bool plan = false;
};

// Plan replay cycles through the plans of this many episode seeds.
constexpr uint64_t kPlanSeeds = 8;

int bench(Context& ctx, const BenchArgs& args) {
  const ActivityData activity = args.source.load(ctx, args.activity);
  check_categories(ctx, args.simulator, activity);
  auto sim = make_simulator(ctx, args.simulator, activity);
  const uint32_t parts = kObsFacts | kObsMask | (args.text ? kObsText : 0u);
  ActionSource source = random_actions(sim->spaces(), args.seed);
  uint64_t cycle = 0;
  nlohmann::json lengths = nlohmann::json::array();
  if (args.plan) {
    // Plans on the world model for the episode seeds, found before the clock starts.
    const PlanningWorld planning(ctx, args.simulator, activity);
    const world::World& model = planning.world();
    std::vector<std::vector<lithe::Action>> plans;
    for (uint64_t k = 0; k < kPlanSeeds; ++k) {
      world::PlanResult p = world::plan(model, args.seed + k);
      if (!p.found)
        throw std::runtime_error("no plan for " + activity.name + " seed " +
                                 std::to_string(args.seed + k) + ": " + p.reason);
      lengths.push_back(p.actions.size());
      plans.push_back(std::move(p.actions));
    }
    source = plan_actions(sim->spaces(), std::move(plans), args.seed);
    cycle = kPlanSeeds;
  }
  const Measured m = measure(*sim, source, args.steps, args.seed, parts, cycle);
  const Distribution place = distribution(m.place_seconds);
  nlohmann::json j{{"simulator", args.simulator.name},
                   {"activity", activity.name},
                   {"actions", args.plan ? "plan" : "random"},
                   {"text", args.text},
                   {"observation", args.text ? "text+facts+mask" : "facts+mask"},
                   {"steps", m.steps},
                   {"episodes", m.episodes},
                   {"executable_fraction",
                    m.steps ? static_cast<double>(m.executable) / static_cast<double>(m.steps) : 0},
                   {"seconds", m.seconds},
                   {"cpu_seconds", m.cpu_seconds},
                   {"steps_per_second", m.steps_per_second()},
                   {"steps_per_cpu_second", m.steps_per_cpu_second()},
                   {"place_latency_ms",
                    {{"count", place.count},
                     {"mean", 1e3 * place.mean},
                     {"p50", 1e3 * place.p50},
                     {"p90", 1e3 * place.p90},
                     {"p99", 1e3 * place.p99},
                     {"max", 1e3 * place.max}}}};
  if (args.plan) j["plan_lengths"] = lengths;
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_bench_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* bench_cmd = app.add_subcommand("bench", "measure plugin performance");
  bench_cmd->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  auto* sim = bench_cmd->add_subcommand(
      "simulator",
      "primitive steps per second with random actions (or plan replay) and the latency of "
      "placements, as JSON");
  add_simulator_options(sim, args->simulator, "simulator plugin");
  args->source.add_to(sim);
  sim->add_option("--activity", args->activity, "activity name")->required();
  sim->add_option("--steps", args->steps, "steps to time")
      ->capture_default_str()
      ->check(whole_number(1));
  add_seed_option(sim, args->seed, "seed of the episodes and actions");
  sim->add_flag("--text", args->text, "render the state text every step");
  sim->add_flag("--plan", args->plan,
                "replay the activity's solution plans (lithe solve) over and over instead of "
                "random actions: every step executable, placements frequent");
  sim->callback([&ctx, &run, args] { run = [&ctx, args] { return bench(ctx, *args); }; });
  add_encoder_bench(bench_cmd, ctx, run);
  add_learner_bench(bench_cmd, ctx, run);
}

}  // namespace lithe::runner
