lithe_add_plugin(simulator proxy SOURCES proxy_simulator.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(proxy_simulator_test proxy_simulator_test.cpp proxy_simulator.cpp
                 LIBS lithe_sdk_testing)
endif()
