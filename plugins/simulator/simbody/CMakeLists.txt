# The simbody simulator: physical scenes settled by Simbody (docs/simbody.md).
# Only physics.cpp includes Simbody. Its headers do not compile as C++20, and Debian builds
# the libraries without NDEBUG, so every target here is C++17 with -UNDEBUG (an NDEBUG TU
# sees other class layouts and crashes in realizeTopology).
add_library(lithe_simbody_core STATIC
  body.cpp
  contact.cpp
  geometry.cpp
  physics.cpp)
target_include_directories(lithe_simbody_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lithe_simbody_core PRIVATE SimTKsimbody SimTKmath SimTKcommon)
set_target_properties(lithe_simbody_core PROPERTIES CXX_STANDARD 17)
target_compile_options(lithe_simbody_core PRIVATE -UNDEBUG)
lithe_target_defaults(lithe_simbody_core)

add_executable(lithe_simbody_physics_bench physics_bench.cpp)
target_link_libraries(lithe_simbody_physics_bench PRIVATE lithe_simbody_core)
set_target_properties(lithe_simbody_physics_bench PROPERTIES CXX_STANDARD 17)
lithe_target_defaults(lithe_simbody_physics_bench)
