// lithe bench simulator: primitive steps per second of a simulator plugin, measured through
// the plugin boundary as learners use it (the loop is in bench_loop.h).
#include <iostream>
#include <nlohmann/json.hpp>

#include "activity_loader.h"
#include "bench_loop.h"
#include "cli.h"

namespace lithe::runner {

namespace {

struct BenchArgs {
  std::string simulator = "symbolic";
  std::string activity;
  uint64_t steps = 1000000;
  uint64_t seed = 0;
  bool text = false;
};

int bench(Context& ctx, const BenchArgs& args) {
  const auto& registry = ctx.registry();
  const ActivityData activity = load_activity(registry, args.activity);
  auto sim = registry.make_simulator(args.simulator, {}, activity);
  const uint32_t parts = kObsFacts | kObsMask | (args.text ? kObsText : 0u);
  const Measured m =
      measure(*sim, random_actions(sim->spaces(), args.seed), args.steps, args.seed, parts);
  nlohmann::json j{{"simulator", args.simulator},
                   {"activity", activity.name},
                   {"actions", "random"},
                   {"text", args.text},
                   {"observation", args.text ? "text+facts+mask" : "facts+mask"},
                   {"steps", m.steps},
                   {"episodes", m.episodes},
                   {"executable_fraction",
                    m.steps ? static_cast<double>(m.executable) / static_cast<double>(m.steps) : 0},
                   {"seconds", m.seconds},
                   {"cpu_seconds", m.cpu_seconds},
                   {"steps_per_second", m.steps_per_second()},
                   {"steps_per_cpu_second", m.steps_per_cpu_second()}};
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_bench_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* bench_cmd = app.add_subcommand("bench", "measure plugin performance");
  bench_cmd->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  auto* sim = bench_cmd->add_subcommand("simulator",
                                        "primitive steps per second with random actions, as JSON");
  sim->add_option("--simulator", args->simulator, "simulator plugin")->capture_default_str();
  sim->add_option("--activity", args->activity, "activity name")->required();
  sim->add_option("--steps", args->steps, "steps to time")->capture_default_str();
  sim->add_option("--seed", args->seed, "seed of the episodes and actions")->capture_default_str();
  sim->add_flag("--text", args->text, "render the state text every step");
  sim->callback([&ctx, &run, args] { run = [&ctx, args] { return bench(ctx, *args); }; });
}

}  // namespace lithe::runner
