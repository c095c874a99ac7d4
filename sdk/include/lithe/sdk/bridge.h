// lithe SDK bridge, export side: what the plugin macros (plugin.h) compile into every plugin to
// turn a C++ object into a C handle + api table, catching every exception at the boundary.
//
// Plugin authors include plugin.h, never this header. The host's side of the bridge (proxies
// that turn C handles back into C++ objects, the C views of host data) is in
// lithe/sdk/detail/, which is not installed.
#ifndef LITHE_SDK_BRIDGE_H_
#define LITHE_SDK_BRIDGE_H_

#include <string_view>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"

namespace lithe::bridge {

inline lithe_str to_c(std::string_view s) { return lithe_str{s.data(), s.size()}; }
inline std::string_view from_c(lithe_str s) {
  return s.data == nullptr ? std::string_view() : std::string_view(s.data, s.size);
}

// ---- errors (sdk/src/bridge/errors.cpp) ------------------------------------------------------

void report(lithe_error_sink err, lithe_status code, std::string_view message);
// The status for the exception currently being handled; reports its message to err.
lithe_status report_current_exception(lithe_error_sink err) noexcept;

// Runs f(); any exception becomes a status code and one report to err. Never throws.
template <class F>
lithe_status guard(lithe_error_sink err, F&& f) noexcept {
  try {
    f();
    return LITHE_OK;
  } catch (...) {
    return report_current_exception(err);
  }
}

// ---- parameters (sdk/src/bridge/c_params.cpp) ------------------------------------------------

Params from_c(const lithe_params* params);

// lithe_param_spec array over ParamSpecs (the specs must outlive it).
class CParamSpecs {
 public:
  explicit CParamSpecs(const std::vector<ParamSpec>& specs);
  CParamSpecs(const CParamSpecs&) = delete;
  CParamSpecs& operator=(const CParamSpecs&) = delete;
  const lithe_param_spec* data() const { return c_.data(); }
  size_t size() const { return c_.size(); }

 private:
  std::vector<lithe_param_spec> c_;
  std::vector<std::vector<lithe_str>> choices_;
  std::vector<std::vector<lithe_str>> default_lists_;
};

// ---- activities (sdk/src/bridge/c_activity.cpp) ----------------------------------------------

// Refuses a description of another struct_size (docs/abi.md) or a malformed goal.
ActivityData from_c(const lithe_activity_desc& desc);

// ---- export: C++ object -> C handle (sdk/src/bridge/export.cpp) ------------------------------

// The api tables below have every function but create filled in; plugin.h sets create.
// Handles made by wrap_* own the object when `owned` (then they delete it, also when wrap_*
// throws). wrap_encoder asks the encoder its dim() and capabilities once, here, so that a
// throwing dim() fails the guarded call that wraps it (create) with the plugin's message.
lithe_simulator_api simulator_api_base();
lithe_simulator* wrap_simulator(Simulator* sim, bool owned);
lithe_encoder_api encoder_api_base();
lithe_encoder* wrap_encoder(Encoder* enc, bool owned);
lithe_activity_api activity_api_base();
lithe_activity* wrap_activity(Activity* act, bool owned);
lithe_learner_api learner_api_base();
lithe_learner* wrap_learner(Learner* learner, bool owned);

}  // namespace lithe::bridge

#endif  // LITHE_SDK_BRIDGE_H_
