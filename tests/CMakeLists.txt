# The test suite: unit tests of the core, fixture plugins, CLI smoke tests.
add_subdirectory(activity)
lithe_add_test(symbolic_plugin_test symbolic_plugin_test.cpp
               LIBS lithe_host lithe_world lithe_sdk_testing)
add_dependencies(symbolic_plugin_test lithe_simulator_symbolic)
lithe_add_test(world_cli_test world_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(world_cli_test lithe lithe_simulator_symbolic lithe_activity_bddl)
if(LITHE_BUILD_SIMBODY)
  add_dependencies(world_cli_test lithe_simulator_simbody)
endif()
