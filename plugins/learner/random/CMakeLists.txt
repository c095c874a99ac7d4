lithe_add_plugin(learner random SOURCES random_learner.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(random_learner_test random_learner_test.cpp
                 LIBS lithe_learner_random_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_learner_random)
endif()
