// lithe scene render ACTIVITY: a labelled picture of a simulator's scene (scene_picture.h).
//
// The geometry comes from the simulator's step metrics (reset option `geometry`; the simbody
// simulator reports it, docs/simbody.md "Geometry metrics"). With --after-plan the episode
// first runs the world model's plan (as lithe solve executes it), then the same actions are
// replayed with geometry on: same seed and actions give the same trajectory. PNG output goes
// through `rsvg-convert` (Debian package librsvg2-bin).
#include <filesystem>
#include <iostream>

#include "activity_source.h"
#include "cli.h"
#include "lithe/host/files.h"
#include "lithe/runner/scene_picture.h"
#include "lithe/study/run.h"
#include "lithe/world/planner.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct SceneArgs {
  ActivitySource source;
  std::string activity;
  SimulatorChoice simulator{study::kDefaultSimulator, {}};
  uint64_t seed = 0;
  bool after_plan = false;
  std::string out;
};

int render(Context& ctx, const SceneArgs& args) {
  const std::filesystem::path out(args.out);
  const bool png = out.extension() == ".png";
  if (!png && out.extension() != ".svg") throw InvalidArgument("--out must end in .svg or .png");
  const ActivityData activity = args.source.load(ctx, args.activity);
  check_categories(ctx, args.simulator, activity);
  auto sim = make_simulator(ctx, args.simulator, activity);
  std::vector<lithe::Action> actions;
  if (args.after_plan) {
    const PlanningWorld planning(ctx, args.simulator, activity);
    const world::World& model = planning.world();
    const world::PlanResult plan = world::plan(model, args.seed);
    if (!plan.found) throw std::runtime_error("no plan for " + activity.name + ": " + plan.reason);
    actions = world::execute(*sim, args.seed, plan.actions).actions;
  }
  Params options;
  options.set("geometry", true);
  const StepResult* r = &sim->reset(args.seed, options);
  for (const lithe::Action& a : actions) r = &sim->step(a);
  const std::string title = activity.name + " (" + args.simulator.name + ", seed " +
                            std::to_string(args.seed) +
                            (args.after_plan ? ", after the plan" : "") + ")";
  const std::string svg = scene_svg(*r, sim->spaces(), title);
  if (svg.empty())
    throw InvalidArgument("simulator '" + args.simulator.name +
                          "' reports no scene geometry (reset option 'geometry'); render a "
                          "physical simulator such as simbody");
  if (!png) {
    host::write_file_atomic(out, svg);
  } else {
    host::write_file_atomic(out, svg_to_png(svg, out));
  }
  if (!ctx.quiet) std::cout << "wrote " << out.string() << "\n";
  return kExitOk;
}

}  // namespace

void add_scene_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* scene = app.add_subcommand("scene", "look at a simulator's scene");
  scene->require_subcommand(1);
  auto args = std::make_shared<SceneArgs>();
  auto* r = scene->add_subcommand(
      "render",
      "a labelled picture: floor plan from above and a front view of each piece of furniture");
  r->add_option("activity", args->activity, "activity name")->required();
  add_simulator_options(r, args->simulator, "simulator plugin");
  args->source.add_to(r);
  add_seed_option(r, args->seed, "episode seed");
  r->add_flag("--after-plan", args->after_plan,
              "run the world model's plan first (as lithe solve does), picture the end");
  r->add_option("--out", args->out, "output file, .svg or .png")->required();
  r->callback([&ctx, &run, args] { run = [&ctx, args] { return render(ctx, *args); }; });
}

}  // namespace lithe::runner
