lithe_add_plugin(simulator symbolic SOURCES symbolic_simulator.cpp LIBS lithe_world)

if(LITHE_BUILD_TESTS)
  lithe_add_test(symbolic_simulator_test symbolic_simulator_test.cpp
                 LIBS lithe_simulator_symbolic_objects lithe_world_test_support
                      lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_simulator_symbolic)
  # The plugin through the loader, as the host and learners use it.
  lithe_add_test(symbolic_plugin_test symbolic_plugin_test.cpp
                 LIBS lithe_host lithe_world_test_support lithe_sdk_testing
                 PLUGINS lithe_simulator_symbolic)
endif()
