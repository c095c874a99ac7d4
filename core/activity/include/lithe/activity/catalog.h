// Where BDDL activities live: folders of activity folders, <folder>/<activity>/problem0.bddl,
// as in bddl's activity_definitions (BEHAVIOR-100 has exactly one definition, problem0, per
// activity). Also the default locations of the shared BEHAVIOR-100 data, set at build time.
#ifndef LITHE_ACTIVITY_CATALOG_H_
#define LITHE_ACTIVITY_CATALOG_H_

#include <filesystem>
#include <string>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

inline constexpr const char* kProblemFileName = "problem0.bddl";

struct BddlFile {
  std::string activity;        // the folder's name, capitals kept
  std::filesystem::path file;  // .../<activity>/problem0.bddl
};

// The activities under `folders`: a folder holding problem0.bddl is one activity, any other
// folder contributes each of its subfolders that holds one. Sorted by name; when two folders
// hold the same activity the first one wins. Throws InvalidArgument for a folder that does not
// exist.
std::vector<BddlFile> find_bddl_files(const std::vector<std::filesystem::path>& folders);

// The shared BEHAVIOR-100 activity folder and taxonomy this build was configured with
// (LITHE_SHARED_DIR/bddl/activities and .../hierarchy_owned.json).
std::filesystem::path default_activities_folder();
std::filesystem::path default_taxonomy_file();

// The paper's seven activities, in its order ("putting away cleaned dishes" is BEHAVIOR's
// putting_dishes_away_after_cleaning).
inline const std::vector<std::string>& paper_activities() {
  static const std::vector<std::string> names = {"storing_food",
                                                 "cleaning_kitchen_cupboard",
                                                 "putting_away_Halloween_decorations",
                                                 "collect_misplaced_items",
                                                 "putting_dishes_away_after_cleaning",
                                                 "locking_every_window",
                                                 "cleaning_microwave_oven"};
  return names;
}

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_CATALOG_H_
