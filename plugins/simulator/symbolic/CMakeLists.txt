lithe_add_plugin(simulator symbolic SOURCES symbolic_simulator.cpp LIBS lithe_world)

if(LITHE_BUILD_TESTS)
  lithe_add_test(symbolic_simulator_test symbolic_simulator_test.cpp symbolic_simulator.cpp
                 LIBS lithe_world lithe_sdk_testing)
endif()
