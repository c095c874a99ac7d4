#include "lithe/study/spec.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "activity_rules.h"
#include "lithe/host/files.h"
#include "lithe/host/library.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/suggest.h"
#include "lithe/study/activities.h"
#include "lithe/study/analysis.h"

namespace lithe::study {

using detail::read_activity_set;
using host::SpecError;

const std::vector<std::string>& study_kinds() {
  static const std::vector<std::string> kinds = {name(StudyKind::scratch),
                                                 name(StudyKind::similarity),
                                                 name(StudyKind::transfer), name(StudyKind::paper)};
  return kinds;
}

namespace {

const std::vector<std::string> kTopKeys = {
    "lithe",    "name",     "seed",        "study",    "activity",     "activities", "simulator",
    "encoder",  "learner",  "train",       "taxonomy", "threads",      "max_runs",   "encoders",
    "transfer", "analysis", "plugin_path", "sweep",    "keep_policies"};
const std::vector<std::string> kTrainKeys = {"episodes", "steps", "runs", "references"};
const std::vector<std::string> kTransferKeys = {"sources", "targets", "episodes",
                                                "windows", "seeds",   "variants"};
const std::vector<std::string> kAnalysisKeys = {"resamples", "seed", "reward_floor",
                                                "head_episodes"};

// Which top-level blocks each study kind reads: required, and allowed besides.
struct KindKeys {
  std::vector<std::string> required, optional;
};
const KindKeys& kind_keys(StudyKind kind) {
  static const std::map<StudyKind, KindKeys> table{
      {StudyKind::scratch, {{"encoder", "learner", "train"}, {"simulator"}}},
      {StudyKind::similarity, {{"encoders"}, {}}},
      {StudyKind::transfer,
       {{"encoder", "learner", "train", "transfer"}, {"simulator", "encoders"}}},
      {StudyKind::paper, {{"encoder", "learner", "train", "transfer", "encoders"}, {"simulator"}}}};
  return table.at(kind);
}
// Blocks a study kind may not be given (it would ignore them silently otherwise).
const std::vector<std::string> kKindBlocks = {"simulator", "encoder",  "learner",
                                              "train",     "encoders", "transfer"};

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
    msg += did_you_mean_clause(key, valid);
    fail(doc, kv.first, path.empty() ? key : path + "." + key, msg + " Valid keys: " + join(valid));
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

// A name used as a folder and a CSV field: letters, digits, '_', '-', '.'; not "." or "..".
bool is_folder_name(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

// A value of an option set whose specification the host does not have (a learner's init_from
// options): read by its YAML form, as strictly as a typed parameter. A quoted scalar is a
// string; true/false a bool; an integer literal an int; another number a float; a sequence a
// list of the first element's type.
ParamValue untyped_value(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  auto attempt = [&](const ParamSpec& spec) -> std::optional<ParamValue> {
    try {
      return host::value_from_yaml(doc, n, key, spec);
    } catch (const SpecError&) {
      return std::nullopt;
    }
  };
  if (n.IsScalar() && n.Tag() == "!") return n.Scalar();
  if (n.IsSequence()) {
    for (const ParamSpec& spec : {param_int_list(key, {}, ""), param_float_list(key, {}, ""),
                                  param_string_list(key, {}, "")})
      if (auto v = attempt(spec)) return *v;
    fail(doc, n, key, "expected a list of numbers or of strings");
  }
  if (!n.IsScalar()) fail(doc, n, key, "expected a value (a number, true/false or a string)");
  for (const ParamSpec& spec :
       {param_bool(key, false, ""), param_int(key, 0, ""), param_float(key, 0, "")})
    if (auto v = attempt(spec)) return *v;
  return read_string(doc, n, key);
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

// Parameters that name files or folders: a relative value is relative to the spec's folder.
void resolve_path_params(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         const std::vector<ParamSpec>& specs, Params& params) {
  for (const ParamSpec& spec : specs) {
    const std::string& name = spec.name;
    if (!host::is_path_param(spec) || !params.has(name) || !n[name]) continue;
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
                         Kind kind, const host::Registry& reg,
                         const std::vector<std::string>& skip = {"name"}) {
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
             "? Available: " + join(reg.names(kind)));
  c.name = read_string(doc, n["name"], key + ".name");
  host::check_name_length(host::location(doc, n["name"]), key + ".name", c.name);
  try {
    const auto& lib = reg.get(kind, c.name);
    c.params = host::params_from_yaml(doc, n, key, lib.params(), lib.label(), skip);
    resolve_path_params(doc, n, key, lib.params(), c.params);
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
        msg += did_you_mean_clause(a.label, names);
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

std::vector<std::string> split_key_path(const std::string& path,
                                        const host::SourceLocation& where) {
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
  return parts;
}

void set_spec_key(host::YamlDoc& doc, const std::vector<std::string>& parts,
                  const YAML::Node& value, const std::string& argument, bool record_value) {
  const host::SourceLocation where{argument, 0, 0};
  std::string path = parts.front();
  for (size_t i = 1; i < parts.size(); ++i) path += "." + parts[i];
  if (!doc.root.IsDefined() || doc.root.IsNull()) doc.root = YAML::Node(YAML::NodeType::Map);
  // Found by tests/fuzz/spec_reader_fuzz: yaml-cpp throws a bare BadSubscript otherwise.
  if (!doc.root.IsMap())
    fail(doc, doc.root, "",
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
  if (record_value) host::record_override(doc, chain.back(), parts.back(), value, argument);
}

void apply_overrides(host::YamlDoc& doc, const std::vector<std::string>& sets) {
  for (const auto& set : sets) {
    const std::string argument = "--set " + (set.size() > 120 ? set.substr(0, 120) + "..." : set);
    const host::SourceLocation where{argument, 0, 0};
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SpecError(where, "", "expected KEY.PATH=VALUE, e.g. --set train.episodes=10");
    const std::vector<std::string> parts = split_key_path(set.substr(0, eq), where);
    set_spec_key(doc, parts, host::parse_override_value(set.substr(eq + 1), argument), argument,
                 true);
  }
}

namespace {

// A path below the temporary folder that does not exist: init_from options are checked by
// giving them to a fresh learner with this as the source (see check_variants).
std::string probe_path() {
  return (std::filesystem::temp_directory_path() / "lithe-init-from-probe.does-not-exist" /
          "policy")
      .string();
}

// Every variant's options go to a fresh learner's init_from with a source that does not
// exist. A learner checks its options before it reads the source (ppo does; docs/specs.md
// asks it of every learner), so an error that names the probe file means the options were
// accepted, and any other error is about the options: a spec error at the variant, before
// anything runs.
void check_variants(const Spec& s, const host::Registry& reg) {
  const std::string probe = probe_path();
  for (const auto& v : s.transfer.variants) {
    const std::string key = "transfer.variants." + v.name;
    auto learner = reg.make_learner(s.learner.name, s.learner.params);
    try {
      learner->init_from(probe, v.options);
    } catch (const Error& e) {
      const std::string msg = e.what();
      if (e.code() == LITHE_ERROR_UNSUPPORTED)
        throw SpecError(v.where, key,
                        "learner '" + s.learner.name + "' does not support transfer (" + msg +
                            "); a transfer study needs one that does, e.g. ppo");
      if (msg.find(probe) != std::string::npos) continue;  // options accepted
      const auto* plugin = dynamic_cast<const PluginError*>(&e);
      throw SpecError(v.where, key,
                      "learner '" + s.learner.name + "' refuses these init_from options: " +
                          (plugin ? plugin->plugin_message() : msg));
    }
  }
}

void read_transfer(const host::YamlDoc& doc, const YAML::Node& t, Spec& s) {
  if (!t.IsMap())
    fail(doc, t, "transfer",
         "expected a mapping like {sources: [locking_every_window], episodes: 160}");
  check_keys(doc, t, "transfer", kTransferKeys);
  std::vector<std::string> labels;
  for (const auto& a : s.activities) labels.push_back(a.label);
  TransferSpec& x = s.transfer;
  x.sources = t["sources"]
                  ? read_activity_set(doc, t["sources"], "transfer.sources", labels, nullptr, s)
                  : labels;
  x.targets = t["targets"] ? read_activity_set(doc, t["targets"], "transfer.targets", labels,
                                               &x.learned_below, s)
                           : labels;
  if (x.pairs().empty())
    fail(doc, t, "transfer",
         "no (source, target) pair with source != target: give more sources or targets");
  if (t["episodes"])
    x.episodes = static_cast<uint64_t>(read_int(doc, t["episodes"], "transfer.episodes", 1));
  if (t["seeds"]) x.seeds = static_cast<uint64_t>(read_int(doc, t["seeds"], "transfer.seeds", 1));
  if (t["windows"]) {
    const YAML::Node& w = t["windows"];
    if (!w.IsSequence() || w.size() == 0)
      fail(doc, w, "transfer.windows",
           "expected a non-empty list of episode counts, e.g. [80, 160]");
    x.windows.clear();
    for (size_t i = 0; i < w.size(); ++i) {
      const std::string k = "transfer.windows[" + std::to_string(i) + "]";
      const auto v = static_cast<uint64_t>(read_int(doc, w[i], k, 1));
      if (std::find(x.windows.begin(), x.windows.end(), v) != x.windows.end())
        fail(doc, w[i], k, "window " + std::to_string(v) + " is listed twice");
      x.windows.push_back(v);
    }
  }
  for (size_t i = 0; i < x.windows.size(); ++i)
    if (x.windows[i] > x.episodes)
      fail(doc, t["windows"] ? t["windows"][i] : t, "transfer.windows",
           "window " + std::to_string(x.windows[i]) + " is longer than the " +
               std::to_string(x.episodes) + " episodes of a transfer run (transfer.episodes)");
  if (t["variants"]) {
    const YAML::Node& v = t["variants"];
    if (!v.IsMap() || v.size() == 0)
      fail(doc, v, "transfer.variants",
           "expected a mapping of names to init_from options, e.g. {paper: {}, frozen: "
           "{freeze_trunk_updates: 4}}");
    for (const auto& kv : v) {
      TransferVariant tv;
      tv.name = kv.first.Scalar();
      tv.where = host::location(doc, kv.first);
      const std::string key = "transfer.variants." + tv.name;
      host::check_name_length(tv.where, key, tv.name);
      if (!is_folder_name(tv.name))
        fail(doc, kv.first, key, "a variant name uses letters, digits, '_', '-' and '.' only");
      if (tv.name == kScratchVariant)
        fail(doc, kv.first, key,
             std::string("'") + kScratchVariant + "' names the scratch baseline; choose another");
      const YAML::Node& o = kv.second;
      if (!o.IsNull() && !o.IsMap())
        fail(doc, o, key,
             "expected a mapping of init_from options, e.g. {freeze_trunk_updates: 4}");
      if (o.IsMap())
        for (const auto& ov : o) {
          const std::string ok = key + "." + ov.first.Scalar();
          host::check_name_length(host::location(doc, ov.first), ok, ov.first.Scalar());
          tv.options.set(ov.first.Scalar(), untyped_value(doc, ov.second, ok));
        }
      x.variants.push_back(std::move(tv));
    }
  } else {
    x.variants.push_back({kDefaultVariant, {}, host::location(doc, t)});
  }
}

void read_encoders(const host::YamlDoc& doc, const YAML::Node& list, const host::Registry& reg,
                   Spec& s) {
  if (!list.IsSequence() || list.size() == 0)
    fail(doc, list, "encoders",
         "expected a non-empty list of encoder blocks, e.g. [{name: wordnet}, {name: hashing}]");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string key = "encoders[" + std::to_string(i) + "]";
    EncoderChoice e;
    e.plugin = read_plugin(doc, list[i], key, Kind::Encoder, reg, {"name", "label"});
    e.label = list[i]["label"] ? read_string(doc, list[i]["label"], key + ".label") : e.plugin.name;
    const YAML::Node& at = list[i]["label"] ? list[i]["label"] : list[i];
    host::check_name_length(host::location(doc, at), key + ".label", e.label);
    if (!is_folder_name(e.label))
      fail(doc, at, key + ".label", "use letters, digits, '_', '-' and '.' only");
    for (const auto& other : s.encoders)
      if (other.label == e.label)
        fail(doc, at, key,
             "a second encoder named '" + e.label +
                 "': give each block its own label, e.g. {name: " + e.plugin.name +
                 ", label: " + e.plugin.name + "_2, ...}");
    s.encoders.push_back(std::move(e));
  }
}

void read_analysis(const host::YamlDoc& doc, const YAML::Node& a, Spec& s) {
  if (!a.IsMap()) fail(doc, a, "analysis", "expected a mapping like {resamples: 10000, seed: 0}");
  check_keys(doc, a, "analysis", kAnalysisKeys);
  if (a["resamples"])
    s.analysis.resamples =
        static_cast<uint64_t>(read_int(doc, a["resamples"], "analysis.resamples", 1));
  if (a["seed"])
    s.analysis.seed = static_cast<uint64_t>(read_int(doc, a["seed"], "analysis.seed", 0));
  if (a["head_episodes"])
    s.analysis.head_episodes =
        static_cast<uint64_t>(read_int(doc, a["head_episodes"], "analysis.head_episodes", 1));
  if (a["reward_floor"])
    s.analysis.reward_floor = std::get<double>(host::value_from_yaml(
        doc, a["reward_floor"], "analysis.reward_floor", param_float("reward_floor", 0, "")));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> TransferSpec::pairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& src : sources)
    for (const auto& tgt : targets)
      if (src != tgt) out.emplace_back(src, tgt);
  return out;
}

std::vector<const ActivityChoice*> Spec::scratch_activities() const {
  std::vector<const ActivityChoice*> out;
  auto listed = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  // A transfer study trains its sources, and with learned_below its candidate targets too: the
  // scratch phase screens them.
  for (const auto& a : activities)
    if (study != StudyKind::transfer || listed(transfer.sources, a.label) ||
        (transfer.learned_below && listed(transfer.targets, a.label)))
      out.push_back(&a);
  return out;
}

namespace {
uint64_t saturating_product(std::initializer_list<uint64_t> factors) {
  uint64_t p = 1;
  for (uint64_t f : factors)
    if (__builtin_mul_overflow(p, f, &p)) return UINT64_MAX;
  return p;
}
uint64_t saturating_sum(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
}  // namespace

uint64_t RunCount::total() const {
  return saturating_sum(saturating_sum(scratch, baselines), transfers);
}

RunCount Spec::run_count() const {
  RunCount c;
  if (runs_scratch()) c.scratch = saturating_product({scratch_activities().size(), train.runs});
  if (runs_transfer()) {
    const auto pairs = transfer.pairs();
    std::set<std::string> targets;
    for (const auto& pr : pairs) targets.insert(pr.second);
    c.baselines = saturating_product({targets.size(), transfer.seeds});
    c.transfers = saturating_product({transfer.variants.size(), pairs.size(), transfer.seeds});
    c.at_most = transfer.learned_below.has_value();
  }
  return c;
}

const ActivityChoice& Spec::activity(const std::string& label) const {
  for (const auto& a : activities)
    if (a.label == label) return a;
  throw InvalidArgument("no activity '" + label + "' in the spec");
}

namespace {

// Refuses a plan of more than max_runs runs, at the key of the largest count that multiplies
// into it, before anything is planned: a huge train.runs would fill memory in run_study.
void check_run_count(const host::YamlDoc& doc, const Spec& s) {
  const RunCount c = s.run_count();
  if (c.total() <= s.max_runs) return;
  // Point at the larger of the counts the user gave (they multiply), else at the spec.
  const YAML::Node& root = doc.root;
  const bool runs = root["train"] && root["train"].IsMap() && root["train"]["runs"];
  const bool seeds = root["transfer"] && root["transfer"].IsMap() && root["transfer"]["seeds"];
  YAML::Node at = root;
  std::string key = "max_runs";
  if (seeds && (!runs || s.transfer.seeds > s.train.runs)) {
    at = root["transfer"]["seeds"];
    key = "transfer.seeds";
  } else if (runs) {
    at = root["train"]["runs"];
    key = "train.runs";
  }
  auto n = [](uint64_t v) {
    return std::to_string(v) + (v == UINT64_MAX ? " or more" : "");  // saturated
  };
  std::string parts = n(c.scratch) + " scratch (" + std::to_string(s.scratch_activities().size()) +
                      " activities x train.runs " + std::to_string(s.train.runs) + ")";
  if (s.runs_transfer())
    parts += " + " + n(c.baselines) + " baselines + " + n(c.transfers) + " transfer (" +
             std::to_string(s.transfer.variants.size()) + " variants x " +
             std::to_string(s.transfer.pairs().size()) + " pairs x transfer.seeds " +
             std::to_string(s.transfer.seeds) + ")";
  fail(doc, at, key,
       "the study plans " + std::string(c.at_most ? "up to " : "") + n(c.total()) +
           " runs: " + parts + ", more than max_runs (" + std::to_string(s.max_runs) +
           "); lower the counts, or raise the limit with max_runs: N " +
           "(or --set max_runs=N) if the machine can hold the plan");
}

}  // namespace

std::vector<std::string> spec_plugin_paths(const host::YamlDoc& doc) {
  std::vector<std::string> out;
  const YAML::Node& root = doc.root;
  if (!root.IsMap() || !root["plugin_path"]) return out;
  const YAML::Node& n = root["plugin_path"];
  const size_t count = n.IsSequence() ? n.size() : 1;
  for (size_t i = 0; i < count; ++i) {
    const YAML::Node& item = n.IsSequence() ? n[i] : n;
    const std::string key =
        n.IsSequence() ? "plugin_path[" + std::to_string(i) + "]" : "plugin_path";
    if (!item.IsScalar())
      fail(doc, item, key, "expected a folder of plugin libraries, or a list of them");
    const std::string folder = resolved_path(doc, item, key, read_string(doc, item, key));
    if (!std::filesystem::is_directory(folder))
      fail(doc, item, key, "'" + folder + "' is not a folder (name the folder holding the .so)");
    out.push_back(folder);
  }
  return out;
}

namespace {

// The spec version, name, seed, study kind and thread count.
void read_header(const host::YamlDoc& doc, const YAML::Node& root, Spec& s) {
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
  if (root["study"]) s.study = *study_kind(read_string(doc, root["study"], "study", study_kinds()));
  if (root["threads"]) {
    const int64_t t = read_int(doc, root["threads"], "threads", 0);
    if (t > 4096) fail(doc, root["threads"], "threads", "at most 4096 (0 = the cores)");
    s.threads = static_cast<int>(t);
  }
  if (root["max_runs"])
    s.max_runs = static_cast<uint64_t>(read_int(doc, root["max_runs"], "max_runs", 1));
  if (root["keep_policies"])
    s.keep_policies =
        read_string(doc, root["keep_policies"], "keep_policies", {"sources", "all"}) == "all"
            ? KeepPolicies::all
            : KeepPolicies::sources;
}

// Each kind reads its own blocks: one it would ignore is an error, not a silent no-op.
void check_kind_blocks(const host::YamlDoc& doc, const YAML::Node& root, const host::Registry& reg,
                       const Spec& s) {
  const KindKeys& kk = kind_keys(s.study);
  for (const auto& block : kKindBlocks) {
    const bool needed =
        std::find(kk.required.begin(), kk.required.end(), block) != kk.required.end();
    const bool allowed =
        needed || std::find(kk.optional.begin(), kk.optional.end(), block) != kk.optional.end();
    if (root[block] && !allowed) {
      std::vector<std::string> readers;
      for (const auto& k : study_kinds()) {
        const KindKeys& o = kind_keys(*study_kind(k));
        if (std::find(o.required.begin(), o.required.end(), block) != o.required.end() ||
            std::find(o.optional.begin(), o.optional.end(), block) != o.optional.end())
          readers.push_back(k);
      }
      fail(doc, root[block], block,
           "study " + name(s.study) + " does not use '" + block + "' (read by study " +
               join(readers, " and ") + "); remove it or change 'study'");
    }
    if (!root[block] && needed) {
      std::string hint;
      if (block == "encoder" || block == "encoders")
        hint = "; available encoders: " + join(reg.names(Kind::Encoder));
      else if (block == "learner")
        hint = "; available learners: " + join(reg.names(Kind::Learner));
      else if (block == "train")
        hint = ", the budget of a scratch run, e.g. train: {episodes: 64, runs: 3}";
      else if (block == "transfer")
        hint = ", e.g. transfer: {sources: [locking_every_window], episodes: 160}";
      fail(doc, root, block, "missing (study " + name(s.study) + " needs it)" + hint);
    }
  }
}

// `activity` or `activities`: names or plugin blocks, each listed once.
void read_activities(const host::YamlDoc& doc, const YAML::Node& root, const host::Registry& reg,
                     Spec& s) {
  if (root["activity"] && root["activities"])
    fail(doc, root["activity"], "activity", "give either 'activity' or 'activities', not both");
  std::optional<ActivityCatalog> catalog;
  if (root["activity"]) {
    s.activities.push_back(read_activity(doc, root["activity"], "activity", reg, catalog));
  } else if (root["activities"] && detail::is_activity_rule(root["activities"])) {
    return;  // read_activity_rule, once the simulator and taxonomy are read
  } else if (root["activities"]) {
    const YAML::Node& list = root["activities"];
    if (!list.IsSequence() || list.size() == 0)
      fail(doc, list, "activities",
           "expected a non-empty list, e.g. [storing_food, locking_every_window], or all, or "
           "{select: all, exclude: [NAME, ...]}");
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
}

// The `train` block: the budget of each scratch run and their number.
void read_train(const host::YamlDoc& doc, const YAML::Node& t, Spec& s) {
  if (!t.IsMap()) fail(doc, t, "train", "expected a mapping like {episodes: 64, runs: 3}");
  check_keys(doc, t, "train", kTrainKeys);
  if (t["episodes"])
    s.train.episodes = static_cast<uint64_t>(read_int(doc, t["episodes"], "train.episodes", 1));
  if (t["steps"])
    s.train.steps = static_cast<uint64_t>(read_int(doc, t["steps"], "train.steps", 1));
  if (t["runs"]) s.train.runs = static_cast<uint64_t>(read_int(doc, t["runs"], "train.runs", 1));
  if (t["references"])
    s.train.references = std::get<bool>(host::value_from_yaml(
        doc, t["references"], "train.references", param_bool("train.references", true, "")));
  if (s.train.episodes == 0 && s.train.steps == 0)
    fail(doc, t, "train", "give a budget: episodes, steps, or both");
}

// Run k (and transfer seed k) gets seed + k: the last seed must still be an int64, for
// validate as for run.
void check_seeds(const host::YamlDoc& doc, const YAML::Node& root, const Spec& s) {
  const uint64_t count = std::max<uint64_t>(s.train.runs, s.runs_transfer() ? s.transfer.seeds : 1);
  const uint64_t last = count - 1;
  auto check_seed = [&](const YAML::Node& n, const std::string& key, int64_t seed) {
    if (seed >= 0 && static_cast<uint64_t>(seed) > static_cast<uint64_t>(INT64_MAX) - last)
      fail(doc, n, key,
           "run k uses seed + k, and with " + std::to_string(count) +
               " runs the last seed would exceed " + std::to_string(INT64_MAX) +
               "; use a seed of at most " +
               std::to_string(static_cast<uint64_t>(INT64_MAX) - last));
  };
  if (root["seed"]) check_seed(root["seed"], "seed", static_cast<int64_t>(s.seed));
  if (root["learner"] && s.learner.params.has("seed"))
    check_seed(root["learner"]["seed"], "learner.seed", s.learner.params.get_int("seed"));
}

}  // namespace

Spec load_spec(const host::YamlDoc& doc, const host::Registry& reg) {
  const YAML::Node& root = doc.root;
  if (!root.IsMap()) fail(doc, root, "", "a spec is a YAML mapping (see docs/specs.md)");
  check_keys(doc, root, "", kTopKeys);
  if (root["sweep"])
    fail(doc, root["sweep"], "sweep",
         "a sweep spec is many studies: load it with load_sweep (lithe run and lithe validate "
         "do)");
  Spec s;
  s.file = doc.file;
  s.plugin_paths = spec_plugin_paths(doc);
  read_header(doc, root, s);
  check_kind_blocks(doc, root, reg, s);
  read_activities(doc, root, reg, s);
  if (root["simulator"]) {
    s.simulator = read_plugin(doc, root["simulator"], "simulator", Kind::Simulator, reg);
  } else if (s.study != StudyKind::similarity) {
    s.simulator.name = kDefaultSimulator;
    if (!reg.find(Kind::Simulator, s.simulator.name))
      fail(doc, root, "simulator",
           std::string("no simulator given and the default '") + kDefaultSimulator +
               "' is not available; available simulators: " + join(reg.names(Kind::Simulator)));
  }
  if (root["encoder"]) s.encoder = read_plugin(doc, root["encoder"], "encoder", Kind::Encoder, reg);
  if (root["learner"]) s.learner = read_plugin(doc, root["learner"], "learner", Kind::Learner, reg);
  if (root["encoders"]) read_encoders(doc, root["encoders"], reg, s);

  if (root["taxonomy"]) {
    s.taxonomy = resolved_path(doc, root["taxonomy"], "taxonomy",
                               read_string(doc, root["taxonomy"], "taxonomy"));
    if (!std::filesystem::is_regular_file(s.taxonomy))
      fail(doc, root["taxonomy"], "taxonomy",
           "no such file '" + s.taxonomy + "' (a bddl hierarchy JSON such as hierarchy_all.json)");
  }
  if (root["activities"] && detail::is_activity_rule(root["activities"]))
    detail::read_activity_rule(doc, root["activities"], reg, s);
  if (root["train"]) read_train(doc, root["train"], s);
  if (root["transfer"]) read_transfer(doc, root["transfer"], s);
  if (root["analysis"]) read_analysis(doc, root["analysis"], s);

  check_run_count(doc, s);
  check_seeds(doc, root, s);
  if (s.runs_transfer()) check_variants(s, reg);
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
  Params full = Params::checked(lib.params(), c.params, lib.label());
  for (const auto& [k, v] : full.values()) params[k] = value_yaml(v);
  n["params"] = params;
  return n;
}
}  // namespace

std::vector<PathChecksum> path_checksums(const PluginChoice& c, Kind kind,
                                         const host::Registry& reg) {
  const auto& specs = reg.get(kind, c.name).params();
  const Params all = Params::with_defaults(specs, c.params);
  // A file that cannot be read (a plugin's own default that is not there) is recorded as such:
  // the provenance is written after the runs, and must not lose them.
  auto sum = [](const std::string& path) {
    try {
      return host::checksum(path);
    } catch (const std::exception& e) {
      return "unreadable: " + std::string(e.what());
    }
  };
  std::vector<PathChecksum> out;
  for (const ParamSpec& spec : specs) {
    if (!host::is_path_param(spec)) continue;
    if (const auto* one = std::get_if<std::string>(&all.at(spec.name))) {
      if (!one->empty()) out.push_back({spec.name, *one, sum(*one)});
    } else if (const auto* many = std::get_if<std::vector<std::string>>(&all.at(spec.name))) {
      for (size_t i = 0; i < many->size(); ++i)
        out.push_back({spec.name + "[" + std::to_string(i) + "]", (*many)[i], sum((*many)[i])});
    }
  }
  return out;
}

YAML::Node resolved_spec(const Spec& s, const host::Registry& reg) {
  // `threads` is left out: it never changes a result, so a study resumes under any count.
  YAML::Node n;
  n["lithe"] = kSpecVersion;
  n["lithe_version"] = LITHE_VERSION;  // project(VERSION) in CMakeLists.txt
  n["sdk_abi_version"] = LITHE_SDK_ABI_VERSION;
  n["name"] = s.name;
  n["seed"] = s.seed;
  n["study"] = name(s.study);
  for (const auto& a : s.activities) {
    YAML::Node an = plugin_yaml(a.plugin, Kind::Activity, reg);
    an["activity"] = a.label;
    n["activities"].push_back(an);
  }
  if (!s.simulator.name.empty()) n["simulator"] = plugin_yaml(s.simulator, Kind::Simulator, reg);
  if (!s.encoder.name.empty()) n["encoder"] = plugin_yaml(s.encoder, Kind::Encoder, reg);
  if (!s.learner.name.empty()) n["learner"] = plugin_yaml(s.learner, Kind::Learner, reg);
  if (s.runs_scratch()) {
    n["train"]["episodes"] = s.train.episodes;
    n["train"]["steps"] = s.train.steps;
    n["train"]["runs"] = s.train.runs;
    n["train"]["references"] = s.train.references;
  }
  for (const auto& e : s.encoders) {
    YAML::Node en = plugin_yaml(e.plugin, Kind::Encoder, reg);
    en["label"] = e.label;
    n["encoders"].push_back(en);
  }
  if (s.runs_transfer()) {
    YAML::Node t;
    for (const auto& x : s.transfer.sources) t["sources"].push_back(x);
    // learned_below: the candidates and the rule (the targets kept follow from the scratch runs).
    YAML::Node targets = s.transfer.learned_below ? t["targets"]["select"] : t["targets"];
    for (const auto& x : s.transfer.targets) targets.push_back(x);
    if (s.transfer.learned_below) t["targets"]["learned_below"] = *s.transfer.learned_below;
    t["episodes"] = s.transfer.episodes;
    for (uint64_t w : s.transfer.windows) t["windows"].push_back(w);
    t["seeds"] = s.transfer.seeds;
    for (const auto& v : s.transfer.variants) {
      YAML::Node o(YAML::NodeType::Map);
      for (const auto& [k, val] : v.options.values()) o[k] = value_yaml(val);
      t["variants"][v.name] = o;
    }
    n["transfer"] = t;
  }
  n["analysis"]["resamples"] = s.analysis.resamples;
  n["analysis"]["seed"] = s.analysis.seed;
  n["analysis"]["reward_floor"] = s.analysis.reward_floor;
  n["analysis"]["head_episodes"] = s.analysis.head_episodes;
  if (!s.taxonomy.empty()) n["taxonomy"] = s.taxonomy;
  if (s.runs_transfer())
    n["keep_policies"] = s.keep_policies == KeepPolicies::all ? "all" : "sources";
  return n;
}

}  // namespace lithe::study
