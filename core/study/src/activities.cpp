#include "lithe/study/activities.h"

#include <algorithm>

#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/suggest.h"

namespace lithe::study {

ActivityCatalog::ActivityCatalog(const host::Registry& registry) : registry_(registry) {
  for (const auto& lib : registry.plugins(Kind::Activity))
    for (const auto& served : registry.list_activities(lib->short_name(), {}))
      served_.emplace_back(served, lib->short_name());
}

std::vector<std::string> ActivityCatalog::serving(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [activity, plugin] : served_)
    if (activity == name) out.push_back(plugin);
  return out;
}

std::vector<std::string> ActivityCatalog::names() const {
  std::vector<std::string> out;
  for (const auto& served : served_)
    if (std::find(out.begin(), out.end(), served.first) == out.end()) out.push_back(served.first);
  return out;
}

ActivityChoice ActivityCatalog::find(const std::string& name) const {
  const std::vector<std::string> plugins = serving(name);
  if (plugins.empty()) {
    std::vector<std::string> all;
    for (const auto& served : served_) all.push_back(served.first);
    std::string msg = "no activity plugin serves '" + name + "'";
    msg += did_you_mean_clause(name, all);
    throw InvalidArgument(msg + " (" + std::to_string(all.size()) +
                          " activities are available: lithe activities lists them)");
  }
  if (plugins.size() > 1)
    throw InvalidArgument("'" + name + "' is served by several activity plugins (" + join(plugins) +
                          "); write {name: PLUGIN, activity: " + name +
                          "} in a spec, or --activity-plugin PLUGIN on the command line");
  return find(name, plugins[0]);
}

ActivityChoice ActivityCatalog::find(const std::string& name, const std::string& plugin) const {
  const std::vector<std::string> plugins = serving(name);
  if (std::find(plugins.begin(), plugins.end(), plugin) == plugins.end())
    throw InvalidArgument("activity plugin '" + plugin + "' does not serve '" + name + "'" +
                          (plugins.empty() ? std::string() : "; " + join(plugins) + " does"));
  ActivityChoice c;
  c.label = name;
  c.plugin.name = plugin;
  // Plugins serving several activities pick one with their `activity` parameter.
  for (const auto& p : registry_.get(Kind::Activity, plugin).params())
    if (p.name == "activity") c.plugin.params.set("activity", name);
  return c;
}

ActivityData load_activity(const host::Registry& registry, const ActivityChoice& choice,
                           const activity::Taxonomy* taxonomy) {
  auto act = registry.make_activity(choice.plugin.name, choice.plugin.params);
  ActivityData data = act->data();
  // Plugins may leave abilities, options and texts to the host; the default taxonomy is read
  // once, and only when no other is given.
  if (taxonomy == nullptr) {
    static const activity::Taxonomy shared =
        activity::Taxonomy::load(activity::default_taxonomy_file());
    taxonomy = &shared;
  }
  activity::complete_activity(data, taxonomy);
  return data;
}

}  // namespace lithe::study
