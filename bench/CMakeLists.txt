# On-demand benchmark programs (not tests); see docs/benchmarks.md.
add_executable(bddl_bench bddl_bench.cpp)
target_link_libraries(bddl_bench PRIVATE lithe_activity nlohmann_json::nlohmann_json)
lithe_target_defaults(bddl_bench)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE lithe_bench_loop lithe_world lithe_world_test_support
                      lithe_study nlohmann_json::nlohmann_json)
add_dependencies(world_bench lithe_simulator_symbolic lithe_activity_bddl)
lithe_target_defaults(world_bench)
