// Parameters and parameter specifications across the boundary.
#include <string>

#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"

namespace lithe::bridge {

lithe_value value_to_c(const ParamValue& v, std::vector<lithe_str>& strings) {
  lithe_value c{};
  c.type = static_cast<uint32_t>(param_type_of(v));
  switch (param_type_of(v)) {
    case ParamType::Bool:
      c.boolean = std::get<bool>(v) ? 1 : 0;
      break;
    case ParamType::Int:
      c.integer = std::get<int64_t>(v);
      break;
    case ParamType::Float:
      c.real = std::get<double>(v);
      break;
    case ParamType::String:
      c.string = to_c(std::get<std::string>(v));
      break;
    case ParamType::IntList: {
      const auto& l = std::get<std::vector<int64_t>>(v);
      c.ints = l.data();
      c.count = l.size();
      break;
    }
    case ParamType::FloatList: {
      const auto& l = std::get<std::vector<double>>(v);
      c.reals = l.data();
      c.count = l.size();
      break;
    }
    case ParamType::StringList: {
      const auto& l = std::get<std::vector<std::string>>(v);
      strings.clear();
      for (const auto& s : l) strings.push_back(to_c(s));
      c.strings = strings.data();
      c.count = strings.size();
      break;
    }
  }
  return c;
}

ParamValue value_from_c(const lithe_value& c) {
  switch (static_cast<ParamType>(c.type)) {
    case ParamType::Bool:
      return c.boolean != 0;
    case ParamType::Int:
      return c.integer;
    case ParamType::Float:
      return c.real;
    case ParamType::String:
      return std::string(from_c(c.string));
    case ParamType::IntList:
      return std::vector<int64_t>(c.ints, c.ints + (c.ints ? c.count : 0));
    case ParamType::FloatList:
      return std::vector<double>(c.reals, c.reals + (c.reals ? c.count : 0));
    case ParamType::StringList: {
      std::vector<std::string> out;
      for (uint64_t i = 0; c.strings && i < c.count; ++i) out.emplace_back(from_c(c.strings[i]));
      return out;
    }
  }
  throw InvalidArgument("parameter value of unknown type " + std::to_string(c.type));
}

CParams::CParams(const Params& params) {
  items_.reserve(params.size());
  string_lists_.resize(params.size());
  size_t i = 0;
  for (const auto& [name, value] : params.values()) {
    lithe_param p{};
    p.name = to_c(name);
    p.value = value_to_c(value, string_lists_[i++]);
    items_.push_back(p);
  }
  c_.items = items_.data();
  c_.count = items_.size();
}

Params from_c(const lithe_params* params) {
  Params out;
  if (params == nullptr) return out;
  for (uint64_t i = 0; i < params->count; ++i)
    out.set(std::string(from_c(params->items[i].name)), value_from_c(params->items[i].value));
  return out;
}

CParamSpecs::CParamSpecs(const std::vector<ParamSpec>& specs) {
  choices_.resize(specs.size());
  default_lists_.resize(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    const ParamSpec& s = specs[i];
    lithe_param_spec c{};
    c.name = s.name.c_str();
    c.type = static_cast<uint32_t>(s.type);
    c.flags = s.allow_nonfinite ? LITHE_PARAM_ALLOW_NONFINITE : 0u;
    c.doc = s.doc.c_str();
    c.default_value = value_to_c(s.default_value, default_lists_[i]);
    for (const auto& ch : s.choices) choices_[i].push_back(to_c(ch));
    c.choices = choices_[i].empty() ? nullptr : choices_[i].data();
    c.n_choices = choices_[i].size();
    c.has_min = s.min.has_value();
    c.has_max = s.max.has_value();
    c.min = s.min.value_or(0.0);
    c.max = s.max.value_or(0.0);
    c_.push_back(c);
  }
}

ParamSpec spec_from_c(const lithe_param_spec& c) {
  ParamSpec s;
  s.name = c.name ? c.name : "";
  s.type = static_cast<ParamType>(c.type);
  s.doc = c.doc ? c.doc : "";
  s.default_value = value_from_c(c.default_value);
  for (uint64_t i = 0; c.choices && i < c.n_choices; ++i)
    s.choices.emplace_back(from_c(c.choices[i]));
  if (c.has_min) s.min = c.min;
  if (c.has_max) s.max = c.max;
  s.allow_nonfinite = (c.flags & LITHE_PARAM_ALLOW_NONFINITE) != 0;
  return s;
}

}  // namespace lithe::bridge
