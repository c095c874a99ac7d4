// Typed parameters from YAML: strict, with errors that name the file, line, key and choices.
//
// YAML scalars are untyped text; the plugin's specification decides how each is read:
//   bool   true / false only. YAML 1.1 spellings (yes, no, on, off, y, n) are refused.
//   int    a plain integer literal. 3.0 or "3" are refused.
//   float  a plain number (1e-4, 0.5, 3, .inf). A quoted "1e-4" is refused: it is a string.
//   string any scalar.
//   lists  a YAML sequence of the element type ([64, 64]); a bare scalar is refused.
// Nothing is coerced silently; the one widening allowed is an integer literal for a float.
#ifndef LITHE_HOST_YAML_PARAMS_H_
#define LITHE_HOST_YAML_PARAMS_H_

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lithe/host/spec_error.h"
#include "lithe/sdk/params.h"

namespace lithe::host {

// Input limits, stated in the errors that enforce them.
constexpr size_t kMaxNameLength = 200;   // names: keys, plugins, activities, the study's name
constexpr size_t kMaxNumberLength = 64;  // characters of an int or float literal
constexpr int kMaxYamlDepth = 500;       // yaml-cpp's own bound (2000 parser steps, ~4 a level)
constexpr size_t kMaxYamlBytes = size_t{4} << 20;  // of one YAML file or value (4 MiB)
// Values (scalars, lists, mappings) of one document with every alias expanded: the bound on
// "billion laughs" (aliases of aliases), far above any real spec.
constexpr uint64_t kMaxYamlValues = 1000000;

// A YAML document and the file it came from, so errors can point into it. `overrides` are the
// nodes a command-line argument (--set K=V, --param K=V) put there: errors about them cite the
// argument instead of a line of the file.
struct YamlDoc {
  std::string file;
  YAML::Node root;
  std::vector<std::pair<YAML::Node, std::string>> overrides;
};
// Parses a YAML file, the one way lithe reads YAML. Syntax errors, nesting deeper than
// kMaxYamlDepth, duplicate keys (naming both lines), more than kMaxYamlBytes, more than
// kMaxYamlValues values once aliases are expanded (naming the alias), an alias inside the node it
// names, a second document ('---') and unreadable files throw SpecError.
YamlDoc load_yaml_file(const std::string& path);
YamlDoc load_yaml_string(const std::string& text, const std::string& file = "");

SourceLocation location(const YamlDoc& doc, const YAML::Node& node);

// Reads the mapping `node` (found at key path `key_path`) as parameters of `owner`
// ("simulator 'symbolic'") with specification `specs`. Keys in `skip` belong to the caller
// (e.g. "name"). Unknown keys, wrong types, bounds and choices throw SpecError. The result
// has only the keys that were given; Registry::make_* fills in defaults.
Params params_from_yaml(const YamlDoc& doc, const YAML::Node& node, const std::string& key_path,
                        const std::vector<ParamSpec>& specs, const std::string& owner,
                        const std::vector<std::string>& skip = {"name"});

// One value read under `spec`'s rules.
ParamValue value_from_yaml(const YamlDoc& doc, const YAML::Node& node, const std::string& key_path,
                           const ParamSpec& spec);

// Parses the text of a command-line override (--set key=value) as a YAML value; errors cite
// `argument` ("--set key=value").
YAML::Node parse_override_value(const std::string& text, const std::string& argument);

// Marks `value`, and the key `key` of `map` it was assigned to, as coming from `argument`.
void record_override(YamlDoc& doc, const YAML::Node& map, const std::string& key,
                     const YAML::Node& value, const std::string& argument);

// Throws SpecError at `where` when `name` is longer than kMaxNameLength.
void check_name_length(const SourceLocation& where, const std::string& key_path,
                       const std::string& name);

// Parameters from command-line NAME=VALUE assignments (e.g. --param max_steps=32), each value
// read as YAML under the same strict rules as a spec; errors name "--param" and the key.
Params params_from_assignments(const std::vector<std::string>& assignments,
                               const std::vector<ParamSpec>& specs, const std::string& owner);

}  // namespace lithe::host

#endif  // LITHE_HOST_YAML_PARAMS_H_
