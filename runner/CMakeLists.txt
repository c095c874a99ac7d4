add_executable(lithe
  activities_command.cpp
  bench_command.cpp
  bench_loop.cpp
  activity_source.cpp
  encoder_bench.cpp
  encoder_choice.cpp
  encoder_commands.cpp
  learner_bench.cpp
  main.cpp
  plugins_command.cpp
  report_command.cpp
  run_command.cpp
  scene_command.cpp
  simulator_choice.cpp
  solve_command.cpp)
target_link_libraries(lithe PRIVATE lithe_study lithe_host lithe_activity lithe_world lithe_sdk_testing CLI11::CLI11
                      nlohmann_json::nlohmann_json Eigen3::Eigen)
lithe_target_defaults(lithe)

# The git revision the build was configured from (`lithe --version`); a source tree that is no
# git checkout (a release tarball, a copied folder) says so instead.
set(LITHE_GIT_REVISION "unknown (not built from a git checkout)")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${CMAKE_SOURCE_DIR}" describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE revision RESULT_VARIABLE status ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(status EQUAL 0 AND revision)
    set(LITHE_GIT_REVISION "${revision}")
  endif()
endif()
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/version.h" @ONLY)
target_include_directories(lithe PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
install(TARGETS lithe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
