#include "activity_source.h"

#include <iostream>

#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/suggest.h"
#include "lithe/study/activities.h"
#include "lithe/world/categories.h"

namespace lithe::runner {

namespace {

// The plugin that reads --bddl folders.
constexpr const char* kBddlPlugin = "bddl";

struct Candidate {
  std::string where;  // for the note
  std::string how;    // how to choose it
  study::ActivityChoice choice;
};

}  // namespace

void ActivitySource::add_to(CLI::App* cmd) {
  cmd->add_option("--bddl", bddl,
                  "read BDDL activities from this folder (of <activity>/problem0.bddl folders) "
                  "before the activity plugins; repeatable")
      ->type_name("DIR");
  cmd->add_option("--activity-plugin", plugin,
                  "take the activity from this activity plugin (when several serve the name)")
      ->type_name("PLUGIN");
}

study::ActivityChoice ActivitySource::choose(Context& ctx, const std::string& name) const {
  const auto& registry = ctx.registry();
  const study::ActivityCatalog catalog(registry);
  if (!plugin.empty()) return catalog.find(name, plugin);
  std::vector<Candidate> found;
  for (const auto& folder : bddl) {
    for (const auto& f : activity::find_bddl_files({folder})) {
      if (f.activity != name) continue;
      study::ActivityChoice c;
      c.label = name;
      c.plugin.name = kBddlPlugin;
      c.plugin.params.set("folders", std::vector<std::string>{folder});
      c.plugin.params.set("activity", name);
      found.push_back(
          {f.file.string() + " (--bddl " + folder + ")", "list that folder first in --bddl", c});
    }
  }
  const std::vector<std::string> plugins = catalog.serving(name);
  if (found.empty() && plugins.size() != 1) {
    try {
      return catalog.find(name);  // throws: none or several plugins serve it
    } catch (const InvalidArgument& e) {
      if (bddl.empty()) throw;
      throw InvalidArgument("no folder of --bddl " + join(bddl) + " holds '" + name +
                            "/problem0.bddl', and " + e.what());
    }
  }
  for (const auto& p : plugins)
    found.push_back({"plugin '" + p + "'" + (p == kBddlPlugin ? " (its default folders)" : ""),
                     "--activity-plugin " + p, catalog.find(name, p)});
  if (found.size() > 1) {
    std::cerr << "note: activity '" << name << "' is served by " << found.size()
              << " sources; using " << found[0].where << ". The others:";
    for (size_t i = 1; i < found.size(); ++i)
      std::cerr << "\n  " << found[i].where << ": " << found[i].how;
    std::cerr << "\n";
  }
  return found[0].choice;
}

ActivityData ActivitySource::load(Context& ctx, const std::string& name) const {
  return study::load_activity(ctx.registry(), choose(ctx, name));
}

ActivityDiagnosis diagnose(const ActivityData& completed, const std::string& categories_file,
                           const activity::Taxonomy* taxonomy) {
  ActivityDiagnosis d;
  try {
    const auto table = world::CategoryTable::for_activity(completed, categories_file);
    d.errors = world::missing_categories(completed, table);
    d.notes = table.overrides();
  } catch (const Error& e) {
    d.errors.emplace_back(e.what());
  }
  if (taxonomy)
    for (auto& note : activity::categories_without_abilities(completed, *taxonomy))
      d.notes.push_back(std::move(note));
  return d;
}

bool print_diagnosis(const ActivityDiagnosis& d) {
  for (const auto& n : d.notes) std::cerr << "note: " << n << "\n";
  for (const auto& e : d.errors) std::cerr << "error: " << e << "\n";
  return d.errors.empty();
}

}  // namespace lithe::runner
