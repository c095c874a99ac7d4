# An activity plugin built outside the lithe tree, against an installed lithe:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<lithe install prefix> && cmake --build build
#   ctest --test-dir build          # conformance, then solved through the installed lithe
#   lithe --plugin-path build solve watering_plants
cmake_minimum_required(VERSION 3.22)
project(watering_plants_activity LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

# lithe::sdk, lithe::sdk_testing, lithe::lithe (the runner), LITHE_PLUGIN_DIR,
# lithe_add_plugin_library, lithe_add_plugin_test
find_package(lithe 0.1 REQUIRED)

lithe_add_plugin_library(watering_plants watering_plants.cpp)  # -> libwatering_plants.so

enable_testing()
# The raw data through the activity conformance suite, in C++.
add_executable(watering_plants_test watering_plants_test.cpp watering_plants.cpp)
target_link_libraries(watering_plants_test PRIVATE lithe::sdk_testing)
add_test(NAME watering_plants_raw COMMAND watering_plants_test)
# The completed activity: conformance, categories, the symbolic simulator's suite, placement
# and a plan reaching the goal; then lithe solve in the physical simulator.
lithe_add_plugin_test(NAME watering_plants_check PLUGIN watering_plants
                      COMMAND activity check watering_plants --simulator symbolic)
lithe_add_plugin_test(NAME watering_plants_solve PLUGIN watering_plants
                      COMMAND solve watering_plants --simulator simbody)
