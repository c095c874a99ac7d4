# The simbody simulator: physical scenes settled by Simbody (docs/simbody.md).
# Only physics.cpp includes Simbody. Its headers do not compile as C++20, and Debian builds
# the libraries without NDEBUG, so that one target is C++17 with -UNDEBUG (an NDEBUG TU sees
# other class layouts and crashes in realizeTopology); nothing else sees Simbody.
# Geometry and contact, shared by the physics and the scene.
add_library(lithe_simbody_geometry STATIC body.cpp contact.cpp geometry.cpp)
target_include_directories(lithe_simbody_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
lithe_target_defaults(lithe_simbody_geometry)

add_library(lithe_simbody_physics STATIC physics.cpp)
target_link_libraries(lithe_simbody_physics PUBLIC lithe_simbody_geometry
                      PRIVATE SimTKsimbody SimTKmath SimTKcommon)
set_target_properties(lithe_simbody_physics PROPERTIES CXX_STANDARD 17)
target_compile_options(lithe_simbody_physics PRIVATE -UNDEBUG)
lithe_target_defaults(lithe_simbody_physics)

# The scene: layout, sampling, predicates, primitives, in the world model's Kinematics types.
add_library(lithe_simbody_scene STATIC layout.cpp measure.cpp sampler.cpp scene.cpp shapes.cpp)
target_link_libraries(lithe_simbody_scene PUBLIC lithe_simbody_physics lithe_world)
lithe_target_defaults(lithe_simbody_scene)

lithe_add_plugin(simulator simbody SOURCES simbody_simulator.cpp
                 LIBS lithe_simbody_scene lithe_world)

add_executable(lithe_simbody_physics_bench physics_bench.cpp)
target_link_libraries(lithe_simbody_physics_bench PRIVATE lithe_simbody_physics)
lithe_target_defaults(lithe_simbody_physics_bench)

if(LITHE_BUILD_TESTS)
  lithe_add_test(simbody_physics_test physics_test.cpp LIBS lithe_simbody_physics)
  lithe_add_test(simbody_scene_test scene_test.cpp LIBS lithe_simbody_scene)
  lithe_add_test(simbody_simulator_test simbody_simulator_test.cpp
                 LIBS lithe_simulator_simbody_objects lithe_world_test_support lithe_host_test_support
                      lithe_sdk_testing
                 PLUGINS lithe_simulator_simbody)
endif()
