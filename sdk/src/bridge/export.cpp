// Export: C++ objects as C handles + api tables. Every function catches every exception at the
// boundary (guard) and reports it through the caller's error sink.
#include <memory>
#include <string>

#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"

namespace lithe::bridge {

namespace {

template <class T>
struct Handle {
  T* object;
  bool owned;
  Handle(T* o, bool own) : object(o), owned(own) {}
  ~Handle() {
    if (owned) delete object;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  void ready() {}  // what a kind asks its object once the handle exists
};

// Makes the handle; an owned object is deleted if that fails.
template <class H, class T>
H* new_handle(T* object, bool owned) {
  std::unique_ptr<T> keep(owned ? object : nullptr);
  auto h = std::make_unique<H>(object, false);
  h->ready();
  h->owned = owned;
  (void)keep.release();  // owned by the handle now
  return h.release();
}

// ---- simulators ----

struct SimulatorHandle : Handle<Simulator> {
  using Handle::Handle;
  bool spaces_ready = false;
  CSpaces spaces;
  CStepResult result;
};

SimulatorHandle* sim_handle(lithe_simulator* s) { return reinterpret_cast<SimulatorHandle*>(s); }

lithe_status sim_spaces(lithe_simulator* self, const lithe_spaces** out, lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = sim_handle(self);
    if (!h->spaces_ready) {
      h->spaces.assign(h->object->spaces());
      h->spaces_ready = true;
    }
    *out = h->spaces.get();
  });
}

lithe_status sim_reset(lithe_simulator* self, uint64_t seed, const lithe_params* options,
                       uint32_t parts, const lithe_step_result** out, lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = sim_handle(self);
    h->result.assign(h->object->reset(seed, from_c(options), parts));
    *out = h->result.get();
  });
}

lithe_status sim_step(lithe_simulator* self, lithe_action action, uint32_t parts,
                      const lithe_step_result** out, lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = sim_handle(self);
    h->result.assign(h->object->step(Action{action.primitive, action.object}, parts));
    *out = h->result.get();
  });
}

void sim_destroy(lithe_simulator* self) { delete sim_handle(self); }

// ---- encoders ----

uint32_t capabilities_of(const Encoder& e) {
  return (e.has_sparse() ? LITHE_ENCODER_SPARSE : 0u) |
         (e.needs_fit() ? LITHE_ENCODER_NEEDS_FIT : 0u);
}

// dim and capabilities have no error sink in the C api: they are asked here, when the handle
// is made (inside the guarded create) and after fit, the only call that may change them, so an
// encoder that throws from them fails a call that reports its message.
struct EncoderHandle : Handle<Encoder> {
  using Handle::Handle;
  void ready() { refresh(); }
  void refresh() {
    dim = object->dim();
    capabilities = capabilities_of(*object);
  }
  uint64_t dim = 0;
  uint32_t capabilities = 0;
  std::vector<std::string_view> views;
  SparseVector sparse;
};

EncoderHandle* enc_handle(lithe_encoder* e) { return reinterpret_cast<EncoderHandle*>(e); }

uint64_t enc_dim(lithe_encoder* self) { return enc_handle(self)->dim; }

uint32_t enc_capabilities(lithe_encoder* self) { return enc_handle(self)->capabilities; }

void views_of(const lithe_str* texts, uint64_t n, std::vector<std::string_view>& views) {
  views.resize(n);
  for (uint64_t i = 0; i < n; ++i) views[i] = from_c(texts[i]);
}

lithe_status enc_encode(lithe_encoder* self, const lithe_str* texts, uint64_t n, float* out,
                        lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = enc_handle(self);
    views_of(texts, n, h->views);
    h->object->encode(h->views.data(), n, out);
  });
}

lithe_status enc_sparse(lithe_encoder* self, lithe_str text, lithe_sparse_vector* out,
                        lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = enc_handle(self);
    if (!h->object->has_sparse()) throw Unsupported("this encoder has no sparse form");
    h->sparse = h->object->encode_sparse(from_c(text));
    if (h->sparse.indices.size() != h->sparse.values.size())
      throw Error("sparse vector with " + std::to_string(h->sparse.indices.size()) +
                  " indices but " + std::to_string(h->sparse.values.size()) + " values");
    out->indices = h->sparse.indices.data();
    out->values = h->sparse.values.data();
    out->count = h->sparse.indices.size();
  });
}

lithe_status enc_fit(lithe_encoder* self, const lithe_str* texts, uint64_t n,
                     lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = enc_handle(self);
    views_of(texts, n, h->views);
    h->object->fit(h->views.data(), n);
    h->refresh();
  });
}

void enc_destroy(lithe_encoder* self) { delete enc_handle(self); }

// ---- activities ----

struct ActivityHandle : Handle<Activity> {
  using Handle::Handle;
  std::unique_ptr<CActivity> desc;
};

lithe_status act_describe(lithe_activity* self, const lithe_activity_desc** out,
                          lithe_error_sink err) {
  return guard(err, [&] {
    auto* h = reinterpret_cast<ActivityHandle*>(self);
    if (!h->desc) h->desc = std::make_unique<CActivity>(h->object->data());
    *out = h->desc->get();
  });
}

void act_destroy(lithe_activity* self) { delete reinterpret_cast<ActivityHandle*>(self); }

// ---- learners: the host's simulators and encoder come in as C handles, seen through proxies
// that do not own them ----

using LearnerHandle = Handle<Learner>;
Learner& learner_of(lithe_learner* l) { return *reinterpret_cast<LearnerHandle*>(l)->object; }

lithe_status learner_train(lithe_learner* self, lithe_env_source envs, lithe_encoder_ref encoder,
                           lithe_budget budget, lithe_train_callbacks callbacks,
                           lithe_error_sink err) {
  return guard(err, [&] {
    EnvSourceProxy env(envs);
    EncoderProxy enc(Owned<lithe_encoder_ref>::borrowed(encoder), "encoder");
    CallbacksProxy cb(callbacks);
    learner_of(self).train(env, enc, Budget{budget.max_steps, budget.max_episodes}, cb);
  });
}

lithe_status learner_act(lithe_learner* self, const lithe_spaces* spaces,
                         const lithe_observation* obs, const lithe_info* info,
                         lithe_encoder_ref encoder, int32_t deterministic, lithe_action* out,
                         lithe_error_sink err) {
  return guard(err, [&] {
    if (!spaces || !obs || !info) throw InvalidArgument("act needs spaces, observation and info");
    Spaces s = from_c(*spaces);
    Observation o;
    observation_from_c(*obs, o);
    Info i;
    info_from_c(*info, i);
    EncoderProxy enc(Owned<lithe_encoder_ref>::borrowed(encoder), "encoder");
    Action a = learner_of(self).act(s, o, i, enc, deterministic != 0);
    *out = lithe_action{a.primitive, a.object};
  });
}

lithe_status learner_save(lithe_learner* self, lithe_str path, lithe_error_sink err) {
  return guard(err, [&] { learner_of(self).save(std::string(from_c(path))); });
}

lithe_status learner_load(lithe_learner* self, lithe_str path, lithe_error_sink err) {
  return guard(err, [&] { learner_of(self).load(std::string(from_c(path))); });
}

lithe_status learner_init_from(lithe_learner* self, lithe_str path, const lithe_params* options,
                               lithe_error_sink err) {
  return guard(err,
               [&] { learner_of(self).init_from(std::string(from_c(path)), from_c(options)); });
}

void learner_destroy(lithe_learner* self) { delete reinterpret_cast<LearnerHandle*>(self); }

const lithe_simulator_api kBorrowedSimulatorApi = simulator_api_base();
const lithe_encoder_api kBorrowedEncoderApi = encoder_api_base();

}  // namespace

lithe_simulator_api simulator_api_base() {
  lithe_simulator_api a{};
  a.struct_size = sizeof(a);
  a.destroy = &sim_destroy;
  a.spaces = &sim_spaces;
  a.reset = &sim_reset;
  a.step = &sim_step;
  return a;
}

lithe_simulator* wrap_simulator(Simulator* sim, bool owned) {
  return reinterpret_cast<lithe_simulator*>(new_handle<SimulatorHandle>(sim, owned));
}

lithe_encoder_api encoder_api_base() {
  lithe_encoder_api a{};
  a.struct_size = sizeof(a);
  a.destroy = &enc_destroy;
  a.dim = &enc_dim;
  a.encode = &enc_encode;
  a.capabilities = &enc_capabilities;
  a.encode_sparse = &enc_sparse;
  a.fit = &enc_fit;
  return a;
}

lithe_encoder* wrap_encoder(Encoder* enc, bool owned) {
  return reinterpret_cast<lithe_encoder*>(new_handle<EncoderHandle>(enc, owned));
}

lithe_activity_api activity_api_base() {
  lithe_activity_api a{};
  a.struct_size = sizeof(a);
  a.destroy = &act_destroy;
  a.describe = &act_describe;
  return a;
}

lithe_activity* wrap_activity(Activity* act, bool owned) {
  return reinterpret_cast<lithe_activity*>(new_handle<ActivityHandle>(act, owned));
}

lithe_learner_api learner_api_base() {
  lithe_learner_api a{};
  a.struct_size = sizeof(a);
  a.destroy = &learner_destroy;
  a.train = &learner_train;
  a.act = &learner_act;
  a.save = &learner_save;
  a.load = &learner_load;
  a.init_from = &learner_init_from;
  return a;
}

lithe_learner* wrap_learner(Learner* learner, bool owned) {
  return reinterpret_cast<lithe_learner*>(new_handle<LearnerHandle>(learner, owned));
}

Owned<lithe_simulator_ref> borrow_simulator(Simulator& sim) {
  return Owned<lithe_simulator_ref>::destroyed(
      {wrap_simulator(&sim, false), &kBorrowedSimulatorApi});
}

Owned<lithe_encoder_ref> borrow_encoder(Encoder& enc) {
  return Owned<lithe_encoder_ref>::destroyed({wrap_encoder(&enc, false), &kBorrowedEncoderApi});
}

Owned<lithe_simulator_ref> c_handle_of(Simulator& sim) {
  const lithe_simulator_ref own = sim.plugin_handle();
  return own.self != nullptr ? Owned<lithe_simulator_ref>::borrowed(own) : borrow_simulator(sim);
}

Owned<lithe_encoder_ref> c_handle_of(Encoder& enc) {
  const lithe_encoder_ref own = enc.plugin_handle();
  return own.self != nullptr ? Owned<lithe_encoder_ref>::borrowed(own) : borrow_encoder(enc);
}

}  // namespace lithe::bridge
