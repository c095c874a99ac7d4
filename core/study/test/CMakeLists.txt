# lithe_study: specs, the study runner, statistics, analysis, the report's files.
lithe_add_test(study_test spec_test.cpp run_test.cpp stats_test.cpp analysis_test.cpp report_test.cpp
               LIBS lithe_study lithe_study_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(study_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}")
add_dependencies(study_test lithe_fixture_plugins)

# A synthetic study, input for the report writers' tests here and `lithe report`'s in runner/test:
# #include "lithe/study/test/synthetic_study.h".
add_library(lithe_study_test_support INTERFACE)
target_include_directories(lithe_study_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_study_test_support INTERFACE lithe_study)
