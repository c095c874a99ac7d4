// simbody: the household world with physics, the default simulator. The shared world model
// (core/world, docs/world.md) with a physical backend (docs/simbody.md): objects are bodies
// with the shape and size of their category, rooms a floor plan, initial literals realised by
// sampling poses and letting them settle in Simbody, kinematic relations measured on the
// geometry after BEHAVIOR's definitions, and primitives that act physically (a placed object
// can slide off, topple, or end next to its target).
//
// Parameters: those of every household simulator (world::Config::table()) and the scene's
// own (grasp_success, tries, integrator), each declared once in the .cpp (`lithe plugins`,
// docs/plugins.md's table).
//
// Reset options:
//   geometry  bool  add the scene's geometry to every step's metrics (scene/...), for
//                   `lithe scene render`; off by default (docs/simbody.md "Geometry metrics")
//
// Same seed and actions give the same trajectory on the same build (integrator, accuracy and
// compiler flags change the numbers; docs/simbody.md "Determinism").
//
// Version history: 1.0.0 first version. 1.1.0: the `categories` file adds to the built-in
// table instead of replacing it, and an activity's introduced categories are merged over both.
// 1.2.0: a failed step's reason code in its metrics (failure/<code>), A grasp is `blocked` when
// nothing can reach it. parameters feedback_in_state and goal_semantics (both off by default: the
// same episodes as 1.1.0).
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_SIMBODY_SIMULATOR_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_SIMBODY_SIMULATOR_H_

#include <memory>

#include "lithe/sdk/plugin.h"
#include "lithe/world/kinematics.h"
#include "lithe/world/simulator.h"
#include "lithe/world/symbolic.h"
#include "scene.h"

namespace lithe::plugins {

// The world model's Kinematics seam over a physical Scene. What the activity leaves open (who
// lies beside what, where the robot starts) is chosen as the symbolic backend chooses it for
// the same seed, so that plans found on the world model meet the start they expect.
class SimbodyKinematics final : public world::Kinematics {
 public:
  SimbodyKinematics(const world::World& world, const simbody::SceneConfig& config);

  void reset(world::Rng& rng) override;
  void measure(world::Relations& out) const override { scene_.measure(out); }
  void navigate(int target) override { scene_.navigate(target); }
  world::GraspOutcome grasp(int object, world::Rng& rng) override {
    return scene_.grasp(object, rng);
  }
  world::PlaceOutcome place(int held, int target, world::Placement how, world::Rng& rng) override {
    return scene_.place(held, target, how, rng);
  }
  void set_open(int object, bool open) override { scene_.set_open(object, open); }

  const simbody::Scene& scene() const { return scene_; }

 private:
  simbody::Scene scene_;
  world::SymbolicKinematics symbolic_;  // its reset gives the open choices
};

class SimbodySimulator : public world::HouseholdSimulator {
 public:
  static PluginInfo info();
  SimbodySimulator(const ActivityData& activity, const Params& params);

  const StepResult& reset(uint64_t seed, const Params& options = {},
                          uint32_t obs_parts = kObsAll) override;
  const StepResult& step(Action action, uint32_t obs_parts = kObsAll) override;

  const simbody::Scene& scene();

 private:
  const StepResult& with_geometry(const StepResult& base);
  bool geometry_ = false;
  StepResult result_;  // the base result plus geometry metrics, when asked for
};

// The scene's geometry as metrics (docs/simbody.md "Geometry metrics").
void geometry_metrics(const simbody::Scene& scene, const world::World& world,
                      std::vector<Metric>& out);

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_SIMBODY_SIMULATOR_H_
