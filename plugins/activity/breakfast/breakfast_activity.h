// breakfast: "setting the breakfast table", an activity written in C++ against the SDK, not in
// BDDL: the worked example of how a third party ships an activity.
//
// The plates and mugs start inside a closed kitchen cabinet; the coffee maker on the counter is
// off. The goal: every plate and every mug on the dining table, the coffee maker on, the
// cabinet closed again. Solvable with the paper's primitives: OPEN the cabinet, GRASP and
// PLACE_ON_TOP each plate and mug, TOGGLE_ON the coffee maker, CLOSE the cabinet.
//
// How it is built (breakfast_activity.cpp):
//  - objects are BDDL-style instances "<synset>_<k>" of taxonomy synsets (plate.n.04,
//    mug.n.04, ...), so the host resolves their abilities and readable names;
//  - the initial literals and the goal formula use the SDK types directly (Literal,
//    Formula::atom / make / negate / quantifier); quantifiers bind variable ids listed in
//    ActivityData::variables and range over the objects of exactly one category;
//  - ground goal options, display names, abilities and the three texts are left empty: the
//    host completes every activity with lithe's upstream-exact semantics before a simulator
//    sees it.
// The plugin links only the SDK (lithe::sdk); out of tree, build it with
// find_package(lithe) and lithe_add_plugin_library(<target> <sources>).
//
// Parameters: declared once in the .cpp, as a ParamTable (`lithe plugins`).
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_ACTIVITY_BREAKFAST_BREAKFAST_ACTIVITY_H_
#define LITHE_PLUGINS_ACTIVITY_BREAKFAST_BREAKFAST_ACTIVITY_H_

#include "lithe/sdk/activity.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

class BreakfastActivity : public Activity {
 public:
  static PluginInfo info();
  explicit BreakfastActivity(const Params& params);
  const ActivityData& data() const override { return data_; }

 private:
  ActivityData data_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ACTIVITY_BREAKFAST_BREAKFAST_ACTIVITY_H_
