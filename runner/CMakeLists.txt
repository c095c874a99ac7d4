# The simulator benchmark loop and CPU clocks, shared by `lithe bench` and bench/world_bench.
add_library(lithe_bench_loop STATIC bench_loop.cpp)
target_include_directories(lithe_bench_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_bench_loop PUBLIC lithe_sdk PRIVATE lithe_world)
lithe_target_defaults(lithe_bench_loop)

# The scene picture (scene_picture.h): `lithe scene render` and the Python package's render().
add_library(lithe_scene_picture STATIC scene_picture.cpp)
target_include_directories(lithe_scene_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_scene_picture PUBLIC lithe_sdk PRIVATE lithe_host)
lithe_target_defaults(lithe_scene_picture)

add_executable(lithe
  activities_command.cpp
  bench_command.cpp
  activity_source.cpp
  encoder_bench.cpp
  encoder_choice.cpp
  encoder_commands.cpp
  learner_bench.cpp
  main.cpp
  plugins_command.cpp
  findings_command.cpp
  report_command.cpp
  rerun_command.cpp
  run_command.cpp
  scene_command.cpp
  simulator_choice.cpp
  solve_command.cpp)
target_link_libraries(lithe PRIVATE lithe_bench_loop lithe_scene_picture lithe_study lithe_host lithe_activity lithe_world lithe_sdk_testing CLI11::CLI11
                      nlohmann_json::nlohmann_json Eigen3::Eigen)
lithe_target_defaults(lithe)

# `lithe --version`: the project version (configured) and the git revision (each build).
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/version.h" @ONLY)
target_include_directories(lithe PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" ${LITHE_GENERATED_DIR})
add_dependencies(lithe lithe_git_revision)
install(TARGETS lithe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

if(LITHE_BUILD_TESTS)
  add_subdirectory(test)
endif()
