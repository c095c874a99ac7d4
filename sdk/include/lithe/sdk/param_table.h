// lithe SDK: a plugin's parameters declared once. Each entry binds a ParamSpec to the member of
// the plugin's typed config that it fills, so info()'s parameter list (specs()), the config
// (read()) and the docs' tables (generated from `lithe plugins`) come from the same lines:
//
//   struct Config { double grasp_success; Mode mode; };
//   const lithe::ParamTable<Config>& table() {
//     static const auto declared = [] {
//       lithe::ParamTable<Config> t;
//       t.add(lithe::param_float("grasp_success", 0.8, "doc", 0, 1), &Config::grasp_success);
//       t.add(lithe::param_string("mode", "fast", "doc", {"fast", "exact"}), &Config::mode,
//             {Mode::Fast, Mode::Exact});
//       return t;
//     }();
//     return declared;
//   }
//   info().params = table().specs();  Config c = table().read(params);
#ifndef LITHE_SDK_PARAM_TABLE_H_
#define LITHE_SDK_PARAM_TABLE_H_

#include <algorithm>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lithe/sdk/error.h"
#include "lithe/sdk/params.h"

namespace lithe {

namespace detail {
template <class T>
constexpr bool kIsStdVector = false;
template <class T, class A>
constexpr bool kIsStdVector<std::vector<T, A>> = true;

// One alternative of a parameter's value as a member of type M. A function template of its own,
// not the body of the generic lambda below: clang 14 instantiates discarded `if constexpr`
// branches that depend on a generic lambda's parameter together with the enclosing template's.
template <class M, class X>
M convert_param(const X& x, const std::string& name) {
  if constexpr (std::is_same_v<X, M>) {
    return x;
  } else if constexpr (std::is_arithmetic_v<X> && std::is_arithmetic_v<M>) {
    return static_cast<M>(x);
  } else if constexpr (kIsStdVector<X> && kIsStdVector<M>) {
    if constexpr (std::is_arithmetic_v<typename X::value_type> &&
                  std::is_arithmetic_v<typename M::value_type>) {
      M out;
      out.reserve(x.size());
      for (const auto& e : x) out.push_back(static_cast<typename M::value_type>(e));
      return out;
    } else {
      throw Error("parameter '" + name + "': its type does not fit the config member");
    }
  } else {
    throw Error("parameter '" + name + "': its type does not fit the config member");
  }
}

// A parameter's value as a member of type M: the same type, a number type it converts to
// (int -> int32_t or uint64_t, float -> float), or a list of such numbers.
template <class M>
M param_as(const ParamValue& value, const std::string& name) {
  return std::visit([&](const auto& x) -> M { return convert_param<M>(x, name); }, value);
}
}  // namespace detail

template <class Config>
class ParamTable {
 public:
  using Reader = std::function<void(Config&, const ParamValue&)>;

  // A parameter read into a member of its type (or a number type it converts to).
  template <class M>
  void add(ParamSpec spec, M Config::*member) {
    const std::string name = spec.name;
    (void)detail::param_as<M>(spec.default_value, name);  // a mismatch fails on first use
    add(std::move(spec), [member, name](Config& c, const ParamValue& v) {
      c.*member = detail::param_as<M>(v, name);
    });
  }
  // A parameter read into a member of a member (config.physics.accuracy).
  template <class S, class M>
  void add(ParamSpec spec, S Config::*outer, M S::*inner) {
    const std::string name = spec.name;
    (void)detail::param_as<M>(spec.default_value, name);
    add(std::move(spec), [outer, inner, name](Config& c, const ParamValue& v) {
      (c.*outer).*inner = detail::param_as<M>(v, name);
    });
  }
  // A string parameter read into an enum: values[i] for spec.choices[i].
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void add(ParamSpec spec, E Config::*member, std::vector<E> values) {
    if (values.size() != spec.choices.size())
      throw Error("parameter '" + spec.name + "': one value per choice");
    std::vector<std::string> choices = spec.choices;
    add(std::move(spec), [member, choices, values](Config& c, const ParamValue& v) {
      const auto& s = std::get<std::string>(v);
      const auto it = std::find(choices.begin(), choices.end(), s);
      c.*member = values[static_cast<size_t>(it - choices.begin())];  // checked: a choice
    });
  }
  // A parameter read by a function, for what one member cannot hold.
  void add(ParamSpec spec, Reader read) {
    specs_.push_back(std::move(spec));
    readers_.push_back(std::move(read));
  }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  // The config of checked parameters (every declared name present, as the host passes them and
  // Params::checked returns them).
  Config read(const Params& params, Config c = {}) const {
    for (size_t i = 0; i < specs_.size(); ++i) readers_[i](c, params.at(specs_[i].name));
    return c;
  }

 private:
  std::vector<ParamSpec> specs_;
  std::vector<Reader> readers_;
};

}  // namespace lithe

#endif  // LITHE_SDK_PARAM_TABLE_H_
