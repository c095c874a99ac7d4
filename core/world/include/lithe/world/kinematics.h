// The seam between the shared episode logic and a simulator backend.
//
// Everything about an episode that does not depend on geometry is shared (episode.h): objects
// and their abilities, which are fixed, the robot's one hand, unary states (open, toggled_on,
// dusty, stained, soaked, cooked, frozen, sliced), preconditions of the seven primitives,
// household processes, reward, termination, facts, text and the action mask.
//
// A backend decides only how things are placed in space and what a primitive does to that:
// it implements Kinematics.
//   - reset():    realise the activity's initial kinematic literals (ontop, inside, onfloor,
//                 under) and put the robot in its start room; every random choice from `rng`.
//   - measure():  report the kinematic relations (ontop, inside, nextto, under, onfloor,
//                 touching) and the robot relations (in reach, in same room) of the current
//                 configuration, as bits. The shared logic reads nothing else about space.
//   - navigate(), grasp(), place(), set_open(): carry out a primitive whose shared
//                 preconditions held; outcomes may fail (a grasp slips, a placement misses).
// The symbolic backend (symbolic.h) does this with logical rules and dice; the Simbody backend
// with bodies, contacts and sampling. Both plug into HouseholdSimulator (simulator.h):
//
//   class PhysicsKinematics : public lithe::world::Kinematics { ... };
//   HouseholdSimulator sim(activity, config, [](const World& w) -> std::unique_ptr<Kinematics> {
//     return std::make_unique<PhysicsKinematics>(w);
//   });   // the symbolic backend's factory is symbolic_kinematics() (symbolic.h)
#ifndef LITHE_WORLD_KINEMATICS_H_
#define LITHE_WORLD_KINEMATICS_H_

#include <array>
#include <functional>
#include <memory>
#include <random>

#include "lithe/sdk/types.h"
#include "lithe/world/world.h"

namespace lithe::world {

using Rng = std::mt19937_64;

// A uniform draw in [0, 1) that is the same on every standard library (unlike <random>'s
// distributions), so trajectories match across machines.
inline double uniform(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

constexpr int kNumKinematic = 6;  // Predicate::Inside .. Predicate::Touching (ids 0..5)

// Relations of one configuration over activity object indices.
struct Relations {
  // rows[p][a] has bit b when p(a, b), for p = Inside, NextTo, OnTop, Under, OnFloor, Touching.
  std::array<std::array<Bits, kMaxObjects>, kNumKinematic> rows{};
  Bits in_reach = 0;   // InReachOfRobot
  Bits same_room = 0;  // InSameRoomAsRobot
  Bits carried = 0;    // the held object and everything resting on or in it

  bool holds(Predicate p, int a, int b) const {
    return test(rows[static_cast<size_t>(p)][static_cast<size_t>(a)], b);
  }
  void set(Predicate p, int a, int b) {
    rows[static_cast<size_t>(p)][static_cast<size_t>(a)] |= bit(b);
  }
  void clear(int n);
};

// How a placement puts the held object relative to its target.
enum class Placement {
  OnTop,    // PLACE_ON_TOP on a surface, or a tool put on what it acts on
  OnFloor,  // PLACE_ON_TOP on a floor
  Inside,   // PLACE_INSIDE into a container
  Beneath,  // PLACE_INSIDE on under_space furniture: into the space beneath it
};

enum class GraspOutcome {
  Held,     // the object (and what rests on or in it) is in the hand
  Slipped,  // the grasp model's dice: the hand closed on nothing
  Blocked,  // no approach: no headroom above it and something between it and the robot
};

enum class PlaceOutcome {
  Placed,   // the relation the primitive aims for now holds
  Dropped,  // the object left the hand but ended somewhere else (on the floor)
  Kept,     // no placement was possible; the object is still in the hand
};

class Kinematics {
 public:
  virtual ~Kinematics() = default;
  // New episode; throws lithe::Error if the initial literals cannot be realised.
  virtual void reset(Rng& rng) = 0;
  virtual void measure(Relations& out) const = 0;
  // Moves the robot so that `target` is in reach, if it is not.
  virtual void navigate(int target) = 0;
  // The hand is empty and `object` graspable and not enclosed.
  virtual GraspOutcome grasp(int object, Rng& rng) = 0;
  // `held` is in the hand; `target` can receive it as `how` says.
  virtual PlaceOutcome place(int held, int target, Placement how, Rng& rng) = 0;
  // An openable object's doors or lid move (the shared logic keeps the Open state).
  virtual void set_open(int object, bool open) = 0;
};

// Makes a simulator's backend for its world (HouseholdSimulator, simulator.h).
using KinematicsFactory = std::function<std::unique_ptr<Kinematics>(const World&)>;

}  // namespace lithe::world

#endif  // LITHE_WORLD_KINEMATICS_H_
