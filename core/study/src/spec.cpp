#include "lithe/study/spec.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "lithe/host/spec_error.h"
#include "lithe/study/run.h"

namespace lithe::study {

using host::SpecError;

const std::vector<std::string>& study_kinds() {
  static const std::vector<std::string> kinds = {"scratch"};
  return kinds;
}

namespace {

const std::vector<std::string> kTopKeys = {"lithe",    "name",       "seed",      "study",
                                           "activity", "activities", "simulator", "encoder",
                                           "learner",  "train",      "taxonomy"};
const std::vector<std::string> kTrainKeys = {"episodes", "steps", "runs"};

[[noreturn]] void fail(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                       const std::string& msg) {
  throw SpecError(host::location(doc, n), key, msg);
}

void check_keys(const host::YamlDoc& doc, const YAML::Node& map, const std::string& path,
                const std::vector<std::string>& valid) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string msg = "unknown key";
    msg += host::did_you_mean_clause(key, valid);
    fail(doc, kv.first, path.empty() ? key : path + "." + key,
         msg + " Valid keys: " + host::join(valid));
  }
}

int64_t read_int(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                 int64_t min) {
  ParamSpec spec = param_int(key, 0, "", static_cast<double>(min));
  return std::get<int64_t>(host::value_from_yaml(doc, n, key, spec));
}

std::string read_string(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                        const std::vector<std::string>& choices = {}) {
  ParamSpec spec = param_string(key, "", "", choices);
  return std::get<std::string>(host::value_from_yaml(doc, n, key, spec));
}

// Parameters that name files or folders: a relative value is relative to the spec's folder.
const std::vector<std::string>& path_params() {
  static const std::vector<std::string> names{"categories", "folders", "taxonomy"};
  return names;
}

// `path` against the spec's folder, and a SpecError at `n` when nothing is there.
std::string resolved_path(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                          const std::string& path) {
  if (path.empty()) return path;
  std::filesystem::path p(path);
  if (p.is_relative() && !doc.file.empty())
    p = (std::filesystem::path(doc.file).parent_path() / p).lexically_normal();
  if (!std::filesystem::exists(p))
    fail(doc, n, key,
         "no such file or folder '" + p.string() + "'" +
             (p.string() != path ? " ('" + path + "' relative to the spec's folder)" : ""));
  return p.string();
}

void resolve_path_params(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         Params& params) {
  for (const std::string& name : path_params()) {
    if (!params.has(name) || !n[name]) continue;
    const std::string where = key + "." + name;
    if (const auto* one = std::get_if<std::string>(&params.at(name))) {
      params.set(name, resolved_path(doc, n[name], where, *one));
    } else if (const auto* many = std::get_if<std::vector<std::string>>(&params.at(name))) {
      std::vector<std::string> out;
      for (size_t i = 0; i < many->size(); ++i)
        out.push_back(
            resolved_path(doc, n[name].IsSequence() ? n[name][i] : n[name], where, (*many)[i]));
      params.set(name, out);
    }
  }
}

// `{name: X, ...}` for a plugin of `kind`; parameters checked against X's specification.
PluginChoice read_plugin(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         Kind kind, const host::Registry& reg) {
  PluginChoice c;
  c.where = host::location(doc, n);
  if (!n.IsMap())
    fail(doc, n, key,
         "expected a mapping like {name: " +
             (reg.names(kind).empty() ? std::string("...") : reg.names(kind)[0]) + "}, got " +
             (n.IsScalar() ? "'" + n.Scalar() + "'" : "something else"));
  if (!n["name"])
    fail(doc, n, key,
         "missing 'name': which " + std::string(kind_name(kind)) +
             "? Available: " + host::join(reg.names(kind)));
  c.name = read_string(doc, n["name"], key + ".name");
  host::check_name_length(host::location(doc, n["name"]), key + ".name", c.name);
  try {
    const auto& lib = reg.get(kind, c.name);
    c.params = host::params_from_yaml(doc, n, key, lib.params(), lib.label());
    resolve_path_params(doc, n, key, c.params);
  } catch (const host::UnknownPlugin& e) {
    fail(doc, n["name"], key + ".name", e.what());
  }
  return c;
}

// `catalog` is made on the first bare name and then reused for the others.
ActivityChoice read_activity(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                             const host::Registry& reg, std::optional<ActivityCatalog>& catalog) {
  ActivityChoice a;
  if (n.IsMap()) {
    a.plugin = read_plugin(doc, n, key, Kind::Activity, reg);
    std::vector<std::string> names;
    try {
      names = reg.list_activities(a.plugin.name, a.plugin.params);
    } catch (const PluginError& e) {
      // The plugin refused its input (a missing or malformed BDDL folder): a spec error.
      if (e.code() != LITHE_ERROR_INVALID_ARGUMENT) throw;
      fail(doc, n, key, e.what());
    }
    if (a.plugin.params.has("activity")) {
      a.label = a.plugin.params.get_string("activity");
      if (std::find(names.begin(), names.end(), a.label) == names.end()) {
        std::string msg =
            "activity plugin '" + a.plugin.name + "' does not serve '" + a.label + "'";
        msg += host::did_you_mean_clause(a.label, names);
        fail(doc, n["activity"], key + ".activity", msg);
      }
    } else if (names.size() == 1) {
      a.label = names[0];
    } else {
      fail(doc, n, key,
           "activity plugin '" + a.plugin.name + "' serves " + std::to_string(names.size()) +
               " activities; pick one with activity: NAME");
    }
    return a;
  }
  const std::string name = read_string(doc, n, key);
  host::check_name_length(host::location(doc, n), key, name);
  if (!catalog) catalog.emplace(reg);
  try {
    a = catalog->find(name);
  } catch (const InvalidArgument& e) {
    fail(doc, n, key, e.what());
  }
  a.plugin.where = host::location(doc, n);
  return a;
}

}  // namespace

namespace {
bool is_key_name(const std::string& s) {
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (s.empty() || !letter(s[0])) return false;
  return std::all_of(s.begin(), s.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}
}  // namespace

void apply_overrides(host::YamlDoc& doc, const std::vector<std::string>& sets) {
  for (const auto& set : sets) {
    const std::string argument = "--set " + (set.size() > 120 ? set.substr(0, 120) + "..." : set);
    const host::SourceLocation where{argument, 0, 0};
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SpecError(where, "", "expected KEY.PATH=VALUE, e.g. --set train.episodes=10");
    const std::string path = set.substr(0, eq);
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= path.size()) {
      size_t dot = path.find('.', start);
      if (dot == std::string::npos) dot = path.size();
      parts.push_back(path.substr(start, dot - start));
      start = dot + 1;
    }
    for (const auto& p : parts) {
      host::check_name_length(where, path, p);
      if (!is_key_name(p)) throw SpecError(where, path, "'" + p + "' is not a key name");
    }
    YAML::Node value = host::parse_override_value(set.substr(eq + 1), argument);
    if (!doc.root.IsDefined() || doc.root.IsNull()) doc.root = YAML::Node(YAML::NodeType::Map);
    // Found by tests/fuzz/spec_reader_fuzz: yaml-cpp throws a bare BadSubscript otherwise.
    if (!doc.root.IsMap())
      fail(
          doc, doc.root, "",
          "a spec is a YAML mapping (see docs/specs.md); " + argument + " cannot be applied to it");
    // yaml-cpp nodes are handles: walk down, creating maps as needed, then assign.
    std::vector<YAML::Node> chain{doc.root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (!next.IsDefined() || next.IsNull()) {
        chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = chain.back()[parts[i]];
        host::record_override(doc, chain.back(), parts[i], next, argument);
      }
      if (!next.IsMap())
        throw SpecError(where, path, "'" + parts[i] + "' is not a mapping in the spec");
      chain.push_back(next);
    }
    chain.back()[parts.back()] = value;
    host::record_override(doc, chain.back(), parts.back(), value, argument);
  }
}

Spec load_spec(const host::YamlDoc& doc, const host::Registry& reg) {
  const YAML::Node& root = doc.root;
  if (!root.IsMap()) fail(doc, root, "", "a spec is a YAML mapping (see docs/specs.md)");
  check_keys(doc, root, "", kTopKeys);
  Spec s;
  s.file = doc.file;
  if (!root["lithe"])
    fail(doc, root, "lithe", "missing the spec version: add 'lithe: 1' at the top");
  const int64_t version = read_int(doc, root["lithe"], "lithe", 1);
  if (version != kSpecVersion)
    fail(doc, root["lithe"], "lithe",
         "spec version " + std::to_string(version) +
             " is not supported; this lithe reads version " + std::to_string(kSpecVersion));
  if (!root["name"]) fail(doc, root, "name", "missing 'name' (it names the output folder)");
  s.name = read_string(doc, root["name"], "name");
  host::check_name_length(host::location(doc, root["name"]), "name", s.name);
  // One folder name below results/: no separators, and not "." or "..".
  const bool name_chars = std::all_of(s.name.begin(), s.name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (s.name.empty() || !name_chars)
    fail(doc, root["name"], "name", "use letters, digits, '_', '-' and '.' only");
  if (s.name == "." || s.name == "..")
    fail(doc, root["name"], "name",
         "'" + s.name + "' is not a folder name of its own; name the study");
  if (root["seed"]) s.seed = static_cast<uint64_t>(read_int(doc, root["seed"], "seed", 0));
  if (root["study"]) s.study = read_string(doc, root["study"], "study", study_kinds());

  if (root["activity"] && root["activities"])
    fail(doc, root["activity"], "activity", "give either 'activity' or 'activities', not both");
  std::optional<ActivityCatalog> catalog;
  if (root["activity"]) {
    s.activities.push_back(read_activity(doc, root["activity"], "activity", reg, catalog));
  } else if (root["activities"]) {
    const YAML::Node& list = root["activities"];
    if (!list.IsSequence() || list.size() == 0)
      fail(doc, list, "activities",
           "expected a non-empty list, e.g. [storing_food, locking_every_window]");
    std::set<std::string> seen;
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string key = "activities[" + std::to_string(i) + "]";
      ActivityChoice a = read_activity(doc, list[i], key, reg, catalog);
      if (!seen.insert(a.label).second)
        fail(doc, list[i], key, "'" + a.label + "' is listed twice");
      s.activities.push_back(std::move(a));
    }
  } else {
    fail(doc, root, "activities", "missing: which activities? e.g. activities: [storing_food]");
  }

  if (root["simulator"]) {
    s.simulator = read_plugin(doc, root["simulator"], "simulator", Kind::Simulator, reg);
  } else {
    s.simulator.name = kDefaultSimulator;
    if (!reg.find(Kind::Simulator, s.simulator.name))
      fail(doc, root, "simulator",
           std::string("no simulator given and the default '") + kDefaultSimulator +
               "' is not available; available simulators: " +
               host::join(reg.names(Kind::Simulator)));
  }
  if (!root["encoder"])
    fail(doc, root, "encoder",
         "missing; available encoders: " + host::join(reg.names(Kind::Encoder)));
  s.encoder = read_plugin(doc, root["encoder"], "encoder", Kind::Encoder, reg);
  if (!root["learner"])
    fail(doc, root, "learner",
         "missing; available learners: " + host::join(reg.names(Kind::Learner)));
  s.learner = read_plugin(doc, root["learner"], "learner", Kind::Learner, reg);

  if (root["taxonomy"]) {
    s.taxonomy = resolved_path(doc, root["taxonomy"], "taxonomy",
                               read_string(doc, root["taxonomy"], "taxonomy"));
    if (!std::filesystem::is_regular_file(s.taxonomy))
      fail(doc, root["taxonomy"], "taxonomy",
           "no such file '" + s.taxonomy + "' (a bddl hierarchy JSON such as hierarchy_all.json)");
  }
  if (!root["train"])
    fail(doc, root, "train", "missing the budget, e.g. train: {episodes: 64, runs: 3}");
  const YAML::Node& t = root["train"];
  if (!t.IsMap()) fail(doc, t, "train", "expected a mapping like {episodes: 64, runs: 3}");
  check_keys(doc, t, "train", kTrainKeys);
  if (t["episodes"])
    s.train.episodes = static_cast<uint64_t>(read_int(doc, t["episodes"], "train.episodes", 1));
  if (t["steps"])
    s.train.steps = static_cast<uint64_t>(read_int(doc, t["steps"], "train.steps", 1));
  if (t["runs"]) s.train.runs = static_cast<uint64_t>(read_int(doc, t["runs"], "train.runs", 1));
  if (s.train.episodes == 0 && s.train.steps == 0)
    fail(doc, t, "train", "give a budget: episodes, steps, or both");
  // Run k gets seed + k: the last run's seed must still be an int64, for validate as for run.
  const uint64_t last = s.train.runs - 1;
  auto check_seed = [&](const YAML::Node& n, const std::string& key, int64_t seed) {
    if (seed >= 0 && static_cast<uint64_t>(seed) > static_cast<uint64_t>(INT64_MAX) - last)
      fail(doc, n, key,
           "run k uses seed + k, and with " + std::to_string(s.train.runs) +
               " runs the last seed would exceed " + std::to_string(INT64_MAX) +
               "; use a seed of at most " +
               std::to_string(static_cast<uint64_t>(INT64_MAX) - last));
  };
  if (root["seed"]) check_seed(root["seed"], "seed", static_cast<int64_t>(s.seed));
  if (s.learner.params.has("seed"))
    check_seed(root["learner"]["seed"], "learner.seed", s.learner.params.get_int("seed"));
  return s;
}

namespace {
YAML::Node value_yaml(const ParamValue& v) {
  return std::visit([](const auto& x) { return YAML::Node(x); }, v);
}

YAML::Node plugin_yaml(const PluginChoice& c, Kind kind, const host::Registry& reg) {
  const auto& lib = reg.get(kind, c.name);
  YAML::Node n;
  n["name"] = c.name;
  n["version"] = lib.version();
  YAML::Node params(YAML::NodeType::Map);
  Params full = host::complete_params(lib.params(), c.params, lib.label());
  for (const auto& [k, v] : full.values()) params[k] = value_yaml(v);
  n["params"] = params;
  return n;
}
}  // namespace

YAML::Node resolved_spec(const Spec& s, const host::Registry& reg) {
  YAML::Node n;
  n["lithe"] = kSpecVersion;
  n["lithe_version"] = LITHE_VERSION;  // project(VERSION) in CMakeLists.txt
  n["sdk_abi_version"] = LITHE_SDK_ABI_VERSION;
  n["name"] = s.name;
  n["seed"] = s.seed;
  n["study"] = s.study;
  for (const auto& a : s.activities) {
    YAML::Node an = plugin_yaml(a.plugin, Kind::Activity, reg);
    an["activity"] = a.label;
    n["activities"].push_back(an);
  }
  n["simulator"] = plugin_yaml(s.simulator, Kind::Simulator, reg);
  n["encoder"] = plugin_yaml(s.encoder, Kind::Encoder, reg);
  n["learner"] = plugin_yaml(s.learner, Kind::Learner, reg);
  n["train"]["episodes"] = s.train.episodes;
  n["train"]["steps"] = s.train.steps;
  n["train"]["runs"] = s.train.runs;
  if (!s.taxonomy.empty()) n["taxonomy"] = s.taxonomy;
  return n;
}

}  // namespace lithe::study
