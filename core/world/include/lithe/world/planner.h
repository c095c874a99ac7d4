// A* over the world model with the symbolic backend: the shortest sequence of primitives from
// an episode's start to a state where the whole goal formula holds. Stochastic primitives are
// taken to succeed (grasp_success = place_success = 1); executing a plan elsewhere has to
// recover from failures (see lithe solve, docs/world.md "Planner").
//
// The heuristic counts, for each option, the actions its unsatisfied literals need at least:
// an object that must move needs a grasp and a placement (one if it is already in the hand);
// an unsatisfied unary literal needs one action. It takes the smallest over the options. It
// never overestimates unless a single action satisfies literals of several objects at once
// (carrying a tray of things, one wipe cleaning two objects), so plans are shortest in all but
// such cases; the tests compare with breadth-first search on small activities.
#ifndef LITHE_WORLD_PLANNER_H_
#define LITHE_WORLD_PLANNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "lithe/sdk/simulator.h"
#include "lithe/sdk/types.h"
#include "lithe/world/world.h"

namespace lithe::world {

struct PlanResult {
  bool found = false;
  std::vector<Action> actions;  // action-object indices, as Simulator::step takes them
  bool optimal = false;         // found by A* with the lower bound: a shortest plan
  size_t expanded = 0;          // states expanded
  std::string reason;           // why nothing was found
};

struct PlanOptions {
  size_t max_expansions = 400000;  // give up after this many states
  bool breadth_first = false;      // ignore the heuristic (for checking optimality)
  int weight = 1;                  // f = g + weight * h; 1 = A*
};

// When A* runs out of states, a weighted search (f = g + kFallbackWeight * h) looks for some
// plan with the same budget; its plans are not proven shortest (PlanResult::optimal false).
constexpr int kFallbackWeight = 4;

// Plans from the start of the episode `seed` (the same start the symbolic simulator has for
// that seed and world).
PlanResult plan(const World& world, uint64_t seed, const PlanOptions& options = {});

struct Execution {
  std::vector<Action> actions;  // what was executed, repairs included
  double reward = 0;            // episode return
  int failures = 0;             // executable actions that did not have their effect
  bool success = false;         // the goal formula held at the end
  bool diverged = false;        // the plan met a state it did not foresee and was abandoned
  bool truncated = false;
};

// Runs `plan` in any simulator from reset(seed), recovering from the failures the planner
// assumed away: a grasp that slipped is tried again; when a placement leaves the object
// elsewhere, the object is grasped again before the placement is repeated. An action that is
// not executable means the simulator is in a state the plan did not foresee: execution stops
// there (diverged). Stops at termination or truncation.
Execution execute(Simulator& sim, uint64_t seed, const std::vector<Action>& plan);

}  // namespace lithe::world

#endif  // LITHE_WORLD_PLANNER_H_
