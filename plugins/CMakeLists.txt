# In-tree plugins, one folder each: plugins/<kind>/<name>/.
add_subdirectory(activity/bddl)
add_subdirectory(activity/breakfast)
add_subdirectory(encoder/hashing)
add_subdirectory(learner/random)
add_subdirectory(simulator/symbolic)
if(LITHE_BUILD_SIMBODY)
  add_subdirectory(simulator/simbody)
endif()
