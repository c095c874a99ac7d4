# lithe_study: specs, the study runner, statistics, analysis, the report's files.
lithe_add_test(study_test spec_test.cpp run_test.cpp executor_test.cpp stats_test.cpp fast_stats_test.cpp
               analysis_test.cpp findings_test.cpp hypothesis_test.cpp report_test.cpp
               transfer_test.cpp shared_cache_test.cpp sweep_test.cpp figure_layout_test.cpp
               grow_test.cpp references_test.cpp
               LIBS lithe_study lithe_study_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(study_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
                                             LITHE_PROJECT_VERSION="${PROJECT_VERSION}"
                                             LITHE_BEHAVIOR100_MANIFEST="${PROJECT_SOURCE_DIR}/data/behavior100/activity_manifest.txt")
add_dependencies(study_test lithe_fixture_plugins lithe_simulator_symbolic lithe_activity_bddl
                 lithe_encoder_hashing lithe_encoder_wordnet lithe_learner_random lithe_learner_ppo
                 lithe_simulator_simbody)

# Shared by the study tests here and the command-line tests in runner/test:
# "lithe/study/test/synthetic_study.h" (a synthetic study, input for the report writers' tests and
# `lithe report`'s), "study_files.h" (reading and comparing results folders), "study_registry.h"
# (the plugins, with the flaky fixture learner, and specs from YAML text).
add_library(lithe_study_test_support INTERFACE)
target_include_directories(lithe_study_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_study_test_support INTERFACE lithe_study)
