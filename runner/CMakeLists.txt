add_executable(lithe
  activities_command.cpp
  bench_command.cpp
  bench_loop.cpp
  encoder_bench.cpp
  encoder_choice.cpp
  encoder_commands.cpp
  main.cpp
  plugins_command.cpp
  run_command.cpp
  scene_command.cpp
  simulator_choice.cpp
  solve_command.cpp)
target_link_libraries(lithe PRIVATE lithe_study lithe_host lithe_activity lithe_world CLI11::CLI11
                      nlohmann_json::nlohmann_json)
lithe_target_defaults(lithe)
# lithe bench encoder runs the bert tools of the source tree (make_fixtures.py, bench_torch.sh).
target_compile_definitions(lithe PRIVATE
  LITHE_BERT_TOOLS_DIR="${CMAKE_SOURCE_DIR}/plugins/encoder/bert")
install(TARGETS lithe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
