# On-demand benchmark programs (not tests); see docs/benchmarks.md. Not built by default:
# cmake --build build/release --target world_bench
add_executable(world_bench EXCLUDE_FROM_ALL world_bench.cpp ../runner/bench_loop.cpp)
target_link_libraries(world_bench PRIVATE lithe_world lithe_host nlohmann_json::nlohmann_json)
add_dependencies(world_bench lithe_simulator_symbolic)
lithe_target_defaults(world_bench)
