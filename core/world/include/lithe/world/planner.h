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
#include <optional>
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
  // The plan ends where the reward counts every subgoal (the reward option's grounding is
  // satisfied, not only the goal formula): its episode return is the most the reward gives.
  bool full_reward = false;
  std::string reward_reason;   // a plan without full_reward: why none earns it
  bool out_of_budget = false;  // the search stopped at its budget without deciding
};

struct PlanOptions {
  size_t max_expansions = 400000;  // give up after this many states
  double max_seconds = 0;          // and after this much wall time; 0 = no limit
  bool breadth_first = false;      // ignore the heuristic (for checking optimality)
  int weight = 1;                  // f = g + weight * h; 1 = A*
  // Plan for the reward: reach a state where the goal holds AND the grounded subgoals the
  // world's reward_option counts all hold (option 0 for `first`); when no such plan exists,
  // a plan for the goal alone with PlanResult::reward_reason. false: the goal alone (the
  // plans the simulators' agreement tests and benchmarks replay).
  bool full_reward = false;
};

// When A* runs out of states, a weighted search (f = g + kFallbackWeight * h) looks for some
// plan with the same budget; its plans are not proven shortest (PlanResult::optimal false).
constexpr int kFallbackWeight = 4;

// Plans from the start of the episode `seed` (the same start the symbolic simulator has for
// that seed and world). The budget (max_expansions, max_seconds) is shared by every search
// plan() runs: A*, the weighted fallback, the goal-only search.
PlanResult plan(const World& world, uint64_t seed, const PlanOptions& options = {});

// Follows a plan through a simulator's step results, repairing the failures the planner
// assumed away: a grasp that slipped is tried again; when a placement leaves the object
// elsewhere, the object is grasped again before the placement is repeated. One per episode;
// the results must carry facts (kObsFacts: whether the object is still in the hand).
class PlanFollower {
 public:
  explicit PlanFollower(const std::vector<Action>& plan) : plan_(&plan) {}
  // The action to take after `last`, the result of reset (first call) or of the action this
  // returned before; nothing when the plan is done or the last action was not executable
  // (the simulator is in a state the plan did not foresee: diverged()).
  std::optional<Action> next(const StepResult& last);
  bool diverged() const { return diverged_; }
  int failures() const { return failures_; }  // executable actions without their effect

 private:
  Action current() const;
  const std::vector<Action>* plan_;
  size_t next_ = 0;       // the plan's action being carried out
  int32_t held_ = -1;     // what the plan's last grasp put in the hand
  int32_t regrasp_ = -1;  // an object to grasp again before the plan goes on
  bool started_ = false, diverged_ = false;
  int failures_ = 0;
};

// A step of an execution that failed: its reason code (the step's failure/<code> metric,
// "unknown" from a simulator that reports none) and its feedback sentence.
struct FailedStep {
  size_t step = 0;  // 1-based
  Action action;
  std::string code, feedback;
};

struct Execution {
  std::vector<Action> actions;     // what was executed, repairs included
  std::vector<FailedStep> failed;  // steps not executable or without their effect
  double reward = 0;               // episode return
  int failures = 0;                // executable actions that did not have their effect
  bool success = false;            // the goal formula held at the end
  bool diverged = false;           // the plan met a state it did not foresee and was abandoned
  bool truncated = false;
};

// Runs `plan` in any simulator from reset(seed) with a PlanFollower: failures repaired, and
// an action that is not executable stops execution there (diverged). Stops at termination or
// truncation.
Execution execute(Simulator& sim, uint64_t seed, const std::vector<Action>& plan);

}  // namespace lithe::world

#endif  // LITHE_WORLD_PLANNER_H_
