lithe_add_plugin(learner random SOURCES random_learner.cpp)
