# On-demand benchmark programs (not tests); see docs/benchmarks.md.
add_executable(bddl_bench bddl_bench.cpp)
target_link_libraries(bddl_bench PRIVATE lithe_activity nlohmann_json::nlohmann_json)
lithe_target_defaults(bddl_bench)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE lithe_bench_loop lithe_world lithe_world_test_support
                      lithe_study nlohmann_json::nlohmann_json)
add_dependencies(world_bench lithe_simulator_symbolic lithe_activity_bddl)
lithe_target_defaults(world_bench)

# The cross-check script's bookkeeping (run order, job width, report), without SB3: seconds.
if(LITHE_BUILD_TESTS AND LITHE_BUILD_PYTHON)
  add_test(NAME bench:sb3_crosscheck
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_sb3_crosscheck.py)
  set_tests_properties(bench:sb3_crosscheck PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 60)
endif()

# The analysis at the all-pairs study's size (docs/benchmarks.md, "Analysis").
add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE lithe_study lithe_study_test_support
                      nlohmann_json::nlohmann_json)
lithe_target_defaults(analysis_bench)

# Resuming a finished study as its run count grows (planning, verifying, reading back): it
# fabricates the runs' folders, so it needs the study runner's own headers.
add_executable(resume_bench resume_bench.cpp)
target_link_libraries(resume_bench PRIVATE lithe_study nlohmann_json::nlohmann_json)
target_include_directories(resume_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/study/src)
add_dependencies(resume_bench lithe_simulator_symbolic lithe_activity_bddl lithe_encoder_hashing
                 lithe_learner_ppo)
lithe_target_defaults(resume_bench)
