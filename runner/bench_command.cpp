// lithe bench simulator: primitive steps per second of a simulator plugin, measured through
// the plugin boundary as learners use it.
//
// The measurement loop takes its actions from an ActionSource, so other load patterns (plan
// replay, place-latency distributions) plug in next to the random one.
#include <chrono>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "activity_loader.h"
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

// The next action, given the last step's result.
using ActionSource = std::function<lithe::Action(const StepResult&)>;

// Half the time an executable action (from the mask), otherwise any action: the mix a
// learner that is still exploring produces.
ActionSource random_actions(const Spaces& s, uint64_t seed) {
  auto state = std::make_shared<uint64_t>(seed * 0x9E3779B97F4A7C15ull + 1);
  auto executable = std::make_shared<std::vector<int32_t>>();
  return [s, state, executable](const StepResult& r) -> lithe::Action {
    auto next = [&] {  // splitmix64: cheap next to a simulator step
      uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return z ^ (z >> 31);
    };
    const uint64_t x = next();
    if (x & 1u) {
      executable->clear();
      const auto& mask = r.info.action_mask;
      for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) executable->push_back(static_cast<int32_t>(i));
      if (!executable->empty()) return s.unflat((*executable)[(x >> 1) % executable->size()]);
    }
    return s.unflat(static_cast<int32_t>((x >> 1) % static_cast<uint64_t>(s.n_actions())));
  };
}

struct Measured {
  uint64_t steps = 0, episodes = 0, executable = 0;
  double seconds = 0;
};

Measured measure(Simulator& sim, const ActionSource& next, uint64_t steps, uint64_t seed,
                 uint32_t parts) {
  Measured m;
  const auto start = std::chrono::steady_clock::now();
  const StepResult* r = &sim.reset(seed, {}, parts);
  for (; m.steps < steps; ++m.steps) {
    if (r->terminated || r->truncated) {
      ++m.episodes;
      r = &sim.reset(seed + m.episodes, {}, parts);
    }
    r = &sim.step(next(*r), parts);
    m.executable += r->info.action_executable ? 1 : 0;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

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
                   {"steps_per_second", m.seconds > 0 ? static_cast<double>(m.steps) / m.seconds : 0}};
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_bench_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* bench_cmd = app.add_subcommand("bench", "measure plugin performance");
  bench_cmd->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  auto* sim = bench_cmd->add_subcommand(
      "simulator", "primitive steps per second with random actions, as JSON");
  sim->add_option("--simulator", args->simulator, "simulator plugin")->capture_default_str();
  sim->add_option("--activity", args->activity, "activity name")->required();
  sim->add_option("--steps", args->steps, "steps to time")->capture_default_str();
  sim->add_option("--seed", args->seed, "seed of the episodes and actions")->capture_default_str();
  sim->add_flag("--text", args->text, "render the state text every step");
  sim->callback([&ctx, &run, args] { run = [&ctx, args] { return bench(ctx, *args); }; });
}

}  // namespace lithe::runner
