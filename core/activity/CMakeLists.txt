# BDDL activities: parsing, goal semantics (evaluation and grounding, exactly as upstream bddl
# 1.0.1), the object taxonomy and the texts. Depends on the SDK only (its validate_activity
# checks plugin activities; privately on nlohmann_json).
add_library(lithe_activity STATIC
  src/bddl.cpp
  src/catalog.cpp
  src/complete.cpp
  src/errors.cpp
  src/goal.cpp
  src/pairs_check.cpp
  src/grounding.cpp
  src/sexpr.cpp
  src/summary.cpp
  src/taxonomy.cpp
  src/text.cpp)
add_library(lithe::activity ALIAS lithe_activity)
target_include_directories(lithe_activity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_activity PUBLIC lithe_sdk PRIVATE nlohmann_json::nlohmann_json)
# The data folder relative to the runner's, the plugins' and the Python module's folders (catalog.cpp): no absolute
# path, so an installation can be moved.
file(RELATIVE_PATH data_from_bindir "/${CMAKE_INSTALL_BINDIR}" "/${LITHE_DATA_SUBDIR}")
file(RELATIVE_PATH data_from_plugindir "/${LITHE_PLUGIN_SUBDIR}" "/${LITHE_DATA_SUBDIR}")
file(RELATIVE_PATH data_from_pythondir "/${LITHE_PYTHON_SUBDIR}/lithe" "/${LITHE_DATA_SUBDIR}")
target_compile_definitions(lithe_activity PRIVATE
  LITHE_DATA_FROM_BINDIR="${data_from_bindir}" LITHE_DATA_FROM_PLUGINDIR="${data_from_plugindir}"
  LITHE_DATA_FROM_PYTHONDIR="${data_from_pythondir}")
lithe_target_defaults(lithe_activity)

if(LITHE_BUILD_TESTS)
  add_subdirectory(test)
endif()
