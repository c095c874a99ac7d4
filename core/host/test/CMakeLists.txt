# lithe_host's tests: the loader and its checks, YAML parameters and limits, checksums, the SDK's
# parameter tables, and the SDK's bridge, encoder cache and conformance suites as the host meets
# them (they load real and broken plugins).
lithe_add_test(host_test loader_test.cpp yaml_params_test.cpp yaml_load_test.cpp checksum_test.cpp
               param_table_test.cpp bridge_test.cpp bridge_errors_test.cpp encoder_cache_test.cpp
               sentence_encoder_test.cpp
               descriptor_replay_test.cpp
               LIBS lithe_host lithe_sdk_testing)
target_compile_definitions(host_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}"
  LITHE_DESCRIPTOR_SEEDS="${PROJECT_SOURCE_DIR}/tests/fuzz/descriptor_seeds")
# The descriptor fuzzer's decoder (tests/fuzz/descriptor_input.h), which the replay test shares.
target_include_directories(host_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_dependencies(host_test lithe_fixture_plugins lithe_encoder_hashing lithe_learner_random)
if(LITHE_ISA_LEVELS)
  lithe_add_test(isa_variants_test isa_variants_test.cpp LIBS lithe_host lithe_host_test_support)
  target_compile_definitions(isa_variants_test PRIVATE LITHE_FIXTURE_DIR="${LITHE_FIXTURE_DIR}")
  add_dependencies(isa_variants_test lithe_fixture_plugins)
endif()

# For a plugin's test: the plugin it was built for, opened from its .so through the host's
# checks (lithe/host/test/plugin_under_test.h; lithe_add_test ... PLUGINS <target>).
add_library(lithe_host_test_support INTERFACE)
target_include_directories(lithe_host_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_host_test_support INTERFACE lithe_host)
