#include "lithe/sdk/bridge.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <type_traits>

#include "lithe/sdk/plugin.h"

namespace lithe::bridge {

// The C++ structs that cross as arrays must keep the C layouts.
static_assert(sizeof(Action) == sizeof(lithe_action) && std::is_standard_layout_v<Action>);
static_assert(sizeof(Fact) == sizeof(lithe_fact) && std::is_standard_layout_v<Fact>);
static_assert(sizeof(Literal) == sizeof(lithe_literal) && std::is_standard_layout_v<Literal>);
static_assert(offsetof(Literal, negations) == offsetof(lithe_literal, negations));
static_assert(offsetof(Fact, b) == offsetof(lithe_fact, b));

// ---- errors --------------------------------------------------------------------------------

void report(lithe_error_sink err, lithe_status code, std::string_view message) {
  if (err.report != nullptr) err.report(err.ctx, code, message.data(), message.size());
}

lithe_status report_current_exception(lithe_error_sink err) noexcept {
  lithe_status code = LITHE_ERROR_RUNTIME;
  try {
    try {
      throw;
    } catch (const Error& e) {
      code = e.code();
      report(err, code, e.what());
    } catch (const std::invalid_argument& e) {
      code = LITHE_ERROR_INVALID_ARGUMENT;
      report(err, code, e.what());
    } catch (const std::exception& e) {
      report(err, code, e.what());
    } catch (...) {
      report(err, code, "unknown exception");
    }
  } catch (...) {
    // The sink itself failed (out of memory); the status code still says what happened.
  }
  return code;
}

lithe_error_sink ErrorCollector::sink() {
  return lithe_error_sink{this, &ErrorCollector::on_report};
}

void ErrorCollector::on_report(void* ctx, lithe_status code, const char* message, uint64_t size) {
  auto* self = static_cast<ErrorCollector*>(ctx);
  self->code_ = code;
  try {
    self->message_.assign(message, size);
  } catch (...) {
  }
}

void ErrorCollector::check(lithe_status status, const std::string& label) const {
  if (status == LITHE_OK) return;
  throw PluginError(label, message_.empty() ? "failed without saying why" : message_, status);
}

lithe_string_sink StringCollector::sink() { return {this, &StringCollector::on_push}; }

void StringCollector::on_push(void* ctx, const char* text, uint64_t size) {
  try {
    static_cast<StringCollector*>(ctx)->strings.emplace_back(text, size);
  } catch (...) {
  }
}

// ---- parameters ----------------------------------------------------------------------------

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

// ---- activities ----------------------------------------------------------------------------

namespace {

void flatten(const Formula& f, std::vector<lithe_formula_node>& out) {
  lithe_formula_node n{};
  n.op = static_cast<int32_t>(f.op);
  n.n_children = static_cast<int32_t>(f.children.size());
  n.predicate = static_cast<int32_t>(f.predicate);
  n.arity = f.arity;
  n.arg[0] = f.args[0];
  n.arg[1] = f.args[1];
  n.var[0] = f.vars[0];
  n.var[1] = f.vars[1];
  n.category[0] = f.categories[0].empty() ? nullptr : f.categories[0].c_str();
  n.category[1] = f.categories[1].empty() ? nullptr : f.categories[1].c_str();
  n.count = f.count;
  n.line = f.line;
  n.column = f.column;
  out.push_back(n);
  for (const auto& c : f.children) flatten(c, out);
}

Formula unflatten(const lithe_formula_node* nodes, uint64_t n, uint64_t& pos) {
  if (pos >= n) throw InvalidArgument("goal formula: node list ends inside a subtree");
  const lithe_formula_node& c = nodes[pos++];
  if (c.op < LITHE_OP_ATOM || c.op > LITHE_OP_FORNPAIRS)
    throw InvalidArgument("goal formula: unknown operator id " + std::to_string(c.op));
  if (c.n_children < 0) throw InvalidArgument("goal formula: negative child count");
  Formula f;
  f.op = static_cast<Op>(c.op);
  f.predicate = static_cast<Predicate>(c.predicate);
  f.arity = c.arity;
  f.args = {c.arg[0], c.arg[1]};
  f.vars = {c.var[0], c.var[1]};
  f.categories = {c.category[0] ? c.category[0] : "", c.category[1] ? c.category[1] : ""};
  f.count = c.count;
  f.line = c.line;
  f.column = c.column;
  f.children.reserve(static_cast<size_t>(c.n_children));
  for (int32_t i = 0; i < c.n_children; ++i) f.children.push_back(unflatten(nodes, n, pos));
  return f;
}

const char* c_str_or_null(const std::string& s) { return s.c_str(); }

}  // namespace

CActivity::CActivity(const ActivityData& d) {
  for (const auto& o : d.objects) {
    lithe_object_desc c{};
    c.name = c_str_or_null(o.name);
    c.category = c_str_or_null(o.category);
    c.display_name = c_str_or_null(o.display_name);
    c.room = o.room;
    c.abilities = o.abilities;
    objects_.push_back(c);
  }
  for (const auto& r : d.rooms) rooms_.push_back(to_c(r));
  for (const auto& v : d.variables) variables_.push_back(to_c(v));
  flatten(d.goal, nodes_);
  for (const auto& opt : d.options)
    options_.push_back(
        lithe_option{reinterpret_cast<const lithe_literal*>(opt.data()), opt.size()});
  c_.struct_size = sizeof(lithe_activity_desc);
  c_.name = d.name.c_str();
  c_.problem_name = d.problem_name.c_str();
  c_.source = d.source.c_str();
  c_.version = d.version.c_str();
  c_.objects = objects_.data();
  c_.n_objects = objects_.size();
  c_.rooms = rooms_.data();
  c_.n_rooms = rooms_.size();
  c_.init = reinterpret_cast<const lithe_literal*>(d.init.data());
  c_.n_init = d.init.size();
  c_.goal = nodes_.data();
  c_.n_goal_nodes = nodes_.size();
  c_.variables = variables_.data();
  c_.n_variables = variables_.size();
  c_.options = options_.data();
  c_.n_options = options_.size();
  c_.goal_text = to_c(d.goal_text);
  c_.init_text = to_c(d.init_text);
  c_.description_text = to_c(d.description_text);
  for (const auto& k : d.introduced_categories) {
    lithe_category_desc c{};
    c.name = k.name.c_str();
    for (size_t i = 0; i < 3; ++i) c.size[i] = k.size[i];
    c.mass = k.mass;
    c.roles = (k.surface ? LITHE_ROLE_SURFACE : 0u) | (k.container ? LITHE_ROLE_CONTAINER : 0u) |
              (k.under_space ? LITHE_ROLE_UNDER_SPACE : 0u) | (k.floor ? LITHE_ROLE_FLOOR : 0u) |
              (k.agent ? LITHE_ROLE_AGENT : 0u);
    c.source = static_cast<int32_t>(k.source);
    c.shape = k.shape.c_str();
    categories_.push_back(c);
  }
  c_.categories = categories_.data();
  c_.n_categories = categories_.size();
}

ActivityData from_c(const lithe_activity_desc& c) {
  if (c.struct_size < sizeof(lithe_activity_desc))
    throw InvalidArgument("activity description of size " + std::to_string(c.struct_size) +
                          " is older than this SDK's " +
                          std::to_string(sizeof(lithe_activity_desc)));
  auto str = [](const char* s) { return std::string(s ? s : ""); };
  ActivityData d;
  d.name = str(c.name);
  d.problem_name = str(c.problem_name);
  d.source = str(c.source);
  d.version = str(c.version);
  for (uint64_t i = 0; i < c.n_objects; ++i) {
    const auto& o = c.objects[i];
    d.objects.push_back(
        ObjectInfo{str(o.name), str(o.category), str(o.display_name), o.room, o.abilities});
  }
  for (uint64_t i = 0; i < c.n_rooms; ++i) d.rooms.emplace_back(from_c(c.rooms[i]));
  auto lits = [](const lithe_literal* p, uint64_t n) {
    const auto* b = reinterpret_cast<const Literal*>(p);
    return std::vector<Literal>(b, b + (p ? n : 0));
  };
  d.init = lits(c.init, c.n_init);
  if (c.n_goal_nodes > 0) {
    uint64_t pos = 0;
    d.goal = unflatten(c.goal, c.n_goal_nodes, pos);
    if (pos != c.n_goal_nodes)
      throw InvalidArgument("goal formula: " + std::to_string(c.n_goal_nodes - pos) +
                            " nodes after the root's subtree");
  }
  for (uint64_t i = 0; i < c.n_variables; ++i) d.variables.emplace_back(from_c(c.variables[i]));
  for (uint64_t i = 0; i < c.n_options; ++i)
    d.options.push_back(lits(c.options[i].literals, c.options[i].count));
  d.goal_text = std::string(from_c(c.goal_text));
  d.init_text = std::string(from_c(c.init_text));
  d.description_text = std::string(from_c(c.description_text));
  for (uint64_t i = 0; c.categories && i < c.n_categories; ++i) {
    const lithe_category_desc& k = c.categories[i];
    if (k.source < LITHE_SOURCE_NONE || k.source > LITHE_SOURCE_ONTOP)
      throw InvalidArgument("category '" + str(k.name) + "': unknown source zone id " +
                            std::to_string(k.source));
    CategoryInfo info;
    info.name = str(k.name);
    for (size_t j = 0; j < 3; ++j) info.size[j] = k.size[j];
    info.mass = k.mass;
    info.surface = (k.roles & LITHE_ROLE_SURFACE) != 0;
    info.container = (k.roles & LITHE_ROLE_CONTAINER) != 0;
    info.under_space = (k.roles & LITHE_ROLE_UNDER_SPACE) != 0;
    info.floor = (k.roles & LITHE_ROLE_FLOOR) != 0;
    info.agent = (k.roles & LITHE_ROLE_AGENT) != 0;
    info.source = static_cast<SourceZone>(k.source);
    info.shape = str(k.shape);
    d.introduced_categories.push_back(std::move(info));
  }
  return d;
}

// ---- simulator results ---------------------------------------------------------------------

void CSpaces::assign(const Spaces& s) {
  primitive_names_.clear();
  object_names_.clear();
  for (const auto& n : s.primitive_names) primitive_names_.push_back(to_c(n));
  for (const auto& n : s.object_names) object_names_.push_back(to_c(n));
  c_.struct_size = sizeof(lithe_spaces);
  c_.autoreset_mode = static_cast<uint32_t>(s.autoreset);
  c_.n_primitives = s.n_primitives;
  c_.n_objects = s.n_objects;
  c_.primitive_names = primitive_names_.data();
  c_.object_names = object_names_.data();
  c_.activity_object = s.activity_object.data();
  c_.max_episode_steps = s.max_episode_steps;
}

Spaces from_c(const lithe_spaces& c) {
  if (c.struct_size < sizeof(lithe_spaces))
    throw InvalidArgument("spaces struct is older than this SDK");
  Spaces s;
  s.autoreset = static_cast<AutoReset>(c.autoreset_mode);
  s.n_primitives = c.n_primitives;
  s.n_objects = c.n_objects;
  for (int32_t i = 0; c.primitive_names && i < c.n_primitives; ++i)
    s.primitive_names.emplace_back(from_c(c.primitive_names[i]));
  for (int32_t i = 0; c.object_names && i < c.n_objects; ++i)
    s.object_names.emplace_back(from_c(c.object_names[i]));
  if (c.activity_object)
    s.activity_object.assign(c.activity_object, c.activity_object + c.n_objects);
  s.max_episode_steps = c.max_episode_steps;
  return s;
}

void observation_to_c(const Observation& o, lithe_observation& c) {
  c.state_text = to_c(o.state_text);
  c.goal_text = to_c(o.goal_text);
  c.facts = reinterpret_cast<const lithe_fact*>(o.facts.data());
  c.n_facts = o.facts.size();
}

void info_to_c(const Info& i, std::vector<lithe_metric>& metrics, lithe_info& c) {
  c.action_mask = i.action_mask.data();
  c.n_actions = i.action_mask.size();
  c.action_executable = i.action_executable ? 1 : 0;
  c.action_succeeded = i.action_succeeded ? 1 : 0;
  c.feedback = to_c(i.feedback);
  c.subgoals_satisfied = i.subgoals_satisfied;
  c.subgoals_total = i.subgoals_total;
  c.success = i.success ? 1 : 0;
  c.episode_step = i.episode_step;
  metrics.clear();
  for (const auto& m : i.metrics) metrics.push_back(lithe_metric{m.key.c_str(), m.value});
  c.metrics = metrics.data();
  c.n_metrics = metrics.size();
}

void observation_from_c(const lithe_observation& c, Observation& o) {
  o.state_text.assign(from_c(c.state_text));
  o.goal_text.assign(from_c(c.goal_text));
  const auto* f = reinterpret_cast<const Fact*>(c.facts);
  o.facts.assign(f, f + (f ? c.n_facts : 0));
}

void info_from_c(const lithe_info& c, Info& i) {
  i.action_mask.assign(c.action_mask, c.action_mask + (c.action_mask ? c.n_actions : 0));
  i.action_executable = c.action_executable != 0;
  i.action_succeeded = c.action_succeeded != 0;
  i.feedback.assign(from_c(c.feedback));
  i.subgoals_satisfied = c.subgoals_satisfied;
  i.subgoals_total = c.subgoals_total;
  i.success = c.success != 0;
  i.episode_step = c.episode_step;
  i.metrics.resize(c.metrics ? c.n_metrics : 0);
  for (size_t k = 0; k < i.metrics.size(); ++k) {
    i.metrics[k].key.assign(c.metrics[k].key ? c.metrics[k].key : "");
    i.metrics[k].value = c.metrics[k].value;
  }
}

void CStepResult::assign(const StepResult& r) {
  observation_to_c(r.observation, c_.observation);
  c_.reward = r.reward;
  c_.terminated = r.terminated ? 1 : 0;
  c_.truncated = r.truncated ? 1 : 0;
  info_to_c(r.info, metrics_, c_.info);
}

void from_c(const lithe_step_result& c, StepResult& r) {
  observation_from_c(c.observation, r.observation);
  r.reward = c.reward;
  r.terminated = c.terminated != 0;
  r.truncated = c.truncated != 0;
  info_from_c(c.info, r.info);
}

// ---- export: C++ object -> C handle --------------------------------------------------------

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
};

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

struct EncoderHandle : Handle<Encoder> {
  using Handle::Handle;
  std::vector<std::string_view> views;
  SparseVector sparse;
};

EncoderHandle* enc_handle(lithe_encoder* e) { return reinterpret_cast<EncoderHandle*>(e); }

uint64_t enc_dim(lithe_encoder* self) {
  try {
    return enc_handle(self)->object->dim();
  } catch (...) {
    return 0;
  }
}

uint32_t enc_capabilities(lithe_encoder* self) {
  try {
    const Encoder& e = *enc_handle(self)->object;
    return (e.has_sparse() ? LITHE_ENCODER_SPARSE : 0u) |
           (e.needs_fit() ? LITHE_ENCODER_NEEDS_FIT : 0u);
  } catch (...) {
    return 0;
  }
}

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
  });
}

void enc_destroy(lithe_encoder* self) { delete enc_handle(self); }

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

using LearnerHandle = Handle<Learner>;
Learner& learner_of(lithe_learner* l) { return *reinterpret_cast<LearnerHandle*>(l)->object; }

lithe_status learner_train(lithe_learner* self, lithe_env_source envs, lithe_encoder_ref encoder,
                           lithe_budget budget, lithe_train_callbacks callbacks,
                           lithe_error_sink err) {
  return guard(err, [&] {
    EnvSourceProxy env(envs);
    EncoderProxy enc(encoder, "encoder");
    enc.set_owned(false);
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
    EncoderProxy enc(encoder, "encoder");
    enc.set_owned(false);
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
  return reinterpret_cast<lithe_simulator*>(new SimulatorHandle(sim, owned));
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
  return reinterpret_cast<lithe_encoder*>(new EncoderHandle(enc, owned));
}

lithe_activity_api activity_api_base() {
  lithe_activity_api a{};
  a.struct_size = sizeof(a);
  a.destroy = &act_destroy;
  a.describe = &act_describe;
  return a;
}

lithe_activity* wrap_activity(Activity* act, bool owned) {
  return reinterpret_cast<lithe_activity*>(new ActivityHandle(act, owned));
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
  return reinterpret_cast<lithe_learner*>(new LearnerHandle(learner, owned));
}

lithe_simulator_ref borrow_simulator(Simulator& sim) {
  return {wrap_simulator(&sim, false), &kBorrowedSimulatorApi};
}
lithe_encoder_ref borrow_encoder(Encoder& enc) {
  return {wrap_encoder(&enc, false), &kBorrowedEncoderApi};
}
void release_borrowed(lithe_simulator_ref ref) { ref.api->destroy(ref.self); }
void release_borrowed(lithe_encoder_ref ref) { ref.api->destroy(ref.self); }

// ---- proxy: C handle -> C++ object ---------------------------------------------------------

SimulatorProxy::SimulatorProxy(lithe_simulator_ref ref, std::string label, KeepAlive keep,
                               std::function<void(lithe_simulator_ref)> release)
    : ref_(ref), label_(std::move(label)), keep_(std::move(keep)), release_(std::move(release)) {
  try {
    const lithe_spaces* s = nullptr;
    ErrorCollector ec;
    ec.check(ref_.api->spaces(ref_.self, &s, ec.sink()), label_);
    spaces_ = from_c(*s);
  } catch (...) {
    if (release_) {
      release_(ref_);
    } else {
      ref_.api->destroy(ref_.self);
    }
    throw;
  }
}

SimulatorProxy::~SimulatorProxy() {
  if (release_) {
    release_(ref_);
  } else {
    ref_.api->destroy(ref_.self);
  }
}

const StepResult& SimulatorProxy::reset(uint64_t seed, const Params& options, uint32_t parts) {
  CParams c(options);
  const lithe_step_result* r = nullptr;
  ErrorCollector ec;
  ec.check(ref_.api->reset(ref_.self, seed, c.get(), parts, &r, ec.sink()), label_);
  from_c(*r, result_);
  return result_;
}

const StepResult& SimulatorProxy::step(Action action, uint32_t parts) {
  const lithe_step_result* r = nullptr;
  ErrorCollector ec;
  ec.check(ref_.api->step(ref_.self, lithe_action{action.primitive, action.object}, parts, &r,
                          ec.sink()),
           label_);
  from_c(*r, result_);
  return result_;
}

EncoderProxy::EncoderProxy(lithe_encoder_ref ref, std::string label, KeepAlive keep)
    : ref_(ref), label_(std::move(label)), keep_(std::move(keep)) {
  dim_ = ref_.api->dim(ref_.self);
  caps_ = ref_.api->capabilities(ref_.self);
}

EncoderProxy::~EncoderProxy() {
  if (owned_) ref_.api->destroy(ref_.self);
}

void EncoderProxy::encode(const std::string_view* texts, size_t n, float* out) {
  scratch_.resize(n);
  for (size_t i = 0; i < n; ++i) scratch_[i] = to_c(texts[i]);
  ErrorCollector ec;
  ec.check(ref_.api->encode(ref_.self, scratch_.data(), n, out, ec.sink()), label_);
}

SparseVector EncoderProxy::encode_sparse(std::string_view text) {
  lithe_sparse_vector v{};
  ErrorCollector ec;
  ec.check(ref_.api->encode_sparse(ref_.self, to_c(text), &v, ec.sink()), label_);
  SparseVector out;
  out.indices.assign(v.indices, v.indices + v.count);
  out.values.assign(v.values, v.values + v.count);
  return out;
}

void EncoderProxy::fit(const std::string_view* texts, size_t n) {
  scratch_.resize(n);
  for (size_t i = 0; i < n; ++i) scratch_[i] = to_c(texts[i]);
  ErrorCollector ec;
  ec.check(ref_.api->fit(ref_.self, scratch_.data(), n, ec.sink()), label_);
}

ActivityProxy::ActivityProxy(lithe_activity* self, const lithe_activity_api* api, std::string label,
                             KeepAlive keep)
    : self_(self), api_(api), label_(std::move(label)), keep_(std::move(keep)) {
  try {
    const lithe_activity_desc* d = nullptr;
    ErrorCollector ec;
    ec.check(api_->describe(self_, &d, ec.sink()), label_);
    data_ = from_c(*d);
  } catch (const PluginError&) {
    api_->destroy(self_);
    throw;
  } catch (const std::exception& e) {
    api_->destroy(self_);
    throw PluginError(label_, e.what(), LITHE_ERROR_INVALID_ARGUMENT);
  }
}

ActivityProxy::~ActivityProxy() { api_->destroy(self_); }

namespace {

// Host callbacks run inside the learner plugin; their exceptions are parked here and rethrown
// once train() has returned, so nothing is thrown through the plugin's frames.
struct CallbackContext {
  TrainCallbacks* callbacks;
  std::exception_ptr error;
  EpisodeSummary episode;
  std::vector<Metric> metrics;
};

int32_t host_on_episode(void* ctx, const lithe_episode_summary* e) {
  auto* c = static_cast<CallbackContext*>(ctx);
  if (c->error) return 1;
  try {
    EpisodeSummary& s = c->episode;
    s.env_index = e->env_index;
    s.episode = e->episode;
    s.total_steps = e->total_steps;
    s.reward = e->reward;
    s.length = e->length;
    s.success = e->success != 0;
    s.truncated = e->truncated != 0;
    s.invalid_actions = e->invalid_actions;
    s.subgoals_satisfied = e->subgoals_satisfied;
    s.subgoals_total = e->subgoals_total;
    s.metrics.clear();
    for (uint64_t i = 0; e->metrics && i < e->n_metrics; ++i)
      s.metrics.push_back(Metric{e->metrics[i].key, e->metrics[i].value});
    return c->callbacks->on_episode(s) ? 0 : 1;
  } catch (...) {
    c->error = std::current_exception();
    return 1;
  }
}

void host_on_update(void* ctx, const lithe_metric* m, uint64_t n) {
  auto* c = static_cast<CallbackContext*>(ctx);
  if (c->error) return;
  try {
    c->metrics.clear();
    for (uint64_t i = 0; i < n; ++i) c->metrics.push_back(Metric{m[i].key, m[i].value});
    c->callbacks->on_update(c->metrics);
  } catch (...) {
    c->error = std::current_exception();
  }
}

// A C reference to any C++ encoder: proxies pass their own handle through.
struct EncoderRef {
  lithe_encoder_ref ref{};
  bool borrowed = false;
  explicit EncoderRef(Encoder& e) {
    if (auto* p = dynamic_cast<EncoderProxy*>(&e)) {
      ref = p->ref();
    } else {
      ref = borrow_encoder(e);
      borrowed = true;
    }
  }
  ~EncoderRef() {
    if (borrowed) release_borrowed(ref);
  }
  EncoderRef(const EncoderRef&) = delete;
  EncoderRef& operator=(const EncoderRef&) = delete;
};

}  // namespace

LearnerProxy::LearnerProxy(lithe_learner* self, const lithe_learner_api* api, std::string label,
                           KeepAlive keep)
    : self_(self), api_(api), label_(std::move(label)), keep_(std::move(keep)) {}

LearnerProxy::~LearnerProxy() { api_->destroy(self_); }

void LearnerProxy::train(EnvSource& envs, Encoder& encoder, const Budget& budget,
                         TrainCallbacks& callbacks) {
  CEnvSource source(envs);
  EncoderRef enc(encoder);
  CallbackContext ctx{&callbacks, nullptr, {}, {}};
  lithe_train_callbacks cb{&ctx, &host_on_episode, &host_on_update};
  ErrorCollector ec;
  lithe_status status =
      api_->train(self_, source.get(), enc.ref, lithe_budget{budget.max_steps, budget.max_episodes},
                  cb, ec.sink());
  if (ctx.error) std::rethrow_exception(ctx.error);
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
  EncoderRef enc(encoder);
  lithe_action a{};
  ErrorCollector ec;
  ec.check(api_->act(self_, s.get(), &o, &i, enc.ref, deterministic ? 1 : 0, &a, ec.sink()),
           label_);
  return Action{a.primitive, a.object};
}

void LearnerProxy::save(const std::string& path) {
  ErrorCollector ec;
  ec.check(api_->save(self_, to_c(path), ec.sink()), label_);
}

void LearnerProxy::load(const std::string& path) {
  ErrorCollector ec;
  ec.check(api_->load(self_, to_c(path), ec.sink()), label_);
}

void LearnerProxy::init_from(const std::string& path, const Params& options) {
  CParams c(options);
  ErrorCollector ec;
  ec.check(api_->init_from(self_, to_c(path), c.get(), ec.sink()), label_);
}

struct CEnvSource::Made {
  std::unique_ptr<Simulator> sim;
  lithe_simulator_ref ref{};
  bool borrowed = false;
};

CEnvSource::CEnvSource(EnvSource& envs) : envs_(envs) {}

CEnvSource::~CEnvSource() {
  for (auto& m : made_)
    if (m->borrowed) release_borrowed(m->ref);
}

lithe_env_source CEnvSource::get() { return {this, &CEnvSource::make, &CEnvSource::release}; }

lithe_status CEnvSource::make(void* ctx, lithe_simulator_ref* out, lithe_error_sink err) {
  return guard(err, [&] {
    auto* self = static_cast<CEnvSource*>(ctx);
    auto made = std::make_unique<Made>();
    made->sim = self->envs_.make();
    if (auto* p = dynamic_cast<SimulatorProxy*>(made->sim.get())) {
      made->ref = p->ref();
    } else {
      made->ref = borrow_simulator(*made->sim);
      made->borrowed = true;
    }
    *out = made->ref;
    self->made_.push_back(std::move(made));
  });
}

void CEnvSource::release(void* ctx, lithe_simulator_ref sim) {
  auto* self = static_cast<CEnvSource*>(ctx);
  auto it = std::find_if(self->made_.begin(), self->made_.end(),
                         [&](const auto& m) { return m->ref.self == sim.self; });
  if (it == self->made_.end()) return;
  if ((*it)->borrowed) release_borrowed((*it)->ref);
  self->made_.erase(it);
}

std::unique_ptr<Simulator> EnvSourceProxy::make() {
  lithe_simulator_ref ref{};
  ErrorCollector ec;
  ec.check(source_.make(source_.ctx, &ref, ec.sink()), "environment source");
  lithe_env_source src = source_;
  return std::make_unique<SimulatorProxy>(
      ref, "simulator", KeepAlive{}, [src](lithe_simulator_ref r) { src.release(src.ctx, r); });
}

bool CallbacksProxy::on_episode(const EpisodeSummary& e) {
  if (c_.on_episode == nullptr) return true;
  std::vector<lithe_metric> metrics;
  for (const auto& m : e.metrics) metrics.push_back(lithe_metric{m.key.c_str(), m.value});
  lithe_episode_summary s{};
  s.struct_size = sizeof(s);
  s.env_index = e.env_index;
  s.episode = e.episode;
  s.total_steps = e.total_steps;
  s.reward = e.reward;
  s.length = e.length;
  s.success = e.success ? 1 : 0;
  s.truncated = e.truncated ? 1 : 0;
  s.invalid_actions = e.invalid_actions;
  s.subgoals_satisfied = e.subgoals_satisfied;
  s.subgoals_total = e.subgoals_total;
  s.metrics = metrics.data();
  s.n_metrics = metrics.size();
  return c_.on_episode(c_.ctx, &s) == 0;
}

void CallbacksProxy::on_update(const std::vector<Metric>& metrics) {
  if (c_.on_update == nullptr) return;
  std::vector<lithe_metric> c;
  c.reserve(metrics.size());
  for (const auto& m : metrics) c.push_back(lithe_metric{m.key.c_str(), m.value});
  c_.on_update(c_.ctx, c.data(), c.size());
}

}  // namespace lithe::bridge

namespace lithe::detail {

const lithe_plugin_descriptor* DescriptorStorage::build(Kind kind, PluginInfo (*info)(),
                                                        const void* api,
                                                        uint64_t api_size) noexcept {
  try {
    info_ = info();
    specs_ = std::make_unique<bridge::CParamSpecs>(info_.params);
    descriptor_.abi_version = LITHE_SDK_ABI_VERSION;
    descriptor_.descriptor_size = sizeof(lithe_plugin_descriptor);
    descriptor_.descriptor_align = alignof(lithe_plugin_descriptor);
    descriptor_.kind = static_cast<uint32_t>(kind);
    descriptor_.short_name = info_.short_name.c_str();
    descriptor_.long_name = info_.long_name.c_str();
    descriptor_.version = info_.version.c_str();
    descriptor_.description = info_.description.c_str();
    descriptor_.params = specs_->data();
    descriptor_.n_params = specs_->size();
    descriptor_.api = api;
    descriptor_.api_size = api_size;
    return &descriptor_;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lithe plugin: building the descriptor failed: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "lithe plugin: building the descriptor failed\n");
  }
  return nullptr;
}

}  // namespace lithe::detail
