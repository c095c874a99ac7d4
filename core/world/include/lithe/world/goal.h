// Goal semantics on an episode, by lithe_activity (upstream bddl's semantics): the grounded
// subgoals the reward counts and whether the whole goal formula holds.
#ifndef LITHE_WORLD_GOAL_H_
#define LITHE_WORLD_GOAL_H_

#include <vector>

#include "lithe/activity/goal.h"
#include "lithe/sdk/activity.h"
#include "lithe/world/episode.h"
#include "lithe/world/world.h"

namespace lithe::world {

class GoalModel {
 public:
  GoalModel(const ActivityData& activity, RewardOption mode,
            activity::PairsSemantics pairs = activity::PairsSemantics::Cover);

  struct Progress {
    int satisfied = 0;  // literals of the counted option that hold
    int total = 0;      // its length
    double fraction() const { return total > 0 ? static_cast<double>(satisfied) / total : 0.0; }
  };
  // The counted option: option 0, or the one with the largest satisfied fraction.
  Progress progress(const Episode& episode) const;
  bool holds(const Episode& episode) const;
  const std::vector<std::vector<Literal>>& options() const { return options_; }

 private:
  activity::GroundGoal goal_;
  std::vector<std::vector<Literal>> options_;
  RewardOption mode_;
};

}  // namespace lithe::world

#endif  // LITHE_WORLD_GOAL_H_
