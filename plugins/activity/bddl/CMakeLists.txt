lithe_add_plugin(activity bddl SOURCES bddl_activity.cpp LIBS lithe_activity lithe_world)

if(LITHE_BUILD_TESTS)
  lithe_add_test(bddl_activity_test bddl_activity_test.cpp bddl_activity.cpp
                 LIBS lithe_activity lithe_world lithe_sdk_testing)
endif()
