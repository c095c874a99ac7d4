# Helpers shared by every lithe target.

# lithe_target_defaults(<target>): warnings as errors for lithe's own code.
function(lithe_target_defaults target)
  target_compile_options(${target} PRIVATE ${LITHE_WARNINGS})
endfunction()

# lithe_add_plugin(<kind> <name> SOURCES ... [LIBS ...] [CXX17])
# Builds plugins/<kind>/<name> as a MODULE library liblithe_<kind>_<name>.so into the
# build tree's plugin folder, where bin/lithe finds it, and installs it beside the runner.
function(lithe_add_plugin kind name)
  cmake_parse_arguments(P "CXX17" "" "SOURCES;LIBS" ${ARGN})
  set(target lithe_${kind}_${name})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE lithe::sdk ${P_LIBS})
  lithe_target_defaults(${target})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${LITHE_PLUGIN_OUTPUT_DIR}"
    OUTPUT_NAME lithe_${kind}_${name})
  # Export nothing but lithe_plugin_entry, not even weak template instantiations.
  target_link_options(${target} PRIVATE "-Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/plugin.map")
  if(P_CXX17)
    set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION "${LITHE_PLUGIN_SUBDIR}" COMPONENT runtime)
endfunction()

# lithe_add_test(<name> <sources>... [LIBS ...]): a Catch2 test executable whose TEST_CASEs
# become CTest tests. Tests find the sources, the build and the built plugins through
# definitions, and the data as every binary does (core/activity catalog.h).
function(lithe_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  # catch_discover_tests splits test names at ';' (a CMake list) and the halves then "pass"
  # without running: refuse such names at configure time.
  foreach(src ${T_UNPARSED_ARGUMENTS})
    get_filename_component(abs "${src}" ABSOLUTE)
    file(STRINGS "${abs}" bad REGEX "TEST_CASE\\(\"[^\"]*;")
    if(bad)
      message(FATAL_ERROR "${abs}: a TEST_CASE name contains ';', which CTest splits: ${bad}")
    endif()
  endforeach()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain lithe_sdk ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    LITHE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LITHE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    LITHE_PLUGIN_DIR="${LITHE_PLUGIN_OUTPUT_DIR}")
  lithe_target_defaults(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()
