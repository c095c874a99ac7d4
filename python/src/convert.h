// Between the C++ environments and Python: configurations from keyword arguments, actions
// checked against the space (ValueError naming it), observations and infos as numpy arrays,
// dicts and strings.
#ifndef LITHE_PYTHON_CONVERT_H_
#define LITHE_PYTHON_CONVERT_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "env_core.h"

namespace lithe::python {

namespace py = pybind11;

// EnvConfig from a dict of: activity, simulator, simulator_params (dict), encoder,
// encoder_params (dict), bddl (list), plugin_path (list), parts (list of "text", "facts",
// "mask"), observation ("concat" or "sum").
EnvConfig config_from_python(const py::dict& kwargs);

// The space's text for messages: "MultiDiscrete([7, 11])" or "Discrete(77)".
std::string space_text(const Spaces& spaces, bool flat);
// One action: an int in [0, 7 * objects) when flat, else two ints (primitive, object).
Action action_from_python(const py::handle& action, const Spaces& spaces, bool flat);
// n actions: shape (n,) when flat, else (n, 2).
std::vector<Action> actions_from_python(const py::handle& actions, const Spaces& spaces, bool flat,
                                        size_t n);

// The observation of `r`: the encoder's float32 vector when the environment has one, else
// {"state": str, "goal": str, "facts": int32 array (k, 3) of (predicate, a, b)}.
py::object observation_to_python(EnvCore& env, const StepResult& r);
py::dict facts_observation(const Observation& obs);
// Gymnasium's info: action_mask (bool array, index primitive * objects + object),
// action_executable, action_succeeded, feedback, subgoals_satisfied, subgoals_total, success,
// episode_step, and every step metric the simulator reports under "metrics" (a dict), so a
// metric a simulator adds reaches Python without code here.
py::dict info_to_python(const Info& info);

template <class T>
py::array_t<T> array_of(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

}  // namespace lithe::python

#endif  // LITHE_PYTHON_CONVERT_H_
