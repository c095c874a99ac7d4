// Proxies: C handles as C++ objects. A failed call throws PluginError with the plugin's label,
// its own message and its status; what the proxy cannot convert of what the plugin returned is
// reported the same way (it is the plugin's fault), with the converter's message.
#include <exception>
#include <string>

#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"

namespace lithe::bridge {

namespace {

// Runs a conversion of data a plugin returned; its failure becomes the plugin's PluginError.
template <class F>
void convert(const std::string& label, F&& f) {
  try {
    f();
  } catch (const PluginError&) {
    throw;
  } catch (const Error& e) {
    throw PluginError(label, e.what(), e.code());
  } catch (const std::exception& e) {
    throw PluginError(label, e.what(), LITHE_ERROR_RUNTIME);
  }
}

}  // namespace

SimulatorProxy::SimulatorProxy(Owned<lithe_simulator_ref> handle, std::string label)
    : handle_(std::move(handle)), label_(std::move(label)) {
  const lithe_spaces* s = nullptr;
  ErrorCollector ec;
  ec.check(handle_.ref().api->spaces(handle_.ref().self, &s, ec.sink()), label_);
  convert(label_, [&] { spaces_ = from_c(*s); });
}

const StepResult& SimulatorProxy::reset(uint64_t seed, const Params& options, uint32_t parts) {
  CParams c(options);
  const lithe_step_result* r = nullptr;
  ErrorCollector ec;
  const lithe_simulator_ref& h = handle_.ref();
  ec.check(h.api->reset(h.self, seed, c.get(), parts, &r, ec.sink()), label_);
  convert(label_, [&] { from_c(*r, result_); });
  return result_;
}

const StepResult& SimulatorProxy::step(Action action, uint32_t parts) {
  const lithe_step_result* r = nullptr;
  ErrorCollector ec;
  const lithe_simulator_ref& h = handle_.ref();
  ec.check(h.api->step(h.self, lithe_action{action.primitive, action.object}, parts, &r, ec.sink()),
           label_);
  convert(label_, [&] { from_c(*r, result_); });
  return result_;
}

EncoderProxy::EncoderProxy(Owned<lithe_encoder_ref> handle, std::string label)
    : handle_(std::move(handle)), label_(std::move(label)) {
  dim_ = handle_.ref().api->dim(handle_.ref().self);
  caps_ = handle_.ref().api->capabilities(handle_.ref().self);
}

void EncoderProxy::encode(const std::string_view* texts, size_t n, float* out) {
  scratch_.resize(n);
  for (size_t i = 0; i < n; ++i) scratch_[i] = to_c(texts[i]);
  ErrorCollector ec;
  const lithe_encoder_ref& h = handle_.ref();
  ec.check(h.api->encode(h.self, scratch_.data(), n, out, ec.sink()), label_);
}

SparseVector EncoderProxy::encode_sparse(std::string_view text) {
  lithe_sparse_vector v{};
  ErrorCollector ec;
  const lithe_encoder_ref& h = handle_.ref();
  ec.check(h.api->encode_sparse(h.self, to_c(text), &v, ec.sink()), label_);
  SparseVector out;
  convert(label_, [&] {
    out.indices.assign(v.indices, v.indices + (v.indices ? v.count : 0));
    out.values.assign(v.values, v.values + (v.values ? v.count : 0));
  });
  return out;
}

void EncoderProxy::fit(const std::string_view* texts, size_t n) {
  scratch_.resize(n);
  for (size_t i = 0; i < n; ++i) scratch_[i] = to_c(texts[i]);
  ErrorCollector ec;
  const lithe_encoder_ref& h = handle_.ref();
  ec.check(h.api->fit(h.self, scratch_.data(), n, ec.sink()), label_);
  // Fitting may change them (a vocabulary's size).
  dim_ = h.api->dim(h.self);
  caps_ = h.api->capabilities(h.self);
}

ActivityProxy::ActivityProxy(Owned<ActivityRef> handle, std::string label)
    : handle_(std::move(handle)), label_(std::move(label)) {
  const lithe_activity_desc* d = nullptr;
  ErrorCollector ec;
  ec.check(handle_.ref().api->describe(handle_.ref().self, &d, ec.sink()), label_);
  convert(label_, [&] { data_ = from_c(*d); });
}

LearnerProxy::LearnerProxy(Owned<LearnerRef> handle, std::string label)
    : handle_(std::move(handle)), label_(std::move(label)) {}

void LearnerProxy::train(EnvSource& envs, Encoder& encoder, const Budget& budget,
                         TrainCallbacks& callbacks) {
  CEnvSource source(envs);
  Owned<lithe_encoder_ref> enc = c_handle_of(encoder);
  CCallbacks cb(callbacks);
  ErrorCollector ec;
  const LearnerRef& h = handle_.ref();
  const lithe_status status =
      h.api->train(h.self, source.get(), enc.ref(),
                   lithe_budget{budget.max_steps, budget.max_episodes}, cb.get(), ec.sink());
  cb.rethrow_if_failed();
  ec.check(status, label_);
}

Action LearnerProxy::act(const Spaces& spaces, const Observation& observation, const Info& info,
                         Encoder& encoder, bool deterministic) {
  CSpaces s;
  s.assign(spaces);
  lithe_observation o{};
  observation_to_c(observation, o);
  std::vector<lithe_metric> metrics;
  lithe_info i{};
  info_to_c(info, metrics, i);
  Owned<lithe_encoder_ref> enc = c_handle_of(encoder);
  lithe_action a{};
  ErrorCollector ec;
  const LearnerRef& h = handle_.ref();
  ec.check(h.api->act(h.self, s.get(), &o, &i, enc.ref(), deterministic ? 1 : 0, &a, ec.sink()),
           label_);
  return Action{a.primitive, a.object};
}

void LearnerProxy::save(const std::string& path) {
  ErrorCollector ec;
  ec.check(handle_.ref().api->save(handle_.ref().self, to_c(path), ec.sink()), label_);
}

void LearnerProxy::load(const std::string& path) {
  ErrorCollector ec;
  ec.check(handle_.ref().api->load(handle_.ref().self, to_c(path), ec.sink()), label_);
}

void LearnerProxy::init_from(const std::string& path, const Params& options) {
  CParams c(options);
  ErrorCollector ec;
  ec.check(handle_.ref().api->init_from(handle_.ref().self, to_c(path), c.get(), ec.sink()),
           label_);
}

}  // namespace lithe::bridge
