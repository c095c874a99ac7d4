// The parts of the lithe._lithe module, each defined in its own file.
#ifndef LITHE_PYTHON_BIND_H_
#define LITHE_PYTHON_BIND_H_

#include <pybind11/pybind11.h>

namespace lithe::python {

void bind_env(pybind11::module_& m);    // EnvCore, VectorCore (bind_env.cpp)
void bind_tools(pybind11::module_& m);  // EncoderCore, plugin and activity lists, run_study

}  // namespace lithe::python

#endif  // LITHE_PYTHON_BIND_H_
