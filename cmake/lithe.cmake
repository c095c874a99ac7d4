# Helpers shared by every lithe target.

# lithe_target_defaults(<target>): warnings as errors for lithe's own code.
function(lithe_target_defaults target)
  target_compile_options(${target} PRIVATE ${LITHE_WARNINGS})
endfunction()

# lithe_add_plugin(<kind> <name> SOURCES ... [LIBS ...] [CXX17] [ISA_VARIANTS])
# Builds plugins/<kind>/<name> as a MODULE library liblithe_<kind>_<name>.so into the
# build tree's plugin folder, where bin/lithe finds it, and installs it beside the runner.
#
# ISA_VARIANTS (for numeric plugins whose Eigen kernels are chosen at compile time): the sources
# are built once per level of LITHE_ISA_LEVELS (-march=<level>) into
# <plugin folder>/lithe_<kind>_<name>.isa/<level>.so, and liblithe_<kind>_<name>.so is a small
# trampoline (cmake/isa_trampoline.c) that forwards the entry to the best level the CPU runs
# (LITHE_ISA=<level> pins one). With LITHE_ISA_LEVELS empty it is an ordinary portable plugin.
# OUTPUT_DIR and NO_INSTALL are for test fixtures, which stay out of the plugin folder.
function(lithe_add_plugin kind name)
  cmake_parse_arguments(P "CXX17;ISA_VARIANTS;NO_INSTALL" "OUTPUT_DIR" "SOURCES;LIBS" ${ARGN})
  set(target lithe_${kind}_${name})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR "${LITHE_PLUGIN_OUTPUT_DIR}")
  endif()
  if(P_ISA_VARIANTS AND LITHE_ISA_LEVELS)
    set(isa_dir ${target}.isa)
    foreach(level ${LITHE_ISA_LEVELS})
      string(REPLACE "-" "_" suffix ${level})
      set(variant ${target}_${suffix})
      lithe_plugin_module(${variant} "${P_SOURCES}" "${P_LIBS}" "${P_CXX17}"
                          "${P_OUTPUT_DIR}/${isa_dir}")
      target_compile_options(${variant} PRIVATE -march=${level})
      # The level the code was built for, for plugins that report it (e.g. in a benchmark).
      target_compile_definitions(${variant} PRIVATE LITHE_ISA_LEVEL="${level}")
      set_target_properties(${variant} PROPERTIES PREFIX "" OUTPUT_NAME ${level})
      if(NOT P_NO_INSTALL)
        install(TARGETS ${variant} LIBRARY DESTINATION "${LITHE_PLUGIN_SUBDIR}/${isa_dir}"
                COMPONENT runtime)
      endif()
      list(APPEND variants ${variant})
    endforeach()
    lithe_plugin_module(${target} "${CMAKE_SOURCE_DIR}/cmake/isa_trampoline.c" "${CMAKE_DL_LIBS}"
                        FALSE "${P_OUTPUT_DIR}")
    target_compile_definitions(${target} PRIVATE LITHE_ISA_DIR="${isa_dir}")
    add_dependencies(${target} ${variants})
  else()
    lithe_plugin_module(${target} "${P_SOURCES}" "${P_LIBS}" "${P_CXX17}" "${P_OUTPUT_DIR}")
  endif()
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${target})
  if(NOT P_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${LITHE_PLUGIN_SUBDIR}" COMPONENT runtime)
  endif()
endfunction()

# One loadable module of lithe_add_plugin: linked to the SDK, exporting only lithe_plugin_entry.
function(lithe_plugin_module target sources libs cxx17 output_dir)
  add_library(${target} MODULE ${sources})
  target_link_libraries(${target} PRIVATE lithe::sdk ${libs})
  lithe_target_defaults(${target})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${output_dir}")
  # Export nothing but lithe_plugin_entry, not even weak template instantiations.
  target_link_options(${target} PRIVATE "-Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/plugin.map")
  if(cxx17)
    set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
  endif()
endfunction()

# lithe_add_test(<name> <sources>... [LIBS ...]): a Catch2 test executable whose TEST_CASEs
# become CTest tests. Tests find the shared data and the built plugins through definitions.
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
    LITHE_SHARED_DIR="${LITHE_SHARED_DIR}"
    LITHE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LITHE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    LITHE_PLUGIN_DIR="${LITHE_PLUGIN_OUTPUT_DIR}")
  lithe_target_defaults(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()
