// What every object of the Python module shares: the plugin registry over a search path (one
// per path, scanned once per process), plugin parameters from Python values, and lithe's errors
// as Python exceptions.
#ifndef LITHE_PYTHON_SESSION_H_
#define LITHE_PYTHON_SESSION_H_

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/sdk/params.h"

namespace lithe::python {

namespace py = pybind11;

// The registry over the module's own plugin folder (<prefix>/lib/lithe/plugins, found from
// where this module is), then `plugin_path`, then LITHE_PLUGIN_PATH: the CLI's search order.
std::shared_ptr<const host::Registry> registry_for(const std::vector<std::string>& plugin_path);

// `given` (a Python dict of plugin parameters) as Params for a plugin with `specs`: Python
// bool, int, float, str and lists of them; an int where the spec asks for a float is that
// float. The values are checked later by the registry, with the CLI's messages.
Params params_from_python(const py::dict& given, const std::vector<ParamSpec>& specs);

// A Params value as a Python object (bool, int, float, str or list).
py::object param_to_python(const ParamValue& value);

// Defines lithe.Error and its subclasses in `m` and translates lithe's C++ exceptions to them.
void register_errors(py::module_& m);

}  // namespace lithe::python

#endif  // LITHE_PYTHON_SESSION_H_
