// Where BDDL activities live: folders of activity folders, <folder>/<activity>/problem0.bddl,
// as in bddl's activity_definitions (BEHAVIOR-100 has exactly one definition, problem0, per
// activity). Also where the BEHAVIOR-100 data shipped with lithe is found at run time.
#ifndef LITHE_ACTIVITY_CATALOG_H_
#define LITHE_ACTIVITY_CATALOG_H_

#include <filesystem>
#include <string>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

inline constexpr const char* kProblemFileName = "problem0.bddl";
// Beside it, optionally: the categories the activity introduces, in the category table's
// format (docs/world.md); the bddl plugin serves them as ActivityData::introduced_categories.
inline constexpr const char* kCategoriesFileName = "categories.yaml";

struct BddlFile {
  std::string activity;        // the folder's name, capitals kept
  std::filesystem::path file;  // .../<activity>/problem0.bddl
};

// The activities under `folders`: a folder holding problem0.bddl is one activity, any other
// folder contributes each of its subfolders that holds one. Sorted by name; when two folders
// hold the same activity the first one wins. Throws InvalidArgument for a folder that does not
// exist.
std::vector<BddlFile> find_bddl_files(const std::vector<std::filesystem::path>& folders);

// The environment variable that overrides where lithe's data folder is.
inline constexpr const char* kDataDirVariable = "LITHE_DATA_DIR";

// lithe's data folder (installed as <prefix>/share/lithe, holding behavior100/): $LITHE_DATA_DIR
// when set, else found relative to the binary this code is linked into, the runner in
// <prefix>/bin or a plugin in <prefix>/lib/lithe/plugins (a build tree has the same layout).
// Nothing of the build machine is compiled in, so an installation can be moved. Throws
// InvalidArgument naming every place looked in and the variable when no usable folder is found.
std::filesystem::path data_folder();

// The BEHAVIOR-100 definitions shipped with lithe: data_folder()/behavior100/activities and
// its hierarchy_owned.json.
std::filesystem::path default_activities_folder();
std::filesystem::path default_taxonomy_file();

// A `taxonomy` setting as commands and plugins take it: "" is the shipped hierarchy_owned.json,
// "none" is no taxonomy (returns ""), anything else a file.
inline constexpr const char* kNoTaxonomy = "none";
std::filesystem::path taxonomy_setting(const std::string& value);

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
