// lithe SDK bridge, internal: proxies, C handles seen as C++ objects whose failed calls throw
// lithe::PluginError. The host makes them for plugin instances; learner plugins (through the
// SDK code compiled into them) for the simulators and encoder they are given. Not installed.
//
// One construction and one ownership rule for all four kinds: a proxy is built from an
// Owned<Ref> and a label, and the Owned disposes of the handle exactly once, when the proxy
// dies or when its constructor throws.
#ifndef LITHE_SDK_DETAIL_PROXY_H_
#define LITHE_SDK_DETAIL_PROXY_H_

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/simulator.h"

namespace lithe::bridge {

// C references for the two kinds abi.h passes only as (self, api) pairs, in the same shape as
// lithe_simulator_ref and lithe_encoder_ref.
struct ActivityRef {
  lithe_activity* self;
  const lithe_activity_api* api;
};
struct LearnerRef {
  lithe_learner* self;
  const lithe_learner_api* api;
};

// Keeps whatever must outlive a handle (the loaded library, for plugin instances).
using KeepAlive = std::shared_ptr<const void>;

// A handle and how it is disposed of. Move-only; disposal happens once, in the destructor,
// before `keep` lets go of the library.
template <class Ref>
class Owned {
 public:
  using Release = std::function<void(const Ref&)>;
  // Destroyed through its api table (a plugin instance the host created).
  static Owned destroyed(Ref ref, KeepAlive keep = {}) {
    return Owned(
        ref, [](const Ref& r) { r.api->destroy(r.self); }, std::move(keep));
  }
  // Handed back to its maker (a learner's simulator goes back to the env source).
  static Owned released(Ref ref, Release release) { return Owned(ref, std::move(release), {}); }
  // Not disposed of: a view of a handle its maker keeps (a learner's view of the host's
  // encoder, valid for the call it was passed to).
  static Owned borrowed(Ref ref) { return Owned(ref, {}, {}); }

  Owned(Owned&& o) noexcept
      : ref_(o.ref_), release_(std::move(o.release_)), keep_(std::move(o.keep_)) {
    o.release_ = nullptr;
  }
  Owned& operator=(Owned&&) = delete;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (release_) release_(ref_);
  }
  const Ref& ref() const { return ref_; }

 private:
  Owned(Ref ref, Release release, KeepAlive keep)
      : ref_(ref), release_(std::move(release)), keep_(std::move(keep)) {}
  Ref ref_;
  Release release_;
  KeepAlive keep_;
};

class SimulatorProxy final : public Simulator {
 public:
  SimulatorProxy(Owned<lithe_simulator_ref> handle, std::string label);
  SimulatorProxy(const SimulatorProxy&) = delete;
  SimulatorProxy& operator=(const SimulatorProxy&) = delete;

  const Spaces& spaces() const override { return spaces_; }
  const StepResult& reset(uint64_t seed, const Params& options, uint32_t obs_parts) override;
  const StepResult& step(Action action, uint32_t obs_parts) override;
  lithe_simulator_ref plugin_handle() const override { return handle_.ref(); }
  const std::string& label() const { return label_; }

 private:
  Owned<lithe_simulator_ref> handle_;
  std::string label_;
  Spaces spaces_;
  StepResult result_;
};

class EncoderProxy final : public Encoder {
 public:
  EncoderProxy(Owned<lithe_encoder_ref> handle, std::string label);
  EncoderProxy(const EncoderProxy&) = delete;
  EncoderProxy& operator=(const EncoderProxy&) = delete;

  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return (caps_ & LITHE_ENCODER_SPARSE) != 0; }
  SparseVector encode_sparse(std::string_view text) override;
  bool needs_fit() const override { return (caps_ & LITHE_ENCODER_NEEDS_FIT) != 0; }
  void fit(const std::string_view* texts, size_t n) override;
  lithe_encoder_ref plugin_handle() const override { return handle_.ref(); }

 private:
  Owned<lithe_encoder_ref> handle_;
  std::string label_;
  size_t dim_ = 0;
  uint32_t caps_ = 0;
  std::vector<lithe_str> scratch_;
};

class ActivityProxy final : public Activity {
 public:
  ActivityProxy(Owned<ActivityRef> handle, std::string label);
  ActivityProxy(const ActivityProxy&) = delete;
  ActivityProxy& operator=(const ActivityProxy&) = delete;
  const ActivityData& data() const override { return data_; }

 private:
  Owned<ActivityRef> handle_;
  std::string label_;
  ActivityData data_;
};

class LearnerProxy final : public Learner {
 public:
  LearnerProxy(Owned<LearnerRef> handle, std::string label);
  LearnerProxy(const LearnerProxy&) = delete;
  LearnerProxy& operator=(const LearnerProxy&) = delete;

  // `envs` and `encoder` may be host C++ objects or proxies; proxies pass their C handle
  // (plugin_handle()) straight through so a learner talks to the simulator plugin directly.
  void train(EnvSource& envs, Encoder& encoder, const Budget& budget,
             TrainCallbacks& callbacks) override;
  Action act(const Spaces& spaces, const Observation& observation, const Info& info,
             Encoder& encoder, bool deterministic) override;
  void save(const std::string& path) override;
  void load(const std::string& path) override;
  void init_from(const std::string& path, const Params& options) override;

 private:
  Owned<LearnerRef> handle_;
  std::string label_;
};

// Non-owning C references to host-side C++ objects, valid while the object lives; the Owned
// frees the wrapper (not the object) when it dies.
Owned<lithe_simulator_ref> borrow_simulator(Simulator& sim);
Owned<lithe_encoder_ref> borrow_encoder(Encoder& enc);
// The object's own plugin handle when it has one (a proxy), else a borrowed wrapper.
Owned<lithe_simulator_ref> c_handle_of(Simulator& sim);
Owned<lithe_encoder_ref> c_handle_of(Encoder& enc);

// ---- the env source (sdk/src/bridge/env_source.cpp) ------------------------------------------

// A C env source over a C++ EnvSource (valid while both live). Simulators that are proxies
// are passed through as their own C handles.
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

// ---- learner callbacks (sdk/src/bridge/learner_callbacks.cpp) --------------------------------

// C callbacks over C++ TrainCallbacks, for the host: the callbacks' exceptions are parked and
// rethrown by rethrow_if_failed() once the plugin's call has returned, so nothing is thrown
// through the plugin's frames.
class CCallbacks {
 public:
  explicit CCallbacks(TrainCallbacks& callbacks) : callbacks_(&callbacks) {}
  CCallbacks(const CCallbacks&) = delete;
  CCallbacks& operator=(const CCallbacks&) = delete;
  lithe_train_callbacks get();
  void rethrow_if_failed() const;

 private:
  static int32_t on_episode(void* ctx, const lithe_episode_summary* e);
  static void on_update(void* ctx, const lithe_metric* m, uint64_t n);
  TrainCallbacks* callbacks_;
  std::exception_ptr error_;
  EpisodeSummary episode_;
  std::vector<Metric> metrics_;
};

// C++ TrainCallbacks over C ones, used inside learner plugins.
class CallbacksProxy final : public TrainCallbacks {
 public:
  explicit CallbacksProxy(lithe_train_callbacks c) : c_(c) {}
  bool on_episode(const EpisodeSummary& episode) override;
  void on_update(const std::vector<Metric>& metrics) override;

 private:
  lithe_train_callbacks c_;
};

}  // namespace lithe::bridge

#endif  // LITHE_SDK_DETAIL_PROXY_H_
