// A physical household scene: the activity's objects as bodies in a floor plan, with the
// robot, its hand, and the primitives acting on them by sampling poses and simulating.
//
// The interface is the world model's Kinematics seam (lithe/world/kinematics.h), in its types:
// reset realises the initial kinematic literals, measure reports the kinematic and robot
// relations as measured on the geometry, and navigate / grasp / place / set_open carry out
// primitives whose shared preconditions held. Outcomes are decided by the geometry after
// settling.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_SCENE_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_SCENE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "body.h"
#include "contact.h"
#include "index.h"
#include "layout.h"
#include "lithe/sdk/activity.h"
#include "lithe/world/kinematics.h"
#include "physics.h"
#include "sampler.h"

namespace lithe::simbody {

class Measurer;

// What the category table says about an object's body.
struct ObjectSpec {
  std::string shape;  // shapes.h
  V3 size;            // m
  double mass = 0;    // kg
};

struct SceneConfig {
  PhysicsConfig physics;
  double grasp_success = 0.85;  // the grasp model: probability that an unblocked grasp holds
  int place_tries = 20;         // sampled poses per placement (iGibson: max_trials = 20)
  int reset_tries = 20;         // whole-scene samples before the init is declared unrealisable
  double reach = 2.0;           // m, InReachOfRobot (iGibson's threshold)
  double robot_height = 0.7;    // m, the robot's reference point above the floor
  // A gap this small still counts as touching, like the margin within which Bullet (iGibson's
  // engine) reports contacts: a soap on a towel on the floor touches the floor.
  double touch_tolerance = 0.015;  // m
  double drop = 0.005;             // m, sampled poses sit this far above their support
  double clearance = 0.003;        // m, a sampled pose keeps this far from everything else
  double grasp_headroom = 0.12;    // m, free space above an object for a grasp from above
};

// Choices an activity leaves open, given so that a scene starts like another backend's start
// for the same seed (the world model's symbolic one): which piece of furniture a thing lying
// on a floor lies beside, which room an object without initial place lies in, and which piece
// the robot starts at. Per activity object; -1 (or an empty vector) leaves a choice to the
// scene.
struct OpenChoices {
  static constexpr int kMidRoom = -1, kAny = -2;
  std::vector<int> beside;  // furniture object a floor-lying object lies beside
  std::vector<int> room;    // room of an object no initial literal places
  int robot_at = kAny;      // furniture object the robot starts at, or kMidRoom
};

// Counters for the bench and metrics.
struct SceneStats {
  int64_t settles = 0;
  int64_t steps = 0;          // integrator steps
  double sim_time = 0;        // simulated seconds
  int64_t unsettled = 0;      // settles stopped at max_time
  int64_t reset_samples = 0;  // whole-scene samples used by resets
};

class Scene {
 public:
  // specs[i] for activity object i (ignored for the agent). Throws InvalidArgument for a
  // shape an object cannot take (a furniture shape for a movable object, ...).
  Scene(const ActivityData& activity, const std::vector<ObjectSpec>& specs,
        const SceneConfig& config);

  // New episode: lays out the rooms, samples poses for the initial literals, settles, and
  // resamples until every initial kinematic literal holds as measured. Throws lithe::Error
  // naming the literals that never held after reset_tries samples.
  void reset(Rng& rng, const OpenChoices& choices = {});
  // The kinematic and robot relations over activity object indices, as the world model reads
  // them.
  void measure(world::Relations& out) const;
  int robot_room() const { return robot_room_.value(); }
  void navigate(int target);
  // Held when the object (and what rests on or in it) is now in the hand; Blocked when there
  // is no headroom above it and something between it and the robot; Slipped by the grasp
  // model.
  world::GraspOutcome grasp(int object, Rng& rng);
  world::PlaceOutcome place(int held, int target, world::Placement how, Rng& rng);
  // Moves every joint of the object to its open end or its closed end; whatever the moving
  // parts now push is settled.
  void set_open(int object, bool open);

  int n_objects() const { return static_cast<int>(objects_.size()); }
  const Bodies& bodies() const { return bodies_; }
  BodyIndex body_of(int object) const { return objects_[ObjectIndex{object}].body; }
  const Layout& layout() const { return layout_; }
  V3 robot() const { return robot_; }
  int held() const { return held_.value(); }
  const SceneStats& stats() const { return stats_; }
  const SceneConfig& config() const { return config_; }
  // The room an object is in: its inroom room (furniture, floors), the robot's when carried,
  // else the room under its centre.
  RoomIndex room_of(int object) const { return room_of(ObjectIndex{object}); }
  // What the geometry says about a kinematic atom p(a, b), as one line (tests, diagnostics).
  std::string explain(Predicate p, int a, int b) const;
  // Moves a movable object to `pose` without simulating (tests set up exact arrangements).
  void teleport(int object, const Frame& pose) { bodies_[body_of(object)].pose = pose; }

 private:
  struct Object {
    BodyIndex body;  // invalid: the agent
    bool fixed = false;
    bool floor = false;
    RoomIndex room;  // inroom room
  };

  void build(const ActivityData& activity, const std::vector<ObjectSpec>& specs);
  BodyIndex body_of(ObjectIndex object) const { return objects_[object].body; }
  RoomIndex room_of(ObjectIndex object) const;
  PoseSampler sampler() { return {bodies_, ignored_, layout_, config_.drop, config_.clearance}; }
  bool sample_initial(Rng& rng, const OpenChoices& choices, std::string& failed);
  // The part of the floor beneath `furniture` in the room of the object's onfloor literal.
  std::vector<Region> beneath_in_room(ObjectIndex object, const Body& furniture,
                                      const std::vector<Region>& regions) const;
  bool initial_literals_hold(std::string& failed) const;
  // What measure() reports about object o alone (in reach of the robot), and about the pair
  // (a, b): which kinematic p(a, b) hold, bit p.
  bool in_reach(ObjectIndex o) const;
  uint32_t relate(const Measurer& m, ObjectIndex a, ObjectIndex b) const;
  SettleReport settle(const std::vector<BodyIndex>& awake);
  // The object and what rests on or in it.
  Group group_of(ObjectIndex object, const Measurer& m) const;
  // The furniture body an object is at (itself, or what it is on, in or under); invalid for
  // floors and things lying on one. The robot stands at its spot to reach the object.
  BodyIndex place_of(ObjectIndex object) const;
  V3 spot_for(ObjectIndex object) const;
  void move_robot(V3 spot);

  SceneConfig config_;
  IndexedVector<ObjectIndex, std::string> names_;
  IndexedVector<ObjectIndex, Object> objects_;
  IndexedVector<BodyIndex, ObjectIndex> body_objects_;  // invalid: a floor of no object
  std::vector<Piece> pieces_;
  std::vector<Bridge> bridges_;
  IndexedVector<RoomIndex, BodyIndex> floor_bodies_;
  BodyIndex ground_;  // the ground around the house, a floor of no room
  IndexedVector<RoomIndex, std::string> room_names_;
  std::vector<Literal> init_;  // kinematic initial literals
  ObjectIndex agent_;
  ObjectIndex agent_floor_;
  Bodies pristine_;  // bodies as built, before layout
  Bodies bodies_;
  IndexedVector<BodyIndex, bool> ignored_;  // in the hand: no contact, no relations with the rest
  Layout layout_;
  V3 robot_;
  RoomIndex robot_room_{0};
  BodyIndex robot_at_;  // the furniture the robot works at; invalid mid-room or by a floor object
  ObjectIndex held_;
  Group carried_;
  SceneStats stats_;
};

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_SCENE_H_
