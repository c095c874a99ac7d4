// Completing an activity before a simulator sees it: what an activity plugin may leave empty
// is filled with lithe's upstream-exact semantics. The host calls complete_activity on every
// activity; plugins may call it themselves (the bddl plugin does).
#ifndef LITHE_ACTIVITY_COMPLETE_H_
#define LITHE_ACTIVITY_COMPLETE_H_

#include <string>
#include <vector>

#include "lithe/activity/grounding.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/sdk/activity.h"

namespace lithe::activity {

struct CompleteOptions {
  GroundingLimits limits;
};

// Structural checks: the SDK's lithe::validate_activity (lithe/sdk/validate.h, which
// lithe::testing::check_activity wraps) with expect_completed = false (indices in range, arities,
// bound variables, quantified categories that exist, ...) after known operators and
// predicates and a goal depth of at most 512. Throws InvalidArgument listing the problems.
// Everything in lithe_activity assumes an activity that passes.
void validate_activity(const ActivityData& activity);

// Validates, then fills what is empty: display names (text.h), abilities of objects that have
// none from `taxonomy` (nullptr: leave them), the ground goal options (grounding.h) and the
// goal, initial-state and description texts. Filled-in fields are never overwritten. Throws
// what validate_activity and ground_options throw.
void complete_activity(ActivityData& activity, const Taxonomy* taxonomy,
                       const CompleteOptions& options = {});

// One note per category whose objects get no abilities because `taxonomy` does not know it
// (objects the plugin gave abilities and the agent aside): such objects cannot be opened,
// toggled, cooked, ... unless the activity sets ObjectInfo::abilities itself.
std::vector<std::string> categories_without_abilities(const ActivityData& activity,
                                                      const Taxonomy& taxonomy);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_COMPLETE_H_
