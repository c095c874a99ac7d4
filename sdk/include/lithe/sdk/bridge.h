// lithe SDK bridge: conversions between the C boundary (abi.h) and the C++ interfaces.
//
// Two directions, both compiled into whoever needs them (host and every plugin link lithe_sdk):
//  - export: wrap a C++ object (Simulator, Encoder, ...) as a C handle + api table, catching
//    every exception at the boundary. The plugin macros use this; the host uses it to hand its
//    own C++ objects to plugins.
//  - proxy: wrap a C handle + api table as a C++ object whose failed calls throw
//    lithe::PluginError. The host uses this for plugin instances; learner plugins use it for
//    the simulators and encoder they are given.
//
// Plugin authors normally never include this header.
#ifndef LITHE_SDK_BRIDGE_H_
#define LITHE_SDK_BRIDGE_H_

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"
#include "lithe/sdk/types.h"

namespace lithe::bridge {

inline lithe_str to_c(std::string_view s) { return lithe_str{s.data(), s.size()}; }
inline std::string_view from_c(lithe_str s) {
  return s.data == nullptr ? std::string_view() : std::string_view(s.data, s.size);
}

// ---- errors --------------------------------------------------------------------------------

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

// Collects what a callee reports, for the caller to turn into an exception.
class ErrorCollector {
 public:
  lithe_error_sink sink();
  lithe_status code() const { return code_; }
  const std::string& message() const { return message_; }
  // Throws PluginError(label, message, status) when status != LITHE_OK.
  void check(lithe_status status, const std::string& label) const;

 private:
  static void on_report(void* ctx, lithe_status code, const char* message, uint64_t size);
  lithe_status code_ = LITHE_OK;
  std::string message_;
};

// Collects strings pushed through a lithe_string_sink.
class StringCollector {
 public:
  lithe_string_sink sink();
  std::vector<std::string> strings;

 private:
  static void on_push(void* ctx, const char* text, uint64_t size);
};

// ---- parameters ----------------------------------------------------------------------------

// A lithe_params view over a Params (the Params must outlive it).
class CParams {
 public:
  explicit CParams(const Params& params);
  CParams(const CParams&) = delete;
  CParams& operator=(const CParams&) = delete;
  const lithe_params* get() const { return &c_; }

 private:
  std::vector<lithe_param> items_;
  std::vector<std::vector<lithe_str>> string_lists_;
  lithe_params c_{};
};
Params from_c(const lithe_params* params);

lithe_value value_to_c(const ParamValue& v, std::vector<lithe_str>& string_list_storage);
ParamValue value_from_c(const lithe_value& v);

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
ParamSpec spec_from_c(const lithe_param_spec& spec);

// ---- activities ----------------------------------------------------------------------------

// A lithe_activity_desc view over an ActivityData (the data must outlive it).
class CActivity {
 public:
  explicit CActivity(const ActivityData& data);
  CActivity(const CActivity&) = delete;
  CActivity& operator=(const CActivity&) = delete;
  const lithe_activity_desc* get() const { return &c_; }

 private:
  std::vector<lithe_object_desc> objects_;
  std::vector<lithe_str> rooms_;
  std::vector<lithe_str> variables_;
  std::vector<lithe_formula_node> nodes_;
  std::vector<lithe_option> options_;
  std::vector<lithe_category_desc> categories_;
  lithe_activity_desc c_{};
};
ActivityData from_c(const lithe_activity_desc& desc);

// ---- simulator results ---------------------------------------------------------------------

// C views over a Spaces / StepResult (which must outlive the view until the next assign).
class CSpaces {
 public:
  void assign(const Spaces& spaces);
  const lithe_spaces* get() const { return &c_; }

 private:
  std::vector<lithe_str> primitive_names_, object_names_;
  lithe_spaces c_{};
};
Spaces from_c(const lithe_spaces& spaces);

void observation_to_c(const Observation& obs, lithe_observation& out);
void info_to_c(const Info& info, std::vector<lithe_metric>& metric_storage, lithe_info& out);
void observation_from_c(const lithe_observation& obs, Observation& out);
void info_from_c(const lithe_info& info, Info& out);

class CStepResult {
 public:
  void assign(const StepResult& result);
  const lithe_step_result* get() const { return &c_; }

 private:
  std::vector<lithe_metric> metrics_;
  lithe_step_result c_{};
};
// Copies into out, reusing its buffers.
void from_c(const lithe_step_result& result, StepResult& out);

// ---- export: C++ object -> C handle --------------------------------------------------------

// The api tables below have every function but create filled in; plugin.h sets create.
// Handles made by wrap_* own the object when `owned`.
lithe_simulator_api simulator_api_base();
lithe_simulator* wrap_simulator(Simulator* sim, bool owned);
lithe_encoder_api encoder_api_base();
lithe_encoder* wrap_encoder(Encoder* enc, bool owned);
lithe_activity_api activity_api_base();
lithe_activity* wrap_activity(Activity* act, bool owned);
lithe_learner_api learner_api_base();
lithe_learner* wrap_learner(Learner* learner, bool owned);

// Non-owning C references to host-side C++ objects, valid while the object lives.
lithe_simulator_ref borrow_simulator(Simulator& sim);
lithe_encoder_ref borrow_encoder(Encoder& enc);
// Releases a reference made by borrow_* (frees the wrapper, not the object).
void release_borrowed(lithe_simulator_ref ref);
void release_borrowed(lithe_encoder_ref ref);

// ---- proxy: C handle -> C++ object ---------------------------------------------------------

// Keeps whatever must outlive a proxy (the loaded library, for plugin instances).
using KeepAlive = std::shared_ptr<const void>;

class SimulatorProxy final : public Simulator {
 public:
  // `release` disposes of the handle (default: api->destroy).
  SimulatorProxy(lithe_simulator_ref ref, std::string label, KeepAlive keep = {},
                 std::function<void(lithe_simulator_ref)> release = {});
  ~SimulatorProxy() override;
  SimulatorProxy(const SimulatorProxy&) = delete;
  SimulatorProxy& operator=(const SimulatorProxy&) = delete;

  const Spaces& spaces() const override { return spaces_; }
  const StepResult& reset(uint64_t seed, const Params& options, uint32_t obs_parts) override;
  const StepResult& step(Action action, uint32_t obs_parts) override;
  lithe_simulator_ref ref() const { return ref_; }
  const std::string& label() const { return label_; }

 private:
  lithe_simulator_ref ref_;
  std::string label_;
  KeepAlive keep_;
  std::function<void(lithe_simulator_ref)> release_;
  Spaces spaces_;
  StepResult result_;
};

class EncoderProxy final : public Encoder {
 public:
  EncoderProxy(lithe_encoder_ref ref, std::string label, KeepAlive keep = {});
  ~EncoderProxy() override;
  EncoderProxy(const EncoderProxy&) = delete;
  EncoderProxy& operator=(const EncoderProxy&) = delete;

  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return (caps_ & LITHE_ENCODER_SPARSE) != 0; }
  SparseVector encode_sparse(std::string_view text) override;
  bool needs_fit() const override { return (caps_ & LITHE_ENCODER_NEEDS_FIT) != 0; }
  void fit(const std::string_view* texts, size_t n) override;
  lithe_encoder_ref ref() const { return ref_; }
  // When `owned` is false the proxy does not destroy the handle (a learner's view of the
  // host's encoder).
  void set_owned(bool owned) { owned_ = owned; }

 private:
  lithe_encoder_ref ref_;
  std::string label_;
  KeepAlive keep_;
  size_t dim_ = 0;
  uint32_t caps_ = 0;
  bool owned_ = true;
  std::vector<lithe_str> scratch_;
};

class ActivityProxy final : public Activity {
 public:
  ActivityProxy(lithe_activity* self, const lithe_activity_api* api, std::string label,
                KeepAlive keep = {});
  ~ActivityProxy() override;
  ActivityProxy(const ActivityProxy&) = delete;
  ActivityProxy& operator=(const ActivityProxy&) = delete;
  const ActivityData& data() const override { return data_; }

 private:
  lithe_activity* self_;
  const lithe_activity_api* api_;
  std::string label_;
  KeepAlive keep_;
  ActivityData data_;
};

class LearnerProxy final : public Learner {
 public:
  LearnerProxy(lithe_learner* self, const lithe_learner_api* api, std::string label,
               KeepAlive keep = {});
  ~LearnerProxy() override;
  LearnerProxy(const LearnerProxy&) = delete;
  LearnerProxy& operator=(const LearnerProxy&) = delete;

  // `envs` and `encoder` may be host C++ objects or proxies; proxies pass their C handle
  // straight through so a learner talks to the simulator plugin directly.
  void train(EnvSource& envs, Encoder& encoder, const Budget& budget,
             TrainCallbacks& callbacks) override;
  Action act(const Spaces& spaces, const Observation& observation, const Info& info,
             Encoder& encoder, bool deterministic) override;
  void save(const std::string& path) override;
  void load(const std::string& path) override;
  void init_from(const std::string& path, const Params& options) override;

 private:
  lithe_learner* self_;
  const lithe_learner_api* api_;
  std::string label_;
  KeepAlive keep_;
};

// A C env source over a C++ EnvSource (valid while both live). Simulators that are
// SimulatorProxy instances are passed through as their own C handles.
class CEnvSource {
 public:
  explicit CEnvSource(EnvSource& envs);
  CEnvSource(const CEnvSource&) = delete;
  CEnvSource& operator=(const CEnvSource&) = delete;
  ~CEnvSource();
  lithe_env_source get();

 private:
  static lithe_status make(void* ctx, lithe_simulator_ref* out, lithe_error_sink err);
  static void release(void* ctx, lithe_simulator_ref sim);
  EnvSource& envs_;
  struct Made;
  std::vector<std::unique_ptr<Made>> made_;
};

// A C++ EnvSource over a C one, used inside learner plugins.
class EnvSourceProxy final : public EnvSource {
 public:
  explicit EnvSourceProxy(lithe_env_source source) : source_(source) {}
  std::unique_ptr<Simulator> make() override;

 private:
  lithe_env_source source_;
};

// C callbacks over C++ TrainCallbacks, and back.
lithe_train_callbacks callbacks_to_c(TrainCallbacks& callbacks);
class CallbacksProxy final : public TrainCallbacks {
 public:
  explicit CallbacksProxy(lithe_train_callbacks c) : c_(c) {}
  bool on_episode(const EpisodeSummary& episode) override;
  void on_update(const std::vector<Metric>& metrics) override;

 private:
  lithe_train_callbacks c_;
};

}  // namespace lithe::bridge

#endif  // LITHE_SDK_BRIDGE_H_
