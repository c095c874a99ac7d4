# Hand-made activities and the shipped BEHAVIOR-100 ones, completed as the host completes them,
# for the tests (and benchmarks) of the world model and of every simulator plugin:
# #include "lithe/world/test/fixtures.h", "lithe/world/test/shared_activities.h".
add_library(lithe_world_test_support INTERFACE)
target_include_directories(lithe_world_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_world_test_support INTERFACE lithe_world lithe_activity)

if(LITHE_BUILD_TESTS)
  lithe_add_test(world_test world_test.cpp LIBS lithe_world lithe_world_test_support)
endif()
