#include "simbody_simulator.h"

#include "lithe/sdk/error.h"
#include "lithe/sdk/param_table.h"
#include "physics.h"
#include "shapes.h"

namespace lithe::plugins {

namespace {

using simbody::PhysicsConfig;
using simbody::SceneConfig;

// The simbody plugin's own parameters, declared once; its defaults are SceneConfig's.
const ParamTable<SceneConfig>& scene_table() {
  static const ParamTable<SceneConfig> declared = [] {
    const SceneConfig d;
    ParamTable<SceneConfig> t;
    t.add(param_float("grasp_success", d.grasp_success,
                      "probability that an unblocked GRASP holds the object", 0.0, 1.0),
          &SceneConfig::grasp_success);
    t.add(param_int("place_tries", d.place_tries,
                    "poses sampled per placement before it is given up", 1, 1000),
          &SceneConfig::place_tries);
    t.add(param_int("reset_tries", d.reset_tries,
                    "scene samples before the initial state is declared unrealisable", 1, 1000),
          &SceneConfig::reset_tries);
    t.add(param_float("accuracy", d.physics.accuracy,
                      "integrator accuracy (Simbody SemiExplicitEuler2)", 1e-6, 1.0),
          &SceneConfig::physics, &PhysicsConfig::accuracy);
    t.add(param_float("max_step", d.physics.max_step, "largest integrator step, s", 1e-5, 0.01),
          &SceneConfig::physics, &PhysicsConfig::max_step);
    t.add(param_float("max_settle_time", d.physics.max_time,
                      "simulated seconds a settle may take at most", 0.01, 60.0),
          &SceneConfig::physics, &PhysicsConfig::max_time);
    return t;
  }();
  return declared;
}

// Bodies from the category table: its shape, size and mass.
std::vector<simbody::ObjectSpec> specs_of(const world::World& world) {
  std::vector<simbody::ObjectSpec> specs(static_cast<size_t>(world.n()));
  for (int i = 0; i < world.n(); ++i) {
    if (i == world.agent()) continue;
    const world::Category& c = *world.object(i).category;
    if (c.shape.empty())
      throw InvalidArgument("category '" + c.name +
                            "' has no shape in the category table; the simbody simulator needs "
                            "one of: " +
                            [] {
                              std::string all;
                              for (const auto& s : simbody::shape_names())
                                all += (all.empty() ? "" : ", ") + s;
                              return all;
                            }());
    if (!simbody::is_shape(c.shape))
      throw InvalidArgument("category '" + c.name + "' has unknown shape '" + c.shape + "'");
    specs[static_cast<size_t>(i)] = {c.shape, {c.size[0], c.size[1], c.size[2]}, c.mass};
  }
  return specs;
}

}  // namespace

SimbodyKinematics::SimbodyKinematics(const world::World& world, const simbody::SceneConfig& config)
    : scene_(world.activity(), specs_of(world), config),
      symbolic_(world, world::SymbolicConfig{}) {}

void SimbodyKinematics::reset(world::Rng& rng) {
  // The symbolic start for this seed, from a copy of the generator.
  world::Rng copy = rng;
  symbolic_.reset(copy);
  const world::SymbolicState& s = symbolic_.state();
  simbody::OpenChoices choices;
  for (int o = 0; o < scene_.n_objects(); ++o) {
    const world::Resting& r = s.rest[static_cast<size_t>(o)];
    const bool on_floor = r.rel == world::Rest::OnFloor;
    choices.beside.push_back(on_floor ? r.anchor : -1);
    choices.room.push_back(on_floor ? r.room : -1);
  }
  choices.robot_at = s.robot_at;
  scene_.reset(rng, choices);
}

PluginInfo SimbodySimulator::info() {
  std::vector<ParamSpec> params = world::Config::table().specs();
  for (const auto& s : scene_table().specs()) params.push_back(s);
  return {"simbody", "Physical household world (Simbody)", "1.2.0",
          "BEHAVIOR activities in physical scenes: bodies settled by Simbody, predicates "
          "measured on the geometry, the seven primitives acting physically",
          std::move(params)};
}

SimbodySimulator::SimbodySimulator(const ActivityData& activity, const Params& params)
    : HouseholdSimulator(activity, world::Config::table().read(params),
                         [cfg = scene_table().read(params)](
                             const world::World& w) -> std::unique_ptr<world::Kinematics> {
                           return std::make_unique<SimbodyKinematics>(w, cfg);
                         }) {}

const simbody::Scene& SimbodySimulator::scene() {
  return static_cast<const SimbodyKinematics&>(kinematics()).scene();
}

const StepResult& SimbodySimulator::with_geometry(const StepResult& base) {
  if (!geometry_) return base;
  result_ = base;
  geometry_metrics(scene(), world(), result_.info.metrics);
  return result_;
}

const StepResult& SimbodySimulator::reset(uint64_t seed, const Params& options, uint32_t parts) {
  for (const auto& [key, value] : options.values())
    if (key != "geometry")
      throw InvalidArgument("simbody: unknown reset option '" + key + "' (known: geometry)");
  geometry_ = options.has("geometry") && options.get_bool("geometry");
  return with_geometry(HouseholdSimulator::reset(seed, options, parts));
}

const StepResult& SimbodySimulator::step(Action action, uint32_t parts) {
  return with_geometry(HouseholdSimulator::step(action, parts));
}

void geometry_metrics(const simbody::Scene& scene, const world::World& world,
                      std::vector<Metric>& out) {
  const simbody::Layout& layout = scene.layout();
  for (simbody::RoomIndex r : simbody::indices<simbody::RoomIndex>(layout.rooms)) {
    const simbody::Room& room = layout.rooms[r];
    const std::string key = "scene/room/" + std::to_string(r.value()) + "/" + room.name + "/";
    out.push_back({key + "x0", room.x0});
    out.push_back({key + "y0", room.y0});
    out.push_back({key + "x1", room.x1});
    out.push_back({key + "y1", room.y1});
  }
  out.push_back({"scene/robot/x", scene.robot().x});
  out.push_back({"scene/robot/y", scene.robot().y});
  for (int o : world.action_objects()) {
    const simbody::Body& b = scene.bodies()[scene.body_of(o)];
    const std::string obj = "scene/object/" + std::to_string(world.object(o).action) + "/";
    out.push_back({obj + "fixed", b.movable ? 0.0 : 1.0});
    size_t k = 0;
    for (size_t part = 0; part < b.parts.size(); ++part) {
      const simbody::Frame f = b.part_frame(part);
      for (const simbody::Solid& s : b.parts[part].solids) {
        const simbody::Frame w = f * s.local;
        const std::string key = obj + std::to_string(k++) + "/";
        out.push_back({key + "type", static_cast<double>(s.type)});
        for (int i = 0; i < 3; ++i) out.push_back({key + "p" + std::to_string(i), w.p[i]});
        for (int i = 0; i < 3; ++i) out.push_back({key + "h" + std::to_string(i), s.half[i]});
        for (size_t i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            out.push_back({key + "r" + std::to_string(i) + std::to_string(j), w.R.r[i][j]});
      }
    }
  }
}

}  // namespace lithe::plugins

LITHE_SIMULATOR_PLUGIN(lithe::plugins::SimbodySimulator)
