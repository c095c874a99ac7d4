# Links the SDK only, as a third-party activity would.
lithe_add_plugin(activity breakfast SOURCES breakfast_activity.cpp)

# Its test uses none of its internals: everything goes through the built .so, as a third party's.
if(LITHE_BUILD_TESTS)
  lithe_add_test(breakfast_activity_test breakfast_activity_test.cpp
                 LIBS lithe_activity lithe_world lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_activity_breakfast)
endif()
