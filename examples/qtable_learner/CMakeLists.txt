# A learner plugin built outside the lithe tree, against an installed lithe:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<lithe install prefix> && cmake --build build
#   ctest --test-dir build          # conformance (with transfer), then the Switches task
#   lithe --plugin-path build run my_study.yaml     # or plugin_path: in the spec
cmake_minimum_required(VERSION 3.22)
project(qtable_learner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(lithe 0.1 REQUIRED)  # lithe::sdk, lithe::sdk_testing, lithe_add_plugin_library

lithe_add_plugin_library(qtable qtable.cpp)  # -> libqtable.so

enable_testing()
add_executable(qtable_test qtable_test.cpp qtable.cpp)
target_link_libraries(qtable_test PRIVATE lithe::sdk_testing)
add_test(NAME qtable_learns_switches COMMAND qtable_test)
