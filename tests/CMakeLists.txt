# The test suite: unit tests of the core, fixture plugins, CLI smoke tests.
add_subdirectory(fixtures/plugins)

lithe_add_test(host_test host/loader_test.cpp host/yaml_params_test.cpp host/bridge_test.cpp
               LIBS lithe_host lithe_sdk_testing)
target_compile_definitions(host_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}")
add_dependencies(host_test lithe_fixture_plugins lithe_encoder_hashing lithe_learner_random)
