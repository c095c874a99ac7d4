# Links the SDK only, as a third-party activity would.
lithe_add_plugin(activity breakfast SOURCES breakfast_activity.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(breakfast_activity_test breakfast_activity_test.cpp breakfast_activity.cpp
                 LIBS lithe_activity lithe_world lithe_sdk_testing)
endif()
