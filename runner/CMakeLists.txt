add_executable(lithe
  activities_command.cpp
  bench_command.cpp
  bench_loop.cpp
  learner_bench.cpp
  main.cpp
  plugins_command.cpp
  run_command.cpp
  scene_command.cpp
  simulator_choice.cpp
  solve_command.cpp)
target_link_libraries(lithe PRIVATE lithe_study lithe_host lithe_activity lithe_world CLI11::CLI11
                      nlohmann_json::nlohmann_json Eigen3::Eigen)
lithe_target_defaults(lithe)
install(TARGETS lithe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
