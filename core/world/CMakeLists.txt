# The household world model shared by every simulator backend (docs/world.md), the symbolic
# backend, and the category table compiled in from data/categories.yaml.
set(LITHE_CATEGORIES_YAML ${CMAKE_CURRENT_SOURCE_DIR}/data/categories.yaml)
set(LITHE_CATEGORIES_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_categories.cpp)
add_custom_command(
  OUTPUT ${LITHE_CATEGORIES_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${LITHE_CATEGORIES_YAML} -DOUT=${LITHE_CATEGORIES_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_yaml.cmake
  DEPENDS ${LITHE_CATEGORIES_YAML} ${CMAKE_CURRENT_SOURCE_DIR}/embed_yaml.cmake
  COMMENT "Embedding the category table")

add_library(lithe_world STATIC
  src/categories.cpp
  src/episode.cpp
  src/failure.cpp
  src/goal.cpp
  src/planner.cpp
  src/simulator.cpp
  src/solve.cpp
  src/symbolic.cpp
  src/world.cpp
  ${LITHE_CATEGORIES_CPP})
add_library(lithe::world ALIAS lithe_world)
target_include_directories(lithe_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# solve.h gives the planner's solution as JSON (lithe solve --json, a study's references).
target_link_libraries(lithe_world PUBLIC lithe_sdk lithe_activity nlohmann_json::nlohmann_json
                      PRIVATE lithe_host yaml-cpp)
lithe_target_defaults(lithe_world)

# The world tests' support library is also the benchmarks' (bench/world_bench.cpp), so the
# folder is always added; the tests only with LITHE_BUILD_TESTS.
add_subdirectory(test)
