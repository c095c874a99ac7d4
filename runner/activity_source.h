// How the commands that take an activity by name find it: in --bddl folders, or from the
// activity plugins (study::ActivityCatalog). A name served by several sources is never picked
// silently: the one used is reported with how to choose another.
#ifndef LITHE_RUNNER_ACTIVITY_SOURCE_H_
#define LITHE_RUNNER_ACTIVITY_SOURCE_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/sdk/activity.h"
#include "lithe/study/spec.h"

namespace lithe::runner {

struct ActivitySource {
  std::vector<std::string> bddl;  // --bddl folders, searched first, in order
  std::string plugin;             // --activity-plugin: take it from this plugin instead

  void add_to(CLI::App* cmd);
  // The plugin and parameters that serve `name`, with a note on stderr when other sources
  // serve it too; InvalidArgument when none does, or when several plugins do and no
  // --activity-plugin says which.
  study::ActivityChoice choose(Context& ctx, const std::string& name) const;
  // What `choose` names, completed as simulators receive it (study::load_activity).
  ActivityData load(Context& ctx, const std::string& name) const;
};

// What stops an activity from running in a simulator whose `categories` parameter is
// `categories_file` (errors), and what the author should know (notes): categories missing
// from the merged table, entries overridden, categories the taxonomy gives no abilities.
struct ActivityDiagnosis {
  std::vector<std::string> errors, notes;
};
ActivityDiagnosis diagnose(const ActivityData& completed, const std::string& categories_file,
                           const activity::Taxonomy* taxonomy);
// Prints notes and errors on stderr; true if there is no error.
bool print_diagnosis(const ActivityDiagnosis& diagnosis);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_ACTIVITY_SOURCE_H_
