#include "lithe/sdk/params.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "lithe/sdk/error.h"
#include "lithe/sdk/suggest.h"

namespace lithe {

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Float:
      return "float";
    case ParamType::String:
      return "string";
    case ParamType::IntList:
      return "list of int";
    case ParamType::FloatList:
      return "list of float";
    case ParamType::StringList:
      return "list of string";
  }
  return "unknown";
}

std::string param_type_phrase(ParamType t) {
  return (t == ParamType::Int ? "an " : "a ") + std::string(param_type_name(t));
}

ParamType param_type_of(const ParamValue& v) { return static_cast<ParamType>(v.index() + 1); }

namespace {
std::string bound_text(const ParamSpec& spec, double b);
}  // namespace

std::string param_range_text(const ParamSpec& spec) {
  if (!spec.min && !spec.max) return "";
  return "[" + (spec.min ? bound_text(spec, *spec.min) : std::string("-inf")) + ", " +
         (spec.max ? bound_text(spec, *spec.max) : std::string("inf")) + "]";
}

namespace {

std::string format_double(double d) {
  // The shortest decimal that reads back as the same double (0.85, not 0.84999999999999998).
  std::string s;
  for (int precision = 1; precision <= 17; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << d;
    s = os.str();
    // strtod, not stod: stod throws out_of_range on a subnormal (ERANGE), which a bound or a
    // default may be (found by tests/fuzz/descriptor_fuzz.cpp).
    if (std::strtod(s.c_str(), nullptr) == d || std::isnan(d)) break;
  }
  // Keep floats recognisable as floats when printed (3 -> 3.0).
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <class T, class F>
std::string join_list(const std::vector<T>& v, F&& f) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += f(v[i]);
  }
  return out + "]";
}

ParamSpec make_spec(std::string name, ParamType type, ParamValue value, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.default_value = std::move(value);
  s.doc = std::move(doc);
  return s;
}

// An int parameter's bound as an integer (16777216, not 1.67772e+07), a float's as a float.
std::string bound_text(const ParamSpec& spec, double b) {
  const bool integral = spec.type == ParamType::Int || spec.type == ParamType::IntList;
  if (integral && std::isfinite(b) && b == std::floor(b) && std::fabs(b) < 9.2e18)
    return std::to_string(static_cast<int64_t>(b));
  return format_double(b);
}

std::optional<std::string> check_bounds(const ParamSpec& spec, double x, const std::string& shown) {
  if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max))
    return "parameter '" + spec.name + "' = " + shown + " is out of range " +
           param_range_text(spec);
  if (std::isnan(x) && !spec.allow_nonfinite) return "parameter '" + spec.name + "' is NaN";
  if (std::isinf(x) && !spec.allow_nonfinite)
    return "parameter '" + spec.name + "' = " + shown + " is not finite";
  return std::nullopt;
}

std::optional<std::string> check_choice(const ParamSpec& spec, const std::string& s) {
  if (spec.choices.empty()) return std::nullopt;
  for (const auto& c : spec.choices)
    if (c == s) return std::nullopt;
  std::string valid;
  for (const auto& c : spec.choices) valid += (valid.empty() ? "" : ", ") + c;
  return "parameter '" + spec.name + "' = " + quote(s) + " is not one of: " + valid;
}

}  // namespace

std::string param_to_string(const ParamValue& v) {
  switch (param_type_of(v)) {
    case ParamType::Bool:
      return std::get<bool>(v) ? "true" : "false";
    case ParamType::Int:
      return std::to_string(std::get<int64_t>(v));
    case ParamType::Float:
      return format_double(std::get<double>(v));
    case ParamType::String:
      return quote(std::get<std::string>(v));
    case ParamType::IntList:
      return join_list(std::get<std::vector<int64_t>>(v),
                       [](int64_t x) { return std::to_string(x); });
    case ParamType::FloatList:
      return join_list(std::get<std::vector<double>>(v), format_double);
    case ParamType::StringList:
      return join_list(std::get<std::vector<std::string>>(v), quote);
  }
  return "?";
}

ParamSpec param_bool(std::string name, bool value, std::string doc) {
  return make_spec(std::move(name), ParamType::Bool, value, std::move(doc));
}
ParamSpec param_int(std::string name, int64_t value, std::string doc, std::optional<double> min,
                    std::optional<double> max) {
  auto s = make_spec(std::move(name), ParamType::Int, value, std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec param_float(std::string name, double value, std::string doc, std::optional<double> min,
                      std::optional<double> max) {
  auto s = make_spec(std::move(name), ParamType::Float, value, std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec param_string(std::string name, std::string value, std::string doc,
                       std::vector<std::string> choices) {
  auto s = make_spec(std::move(name), ParamType::String, std::move(value), std::move(doc));
  s.choices = std::move(choices);
  return s;
}
ParamSpec param_int_list(std::string name, std::vector<int64_t> value, std::string doc,
                         std::optional<double> min, std::optional<double> max) {
  auto s = make_spec(std::move(name), ParamType::IntList, std::move(value), std::move(doc));
  s.min = min;
  s.max = max;
  return s;
}
ParamSpec param_float_list(std::string name, std::vector<double> value, std::string doc) {
  return make_spec(std::move(name), ParamType::FloatList, std::move(value), std::move(doc));
}
ParamSpec param_string_list(std::string name, std::vector<std::string> value, std::string doc,
                            std::vector<std::string> choices) {
  auto s = make_spec(std::move(name), ParamType::StringList, std::move(value), std::move(doc));
  s.choices = std::move(choices);
  return s;
}

std::optional<std::string> check_param(const ParamSpec& spec, const ParamValue& value) {
  if (param_type_of(value) != spec.type) {
    return "parameter '" + spec.name + "' must be " + param_type_phrase(spec.type) + ", got " +
           std::string(param_type_name(param_type_of(value))) + " " + param_to_string(value);
  }
  switch (spec.type) {
    case ParamType::Int: {
      auto x = std::get<int64_t>(value);
      return check_bounds(spec, static_cast<double>(x), std::to_string(x));
    }
    case ParamType::Float: {
      auto x = std::get<double>(value);
      return check_bounds(spec, x, format_double(x));
    }
    case ParamType::IntList:
      for (auto x : std::get<std::vector<int64_t>>(value))
        if (auto e = check_bounds(spec, static_cast<double>(x), std::to_string(x))) return e;
      return std::nullopt;
    case ParamType::FloatList:
      for (auto x : std::get<std::vector<double>>(value))
        if (auto e = check_bounds(spec, x, format_double(x))) return e;
      return std::nullopt;
    case ParamType::String:
      return check_choice(spec, std::get<std::string>(value));
    case ParamType::StringList:
      for (const auto& x : std::get<std::vector<std::string>>(value))
        if (auto e = check_choice(spec, x)) return e;
      return std::nullopt;
    case ParamType::Bool:
      return std::nullopt;
  }
  return std::nullopt;
}

const ParamValue& Params::at(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    std::vector<std::string> known;
    for (const auto& [k, v] : values_) known.push_back(k);
    throw InvalidArgument("no parameter '" + std::string(name) + "' (have: " + join(known) + ")");
  }
  return it->second;
}

namespace {
template <class T>
const T& typed(const Params& p, std::string_view name, ParamType want) {
  const ParamValue& v = p.at(name);
  if (const T* x = std::get_if<T>(&v)) return *x;
  throw InvalidArgument("parameter '" + std::string(name) + "' is a " +
                        std::string(param_type_name(param_type_of(v))) + ", not a " +
                        std::string(param_type_name(want)));
}
}  // namespace

bool Params::get_bool(std::string_view n) const { return typed<bool>(*this, n, ParamType::Bool); }
int64_t Params::get_int(std::string_view n) const {
  return typed<int64_t>(*this, n, ParamType::Int);
}
double Params::get_float(std::string_view n) const {
  return typed<double>(*this, n, ParamType::Float);
}
const std::string& Params::get_string(std::string_view n) const {
  return typed<std::string>(*this, n, ParamType::String);
}
const std::vector<int64_t>& Params::get_int_list(std::string_view n) const {
  return typed<std::vector<int64_t>>(*this, n, ParamType::IntList);
}
const std::vector<double>& Params::get_float_list(std::string_view n) const {
  return typed<std::vector<double>>(*this, n, ParamType::FloatList);
}
const std::vector<std::string>& Params::get_string_list(std::string_view n) const {
  return typed<std::vector<std::string>>(*this, n, ParamType::StringList);
}

Params Params::with_defaults(const std::vector<ParamSpec>& specs, const Params& given) {
  Params out;
  for (const auto& s : specs) out.set(s.name, s.default_value);
  for (const auto& [k, v] : given.values()) out.set(k, v);
  return out;
}

Params Params::checked(const std::vector<ParamSpec>& specs, const Params& given,
                       const std::string& owner) {
  std::vector<std::string> valid;
  valid.reserve(specs.size());
  for (const auto& s : specs) valid.push_back(s.name);
  for (const auto& entry : given.values()) {
    // Not a structured binding: clang before 16 cannot capture one in a lambda (the clang preset).
    const std::string& name = entry.first;
    auto it = std::find_if(specs.begin(), specs.end(),
                           [&](const ParamSpec& s) { return s.name == name; });
    if (it == specs.end()) {
      std::string msg = "unknown parameter '" + name + "' for " + owner;
      const std::string guess = did_you_mean_clause(name, valid);
      msg += guess.empty() ? "." : guess;  // the guess ends in '?'
      throw InvalidArgument(msg + " Valid parameters: " + join(valid));
    }
    if (auto err = check_param(*it, entry.second)) throw InvalidArgument(owner + ": " + *err);
  }
  return with_defaults(specs, given);
}

}  // namespace lithe
