# The test suite: unit tests of the core, fixture plugins, CLI smoke tests.
add_subdirectory(fixtures/plugins)

lithe_add_test(host_test host/loader_test.cpp host/yaml_params_test.cpp host/bridge_test.cpp
               host/bridge_errors_test.cpp host/encoder_cache_test.cpp host/descriptor_replay_test.cpp
               LIBS lithe_host lithe_sdk_testing)
target_compile_definitions(host_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
  LITHE_DESCRIPTOR_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/descriptor_seeds")
# The descriptor fuzzer's decoder, which descriptor_replay_test.cpp shares.
target_include_directories(host_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
add_dependencies(host_test lithe_fixture_plugins lithe_encoder_hashing lithe_learner_random)
if(LITHE_ISA_LEVELS)
  lithe_add_test(isa_variants_test host/isa_variants_test.cpp LIBS lithe_host)
  target_compile_definitions(isa_variants_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}")
  add_dependencies(isa_variants_test lithe_fixture_plugins)
endif()

# A third-party plugin, built against the installed SDK only.
add_test(NAME install:out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/out_of_tree
                 # The third party builds with this build's flags (sanitizers in debug).
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:out_of_tree_plugin PROPERTIES TIMEOUT 300)
# What a third-party author does, from the full installed prefix only (docs/new_plugin.md).
add_test(NAME install:third_party_author
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/third_party_test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/third_party
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:third_party_author PROPERTIES TIMEOUT 300)

# The whole installation, moved after installing, finds its data and plugins relative to itself.
add_test(NAME install:relocated
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/relocated_install_test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/relocated
                 "${CMAKE_BUILD_TYPE}")
set_tests_properties(install:relocated PROPERTIES TIMEOUT 300)

# The Debian package of this build, unpacked into a scratch root.
add_test(NAME install:deb_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_package_test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/deb_package
                 ${PROJECT_VERSION}
                 # The example builds with this build's flags (sanitizers in debug).
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:deb_package PROPERTIES TIMEOUT 300)
# The examples build with this build's compiler too: a clang-sanitized runner cannot load a
# GCC-sanitized plugin (two ASan runtimes).
set_tests_properties(install:out_of_tree_plugin install:third_party_author install:deb_package
                     PROPERTIES ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER}")

lithe_add_test(cli_test cli/plugins_cli_test.cpp cli/study_cli_test.cpp cli/scale_cli_test.cpp
               cli/input_cli_test.cpp
               LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
                                           LITHE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test lithe lithe_fixture_plugins lithe_simulator_symbolic lithe_activity_bddl
                 lithe_encoder_hashing lithe_learner_random)

# lithe run over 2 MPI ranks gives one process's files (docs/cluster.md).
if(LITHE_WITH_MPI AND LITHE_MPIEXEC)
  add_test(NAME cli:mpi_two_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_run_test.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/tests/mpi_two_ranks ${LITHE_MPIEXEC})
else()
  add_test(NAME cli:mpi_two_ranks
           COMMAND ${CMAKE_COMMAND} -E echo
                   "skipped: built without MPI (LITHE_WITH_MPI=OFF or no mpirun); install libopenmpi-dev openmpi-bin and reconfigure")
  set_tests_properties(cli:mpi_two_ranks PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: built without MPI")
endif()
set_tests_properties(cli:mpi_two_ranks PROPERTIES TIMEOUT 300)

lithe_add_test(study_test study/spec_test.cpp study/run_test.cpp study/executor_test.cpp study/stats_test.cpp
               study/analysis_test.cpp study/report_test.cpp study/transfer_test.cpp LIBS lithe_study nlohmann_json::nlohmann_json)
target_compile_definitions(study_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
                                             LITHE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(study_test lithe_fixture_plugins lithe_simulator_symbolic lithe_activity_bddl
                 lithe_encoder_hashing lithe_encoder_wordnet lithe_learner_random lithe_learner_ppo)

add_subdirectory(activity)
lithe_add_test(symbolic_plugin_test world/symbolic_plugin_test.cpp
               LIBS lithe_host lithe_world lithe_sdk_testing)
add_dependencies(symbolic_plugin_test lithe_simulator_symbolic)
lithe_add_test(encoder_cli_test cli/encoder_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(encoder_cli_test lithe lithe_activity_bddl lithe_encoder_hashing
                 lithe_encoder_wordnet)
lithe_add_test(world_cli_test cli/world_cli_test.cpp cli/activity_cli_test.cpp
               LIBS nlohmann_json::nlohmann_json)
add_dependencies(world_cli_test lithe lithe_simulator_symbolic lithe_activity_bddl
                 lithe_activity_breakfast lithe_encoder_hashing lithe_learner_random)
if(LITHE_BUILD_SIMBODY)
  add_dependencies(world_cli_test lithe_simulator_simbody)
endif()

lithe_add_test(report_cli_test cli/report_cli_test.cpp LIBS lithe_study nlohmann_json::nlohmann_json)
add_dependencies(report_cli_test lithe lithe_simulator_symbolic lithe_activity_bddl lithe_encoder_hashing
                 lithe_learner_random)
