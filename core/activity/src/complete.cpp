#include "lithe/activity/complete.h"

#include "lithe/activity/text.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/validate.h"

namespace lithe::activity {

void validate_activity(const ActivityData& activity) {
  ActivityRules rules;
  rules.expect_completed = false;  // a plugin's own data: completion comes after
  lithe::validate_activity(activity, rules);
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

std::vector<std::string> categories_without_abilities(const ActivityData& activity,
                                                      const Taxonomy& taxonomy) {
  std::vector<std::string> out;
  for (const std::string& category : activity.categories()) {
    if (taxonomy.contains(category) || category == "agent.n.01") continue;
    bool given = false;  // by the plugin, which then knows what it wants
    for (int32_t i : activity.objects_of(category))
      given = given || activity.objects[static_cast<size_t>(i)].abilities != 0;
    if (given) continue;
    out.push_back("category '" + category + "' is not in the taxonomy (" + taxonomy.source() +
                  "): its objects get no abilities (they cannot be opened, toggled, cooked, "
                  "soaked, ...); set ObjectInfo::abilities in the activity to give them some");
  }
  return out;
}

}  // namespace lithe::activity
