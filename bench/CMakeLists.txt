# On-demand benchmark programs (not tests); see docs/benchmarks.md.
add_executable(bddl_bench bddl_bench.cpp)
target_link_libraries(bddl_bench PRIVATE lithe_activity nlohmann_json::nlohmann_json)
lithe_target_defaults(bddl_bench)
