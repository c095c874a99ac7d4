#include "bddl_activity.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/sdk/error.h"
#include "lithe/world/categories.h"

namespace lithe::plugins {

namespace act = lithe::activity;

namespace {

// No folders: the BEHAVIOR-100 activities shipped with lithe, found at run time.
std::vector<std::filesystem::path> folders_of(const std::vector<std::string>& given) {
  if (given.empty()) return {act::default_activities_folder()};
  return {given.begin(), given.end()};
}

// Taxonomies are large and immutable: one per file for the life of the library.
std::shared_ptr<const act::Taxonomy> taxonomy(const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const act::Taxonomy>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[file];
  if (!slot) slot = std::make_shared<const act::Taxonomy>(act::Taxonomy::load(file));
  return slot;
}

}  // namespace

PluginInfo BddlActivity::info() {
  return {"bddl", "BDDL activities (BEHAVIOR-100)", "1.1.0",
          "Serves every <activity>/problem0.bddl in its folders, with upstream bddl's semantics.",
          table().specs()};
}

const ParamTable<BddlActivity::Config>& BddlActivity::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_string("activity", "storing_food",
                       "the activity to serve: its folder name, capitals kept"),
          &Config::activity);
    t.add(param_string_list("folders", {},
                            "folders of activity folders, searched in order; none: the "
                            "BEHAVIOR-100 activities shipped with lithe"),
          &Config::folders);
    t.add(param_string("taxonomy", "",
                       "object taxonomy JSON for abilities; \"\": the one shipped with lithe "
                       "(hierarchy_owned.json), \"none\": abilities left empty"),
          &Config::taxonomy);
    t.add(param_int("option_cap", static_cast<int64_t>(act::GroundingLimits{}.max_options),
                    "most ground goal options any part of a goal may have (upstream has no "
                    "cap; past it the activity is refused)",
                    1, 1e9),
          &Config::option_cap);
    return t;
  }();
  return declared;
}

std::vector<std::string> BddlActivity::list(const Params& params) {
  std::vector<std::string> names;
  for (const auto& f : act::find_bddl_files(folders_of(table().read(params).folders)))
    names.push_back(f.activity);
  return names;
}

BddlActivity::BddlActivity(const Params& params) {
  const Config cfg = table().read(params);
  const std::string& name = cfg.activity;
  const auto files = act::find_bddl_files(folders_of(cfg.folders));
  const act::BddlFile* file = nullptr;
  for (const auto& f : files)
    if (f.activity == name) file = &f;
  if (!file) {
    std::string known;
    for (const auto& f : files) known += (known.empty() ? "" : ", ") + f.activity;
    throw InvalidArgument("no activity '" + name + "' in the BDDL folders; they hold: " + known);
  }
  data_ = act::load_problem(file->file, file->activity);
  // BDDL has no place for sizes and masses; a categories.yaml beside the problem brings them.
  const auto categories = file->file.parent_path() / act::kCategoriesFileName;
  if (std::filesystem::exists(categories))
    data_.introduced_categories = world::CategoryTable::load(categories).entries();
  const auto taxonomy_file = act::taxonomy_setting(cfg.taxonomy);
  const auto tax = taxonomy_file.empty() ? nullptr : taxonomy(taxonomy_file.string());
  act::CompleteOptions options;
  options.limits.max_options = cfg.option_cap;
  act::complete_activity(data_, tax.get(), options);
}

}  // namespace lithe::plugins

LITHE_ACTIVITY_PLUGIN(lithe::plugins::BddlActivity)
