// The shared episode logic of the household world (see kinematics.h for the seam): unary
// states, the robot's hand, preconditions and effects of the seven primitives, household
// processes, goal literals, facts and state text. A backend's Kinematics supplies where
// things are; Episode never looks at geometry.
#ifndef LITHE_WORLD_EPISODE_H_
#define LITHE_WORLD_EPISODE_H_

#include <array>
#include <string>
#include <vector>

#include "lithe/activity/goal.h"
#include "lithe/sdk/types.h"
#include "lithe/world/failure.h"
#include "lithe/world/kinematics.h"
#include "lithe/world/world.h"

namespace lithe::world {

// The non-kinematic part of a state: unary states by predicate id, and the hand.
struct SharedState {
  std::array<Bits, kNumPredicates> unary{};
  int holding = -1;
  bool operator==(const SharedState& o) const { return unary == o.unary && holding == o.holding; }
};

// Executable objects (activity indices) of each primitive, by primitive id.
using ActionSets = std::array<Bits, kNumPrimitives>;

class Episode {
 public:
  Episode(const World& world, Kinematics& kinematics);

  // Starts from the activity's :init: every initial literal holds afterwards (checked;
  // lithe::Error naming the literal otherwise). `seed` fixes every random choice.
  void reset(uint64_t seed);

  // Why `p` on activity object `o` is not executable now: its code, and the end of a sentence
  // ("it is fixed furniture") appended to `out`; Failure::None and nothing appended when it
  // is executable. Appending lets a step write its feedback line without a temporary string.
  Failure why_not(Primitive p, int o, std::string& out) const;
  ActionSets executable() const;

  struct Outcome {
    bool executable = false;
    bool succeeded = false;
    Failure failure = Failure::None;  // why not executable, or why it did not succeed
  };
  // Applies `p` to activity object `o`: a non-executable action changes nothing. `feedback`
  // gets one line saying what happened or why not. Household processes run after every
  // executed action.
  Outcome apply(Primitive p, int o, std::string& feedback);

  const World& world() const { return world_; }
  const Relations& relations() const { return rel_; }
  const SharedState& state() const { return state_; }
  // Puts back a state saved with state(); the caller restores the backend's configuration
  // first (the planner does this with the symbolic backend).
  void restore(const SharedState& state);

  // Objects hidden inside a closed container: not reachable, not visible.
  Bits hidden() const { return hidden_; }
  Bits in_fov() const { return rel_.in_reach & ~hidden_; }
  bool atom(Predicate p, int a, int b) const;
  // A literal under its nots, by lithe_activity's goal semantics.
  bool literal(const Literal& l) const {
    return activity::literal_holds(
        l, [this](Predicate p, int32_t a, int32_t b) { return atom(p, a, b); });
  }

  // True facts over action-object indices, grouped by object: unary states, relations,
  // robot relations (the order of the state text). `text` gets those the state text says:
  // all but touching (Fig. 1 has none, and every touch the world makes is already said by
  // on top, inside or on floor).
  void facts(std::vector<Fact>& out, std::vector<Fact>* text = nullptr) const;

 private:
  Failure grasp(int o, const std::string& name, std::string& feedback);
  Failure place(bool inside, int o, const std::string& name, std::string& feedback);
  void run_processes();
  void measure();  // relations and hidden objects of the current configuration
  bool initial_literals_hold(std::string& failed) const;
  const World& world_;
  Kinematics& kin_;
  SharedState state_;
  Relations rel_;
  Bits hidden_ = 0;
  Rng rng_;
};

}  // namespace lithe::world

#endif  // LITHE_WORLD_EPISODE_H_
