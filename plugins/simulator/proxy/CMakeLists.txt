lithe_add_plugin(simulator proxy SOURCES proxy_simulator.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(proxy_simulator_test proxy_simulator_test.cpp
                 LIBS lithe_simulator_proxy_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_simulator_proxy)
endif()
