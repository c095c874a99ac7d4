#include "lithe/world/goal.h"

namespace lithe::world {

GoalModel::GoalModel(const ActivityData& activity, RewardOption mode,
                     activity::PairsSemantics pairs)
    : goal_(activity::compile_goal(activity, pairs)), options_(activity.options), mode_(mode) {}

namespace {
int count(const Episode& e, const std::vector<Literal>& option) {
  return activity::count_satisfied(
      option, [&](Predicate p, int32_t a, int32_t b) { return e.atom(p, a, b); });
}
}  // namespace

GoalModel::Progress GoalModel::progress(const Episode& e) const {
  if (options_.empty()) return {};
  Progress best{count(e, options_[0]), static_cast<int>(options_[0].size())};
  if (mode_ == RewardOption::First) return best;
  for (size_t k = 1; k < options_.size(); ++k) {
    Progress p{count(e, options_[k]), static_cast<int>(options_[k].size())};
    if (p.fraction() > best.fraction()) best = p;
  }
  return best;
}

bool GoalModel::holds(const Episode& e) const {
  return goal_.holds([&](Predicate p, int32_t a, int32_t b) { return e.atom(p, a, b); });
}

}  // namespace lithe::world
