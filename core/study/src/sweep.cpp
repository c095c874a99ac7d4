// Reading a sweep (sweep.h): the block's keys and values, the grid's product or the seeded
// draw, and every setting loaded as a plain spec with its values at their keys.
#include "lithe/study/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/random.h"
#include "lithe/sdk/suggest.h"

namespace lithe::study {

using host::SpecError;

namespace {

const std::vector<std::string> kSweepKeys = {"mode", "samples", "seed", "keys"};
const std::vector<std::string> kModes = {"grid", "random"};

[[noreturn]] void fail(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                       const std::string& msg) {
  throw SpecError(host::location(doc, n), key, msg);
}

uint64_t read_count(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                    int64_t min) {
  return static_cast<uint64_t>(std::get<int64_t>(
      host::value_from_yaml(doc, n, key, param_int(key, 0, "", static_cast<double>(min)))));
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// One swept key: the listed values, or a range to draw from (random only).
struct KeyValues {
  std::string key;
  std::vector<std::string> parts;
  YAML::Node list;        // a sequence of values (else null)
  YAML::Node range;       // {uniform: [lo, hi]} or {log_uniform: [lo, hi]} (else null)
  bool log = false;       // log_uniform
  bool integers = false;  // both bounds integers: draw an integer
  double low = 0, high = 0;
};

double range_bound(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  return std::get<double>(host::value_from_yaml(doc, n, key, param_float(key, 0, "")));
}

KeyValues read_range(const host::YamlDoc& doc, const YAML::Node& n, const std::string& key,
                     KeyValues kv) {
  const std::string form = n.size() == 1 ? n.begin()->first.Scalar() : "";
  if (form != "uniform" && form != "log_uniform")
    fail(doc, n, key,
         "expected a list of values, or a range {uniform: [LOW, HIGH]} or "
         "{log_uniform: [LOW, HIGH]}");
  const YAML::Node b = n[form];
  if (!b.IsSequence() || b.size() != 2) fail(doc, b, key + "." + form, "expected [LOW, HIGH]");
  kv.range = n;
  kv.log = form == "log_uniform";
  kv.low = range_bound(doc, b[0], key + "." + form + "[0]");
  kv.high = range_bound(doc, b[1], key + "." + form + "[1]");
  auto is_int = [](const YAML::Node& x) {
    const std::string& t = x.Scalar();
    return !t.empty() && t.find_first_not_of("-+0123456789") == std::string::npos;
  };
  kv.integers = !kv.log && is_int(b[0]) && is_int(b[1]);
  if (!(kv.low < kv.high)) fail(doc, b, key + "." + form, "LOW must be below HIGH");
  if (kv.log && kv.low <= 0) fail(doc, b[0], key + "." + form + "[0]", "LOW must be above 0");
  return kv;
}

std::vector<KeyValues> read_keys(const host::YamlDoc& doc, const YAML::Node& keys) {
  if (!keys || !keys.IsMap() || keys.size() == 0)
    fail(doc, keys ? keys : doc.root["sweep"], "sweep.keys",
         "expected a mapping of spec keys to the values to try, e.g. "
         "keys: {learner.learning_rate: [0.0003, 0.001]}");
  std::vector<KeyValues> out;
  for (const auto& entry : keys) {
    KeyValues kv;
    kv.key = entry.first.Scalar();
    const std::string key = "sweep.keys." + kv.key;
    kv.parts = split_key_path(kv.key, host::location(doc, entry.first));
    const auto& no = unsweepable_keys();
    const bool whole = std::find(no.begin(), no.end(), kv.parts.front()) != no.end();
    if (whole || kv.key == "learner.seed" || kv.parts.front() == "analysis")
      fail(doc, entry.first, key,
           "'" + kv.key + "' cannot be swept: it is not a setting of the runs (a sweep varies " +
               "the plugins' parameters, train and transfer; seeds are the spread of each " +
               "setting, set by train.runs and transfer.seeds). Not sweepable: " + join(no) +
               ", learner.seed, analysis.*");
    const YAML::Node& v = entry.second;
    if (v.IsSequence()) {
      if (v.size() == 0) fail(doc, v, key, "expected at least one value");
      kv.list = v;
    } else if (v.IsMap()) {
      kv = read_range(doc, v, key, kv);
    } else {
      fail(doc, v, key,
           "expected a list of values, e.g. [0.0003, 0.001], or a range {uniform: "
           "[LOW, HIGH]}");
    }
    out.push_back(std::move(kv));
  }
  return out;
}

struct SweepBlock {
  std::string mode = "grid";
  uint64_t samples = 0, seed = 0;
  std::vector<KeyValues> keys;
};

SweepBlock read_block(const host::YamlDoc& doc) {
  const YAML::Node n = doc.root["sweep"];
  if (!n.IsMap())
    fail(doc, n, "sweep", "expected a mapping like {mode: grid, keys: {learner.lr: [1, 2]}}");
  for (const auto& kv : n)
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), kv.first.Scalar()) == kSweepKeys.end())
      fail(doc, kv.first, "sweep." + kv.first.Scalar(),
           "unknown key" + did_you_mean_clause(kv.first.Scalar(), kSweepKeys) +
               " Valid keys: " + join(kSweepKeys));
  SweepBlock b;
  if (n["mode"]) {
    b.mode = std::get<std::string>(
        host::value_from_yaml(doc, n["mode"], "sweep.mode", param_string("mode", "", "", kModes)));
  }
  const bool random = b.mode == "random";
  if (n["samples"] && !random)
    fail(doc, n["samples"], "sweep.samples", "only a random sweep draws samples (mode: random)");
  if (random && !n["samples"])
    fail(doc, n, "sweep.samples", "a random sweep needs samples: N, the settings to draw");
  if (n["samples"]) b.samples = read_count(doc, n["samples"], "sweep.samples", 1);
  if (n["seed"]) b.seed = read_count(doc, n["seed"], "sweep.seed", 0);
  b.keys = read_keys(doc, n["keys"]);
  for (const auto& k : b.keys)
    if (k.range.IsMap() && !random)
      fail(doc, k.range, "sweep.keys." + k.key,
           "a range is drawn from: it needs mode: random (a grid lists its values)");
  return b;
}

std::string number_text(double v, bool integer) {
  if (integer) return std::to_string(static_cast<int64_t>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string t = buf;
  // A float stays a float when read back (an init_from option is typed by its form).
  if (t.find_first_of(".en") == std::string::npos) t += ".0";
  return t;
}

// A value drawn for `k`: one of its listed values, or a number in its range.
std::string draw(const KeyValues& k, uint64_t& state) {
  const uint64_t r = splitmix64_next(state);
  if (k.list.IsSequence()) return yaml_text(k.list[static_cast<size_t>(r % k.list.size())]);
  if (k.integers) {
    const auto span = static_cast<uint64_t>(k.high - k.low) + 1;
    return number_text(k.low + static_cast<double>(r % span), true);
  }
  const double u = static_cast<double>(r >> 11) * 0x1.0p-53;  // [0, 1)
  const double v = k.log ? std::exp(std::log(k.low) + u * (std::log(k.high) - std::log(k.low)))
                         : k.low + u * (k.high - k.low);
  return number_text(v, false);
}

using Values = std::vector<std::pair<std::string, std::string>>;

std::vector<Values> expand(const host::YamlDoc& doc, const SweepBlock& b, uint64_t max_settings) {
  std::vector<Values> out;
  if (b.mode == "random") {
    if (b.samples > max_settings)
      fail(doc, doc.root["sweep"]["samples"], "sweep.samples",
           "more settings than max_runs (" + std::to_string(max_settings) + ")");
    uint64_t state = b.seed;
    for (uint64_t i = 0; i < b.samples; ++i) {
      Values v;
      for (const auto& k : b.keys) v.emplace_back(k.key, draw(k, state));
      out.push_back(std::move(v));
    }
    return out;
  }
  uint64_t total = 1;
  for (const auto& k : b.keys) {
    total = total > max_settings / k.list.size() ? max_settings + 1 : total * k.list.size();
    if (total > max_settings)
      fail(doc, doc.root["sweep"]["keys"], "sweep.keys",
           "the grid has more settings than max_runs (" + std::to_string(max_settings) +
               "); list fewer values or raise max_runs");
  }
  // The first key outermost: setting k's values are k's digits, the last key fastest.
  for (uint64_t i = 0; i < total; ++i) {
    Values v(b.keys.size());
    uint64_t rest = i;
    for (size_t j = b.keys.size(); j-- > 0;) {
      const YAML::Node& list = b.keys[j].list;
      v[j] = {b.keys[j].key, yaml_text(list[static_cast<size_t>(rest % list.size())])};
      rest /= list.size();
    }
    out.push_back(std::move(v));
  }
  return out;
}

uint64_t max_runs_of(const host::YamlDoc& doc) {
  const YAML::Node n = doc.root["max_runs"];
  return n ? read_count(doc, n, "max_runs", 1) : kDefaultMaxRuns;
}

// A listed value's own node (its line in the file), found again in a fresh document.
YAML::Node listed_node(const YAML::Node& list, const std::string& text) {
  for (const auto& item : list)
    if (yaml_text(item) == text) return item;
  return list;  // not found (a value --set changed): the list's line
}

}  // namespace

const std::vector<std::string>& unsweepable_keys() {
  static const std::vector<std::string> keys = {"lithe",    "name",       "study", "seed",
                                                "threads",  "max_runs",   "sweep", "activities",
                                                "activity", "plugin_path"};
  return keys;
}

bool has_sweep(const host::YamlDoc& doc) { return doc.root.IsMap() && doc.root["sweep"]; }

uint64_t Sweep::run_count() const {
  uint64_t n = 0;
  for (const auto& s : settings) {
    const uint64_t r = s.spec.run_count().total();
    n = n > UINT64_MAX - r ? UINT64_MAX : n + r;
  }
  return n;
}

std::vector<Values> expand_sweep(const host::YamlDoc& doc, uint64_t max_settings) {
  return expand(doc, read_block(doc), max_settings);
}

namespace {

// Loads the setting `values` on a fresh document: listed values are the sweep block's own nodes
// (errors at their line), drawn ones cite the range's line.
Spec load_setting(const std::function<host::YamlDoc()>& fresh, const host::Registry& reg,
                  const Values& values, const std::string& what) {
  host::YamlDoc doc = fresh();
  const SweepBlock b = read_block(doc);
  struct Placed {
    std::string key, argument;
    host::SourceLocation at;
  };
  std::vector<Placed> placed;
  for (size_t j = 0; j < values.size(); ++j) {
    const KeyValues& k = b.keys[j];
    const YAML::Node at_node =
        k.list.IsSequence() ? listed_node(k.list, values[j].second) : k.range;
    const host::SourceLocation at = host::location(doc, at_node);
    // Errors at the value (or at a key it makes) cite this argument, then are put back at `at`.
    const std::string argument = at.str() + ": sweep.keys." + k.key + " = " + values[j].second;
    set_spec_key(doc, k.parts, host::parse_override_value(values[j].second, argument), argument,
                 true);
    placed.push_back({k.key, argument, at});
  }
  doc.root.remove("sweep");
  try {
    return load_spec(doc, reg);
  } catch (const SpecError& e) {
    // Name the sweep key whose value it is, else the setting the error came up in.
    for (const Placed& p : placed)
      if (e.where().file == p.argument)
        throw SpecError(p.at, "sweep.keys." + p.key,
                        e.key_path() + ": " + e.message() + " (" + what + ")");
    throw SpecError(e.where(), e.key_path(), e.message() + " (in " + what + ")");
  }
}

std::string describe_values(const Values& v) {
  std::string s;
  for (const auto& [k, x] : v) s += (s.empty() ? "" : ", ") + k + "=" + x;
  return s;
}

}  // namespace

Sweep load_sweep(const std::function<host::YamlDoc()>& fresh, const host::Registry& reg) {
  const host::YamlDoc doc = fresh();
  const SweepBlock b = read_block(doc);
  Sweep sw;
  sw.mode = b.mode;
  sw.samples = b.samples;
  sw.seed = b.seed;
  for (const auto& k : b.keys) sw.keys.push_back(k.key);
  sw.block = yaml_text(doc.root["sweep"]);
  const uint64_t max_runs = max_runs_of(doc);
  const std::vector<Values> all = expand(doc, b, max_runs);
  // A random draw may miss a listed value or a bound: each is checked once on its own.
  if (b.mode == "random") {
    for (size_t j = 0; j < b.keys.size(); ++j) {
      std::vector<std::string> candidates;
      if (b.keys[j].list.IsSequence()) {
        for (const auto& item : b.keys[j].list) candidates.push_back(yaml_text(item));
      } else {
        candidates = {number_text(b.keys[j].low, b.keys[j].integers),
                      number_text(b.keys[j].high, b.keys[j].integers)};
      }
      for (const auto& c : candidates) {
        Values probe = all.front();
        probe[j].second = c;
        load_setting(fresh, reg, probe, "the sweep's value " + c + " of " + b.keys[j].key);
      }
    }
  }
  for (size_t i = 0; i < all.size(); ++i) {
    SweepSetting st;
    st.index = i;
    st.folder = "settings/setting_" + std::to_string(i);
    st.values = all[i];
    const std::string what = "sweep setting " + std::to_string(i) + ": " + describe_values(all[i]);
    st.spec = load_setting(fresh, reg, all[i], what);
    sw.name = st.spec.name;
    st.spec.name += ".setting_" + std::to_string(i);
    sw.settings.push_back(std::move(st));
  }
  const uint64_t runs = sw.run_count();
  if (runs > max_runs)
    fail(doc, doc.root["sweep"], "sweep",
         "the sweep plans " + std::to_string(runs) + " runs: " + std::to_string(all.size()) +
             " settings x " + std::to_string(sw.settings.front().spec.run_count().total()) +
             " runs of the first, more than max_runs (" + std::to_string(max_runs) +
             "); sweep fewer values or raise max_runs");
  return sw;
}

}  // namespace lithe::study
