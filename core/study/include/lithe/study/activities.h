// The activity catalog: which activity plugin serves which activity name, and an activity
// loaded the way every simulator receives it. Used by the spec reader (spec.cpp) to resolve
// activity names and by the runs (run.cpp) to load them.
#ifndef LITHE_STUDY_ACTIVITIES_H_
#define LITHE_STUDY_ACTIVITIES_H_

#include <string>
#include <utility>
#include <vector>

#include "lithe/activity/taxonomy.h"
#include "lithe/host/registry.h"
#include "lithe/sdk/activity.h"
#include "lithe/study/spec.h"

namespace lithe::study {

// Which activity plugin serves which activity name. Each plugin's list() (which may scan
// folders) runs once, when the catalogue is made.
class ActivityCatalog {
 public:
  explicit ActivityCatalog(const host::Registry& registry);
  // The plugin serving `name`, with the parameters that select it. Throws InvalidArgument with
  // a did-you-mean when none does, or when several do.
  ActivityChoice find(const std::string& name) const;
  // The plugins serving `name`, in registry order (several: find refuses to pick one).
  std::vector<std::string> serving(const std::string& name) const;
  // `name` as `plugin` serves it (InvalidArgument if it does not).
  ActivityChoice find(const std::string& name, const std::string& plugin) const;
  // Every name served, once, in registry then plugin order (the `activities: all` rule's).
  std::vector<std::string> names() const;

 private:
  const host::Registry& registry_;
  std::vector<std::pair<std::string, std::string>> served_;  // (activity, plugin)
};

inline ActivityChoice find_activity(const host::Registry& registry, const std::string& name) {
  return ActivityCatalog(registry).find(name);
}

// The activity a choice names, completed (options, texts, display names, abilities) the way
// every simulator receives it. Abilities come from `taxonomy` (nullptr: the shared
// hierarchy_owned.json, read once).
ActivityData load_activity(const host::Registry& registry, const ActivityChoice& choice,
                           const activity::Taxonomy* taxonomy = nullptr);
inline ActivityData load_activity(const host::Registry& registry, const std::string& name) {
  return load_activity(registry, find_activity(registry, name));
}

}  // namespace lithe::study

#endif  // LITHE_STUDY_ACTIVITIES_H_
