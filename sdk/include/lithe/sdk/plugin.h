// lithe SDK: declaring a plugin.
//
// A plugin library holds exactly one plugin. Write the class, give it a static info(), and
// register it with the macro for its kind, once, in one source file:
//
//   class MySimulator : public lithe::Simulator {
//    public:
//     static lithe::PluginInfo info() {
//       return {/*short_name=*/"my_sim", /*long_name=*/"My simulator", /*version=*/"1.0.0",
//               /*description=*/"What it simulates, in one line.",
//               /*params=*/{lithe::param_float("noise", 0.1, "action noise", 0, 1)}};
//     }
//     MySimulator(const lithe::ActivityData& activity, const lithe::Params& params);
//     ...
//   };
//   LITHE_SIMULATOR_PLUGIN(MySimulator)
//
// The macro writes the library's only exported symbol, the extern "C" lithe_plugin_entry,
// which returns the plain descriptor the host checks (ABI version, sizes, kind) before it
// calls any of your code. Every call into the plugin goes through wrappers that catch all
// exceptions, so throwing lithe::InvalidArgument("...") from a constructor is the right way
// to refuse bad input.
//
// Constructors by kind:
//   simulator: T(const lithe::ActivityData&, const lithe::Params&)
//   activity:  T(const lithe::Params&); optionally
//              static std::vector<std::string> list(const lithe::Params&)  (activities served)
//   encoder:   T(const lithe::Params&)
//   learner:   T(const lithe::Params&)
#ifndef LITHE_SDK_PLUGIN_H_
#define LITHE_SDK_PLUGIN_H_

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/bridge.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"

namespace lithe {

struct PluginInfo {
  std::string short_name;   // snake_case registry key
  std::string long_name;    // human name
  std::string version;      // the plugin's version, e.g. "1.0.0"
  std::string description;  // one line
  std::vector<ParamSpec> params;
  // Learners: the options init_from accepts (the learner checks them, e.g. with
  // Params::checked); `lithe plugins` lists them and the host checks them as it checks params.
  std::vector<ParamSpec> init_from_options = {};
};

namespace detail {

// Owns the descriptor and everything it points to, for as long as the library is loaded.
class DescriptorStorage {
 public:
  DescriptorStorage() = default;
  DescriptorStorage(const DescriptorStorage&) = delete;
  DescriptorStorage& operator=(const DescriptorStorage&) = delete;
  // Builds the descriptor from info(); nullptr if info() throws, after printing why to stderr.
  const lithe_plugin_descriptor* build(Kind kind, PluginInfo (*info)(), const void* api,
                                       uint64_t api_size) noexcept;

 private:
  PluginInfo info_;
  std::unique_ptr<bridge::CParamSpecs> specs_, options_;
  lithe_plugin_descriptor descriptor_{};
};

template <class T, class = void>
struct HasList : std::false_type {};
template <class T>
struct HasList<T, std::void_t<decltype(T::list(std::declval<const Params&>()))>> : std::true_type {
};

template <class T>
struct SimulatorPlugin {
  static_assert(std::is_base_of_v<Simulator, T>, "a simulator plugin derives from Simulator");
  static lithe_status create(const lithe_params* params, const lithe_activity_desc* activity,
                             lithe_simulator** out, lithe_error_sink err) noexcept {
    return bridge::guard(err, [&] {
      if (activity == nullptr) throw InvalidArgument("no activity given");
      auto sim = std::make_unique<T>(bridge::from_c(*activity), bridge::from_c(params));
      *out = bridge::wrap_simulator(sim.release(), /*owned=*/true);
    });
  }
  static const lithe_plugin_descriptor* descriptor() noexcept {
    static const lithe_simulator_api api = [] {
      lithe_simulator_api a = bridge::simulator_api_base();
      a.create = &create;
      return a;
    }();
    static DescriptorStorage storage;
    static const lithe_plugin_descriptor* d =
        storage.build(Kind::Simulator, &T::info, &api, sizeof(api));
    return d;
  }
};

template <class T>
struct ActivityPlugin {
  static_assert(std::is_base_of_v<Activity, T>, "an activity plugin derives from Activity");
  static lithe_status list(const lithe_params* params, lithe_string_sink names,
                           lithe_error_sink err) noexcept {
    return bridge::guard(err, [&] {
      std::vector<std::string> served;
      if constexpr (HasList<T>::value) {
        served = T::list(bridge::from_c(params));
      } else {
        served.push_back(T(bridge::from_c(params)).data().name);
      }
      for (const auto& s : served) names.push(names.ctx, s.data(), s.size());
    });
  }
  static lithe_status create(const lithe_params* params, lithe_activity** out,
                             lithe_error_sink err) noexcept {
    return bridge::guard(err, [&] {
      auto act = std::make_unique<T>(bridge::from_c(params));
      *out = bridge::wrap_activity(act.release(), /*owned=*/true);
    });
  }
  static const lithe_plugin_descriptor* descriptor() noexcept {
    static const lithe_activity_api api = [] {
      lithe_activity_api a = bridge::activity_api_base();
      a.list = &list;
      a.create = &create;
      return a;
    }();
    static DescriptorStorage storage;
    static const lithe_plugin_descriptor* d =
        storage.build(Kind::Activity, &T::info, &api, sizeof(api));
    return d;
  }
};

template <class T>
struct EncoderPlugin {
  static_assert(std::is_base_of_v<Encoder, T>, "an encoder plugin derives from Encoder");
  static lithe_status create(const lithe_params* params, lithe_encoder** out,
                             lithe_error_sink err) noexcept {
    return bridge::guard(err, [&] {
      auto enc = std::make_unique<T>(bridge::from_c(params));
      *out = bridge::wrap_encoder(enc.release(), /*owned=*/true);
    });
  }
  static const lithe_plugin_descriptor* descriptor() noexcept {
    static const lithe_encoder_api api = [] {
      lithe_encoder_api a = bridge::encoder_api_base();
      a.create = &create;
      return a;
    }();
    static DescriptorStorage storage;
    static const lithe_plugin_descriptor* d =
        storage.build(Kind::Encoder, &T::info, &api, sizeof(api));
    return d;
  }
};

template <class T>
struct LearnerPlugin {
  static_assert(std::is_base_of_v<Learner, T>, "a learner plugin derives from Learner");
  static lithe_status create(const lithe_params* params, lithe_learner** out,
                             lithe_error_sink err) noexcept {
    return bridge::guard(err, [&] {
      auto learner = std::make_unique<T>(bridge::from_c(params));
      *out = bridge::wrap_learner(learner.release(), /*owned=*/true);
    });
  }
  static const lithe_plugin_descriptor* descriptor() noexcept {
    static const lithe_learner_api api = [] {
      lithe_learner_api a = bridge::learner_api_base();
      a.create = &create;
      return a;
    }();
    static DescriptorStorage storage;
    static const lithe_plugin_descriptor* d =
        storage.build(Kind::Learner, &T::info, &api, sizeof(api));
    return d;
  }
};

}  // namespace detail
}  // namespace lithe

// The library's one exported symbol. Use the kind-specific macros below.
#define LITHE_DEFINE_PLUGIN_ENTRY(...)                                              \
  extern "C" LITHE_EXPORT const lithe_plugin_descriptor* lithe_plugin_entry(void) { \
    return __VA_ARGS__::descriptor();                                               \
  }

#define LITHE_SIMULATOR_PLUGIN(T) LITHE_DEFINE_PLUGIN_ENTRY(::lithe::detail::SimulatorPlugin<T>)
#define LITHE_ACTIVITY_PLUGIN(T) LITHE_DEFINE_PLUGIN_ENTRY(::lithe::detail::ActivityPlugin<T>)
#define LITHE_ENCODER_PLUGIN(T) LITHE_DEFINE_PLUGIN_ENTRY(::lithe::detail::EncoderPlugin<T>)
#define LITHE_LEARNER_PLUGIN(T) LITHE_DEFINE_PLUGIN_ENTRY(::lithe::detail::LearnerPlugin<T>)

#endif  // LITHE_SDK_PLUGIN_H_
