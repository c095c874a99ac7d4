# Experiment specs and the study runner.
add_library(lithe_study STATIC
  src/activities.cpp
  src/analysis.cpp
  src/run.cpp
  src/spec.cpp
  src/stats.cpp)
target_include_directories(lithe_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_study PUBLIC lithe_host lithe_activity PRIVATE nlohmann_json::nlohmann_json)
lithe_target_defaults(lithe_study)
