// world_bench [--steps N] [ACTIVITY...]: random-action steps per second of the symbolic
// household world, in process (HouseholdSimulator called directly) and through the plugin
// boundary (the symbolic plugin loaded by the host, as learners use it), with and without
// state text. One JSON object per line. Default activities: the paper's seven. Activities are
// loaded by name as every command loads them (study::load_activity: the activity plugins).
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lithe/host/registry.h"
#include "lithe/runner/bench_loop.h"
#include "lithe/study/activities.h"
#include "lithe/world/simulator.h"
#include "lithe/world/symbolic.h"
#include "lithe/world/test/shared_activities.h"

using namespace lithe;

namespace {

int run(int argc, char** argv) {
  uint64_t steps = 2000000;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
      steps = std::stoull(argv[++i]);
    } else if (argv[i][0] == '-') {
      std::cerr << "usage: world_bench [--steps N] [ACTIVITY...]\n";
      return 2;
    } else {
      names.emplace_back(argv[i]);
    }
  }
  if (names.empty()) names = world::fixtures::paper_activities();
  host::Registry registry;
  registry.scan(host::plugin_search_path());
  for (const auto& name : names) {
    const ActivityData activity = study::load_activity(registry, name);
    world::HouseholdSimulator direct(activity, world::Config{}, world::symbolic_kinematics());
    auto plugin = registry.make_simulator("symbolic", {}, activity);
    for (bool text : {false, true}) {
      const uint32_t parts = kObsFacts | kObsMask | (text ? kObsText : 0u);
      for (Simulator* sim : {static_cast<Simulator*>(&direct), plugin.get()}) {
        const auto m =
            runner::measure(*sim, runner::random_actions(sim->spaces(), 1), steps, 1, parts);
        std::cout << nlohmann::json{{"activity", name},
                                    {"objects", sim->spaces().n_objects},
                                    {"boundary", sim == &direct ? "in-process" : "plugin"},
                                    {"text", text},
                                    {"steps", m.steps},
                                    {"executable_fraction", static_cast<double>(m.executable) /
                                                                static_cast<double>(m.steps)},
                                    {"steps_per_second", m.steps_per_second()},
                                    {"steps_per_cpu_second", m.steps_per_cpu_second()}}
                         .dump()
                  << std::endl;
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "world_bench: error: " << e.what() << "\n";
    return 2;
  }
}
