cmake_minimum_required(VERSION 3.22)
project(lithe VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Language-Informed Transfer for Household Embodied activities")

# C++20 everywhere except the one target that includes Simbody headers (plugins/simulator/simbody).
# The installed SDK headers (sdk/) stay C++17 for third-party plugins (sdk/CMakeLists.txt).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Plugins export exactly one symbol; everything else stays hidden.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(LITHE_BUILD_TESTS "Build the test suite" ON)
option(LITHE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(LITHE_BUILD_SIMBODY "Build the Simbody simulator plugin" ON)
# x86-64 levels numeric plugins are built for (lithe_add_plugin ... ISA_VARIANTS); the best one
# the CPU runs is chosen at load time. Empty: one portable build (the sanitizer and fuzz presets,
# other architectures).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(default_isa_levels "x86-64;x86-64-v3;x86-64-v4")
endif()
set(LITHE_ISA_LEVELS "${default_isa_levels}" CACHE STRING "x86-64 levels of ISA_VARIANTS plugins")

include(GNUInstallDirs)
# One layout for the build tree and the install tree: bin/lithe finds its plugins in
# ../lib/lithe/plugins with no configuration.
set(LITHE_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/lithe/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(LITHE_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${LITHE_PLUGIN_SUBDIR}")
# The Python package (python/): Debian's folder for modules of every Python 3, in the build tree
# as in an installation, so `PYTHONPATH=<prefix or build>/lib/python3/dist-packages`.
set(LITHE_PYTHON_SUBDIR "lib/python3/dist-packages")

# lithe's data (data/behavior100: the BEHAVIOR-100 definitions and taxonomy) and the configs,
# installed to share/lithe. The build tree gets the same layout through links to the sources, so
# binaries find the data relative to themselves the same way built or installed (catalog.h).
set(LITHE_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/lithe")
set(LITHE_DATA_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${LITHE_DATA_SUBDIR}")
file(MAKE_DIRECTORY "${LITHE_DATA_OUTPUT_DIR}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/data/behavior100" "${LITHE_DATA_OUTPUT_DIR}/behavior100" SYMBOLIC)
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/configs" "${LITHE_DATA_OUTPUT_DIR}/configs" SYMBOLIC)
# lithe bench encoder's bert tools (make_fixtures.py, bench_torch.sh), found the same way.
file(MAKE_DIRECTORY "${LITHE_DATA_OUTPUT_DIR}/tools")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/plugins/encoder/bert" "${LITHE_DATA_OUTPUT_DIR}/tools/bert" SYMBOLIC)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
if(LITHE_BUILD_SIMBODY)
  find_package(Simbody REQUIRED)
endif()

# Warnings for lithe's own code (third-party headers come in through imported targets, so as
# -isystem, and are not checked). LITHE_WERROR makes them errors: ON in the presets (CI, lithe's
# developers), OFF for a plain configure, so a user's newer compiler with new warnings still builds.
# -Wno-restrict: GCC 12 reports false positives inside std::string at -O3 (GCC bug 105329).
option(LITHE_WERROR "Treat warnings in lithe's own code as errors" OFF)
set(LITHE_WARNINGS -Wall -Wextra -Wshadow -Wpedantic -Wno-missing-field-initializers)
if(LITHE_WERROR)
  list(APPEND LITHE_WARNINGS -Werror)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND LITHE_WARNINGS -Wno-restrict)
endif()
# Boost.DLL on std::filesystem: no Boost library is linked anywhere.
add_compile_definitions(BOOST_DLL_USE_STD_FS)

find_package(nlohmann_json 3 REQUIRED)
# Studies spread their runs over MPI ranks when lithe is built with MPI (Open MPI: Debian's
# libopenmpi-dev); on by default when it is found, and a build without it still runs everything
# in one process (docs/cluster.md).
find_package(MPI COMPONENTS C QUIET)
option(LITHE_WITH_MPI "Spread study runs over MPI ranks (needs MPI's C API)" ${MPI_C_FOUND})
if(LITHE_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  find_program(LITHE_MPIEXEC NAMES mpirun mpiexec)
endif()
# The Python package (python/, docs/python.md), for Debian's /usr/bin/python3 (not a pyenv shim
# on PATH): on by default when Python's headers and pybind11 are found; the presets turn it on
# in release and off in the sanitizer builds (an ASan-built module cannot load into python3).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(LITHE_BUILD_PYTHON "Build the Python package (needs python3-dev and pybind11-dev)" ${python_default})
if(LITHE_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
endif()
if(LITHE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
endif()

include(cmake/lithe.cmake)

# The git revision the binaries were built from (`lithe --version`, results.json): regenerated on
# every build into ${LITHE_GENERATED_DIR}/lithe_git_revision.h, rewritten only when it changed.
set(LITHE_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(lithe_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${LITHE_GENERATED_DIR}/lithe_git_revision.h
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${LITHE_GENERATED_DIR}/lithe_git_revision.h
  COMMENT "git revision")

# Fuzzing builds instrument lithe's own code for libFuzzer's coverage and check it with
# AddressSanitizer and UndefinedBehaviorSanitizer.
if(LITHE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LITHE_BUILD_FUZZERS needs clang (cmake --preset clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The deliberately broken plugins (tests/fixtures/plugins) that several libraries' tests load.
set(LITHE_FIXTURE_DIR "${PROJECT_BINARY_DIR}/tests/fixtures/plugins")

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(runner)
add_subdirectory(bench)
if(LITHE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(LITHE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LITHE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/install.cmake)
include(cmake/package.cmake)
