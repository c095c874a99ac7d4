// lithe._lithe.EnvCore and VectorCore: the C++ side of lithe.Env and lithe.VectorEnv.
#include <pybind11/stl.h>

#include "bind.h"
#include "convert.h"
#include "lithe/runner/scene_picture.h"
#include "session.h"
#include "vector_core.h"

namespace lithe::python {

namespace {

py::dict spaces_to_python(const EnvCore& env) {
  const Spaces& s = env.spaces();
  py::dict d;
  d["n_primitives"] = s.n_primitives;
  d["n_objects"] = s.n_objects;
  d["primitive_names"] = s.primitive_names;
  d["object_names"] = s.object_names;
  d["max_episode_steps"] = s.max_episode_steps;
  d["obs_dim"] = env.obs_dim();
  d["activity"] = env.activity().name;
  d["description"] = env.activity().description_text;
  d["goal_text"] = env.activity().goal_text;
  return d;
}

std::optional<uint64_t> seed_from(const py::handle& seed) {
  if (seed.is_none()) return std::nullopt;
  const auto value = py::cast<long long>(seed);
  if (value < 0)
    throw py::value_error("seed must be a non-negative integer, got " + std::to_string(value));
  return static_cast<uint64_t>(value);
}

py::tuple single_reset(EnvCore& env, const py::handle& seed, const py::dict& options) {
  const Params opts = params_from_python(options, {});
  const StepResult& r = env.reset(seed_from(seed), opts);
  return py::make_tuple(observation_to_python(env, r), info_to_python(r.info));
}

py::tuple single_step(EnvCore& env, const py::handle& action, bool flat) {
  const StepResult& r = env.step(action_from_python(action, env.spaces(), flat));
  return py::make_tuple(observation_to_python(env, r), r.reward, r.terminated, r.truncated,
                        info_to_python(r.info));
}

// One element of an object array.
void set_item(py::array& arr, size_t i, const py::object& value) {
  if (PySequence_SetItem(arr.ptr(), static_cast<py::ssize_t>(i), value.ptr()) != 0)
    throw py::error_already_set();
}

template <class T>
py::array_t<T> column(const std::vector<T>& v) {
  return array_of(v.data(), {static_cast<py::ssize_t>(v.size())});
}
py::array_t<bool> flags(const std::vector<uint8_t>& v, std::vector<py::ssize_t> shape) {
  static_assert(sizeof(bool) == sizeof(uint8_t));
  return array_of(reinterpret_cast<const bool*>(v.data()), std::move(shape));
}

py::object batch_observation(VectorCore& core, const std::vector<float>& obs, bool final_rows) {
  const Batch& b = core.batch();
  if (b.dim > 0)
    return array_of(obs.data(), {static_cast<py::ssize_t>(b.n), static_cast<py::ssize_t>(b.dim)});
  py::tuple state(b.n), goal(b.n), facts(b.n);
  for (size_t i = 0; i < b.n; ++i) {
    const Observation& o =
        final_rows ? b.final_result[i].observation : core.env(i).last().observation;
    py::dict d = facts_observation(o);
    state[i] = d["state"], goal[i] = d["goal"], facts[i] = d["facts"];
  }
  py::dict d;
  d["state"] = state, d["goal"] = goal, d["facts"] = facts;
  return d;
}

// Gymnasium 0.29's vector info: a batched array per key and "_<key>", which rows have it.
py::dict batch_info(VectorCore& core) {
  const Batch& b = core.batch();
  const auto n = static_cast<py::ssize_t>(b.n);
  py::dict d;
  d["action_mask"] = flags(b.mask, {n, static_cast<py::ssize_t>(b.n_actions)});
  d["action_executable"] = flags(b.executable, {n});
  d["action_succeeded"] = flags(b.succeeded, {n});
  d["success"] = flags(b.success, {n});
  d["subgoals_satisfied"] = column(b.subgoals_satisfied);
  d["subgoals_total"] = column(b.subgoals_total);
  d["episode_step"] = column(b.episode_step);
  py::array feedback(py::dtype("O"), std::vector<py::ssize_t>{n});
  bool any_metrics = false;
  for (size_t i = 0; i < b.n; ++i) {
    const Info& info = core.env(i).last().info;
    set_item(feedback, i, py::str(info.feedback));
    any_metrics = any_metrics || !info.metrics.empty();
  }
  d["feedback"] = feedback;
  if (any_metrics) {
    py::array metrics(py::dtype("O"), std::vector<py::ssize_t>{n});
    for (size_t i = 0; i < b.n; ++i)
      set_item(metrics, i, info_to_python(core.env(i).last().info)["metrics"]);
    d["metrics"] = metrics;
  }
  py::array_t<bool> all(n);
  std::fill(all.mutable_data(), all.mutable_data() + n, true);
  for (const auto& key : py::list(d.attr("keys")())) d[py::str("_") + py::str(key)] = all;
  return d;
}

// Same-step autoreset: final_observation and final_info of the rows whose episode ended.
void add_finals(VectorCore& core, py::dict& info) {
  const Batch& b = core.batch();
  if (std::none_of(b.ended.begin(), b.ended.end(), [](uint8_t e) { return e != 0; })) return;
  const auto n = static_cast<py::ssize_t>(b.n);
  py::array obs(py::dtype("O"), std::vector<py::ssize_t>{n});
  py::array infos(py::dtype("O"), std::vector<py::ssize_t>{n});
  const py::object batch_obs = batch_observation(core, b.final_obs, true);
  for (size_t i = 0; i < b.n; ++i) {
    if (!b.ended[i]) continue;
    py::object row;
    if (b.dim > 0) {
      row = batch_obs[py::int_(i)];
    } else {
      row = facts_observation(b.final_result[i].observation);
    }
    set_item(obs, i, row);
    set_item(infos, i, info_to_python(b.final_result[i].info));
  }
  info["final_observation"] = obs;
  info["_final_observation"] = flags(b.ended, {n});
  info["final_info"] = infos;
  info["_final_info"] = flags(b.ended, {n});
}

py::tuple vector_reset(VectorCore& core, const py::list& seeds, const py::dict& options) {
  if (seeds.size() != core.size())
    throw py::value_error("reset: " + std::to_string(seeds.size()) + " seeds for " +
                          std::to_string(core.size()) + " environments");
  std::vector<std::optional<uint64_t>> s;
  for (const auto& x : seeds) s.push_back(seed_from(x));
  const Params opts = params_from_python(options, {});
  {
    const py::gil_scoped_release unlocked;
    core.reset(s, opts);
  }
  return py::make_tuple(batch_observation(core, core.batch().obs, false), batch_info(core));
}

py::tuple vector_step(VectorCore& core, const py::handle& actions, bool flat) {
  const auto a = actions_from_python(actions, core.env(0).spaces(), flat, core.size());
  {
    const py::gil_scoped_release unlocked;
    core.step(a);
  }
  const Batch& b = core.batch();
  const auto n = static_cast<py::ssize_t>(b.n);
  py::dict info = batch_info(core);
  add_finals(core, info);
  return py::make_tuple(batch_observation(core, b.obs, false), column(b.reward),
                        flags(b.terminated, {n}), flags(b.truncated, {n}), info);
}

std::unique_ptr<VectorCore> make_vector(const py::list& configs, size_t threads) {
  std::vector<EnvConfig> c;
  for (const auto& kw : configs) c.push_back(config_from_python(kw.cast<py::dict>()));
  if (c.empty()) throw py::value_error("VectorEnv needs at least one environment");
  const py::gil_scoped_release unlocked;
  return std::make_unique<VectorCore>(c, threads);
}

}  // namespace

void bind_env(py::module_& m) {
  m.def("svg_to_png", [](const std::string& svg) {
    return py::bytes(runner::svg_to_png(svg, "the rendered scene"));
  });
  py::class_<EnvCore>(m, "EnvCore")
      .def(py::init([](const py::dict& kw) {
        const EnvConfig c = config_from_python(kw);
        const py::gil_scoped_release unlocked;
        return std::make_unique<EnvCore>(c);
      }))
      .def("spaces", &spaces_to_python)
      .def("reset", &single_reset)
      .def("step", &single_step)
      .def("texts",
           [](EnvCore& e) {
             const Observation& o = e.last().observation;
             py::dict d;
             d["state"] = o.state_text, d["goal"] = o.goal_text;
             return d;
           })
      .def("scene_svg",
           [](EnvCore& e, const std::string& title) {
             return runner::scene_svg(e.last(), e.spaces(), title);
           })
      .def("last", [](EnvCore& e) {
        return py::make_tuple(observation_to_python(e, e.last()), info_to_python(e.last().info));
      });
  py::class_<VectorCore>(m, "VectorCore")
      .def(py::init(&make_vector))
      .def("spaces", [](VectorCore& v, size_t i) { return spaces_to_python(v.env(i)); })
      .def_property_readonly("size", &VectorCore::size)
      .def_property_readonly("threads", &VectorCore::threads)
      .def("reset", &vector_reset)
      .def("step", &vector_step);
}

}  // namespace lithe::python
