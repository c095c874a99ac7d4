// The BEHAVIOR-100 activities shipped with lithe, parsed and completed as the host completes them.
#ifndef LITHE_WORLD_TEST_SHARED_ACTIVITIES_H_
#define LITHE_WORLD_TEST_SHARED_ACTIVITIES_H_

#include <string>
#include <vector>

#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"

namespace lithe::world::fixtures {

using activity::paper_activities;

inline ActivityData shared_activity(const std::string& name) {
  static const activity::Taxonomy taxonomy =
      activity::Taxonomy::load(activity::default_taxonomy_file());
  ActivityData a = activity::load_problem(activity::default_activities_folder() / name /
                                          activity::kProblemFileName);
  activity::complete_activity(a, &taxonomy);
  return a;
}

inline std::vector<std::string> shared_activity_names() {
  std::vector<std::string> out;
  for (const auto& f : activity::find_bddl_files({activity::default_activities_folder()}))
    out.push_back(f.activity);
  return out;
}

}  // namespace lithe::world::fixtures

#endif  // LITHE_WORLD_TEST_SHARED_ACTIVITIES_H_
