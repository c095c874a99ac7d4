// The symbolic backend: kinematic relations from logical rules, outcomes from dice.
//
// Every movable object rests somewhere: on top of a support, inside a container, on a floor
// beside something, beneath under_space furniture, or in the hand. Relations follow from that
// (docs/world.md "Kinematic relations"): ontop(a, b) and under(b, a) when a rests on b; inside
// through any chain of supports with a container in it; touching between an object and what
// it rests on; nextto between an object and its container, between an object on a floor and
// what it was put down beside, and between neighbours in the row of things on one support
// (each placement goes to the end of the row, beside the object placed there last).
//
// The robot stands at one place: a piece of furniture, a thing lying on a floor, or the middle
// of a room. An object is in reach when it is at the robot's place (on it, in it, beside it),
// in the hand, or is the floor of the robot's room. Navigation walks to the target's place.
// Putting something on a floor puts it beside the robot's place.
#ifndef LITHE_WORLD_SYMBOLIC_H_
#define LITHE_WORLD_SYMBOLIC_H_

#include <array>
#include <cstdint>

#include "lithe/world/kinematics.h"
#include "lithe/world/world.h"

namespace lithe::world {

struct SymbolicConfig {
  double grasp_success = 0.85;  // probability that an executable GRASP holds the object
  double place_success = 0.95;  // probability that a placement lands; else it falls to the floor

  // The symbolic simulator's own parameters, declared once (as Config::table()).
  static const ParamTable<SymbolicConfig>& table();
};

enum class Rest : int8_t { None, Fixed, Held, OnTop, Inside, OnFloor, Beneath };

struct Resting {
  Rest rel = Rest::None;
  int8_t parent = -1;  // OnTop/Inside: the support; OnFloor/Beneath: the floor object or -1
  int8_t anchor = -1;  // OnFloor: what it lies beside (-1: nothing); Beneath: what is above it
  int8_t room = -1;    // OnFloor/Beneath: the room it lies in
  int16_t slot = 0;    // OnTop/OnFloor/Beneath: position in the row on its support
  bool operator==(const Resting& o) const {
    return rel == o.rel && parent == o.parent && anchor == o.anchor && room == o.room &&
           slot == o.slot;
  }
};

struct SymbolicState {
  std::array<Resting, kMaxObjects> rest{};
  int8_t robot_at = -1;  // the robot's place; -1 = the middle of its room
  int8_t robot_room = 0;
  bool operator==(const SymbolicState& o) const {
    return rest == o.rest && robot_at == o.robot_at && robot_room == o.robot_room;
  }
};

class SymbolicKinematics final : public Kinematics {
 public:
  SymbolicKinematics(const World& world, const SymbolicConfig& config);

  void reset(Rng& rng) override;
  void measure(Relations& out) const override;
  void navigate(int target) override;
  GraspOutcome grasp(int object, Rng& rng) override;
  PlaceOutcome place(int held, int target, Placement how, Rng& rng) override;
  void set_open(int, bool) override {}  // doors have no geometry here

  const SymbolicState& state() const { return s_; }
  void set_state(const SymbolicState& s) { s_ = s; }

 private:
  static constexpr int kHand = -2;
  int place_of(int o) const;  // the robot's place to reach o; kHand if carried
  int room_of(int o) const;
  bool in_reach(int o) const;
  int16_t next_slot(Rest rel, int parent, int anchor) const;
  void put(int o, Resting r);
  // reset's steps: one initial literal realised (anchored: lies beside what a literal names),
  // the open choices for what no literal places, and the robot's start.
  void realise(const Literal& l, std::vector<bool>& anchored);
  void place_the_rest(Rng& rng, const std::vector<bool>& anchored);
  void place_robot(Rng& rng, int agent_floor);
  Error unrealisable(const Literal& l, const std::string& why) const;
  const World& world_;
  SymbolicConfig config_;
  SymbolicState s_;
};

// The symbolic backend as HouseholdSimulator's factory: HouseholdSimulator(activity, config,
// symbolic_kinematics()) is the symbolic simulator.
KinematicsFactory symbolic_kinematics(const SymbolicConfig& config = {});

}  // namespace lithe::world

#endif  // LITHE_WORLD_SYMBOLIC_H_
