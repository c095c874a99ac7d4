#include "convert.h"

#include "session.h"

namespace lithe::python {

namespace {

std::vector<std::string> strings(const py::dict& d, const char* key) {
  if (!d.contains(key) || d[key].is_none()) return {};
  if (py::isinstance<py::str>(d[key])) return {d[key].cast<std::string>()};
  std::vector<std::string> out;
  for (const auto& item : d[key]) out.push_back(py::str(item).cast<std::string>());
  return out;
}

std::string text(const py::dict& d, const char* key, const std::string& fallback) {
  return d.contains(key) && !d[key].is_none() ? py::str(d[key]).cast<std::string>() : fallback;
}

py::dict dict_of(const py::dict& d, const char* key) {
  return d.contains(key) && !d[key].is_none() ? d[key].cast<py::dict>() : py::dict();
}

uint32_t parts_from(const std::vector<std::string>& names) {
  uint32_t parts = 0;
  for (const auto& n : names) {
    if (n == "text")
      parts |= kObsText;
    else if (n == "facts")
      parts |= kObsFacts;
    else if (n == "mask")
      parts |= kObsMask;
    else
      throw InvalidArgument("parts: unknown part '" + n + "' (valid: text, facts, mask)");
  }
  return parts;
}

}  // namespace

EnvConfig config_from_python(const py::dict& kw) {
  EnvConfig c;
  c.activity = text(kw, "activity", "");
  c.simulator = text(kw, "simulator", c.simulator);
  c.encoder = text(kw, "encoder", "");
  c.bddl = strings(kw, "bddl");
  c.plugin_path = strings(kw, "plugin_path");
  const auto registry = registry_for(c.plugin_path);
  c.simulator_params = params_from_python(dict_of(kw, "simulator_params"),
                                          registry->get(Kind::Simulator, c.simulator).params());
  if (!c.encoder.empty())
    c.encoder_params = params_from_python(dict_of(kw, "encoder_params"),
                                          registry->get(Kind::Encoder, c.encoder).params());
  if (kw.contains("parts") && !kw["parts"].is_none()) c.parts = parts_from(strings(kw, "parts"));
  const std::string observation = text(kw, "observation", "concat");
  if (observation != "concat" && observation != "sum")
    throw InvalidArgument("observation: '" + observation + "' (valid: concat, sum)");
  c.sum_texts = observation == "sum";
  return c;
}

std::string space_text(const Spaces& s, bool flat) {
  return flat ? "Discrete(" + std::to_string(s.n_actions()) + ")"
              : "MultiDiscrete([" + std::to_string(s.n_primitives) + ", " +
                    std::to_string(s.n_objects) + "])";
}

namespace {

[[noreturn]] void bad_action(const py::handle& action, const Spaces& s, bool flat,
                             const std::string& why) {
  throw py::value_error("action " + py::repr(action).cast<std::string>() + " is not in " +
                        space_text(s, flat) + ": " + why);
}

// An integer numpy array of `action` (any integer dtype), or an error naming the space.
py::array_t<int64_t> integer_array(const py::handle& action, const Spaces& s, bool flat) {
  if (py::isinstance<py::bool_>(action)) bad_action(action, s, flat, "a bool is not an action");
  py::array arr = py::array::ensure(action);
  if (!arr) bad_action(action, s, flat, "expected integers");
  const char kind = arr.dtype().kind();
  if (kind != 'i' && kind != 'u')
    bad_action(action, s, flat,
               "expected integers, got dtype " + py::str(arr.dtype()).cast<std::string>());
  return py::array_t<int64_t>::ensure(arr);
}

Action checked(int64_t p, int64_t o, const py::handle& action, const Spaces& s, bool flat) {
  if (p < 0 || p >= s.n_primitives)
    bad_action(
        action, s, flat,
        "primitive " + std::to_string(p) + " not in [0, " + std::to_string(s.n_primitives) + ")");
  if (o < 0 || o >= s.n_objects)
    bad_action(action, s, flat,
               "object " + std::to_string(o) + " not in [0, " + std::to_string(s.n_objects) + ")");
  return {static_cast<int32_t>(p), static_cast<int32_t>(o)};
}

Action flat_action(int64_t a, const py::handle& action, const Spaces& s) {
  if (a < 0 || a >= s.n_actions())
    bad_action(action, s, true,
               std::to_string(a) + " not in [0, " + std::to_string(s.n_actions()) + ")");
  // BehaviorMPEnv's decoding: primitive = a // objects, object = a % objects.
  return s.unflat(static_cast<int32_t>(a));
}

}  // namespace

Action action_from_python(const py::handle& action, const Spaces& s, bool flat) {
  if (flat) {
    if (PyLong_CheckExact(action.ptr())) return flat_action(action.cast<int64_t>(), action, s);
    const auto arr = integer_array(action, s, true);
    if (arr.size() != 1 || arr.ndim() > 1)
      bad_action(
          action, s, true,
          "expected one integer, got shape " + py::str(arr.attr("shape")).cast<std::string>());
    return flat_action(arr.data()[0], action, s);
  }
  const auto arr = integer_array(action, s, false);
  if (arr.ndim() != 1 || arr.size() != 2)
    bad_action(action, s, false,
               "expected shape (2,) (primitive, object), got shape " +
                   py::str(arr.attr("shape")).cast<std::string>());
  return checked(arr.data()[0], arr.data()[1], action, s, false);
}

std::vector<Action> actions_from_python(const py::handle& actions, const Spaces& s, bool flat,
                                        size_t n) {
  const auto arr = integer_array(actions, s, flat);
  const auto want = flat ? "(" + std::to_string(n) + ",)" : "(" + std::to_string(n) + ", 2)";
  const bool fits =
      flat ? arr.ndim() == 1 && static_cast<size_t>(arr.shape(0)) == n
           : arr.ndim() == 2 && static_cast<size_t>(arr.shape(0)) == n && arr.shape(1) == 2;
  if (!fits)
    throw py::value_error("actions of shape " + py::str(arr.attr("shape")).cast<std::string>() +
                          " do not fit " + std::to_string(n) + " environments of " +
                          space_text(s, flat) + ": expected shape " + want);
  std::vector<Action> out(n);
  const int64_t* d = arr.data();
  for (size_t i = 0; i < n; ++i) {
    const int64_t p = flat ? d[i] : d[2 * i], o = flat ? 0 : d[2 * i + 1];
    const bool fine = flat ? p >= 0 && p < s.n_actions()
                           : p >= 0 && p < s.n_primitives && o >= 0 && o < s.n_objects;
    if (fine) {
      out[i] = flat ? s.unflat(static_cast<int32_t>(p))
                    : Action{static_cast<int32_t>(p), static_cast<int32_t>(o)};
      continue;
    }
    try {  // the message, with the environment's index
      const py::object row = arr[py::int_(i)];
      flat ? flat_action(p, row, s) : checked(p, o, row, s, false);
    } catch (const py::value_error& e) {
      throw py::value_error("environment " + std::to_string(i) + ": " + e.what());
    }
  }
  return out;
}

py::dict facts_observation(const Observation& obs) {
  py::array_t<int32_t> facts({static_cast<py::ssize_t>(obs.facts.size()), py::ssize_t{3}});
  int32_t* f = facts.mutable_data();
  for (const Fact& x : obs.facts) {
    *f++ = static_cast<int32_t>(x.predicate);
    *f++ = x.a;
    *f++ = x.b;
  }
  py::dict out;
  out["state"] = py::str(obs.state_text);
  out["goal"] = py::str(obs.goal_text);
  out["facts"] = std::move(facts);
  return out;
}

py::object observation_to_python(EnvCore& env, const StepResult& r) {
  const size_t dim = env.obs_dim();
  if (dim == 0) return facts_observation(r.observation);
  py::array_t<float> v(static_cast<py::ssize_t>(dim));
  env.encode(v.mutable_data());
  return v;
}

py::dict info_to_python(const Info& info) {
  py::array_t<bool> mask(static_cast<py::ssize_t>(info.action_mask.size()));
  bool* m = mask.mutable_data();
  for (uint8_t x : info.action_mask) *m++ = x != 0;
  py::dict metrics;
  for (const auto& x : info.metrics) metrics[py::str(x.key)] = x.value;
  py::dict d;
  d["action_mask"] = std::move(mask);
  d["action_executable"] = info.action_executable;
  d["action_succeeded"] = info.action_succeeded;
  d["feedback"] = py::str(info.feedback);
  d["subgoals_satisfied"] = info.subgoals_satisfied;
  d["subgoals_total"] = info.subgoals_total;
  d["success"] = info.success;
  d["episode_step"] = info.episode_step;
  d["metrics"] = std::move(metrics);
  return d;
}

}  // namespace lithe::python
