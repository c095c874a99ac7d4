lithe_add_plugin(activity bddl SOURCES bddl_activity.cpp LIBS lithe_activity lithe_world)

if(LITHE_BUILD_TESTS)
  lithe_add_test(bddl_activity_test bddl_activity_test.cpp
                 LIBS lithe_activity_bddl_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_activity_bddl)
endif()
