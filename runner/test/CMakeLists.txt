# The `lithe` command line, run as a user runs it (run_lithe.h starts the built binary).
lithe_add_test(cli_test plugins_cli_test.cpp study_cli_test.cpp scale_cli_test.cpp input_cli_test.cpp
               trace_cli_test.cpp sweep_cli_test.cpp
               LIBS lithe_study_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
                                           LITHE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test lithe lithe_fixture_plugins lithe_simulator_symbolic lithe_activity_bddl
                 lithe_encoder_hashing lithe_learner_random lithe_learner_ppo)

lithe_add_test(encoder_cli_test encoder_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(encoder_cli_test lithe lithe_activity_bddl lithe_encoder_hashing
                 lithe_encoder_wordnet lithe_encoder_bert lithe_simulator_symbolic)
target_compile_definitions(encoder_cli_test PRIVATE
  BERT_FIXTURES="${PROJECT_SOURCE_DIR}/plugins/encoder/bert/fixtures")
lithe_add_test(world_cli_test world_cli_test.cpp activity_cli_test.cpp
               LIBS nlohmann_json::nlohmann_json)
add_dependencies(world_cli_test lithe lithe_simulator_symbolic lithe_activity_bddl
                 lithe_activity_breakfast lithe_encoder_hashing lithe_learner_random)
if(LITHE_BUILD_SIMBODY)
  add_dependencies(world_cli_test lithe_simulator_simbody)
endif()

lithe_add_test(report_cli_test report_cli_test.cpp
               LIBS lithe_study lithe_study_test_support nlohmann_json::nlohmann_json)
add_dependencies(report_cli_test lithe lithe_simulator_symbolic lithe_activity_bddl lithe_encoder_hashing
                 lithe_learner_random)

# lithe run over 2 MPI ranks gives one process's files (docs/cluster.md): a scratch study, and a
# ppo transfer study (its second batch planned from the sources every rank chose), and a sweep of
# one (every setting's runs in one pool).
foreach(study scratch transfer sweep allpairs)
  if(study STREQUAL "scratch")
    set(test cli:mpi_two_ranks)
  else()
    set(test cli:mpi_${study}_two_ranks)
  endif()
  if(LITHE_WITH_MPI AND LITHE_MPIEXEC)
    add_test(NAME ${test}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_BINARY_DIR}/tests/mpi_${study}_two_ranks ${LITHE_MPIEXEC} ${study})
  else()
    add_test(NAME ${test}
             COMMAND ${CMAKE_COMMAND} -E echo
                     "skipped: built without MPI (LITHE_WITH_MPI=OFF or no mpirun); install libopenmpi-dev openmpi-bin and reconfigure")
    set_tests_properties(${test} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: built without MPI")
  endif()
  set_tests_properties(${test} PROPERTIES TIMEOUT 300)
endforeach()

# The docs' plugin tables are `lithe plugins --markdown` (scripts/docs_tables.py --fix writes them).
add_test(NAME docs:plugin_tables
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/docs_tables.py --lithe
                 $<TARGET_FILE:lithe>)

# scripts/learning_gap.py on a trace the real binary writes (docs/findings.md): seconds.
add_test(NAME scripts:learning_gap
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/test/test_learning_gap.py
                 $<TARGET_FILE:lithe>)
set_tests_properties(scripts:learning_gap PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                     TIMEOUT 60)
