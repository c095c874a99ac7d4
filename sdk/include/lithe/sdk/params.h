// lithe SDK parameters: the typed specification a plugin declares, and the values it receives.
//
// A plugin lists its parameters once, in its info() (see plugin.h):
//
//   lithe::param_float("grasp_success", 0.8, "probability that GRASP holds the object", 0, 1)
//
// The host validates the user's YAML against that list (unknown keys, wrong types, bounds,
// choices) before the plugin is created, and passes every declared parameter with defaults
// filled in. So inside a plugin, params.get_float("grasp_success") never fails for a declared
// name.
#ifndef LITHE_SDK_PARAMS_H_
#define LITHE_SDK_PARAMS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "lithe/sdk/abi.h"

namespace lithe {

enum class ParamType : uint32_t {
  Bool = LITHE_PARAM_BOOL,
  Int = LITHE_PARAM_INT,
  Float = LITHE_PARAM_FLOAT,
  String = LITHE_PARAM_STRING,
  IntList = LITHE_PARAM_INT_LIST,
  FloatList = LITHE_PARAM_FLOAT_LIST,
  StringList = LITHE_PARAM_STRING_LIST,
};
std::string_view param_type_name(ParamType t);  // "bool", "int", "float", "string", "list of int"
std::string param_type_phrase(ParamType t);     // with its article: "an int", "a list of float"

// Alternative index + 1 == ParamType value.
using ParamValue = std::variant<bool, int64_t, double, std::string, std::vector<int64_t>,
                                std::vector<double>, std::vector<std::string>>;
ParamType param_type_of(const ParamValue& v);
// YAML-style rendering: true, 3, 0.0003, "text", [64, 64].
std::string param_to_string(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Bool;
  ParamValue default_value;
  std::string doc;
  std::vector<std::string> choices;  // String / StringList: allowed values; empty = any
  std::optional<double> min, max;    // Int / Float (and lists): inclusive bounds
  // Float / FloatList: accept .inf, -.inf and .nan (refused otherwise: they would silently turn
  // rewards or losses into NaN). Set it on a spec from param_float / param_float_list.
  bool allow_nonfinite = false;
};

// A spec's inclusive bounds, "[1, 16777216]" (an int's as integers) or "[0.0, inf]"; "" when it
// has none.
std::string param_range_text(const ParamSpec& spec);

ParamSpec param_bool(std::string name, bool value, std::string doc);
ParamSpec param_int(std::string name, int64_t value, std::string doc,
                    std::optional<double> min = std::nullopt,
                    std::optional<double> max = std::nullopt);
ParamSpec param_float(std::string name, double value, std::string doc,
                      std::optional<double> min = std::nullopt,
                      std::optional<double> max = std::nullopt);
ParamSpec param_string(std::string name, std::string value, std::string doc,
                       std::vector<std::string> choices = {});
ParamSpec param_int_list(std::string name, std::vector<int64_t> value, std::string doc,
                         std::optional<double> min = std::nullopt,
                         std::optional<double> max = std::nullopt);
ParamSpec param_float_list(std::string name, std::vector<double> value, std::string doc);
ParamSpec param_string_list(std::string name, std::vector<std::string> value, std::string doc,
                            std::vector<std::string> choices = {});

// Checks one value against its spec (type, bounds, choices). Returns an error message naming
// the parameter and what was expected, or nothing when the value is fine.
std::optional<std::string> check_param(const ParamSpec& spec, const ParamValue& value);

// Values by name. Getters throw lithe::InvalidArgument for a missing name or another type.
class Params {
 public:
  Params() = default;
  void set(std::string name, ParamValue value) { values_[std::move(name)] = std::move(value); }
  bool has(std::string_view name) const { return values_.find(name) != values_.end(); }
  const ParamValue& at(std::string_view name) const;
  bool get_bool(std::string_view name) const;
  int64_t get_int(std::string_view name) const;
  double get_float(std::string_view name) const;
  const std::string& get_string(std::string_view name) const;
  const std::vector<int64_t>& get_int_list(std::string_view name) const;
  const std::vector<double>& get_float_list(std::string_view name) const;
  const std::vector<std::string>& get_string_list(std::string_view name) const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }
  bool empty() const { return values_.empty(); }
  size_t size() const { return values_.size(); }
  bool operator==(const Params& o) const { return values_ == o.values_; }

  // Every spec'd name set to its default, then overridden by `given`. Does not validate.
  static Params with_defaults(const std::vector<ParamSpec>& specs, const Params& given = {});
  // `given` checked against `specs` (every name declared, every value its type, in bounds, one
  // of its choices), then with_defaults. Throws lithe::InvalidArgument naming `owner`, the
  // value's problem, or for an undeclared name a guess and the valid names. What the host does
  // to a plugin's parameters before create(); a plugin calls it for options of its own (a
  // learner's init_from options) so that they are refused in the same words.
  static Params checked(const std::vector<ParamSpec>& specs, const Params& given,
                        const std::string& owner);

 private:
  std::map<std::string, ParamValue, std::less<>> values_;
};

}  // namespace lithe

#endif  // LITHE_SDK_PARAMS_H_
