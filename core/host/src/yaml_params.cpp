#include "lithe/host/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace lithe::host {

namespace {

bool is_plain(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }

std::string scalar_shown(const YAML::Node& n) {
  return is_plain(n) ? n.Scalar() : "\"" + n.Scalar() + "\"";
}

const char* node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined value";
  }
}

}  // namespace

SourceLocation location(const YamlDoc& doc, const YAML::Node& node) {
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

YamlDoc load_yaml_string(const std::string& text, const std::string& file) {
  YamlDoc doc{file, {}};
  try {
    doc.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, "",
                    "YAML syntax error: " + e.msg);
  }
  return doc;
}

YamlDoc load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(SourceLocation{path, 0, 0}, "", "cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_yaml_string(ss.str(), path);
}

namespace {

const std::regex kInt("[-+]?[0-9]+");
const std::regex kFloat("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
const std::regex kSpecialFloat("[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
const std::regex kYaml11Bool("y|Y|yes|Yes|YES|n|N|no|No|NO|on|On|ON|off|Off|OFF");

[[noreturn]] void fail(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                       const std::string& msg) {
  throw SpecError(location(doc, n), key, msg);
}

bool read_bool(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string& s = n.Scalar();
  if (is_plain(n)) {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    if (std::regex_match(s, kYaml11Bool))
      fail(doc, n, key,
           "'" + s + "' is not a boolean here (YAML 1.1 spelling); write true or false");
  }
  fail(doc, n, key, "expected a bool (true or false), got " + scalar_shown(n));
}

int64_t read_int(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string& s = n.Scalar();
  if (!is_plain(n))
    fail(doc, n, key, "expected an int, got the quoted string " + scalar_shown(n) +
                          "; remove the quotes");
  if (!std::regex_match(s, kInt)) fail(doc, n, key, "expected an int, got " + s);
  try {
    return std::stoll(s);
  } catch (const std::exception&) {
    fail(doc, n, key, "int " + s + " is out of range");
  }
}

double read_float(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string& s = n.Scalar();
  if (!is_plain(n))
    fail(doc, n, key, "expected a float, got the quoted string " + scalar_shown(n) +
                          "; remove the quotes");
  if (std::regex_match(s, kSpecialFloat)) {
    if (s.find("nan") != std::string::npos || s.find("NaN") != std::string::npos ||
        s.find("NAN") != std::string::npos)
      return std::nan("");
    return s[0] == '-' ? -INFINITY : INFINITY;
  }
  if (!std::regex_match(s, kFloat)) fail(doc, n, key, "expected a float, got " + s);
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    fail(doc, n, key, "float " + s + " is out of range");
  }
}

std::string read_string(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(doc, n, key, std::string("expected a string, got ") + node_kind(n));
  return n.Scalar();
}

template <class T, class F>
std::vector<T> read_list(const YamlDoc& doc, const YAML::Node& n, const std::string& key,
                         const char* what, F&& read) {
  if (!n.IsSequence())
    fail(doc, n, key, std::string("expected a list of ") + what + " like [" +
                          (std::string(what) == "string" ? "\"a\", \"b\"" : "1, 2") + "], got " +
                          node_kind(n));
  std::vector<T> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node& e = n[i];
    const std::string ek = key + "[" + std::to_string(i) + "]";
    if (!e.IsScalar())
      fail(doc, e, ek, std::string(std::string(what) == "int" ? "expected an " : "expected a ") +
                           what + ", got " + node_kind(e));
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
    case ParamType::Bool: v = read_bool(doc, n, key); break;
    case ParamType::Int: v = read_int(doc, n, key); break;
    case ParamType::Float: v = read_float(doc, n, key); break;
    case ParamType::String: v = read_string(doc, n, key); break;
    case ParamType::IntList: v = read_list<int64_t>(doc, n, key, "int", read_int); break;
    case ParamType::FloatList: v = read_list<double>(doc, n, key, "float", read_float); break;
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
  if (!node.IsMap()) fail(doc, node, key_path, std::string("expected a mapping, got ") + node_kind(node));
  std::vector<std::string> valid;
  for (const auto& s : specs) valid.push_back(s.name);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const std::string path = key_path.empty() ? key : key_path + "." + key;
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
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

YAML::Node parse_override_value(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLocation{"--set", 0, 0}, "", "cannot parse '" + text + "': " + e.msg);
  }
}

Params params_from_assignments(const std::vector<std::string>& assignments,
                               const std::vector<ParamSpec>& specs, const std::string& owner) {
  YamlDoc doc{"--param", YAML::Node(YAML::NodeType::Map)};
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SpecError(SourceLocation{"--param", 0, 0}, a, "expected NAME=VALUE, e.g. max_steps=32");
    doc.root[a.substr(0, eq)] = parse_override_value(a.substr(eq + 1));
  }
  return params_from_yaml(doc, doc.root, "", specs, owner, {});
}

}  // namespace lithe::host
