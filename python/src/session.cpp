#include "session.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "lithe/activity/errors.h"
#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"

namespace lithe::python {

namespace fs = std::filesystem;

namespace {

// This module's file (lib/python3/dist-packages/lithe/_lithe....so, built or installed).
fs::path module_file() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_file), &info) == 0 || info.dli_fname == nullptr)
    return {};
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(info.dli_fname, ec);
  return ec ? fs::path{} : file;
}

}  // namespace

std::shared_ptr<const host::Registry> registry_for(const std::vector<std::string>& plugin_path) {
  static std::mutex mutex;
  static std::map<std::vector<std::string>, std::shared_ptr<const host::Registry>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[plugin_path];
  if (!slot) {
    const fs::path builtin =
        (module_file().parent_path() / LITHE_PLUGIN_FROM_PYTHONDIR).lexically_normal();
    const std::vector<fs::path> extra(plugin_path.begin(), plugin_path.end());
    auto registry = std::make_shared<host::Registry>();
    registry->scan(host::plugin_search_path(extra, builtin));
    slot = std::move(registry);
  }
  return slot;
}

namespace {

template <class T>
std::vector<T> list_of(const py::handle& value) {
  std::vector<T> out;
  for (const auto& item : value) out.push_back(item.cast<T>());
  return out;
}

ParamValue scalar_value(const py::handle& v, const std::string& name) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<int64_t>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // numpy scalars and other number types.
  if (py::hasattr(v, "__index__")) return py::cast<int64_t>(v);
  if (py::hasattr(v, "__float__")) return py::cast<double>(v);
  throw InvalidArgument("parameter '" + name + "': expected a bool, int, float, str or a list of " +
                        "them, got " +
                        py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

ParamValue list_value(const py::handle& v, const std::string& name) {
  bool all_int = true, all_number = true, all_str = true;
  for (const auto& item : v) {
    const bool is_int = py::isinstance<py::int_>(item) && !py::isinstance<py::bool_>(item);
    all_int = all_int && is_int;
    all_number = all_number && (is_int || py::isinstance<py::float_>(item));
    all_str = all_str && py::isinstance<py::str>(item);
  }
  if (all_int) return list_of<int64_t>(v);
  if (all_number) return list_of<double>(v);
  if (all_str) return list_of<std::string>(v);
  throw InvalidArgument("parameter '" + name +
                        "': a list must hold only ints, only numbers or only strings");
}

// An int given for a float (or a list of ints for a list of floats) is that float.
ParamValue coerced(ParamValue value, const ParamSpec* spec) {
  if (spec == nullptr) return value;
  if (spec->type == ParamType::Float && std::holds_alternative<int64_t>(value))
    return static_cast<double>(std::get<int64_t>(value));
  if (spec->type == ParamType::FloatList && std::holds_alternative<std::vector<int64_t>>(value)) {
    const auto& ints = std::get<std::vector<int64_t>>(value);
    return std::vector<double>(ints.begin(), ints.end());
  }
  return value;
}

}  // namespace

Params params_from_python(const py::dict& given, const std::vector<ParamSpec>& specs) {
  Params out;
  for (const auto& [key, value] : given) {
    const auto name = py::str(key).cast<std::string>();
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    const bool is_list = py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value);
    out.set(name, coerced(is_list ? list_value(value, name) : scalar_value(value, name), spec));
  }
  return out;
}

py::object param_to_python(const ParamValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

namespace {

PyObject* new_error(py::module_& m, const char* name, std::initializer_list<PyObject*> bases) {
  py::tuple tuple(bases.size());
  size_t i = 0;
  for (PyObject* b : bases) tuple[i++] = py::reinterpret_borrow<py::object>(b);
  const std::string qualified = std::string("lithe.") + name;
  PyObject* type = PyErr_NewException(qualified.c_str(), tuple.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

// The Python classes, made once and kept for the life of the interpreter.
struct ErrorTypes {
  PyObject *error, *invalid, *bddl, *spec, *plugin, *load, *unknown, *state, *unsupported, *write;
};
ErrorTypes errors{};

// pybind11 calls translators with the exception_ptr by value.
void translate(std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
  try {
    if (p) std::rethrow_exception(p);
  } catch (const activity::BddlError& e) {
    PyErr_SetString(errors.bddl, e.what());
  } catch (const InvalidArgument& e) {
    PyErr_SetString(errors.invalid, e.what());
  } catch (const host::SpecError& e) {
    PyErr_SetString(errors.spec, e.what());
  } catch (const host::LoadError& e) {
    PyErr_SetString(errors.load, e.what());
  } catch (const host::UnknownPlugin& e) {
    PyErr_SetString(errors.unknown, e.what());
  } catch (const PluginError& e) {
    // The plugin's own kind of error, by the status code it crossed the C boundary with.
    PyObject* type = e.code() == LITHE_ERROR_STATE              ? errors.state
                     : e.code() == LITHE_ERROR_INVALID_ARGUMENT ? errors.invalid
                     : e.code() == LITHE_ERROR_UNSUPPORTED      ? errors.unsupported
                                                                : errors.plugin;
    PyErr_SetString(type, e.what());
  } catch (const StateError& e) {
    PyErr_SetString(errors.state, e.what());
  } catch (const Unsupported& e) {
    PyErr_SetString(errors.unsupported, e.what());
  } catch (const host::WriteError& e) {
    PyErr_SetString(errors.write, e.what());
  } catch (const Error& e) {
    PyErr_SetString(errors.error, e.what());
  }
}

}  // namespace

void register_errors(py::module_& m) {
  ErrorTypes& t = errors;
  t.error = new_error(m, "Error", {PyExc_Exception});
  t.invalid = new_error(m, "InvalidArgument", {t.error, PyExc_ValueError});
  t.bddl = new_error(m, "BddlError", {t.invalid});
  t.spec = new_error(m, "SpecError", {t.error, PyExc_ValueError});
  t.plugin = new_error(m, "PluginError", {t.error});
  t.load = new_error(m, "LoadError", {t.plugin});
  t.unknown = new_error(m, "UnknownPlugin", {t.plugin, PyExc_ValueError});
  t.state = new_error(m, "StateError", {t.error, PyExc_RuntimeError});
  t.unsupported = new_error(m, "Unsupported", {t.error, PyExc_NotImplementedError});
  t.write = new_error(m, "WriteError", {t.error, PyExc_OSError});
  py::register_exception_translator(&translate);
}

}  // namespace lithe::python
