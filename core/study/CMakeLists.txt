# Experiment specs, the study runner and its analysis and report.
add_library(lithe_study STATIC
  src/activities.cpp
  src/activity_rules.cpp
  src/analysis.cpp
  src/executor.cpp
  src/findings.cpp
  src/forecast.cpp
  src/kinds.cpp
  src/mantel.cpp
  src/metrics_csv.cpp
  src/parallel.cpp
  src/references.cpp
  src/report.cpp
  src/report_document.cpp
  src/figure_layout.cpp
  src/report_figures.cpp
  src/report_folder.cpp
  src/report_util.cpp
  src/run.cpp
  src/run_files.cpp
  src/run_inputs.cpp
  src/run_plan.cpp
  src/selection.cpp
  src/similarity.cpp
  src/spec.cpp
  src/stats.cpp
  src/step_trace.cpp
  src/study_files.cpp
  src/summary.cpp
  src/study_inputs.cpp
  src/sweep.cpp
  src/sweep_run.cpp
  src/transfer_measures.cpp)
target_include_directories(lithe_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_study PUBLIC lithe_host lithe_activity nlohmann_json::nlohmann_json)
# The `activities: all` rule judges activities by the household world model (activity_rules.cpp).
target_link_libraries(lithe_study PRIVATE lithe_world)
target_compile_definitions(lithe_study PRIVATE LITHE_VERSION="${PROJECT_VERSION}")
lithe_target_defaults(lithe_study)

# results.json records the revision the binary was built from (lithe_git_revision, top level).
add_dependencies(lithe_study lithe_git_revision)
target_include_directories(lithe_study PRIVATE ${LITHE_GENERATED_DIR})

# Runs spread over MPI ranks (executor.cpp, docs/cluster.md); without MPI the same code runs
# every job in this process.
if(LITHE_WITH_MPI)
  target_link_libraries(lithe_study PRIVATE MPI::MPI_C)
  target_compile_definitions(lithe_study PRIVATE LITHE_WITH_MPI=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(lithe_study PUBLIC Threads::Threads)
if(LITHE_BUILD_TESTS)
  add_subdirectory(test)
endif()
