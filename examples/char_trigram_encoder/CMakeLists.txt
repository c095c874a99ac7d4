# An encoder plugin built outside the lithe tree, against the installed SDK only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<lithe install prefix> && cmake --build build
#   lithe --plugin-path build plugins
cmake_minimum_required(VERSION 3.22)
project(char_trigram_encoder LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(lithe 0.1 REQUIRED)  # lithe::sdk, lithe::sdk_testing, lithe_add_plugin_library

lithe_add_plugin_library(char_trigram char_trigram.cpp)  # -> libchar_trigram.so

# The plugin's own test runs lithe's encoder conformance suite on it.
enable_testing()
add_executable(char_trigram_test char_trigram_test.cpp char_trigram.cpp)
target_link_libraries(char_trigram_test PRIVATE lithe::sdk_testing)
add_test(NAME char_trigram_conformance COMMAND char_trigram_test)
