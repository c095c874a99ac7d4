lithe_add_plugin(learner ppo SOURCES ppo_learner.cpp checkpoint.cpp LIBS Eigen3::Eigen)

if(LITHE_BUILD_TESTS)
  lithe_add_test(ppo_learner_test ppo_learner_test.cpp ppo_gradient_test.cpp ppo_checkpoint_test.cpp ppo_learner.cpp
                 checkpoint.cpp LIBS lithe_sdk_testing Eigen3::Eigen)
endif()
