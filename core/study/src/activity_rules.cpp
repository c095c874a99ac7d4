#include "activity_rules.h"

#include <algorithm>
#include <optional>

#include "lithe/activity/taxonomy.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/suggest.h"
#include "lithe/study/activities.h"
#include "lithe/world/categories.h"
#include "lithe/world/world.h"

namespace lithe::study::detail {

namespace {

const char* const kRuleHint = "a list of activities, all, or {select: all, exclude: [NAME, ...]}";

[[noreturn]] void fail(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                       const std::string& msg) {
  throw host::SpecError(host::location(doc, n), key, msg);
}

std::string read_name(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  return std::get<std::string>(host::value_from_yaml(doc, n, key, param_string(key, "", "")));
}

bool is_all(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!" && n.Scalar() == "all"; }

// The candidates of a rule's `select` (all by default) and the names it excludes, recorded in
// s.left_out under `key`.
std::vector<std::string> select_and_exclude(const host::YamlDoc& doc, const YAML::Node& n,
                                            const std::string& key,
                                            const std::vector<std::string>& valid, Spec& s) {
  if (is_all(n)) return valid;
  std::vector<std::string> chosen = valid;
  if (n["select"] && !is_all(n["select"]))
    chosen = read_labels(doc, n["select"], key + ".select", valid);
  if (!n["exclude"]) return chosen;
  for (const std::string& name : read_labels(doc, n["exclude"], key + ".exclude", valid)) {
    auto it = std::find(chosen.begin(), chosen.end(), name);
    if (it == chosen.end()) continue;  // not selected anyway
    chosen.erase(it);
    s.left_out.push_back({name, key, "excluded by " + key + ".exclude"});
  }
  return chosen;
}

// The rule's mapping: known keys only (learned_below where `learned` allows it).
void check_rule_keys(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                     bool learned) {
  std::vector<std::string> valid = kRuleKeys;
  if (!learned) valid.pop_back();
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), k) == valid.end())
      fail(doc, kv.first, key + "." + k,
           "unknown key" + did_you_mean_clause(k, valid) + " Valid keys: " + join(valid));
  }
  if (n["select"] && !is_all(n["select"]) && !n["select"].IsSequence())
    fail(doc, n["select"], key + ".select",
         "expected all or a list of activities, got '" +
             (n["select"].IsScalar() ? n["select"].Scalar() : std::string("a mapping")) + "'");
}

// The household world settings of the spec's simulator (the defaults for a similarity study,
// which has none): the category table and settings an activity's support is judged by.
world::Config world_config(const Spec& s, const host::Registry& reg) {
  const auto& specs = world::Config::table().specs();
  Params shared;
  if (!s.simulator.name.empty()) {
    const auto& lib = reg.get(Kind::Simulator, s.simulator.name);
    const Params full = Params::checked(lib.params(), s.simulator.params, lib.label());
    for (const auto& spec : specs)
      if (full.has(spec.name)) shared.set(spec.name, full.at(spec.name));
  }
  return world::Config::table().read(Params::with_defaults(specs, shared));
}

// Why the world cannot run `name` ("" when it can): served twice, refused by its plugin,
// unsupported or proven unsolvable in the world model.
std::string why_not_runnable(const std::string& name, const ActivityCatalog& catalog,
                             const host::Registry& reg, const activity::Taxonomy* taxonomy,
                             const world::Config& config) {
  const std::vector<std::string> plugins = catalog.serving(name);
  if (plugins.size() > 1)
    return "served by several activity plugins (" + join(plugins) +
           "): list it as {name: PLUGIN, activity: " + name + "}";
  try {
    const ActivityData a = load_activity(reg, catalog.find(name), taxonomy);
    return world::support_problem(a, world::CategoryTable::for_activity(a, config.categories),
                                  config);
  } catch (const std::exception& e) {
    return std::string("cannot be loaded: ") + e.what();
  }
}

}  // namespace

bool is_activity_rule(const YAML::Node& n) { return is_all(n) || n.IsMap(); }

void read_activity_rule(const host::YamlDoc& doc, const YAML::Node& n, const host::Registry& reg,
                        Spec& s) {
  if (n.IsMap()) check_rule_keys(doc, n, "activities", false);
  const ActivityCatalog catalog(reg);
  std::optional<activity::Taxonomy> taxonomy;
  if (!s.taxonomy.empty()) taxonomy = activity::Taxonomy::load(s.taxonomy);
  const world::Config config = world_config(s, reg);
  const bool everything = is_all(n) || !n["select"] || is_all(n["select"]);
  for (const std::string& name : select_and_exclude(doc, n, "activities", catalog.names(), s)) {
    // Named in select: the user asked for it, so it is not judged (a run that fails says why).
    const std::string why =
        everything ? why_not_runnable(name, catalog, reg, taxonomy ? &*taxonomy : nullptr, config)
                   : "";
    if (!why.empty()) {
      s.left_out.push_back({name, "activities", why});
      continue;
    }
    ActivityChoice a = catalog.find(name);
    a.plugin.where = host::location(doc, n);
    s.activities.push_back(std::move(a));
  }
  if (s.activities.empty())
    fail(doc, n, "activities",
         "the rule selects no activity (" + std::to_string(s.left_out.size()) +
             " left out: lithe activities says why)");
}

std::vector<std::string> read_labels(const host::YamlDoc& doc, const YAML::Node& n,
                                     const std::string& key,
                                     const std::vector<std::string>& valid) {
  if (!n.IsSequence() || n.size() == 0)
    fail(doc, n, key, "expected a non-empty list of activities, e.g. [" + valid.front() + "]");
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const std::string name = read_name(doc, n[i], k);
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
      fail(doc, n[i], k,
           "'" + name + "' is not one of the study's activities" +
               did_you_mean_clause(name, valid) + " Valid: " + join(valid));
    if (std::find(out.begin(), out.end(), name) != out.end())
      fail(doc, n[i], k, "'" + name + "' is listed twice");
    out.push_back(name);
  }
  return out;
}

std::vector<std::string> read_activity_set(const host::YamlDoc& doc, const YAML::Node& n,
                                           const std::string& key,
                                           const std::vector<std::string>& labels,
                                           std::optional<double>* learned_below, Spec& s) {
  if (n.IsSequence()) return read_labels(doc, n, key, labels);
  if (!is_activity_rule(n))
    fail(doc, n, key,
         std::string("expected ") + kRuleHint + (learned_below ? " (or {learned_below: R})" : "") +
             ", got '" + (n.IsScalar() ? n.Scalar() : std::string("something else")) + "'" +
             (n.IsScalar() ? did_you_mean_clause(n.Scalar(), {"all"}) : std::string()));
  if (n.IsMap()) check_rule_keys(doc, n, key, learned_below != nullptr);
  std::vector<std::string> chosen = select_and_exclude(doc, n, key, labels, s);
  if (chosen.empty()) fail(doc, n, key, "the rule selects no activity");
  if (learned_below && n.IsMap() && n["learned_below"])
    *learned_below = std::get<double>(host::value_from_yaml(
        doc, n["learned_below"], key + ".learned_below", param_float("learned_below", 0, "")));
  return chosen;
}

}  // namespace lithe::study::detail
