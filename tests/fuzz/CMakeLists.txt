# libFuzzer targets (LITHE_BUILD_FUZZERS, preset clang). scripts/fuzz.sh builds and runs them.
add_executable(bddl_parser_fuzz bddl_parser_fuzz.cpp)
target_link_libraries(bddl_parser_fuzz PRIVATE lithe_activity)
target_link_options(bddl_parser_fuzz PRIVATE -fsanitize=fuzzer)
lithe_target_defaults(bddl_parser_fuzz)

# The spec reader (YAML + --set) against the built-in plugins, which scripts/fuzz.sh builds.
add_executable(spec_reader_fuzz spec_reader_fuzz.cpp)
target_link_libraries(spec_reader_fuzz PRIVATE lithe_study)
target_link_options(spec_reader_fuzz PRIVATE -fsanitize=fuzzer)
lithe_target_defaults(spec_reader_fuzz)

# A fuzzed plugin descriptor through the loader's checks (PluginLibrary::check_descriptor).
add_executable(descriptor_fuzz descriptor_fuzz.cpp)
target_link_libraries(descriptor_fuzz PRIVATE lithe_host)
target_link_options(descriptor_fuzz PRIVATE -fsanitize=fuzzer)
lithe_target_defaults(descriptor_fuzz)
