#include "lithe/host/yaml_params.h"
#include "lithe/sdk/suggest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>

namespace lithe::host {

namespace {

bool is_plain(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }

std::string scalar_shown(const YAML::Node& n) {
  return is_plain(n) ? n.Scalar() : "\"" + n.Scalar() + "\"";
}

const char* node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

}  // namespace

SourceLocation location(const YamlDoc& doc, const YAML::Node& node) {
  for (const auto& [n, argument] : doc.overrides)
    if (node.IsDefined() && n.is(node)) return SourceLocation{argument, 0, 0};
  SourceLocation loc{doc.file, 0, 0};
  if (node.IsDefined()) {
    YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Literal checks by hand, not std::regex: libstdc++'s regex recurses per character and
// overflows the stack on long input.
bool is_int_literal(std::string_view s) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
  return !s.empty() && std::all_of(s.begin(), s.end(), is_digit);
}

// [-+]? (digits [. digits?]? | . digits) ([eE] [-+]? digits)?
bool is_float_literal(std::string_view s) {
  size_t i = 0;
  auto digits = [&] {
    const size_t from = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    return i > from;
  };
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  const bool whole = digits();
  bool fraction = false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (!whole && !fraction) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

bool is_special_float(const std::string& s) {
  static const std::set<std::string> names = {".inf",  ".Inf",  ".INF",  "+.inf", "+.Inf", "+.INF",
                                              "-.inf", "-.Inf", "-.INF", ".nan",  ".NaN",  ".NAN"};
  return names.count(s) != 0;
}

bool is_yaml11_bool(const std::string& s) {
  static const std::set<std::string> names = {"y",  "Y",  "yes", "Yes", "YES", "n",   "N",   "no",
                                              "No", "NO", "on",  "On",  "ON",  "off", "Off", "OFF"};
  return names.count(s) != 0;
}

[[noreturn]] void fail(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                       const std::string& msg) {
  throw SpecError(location(doc, n), key, msg);
}

bool read_bool(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string& s = n.Scalar();
  if (is_plain(n)) {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    if (is_yaml11_bool(s))
      fail(doc, n, key,
           "'" + s + "' is not a boolean here (YAML 1.1 spelling); write true or false");
  }
  fail(doc, n, key, "expected a bool (true or false), got " + scalar_shown(n));
}

// A number literal longer than any int64 or double needs is refused before it is looked at.
void check_number_length(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         const char* what) {
  if (n.Scalar().size() > kMaxNumberLength)
    fail(doc, n, key,
         std::string("expected ") + what + ", got a value of " + std::to_string(n.Scalar().size()) +
             " characters; numbers are at most " + std::to_string(kMaxNumberLength) +
             " characters");
}

int64_t read_int(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string& s = n.Scalar();
  check_number_length(doc, n, key, "an int");
  if (!is_plain(n))
    fail(doc, n, key,
         "expected an int, got the quoted string " + scalar_shown(n) + "; remove the quotes");
  if (!is_int_literal(s)) fail(doc, n, key, "expected an int, got " + s);
  try {
    return std::stoll(s);
  } catch (const std::exception&) {
    fail(doc, n, key, "int " + s + " is out of range");
  }
}

// A YAML 1.2 special float (.inf, -.inf, .nan) as a double.
double special_float(const std::string& s) {
  if (s.find_first_of("aA") != std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return s[0] == '-' ? -std::numeric_limits<double>::infinity()
                     : std::numeric_limits<double>::infinity();
}

double read_float(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                  bool allow_nonfinite) {
  const std::string& s = n.Scalar();
  check_number_length(doc, n, key, "a float");
  if (!is_plain(n))
    fail(doc, n, key,
         "expected a float, got the quoted string " + scalar_shown(n) + "; remove the quotes");
  // Infinities and NaN would silently turn rewards into NaN: only a parameter that says it
  // takes them (ParamSpec::allow_nonfinite) gets them.
  if (is_special_float(s)) {
    if (allow_nonfinite) return special_float(s);
    fail(doc, n, key,
         "expected a finite float, got " + s + " (this parameter takes no .inf or .nan)");
  }
  if (!is_float_literal(s)) fail(doc, n, key, "expected a float, got " + s);
  double v = 0;
  try {
    v = std::stod(s);
  } catch (const std::exception&) {
    fail(doc, n, key, "float " + s + " is out of range");
  }
  if (!std::isfinite(v)) fail(doc, n, key, "float " + s + " is out of range (not finite)");
  return v;
}

std::string read_string(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(doc, n, key, std::string("expected a string, got ") + node_kind(n));
  return n.Scalar();
}

template <class T, class F>
std::vector<T> read_list(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         const char* what, F&& read) {
  if (!n.IsSequence())
    fail(doc, n, key,
         std::string("expected a list of ") + what + " like [" +
             (std::string(what) == "string" ? "\"a\", \"b\"" : "1, 2") + "], got " + node_kind(n));
  std::vector<T> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node& e = n[i];
    const std::string ek = key + "[" + std::to_string(i) + "]";
    if (!e.IsScalar())
      fail(doc, e, ek,
           std::string(std::string(what) == "int" ? "expected an " : "expected a ") + what +
               ", got " + node_kind(e));
    out.push_back(read(doc, e, ek));
  }
  return out;
}

}  // namespace

ParamValue value_from_yaml(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                           const ParamSpec& spec) {
  if (!n.IsDefined() || n.IsNull())
    fail(doc, n, key, "missing value; expected " + param_type_phrase(spec.type));
  ParamValue v;
  const bool scalar_type = spec.type == ParamType::Bool || spec.type == ParamType::Int ||
                           spec.type == ParamType::Float || spec.type == ParamType::String;
  if (scalar_type && !n.IsScalar())
    fail(doc, n, key, "expected " + param_type_phrase(spec.type) + ", got " + node_kind(n));
  switch (spec.type) {
    case ParamType::Bool:
      v = read_bool(doc, n, key);
      break;
    case ParamType::Int:
      v = read_int(doc, n, key);
      break;
    case ParamType::Float:
      v = read_float(doc, n, key, spec.allow_nonfinite);
      break;
    case ParamType::String:
      v = read_string(doc, n, key);
      break;
    case ParamType::IntList:
      v = read_list<int64_t>(doc, n, key, "int", read_int);
      break;
    case ParamType::FloatList:
      v = read_list<double>(doc, n, key, "float",
                            [&](const YamlDoc& d, const YAML::Node& e, const std::string& k) {
                              return read_float(d, e, k, spec.allow_nonfinite);
                            });
      break;
    case ParamType::StringList:
      v = read_list<std::string>(doc, n, key, "string", read_string);
      break;
  }
  if (auto err = check_param(spec, v)) {
    std::string msg = *err;
    // check_param names the parameter; the key path already does.
    fail(doc, n, key, msg);
  }
  return v;
}

Params params_from_yaml(const YamlDoc& doc, const YAML::Node& node, const std::string& key_path,
                        const std::vector<ParamSpec>& specs, const std::string& owner,
                        const std::vector<std::string>& skip) {
  Params out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsMap())
    fail(doc, node, key_path, std::string("expected a mapping, got ") + node_kind(node));
  std::vector<std::string> valid;
  valid.reserve(specs.size());
  for (const auto& s : specs) valid.push_back(s.name);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const std::string path = key_path.empty() ? key : key_path + "." + key;
    auto it =
        std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (it == specs.end()) {
      std::string msg = "unknown parameter of " + owner;
      const std::string guess = did_you_mean_clause(key, valid);
      msg += guess.empty() ? "." : guess;  // the guess ends in '?'
      fail(doc, kv.first, path, msg + " Valid parameters: " + join(valid));
    }
    out.set(key, value_from_yaml(doc, kv.second, path, *it));
  }
  return out;
}

YAML::Node parse_override_value(const std::string& text, const std::string& argument) {
  YamlDoc doc = load_yaml_string(text, argument);
  return doc.root;
}

void check_name_length(const SourceLocation& where, const std::string& key_path,
                       const std::string& name) {
  if (name.size() > kMaxNameLength)
    throw SpecError(where, key_path.size() > 80 ? key_path.substr(0, 80) + "..." : key_path,
                    "a name of " + std::to_string(name.size()) + " characters; names are at most " +
                        std::to_string(kMaxNameLength) + " characters");
}

namespace {
void record_tree(YamlDoc& doc, const YAML::Node& n, const std::string& argument) {
  doc.overrides.emplace_back(n, argument);
  if (n.IsSequence())
    for (size_t i = 0; i < n.size(); ++i) record_tree(doc, n[i], argument);
  if (n.IsMap())
    for (const auto& kv : n) {
      doc.overrides.emplace_back(kv.first, argument);
      record_tree(doc, kv.second, argument);
    }
}
}  // namespace

void record_override(YamlDoc& doc, const YAML::Node& map, const std::string& key,
                     const YAML::Node& value, const std::string& argument) {
  for (const auto& kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == key)
      doc.overrides.emplace_back(kv.first, argument);
  record_tree(doc, value, argument);
}

Params params_from_assignments(const std::vector<std::string>& assignments,
                               const std::vector<ParamSpec>& specs, const std::string& owner) {
  YamlDoc doc{"--param", YAML::Node(YAML::NodeType::Map), {}};
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SpecError(SourceLocation{"--param", 0, 0}, a, "expected NAME=VALUE, e.g. max_steps=32");
    const std::string name = a.substr(0, eq);
    check_name_length(SourceLocation{"--param " + a, 0, 0}, name, name);
    YAML::Node value = parse_override_value(a.substr(eq + 1), "--param " + a);
    doc.root[name] = value;
    record_override(doc, doc.root, name, value, "--param " + a);
  }
  return params_from_yaml(doc, doc.root, "", specs, owner, {});
}

}  // namespace lithe::host
