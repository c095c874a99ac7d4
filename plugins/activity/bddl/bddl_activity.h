// bddl: every BDDL activity found in the configured folders, by name
// (`activity: {name: bddl, activity: storing_food}`). The default folder is the BEHAVIOR-100
// set shipped with lithe (found at run time, catalog.h); each activity is
// <folder>/<activity>/problem0.bddl. The plugin parses the definition with lithe_activity and
// completes it (display names, abilities from the taxonomy, ground goal options, texts) with
// upstream bddl 1.0.1's semantics, so what it serves equals bddl's own output (docs/bddl.md).
// A `categories.yaml` beside a problem0.bddl (the category table's format, docs/world.md) lists
// the categories that activity introduces.
//
// Parameters: declared once in the .cpp (`lithe plugins`, docs/plugins.md's table); of the
// folders, the first holding the activity wins.
//
// Version history: 1.0.0 first version; 1.1.0 a categories.yaml beside the problem brings the
// activity's categories, the default folder and taxonomy are the data shipped with lithe, found
// at run time, and "none" (no longer "") leaves abilities empty.
#ifndef LITHE_PLUGINS_ACTIVITY_BDDL_BDDL_ACTIVITY_H_
#define LITHE_PLUGINS_ACTIVITY_BDDL_BDDL_ACTIVITY_H_

#include <string>
#include <vector>

#include "lithe/sdk/activity.h"
#include "lithe/sdk/param_table.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

class BddlActivity : public Activity {
 public:
  static PluginInfo info();
  // The names of the activities in `folders`, sorted.
  static std::vector<std::string> list(const Params& params);
  explicit BddlActivity(const Params& params);
  const ActivityData& data() const override { return data_; }

 private:
  struct Config {
    std::string activity;
    std::vector<std::string> folders;  // none: the shipped BEHAVIOR-100 activities
    std::string taxonomy;
    size_t option_cap = 0;
  };
  static const ParamTable<Config>& table();

  ActivityData data_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ACTIVITY_BDDL_BDDL_ACTIVITY_H_
