lithe_add_plugin(learner random SOURCES random_learner.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(random_learner_test random_learner_test.cpp random_learner.cpp
                 LIBS lithe_sdk_testing)
endif()
