// lithe._lithe: the C++ half of the lithe Python package (python/lithe/ is the other half).
#include <pybind11/pybind11.h>

#include "bind.h"
#include "lithe/sdk/abi.h"
#include "lithe_git_revision.h"
#include "session.h"

PYBIND11_MODULE(_lithe, m) {
  m.doc() = "lithe's environments, encoders and studies (use the lithe package, not this module)";
  m.attr("__version__") = LITHE_VERSION;
  m.attr("git_revision") = LITHE_GIT_REVISION;
  m.attr("abi_version") = LITHE_SDK_ABI_VERSION;
  lithe::python::register_errors(m);
  lithe::python::bind_env(m);
  lithe::python::bind_tools(m);
}
