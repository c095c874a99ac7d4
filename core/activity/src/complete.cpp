#include "lithe/activity/complete.h"

#include "lithe/activity/text.h"
#include "lithe/sdk/error.h"
#include "lithe/testing/conformance.h"

namespace lithe::activity {

void validate_activity(const ActivityData& activity) {
  const testing::Report report = testing::check_activity(activity, /*expect_completed=*/false);
  if (!report.ok()) throw InvalidArgument(report.text());
}

void complete_activity(ActivityData& activity, const Taxonomy* taxonomy,
                       const CompleteOptions& options) {
  validate_activity(activity);
  fill_display_names(activity);
  if (taxonomy) {
    for (auto& o : activity.objects)
      if (o.abilities == 0) o.abilities = taxonomy->abilities(o.category);
  }
  if (activity.options.empty()) activity.options = ground_options(activity, options.limits);
  if (activity.init_text.empty()) activity.init_text = init_text(activity);
  if (activity.goal_text.empty()) activity.goal_text = goal_text(activity);
  if (activity.description_text.empty()) activity.description_text = description_text(activity);
}

}  // namespace lithe::activity
