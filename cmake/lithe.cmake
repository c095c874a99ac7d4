# Helpers shared by every lithe target. Paths come from this file's folder and lithe's own
# project variables, never CMAKE_SOURCE_DIR/CMAKE_BINARY_DIR, so lithe also builds when a parent
# project adds it with add_subdirectory (tests/install/add_subdirectory_test.sh).

# The installed helper, lithe_add_plugin_library, is the one way a plugin library is made, in
# the tree and out of it.
include("${CMAKE_CURRENT_LIST_DIR}/litheAddPlugin.cmake")

# lithe_target_defaults(<target>): warnings as errors for lithe's own code.
function(lithe_target_defaults target)
  target_compile_options(${target} PRIVATE ${LITHE_WARNINGS})
endfunction()

# lithe_add_plugin(<kind> <name> SOURCES ... [LIBS ...] [ISA_VARIANTS])
# Builds plugins/<kind>/<name> as a MODULE library liblithe_<kind>_<name>.so into the
# build tree's plugin folder, where bin/lithe finds it, and installs it beside the runner.
# The sources are compiled once, into the OBJECT library lithe_<kind>_<name>_objects, which the
# plugin links and a unit test that needs the plugin's internals may link too; conformance
# tests load the built .so instead (LITHE_PLUGIN_FILE in lithe_add_test ... PLUGIN).
#
# ISA_VARIANTS (for numeric plugins whose Eigen kernels are chosen at compile time): the sources
# are built once per level of LITHE_ISA_LEVELS (-march=<level>) into
# <plugin folder>/lithe_<kind>_<name>.isa/<level>.so, and liblithe_<kind>_<name>.so is a small
# trampoline (cmake/isa_trampoline.c) that forwards the entry to the best level the CPU runs
# (LITHE_ISA=<level> pins one). lithe_<kind>_<name>_objects is then the first (most portable)
# level's objects. With LITHE_ISA_LEVELS empty it is an ordinary portable plugin.
# OUTPUT_DIR and NO_INSTALL are for test fixtures, which stay out of the plugin folder.
function(lithe_add_plugin kind name)
  cmake_parse_arguments(P "ISA_VARIANTS;NO_INSTALL" "OUTPUT_DIR" "SOURCES;LIBS" ${ARGN})
  set(target lithe_${kind}_${name})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR "${LITHE_PLUGIN_OUTPUT_DIR}")
  endif()
  if(P_ISA_VARIANTS AND LITHE_ISA_LEVELS)
    set(isa_dir ${target}.isa)
    foreach(level ${LITHE_ISA_LEVELS})
      string(REPLACE "-" "_" suffix ${level})
      set(variant ${target}_${suffix})
      lithe_plugin_objects(${variant}_objects "${P_SOURCES}" "${P_LIBS}")
      target_compile_options(${variant}_objects PRIVATE -march=${level})
      # The level the code was built for, for plugins that report it (e.g. in a benchmark).
      target_compile_definitions(${variant}_objects PRIVATE LITHE_ISA_LEVEL="${level}")
      lithe_plugin_module(${variant} ${variant}_objects "${P_OUTPUT_DIR}/${isa_dir}")
      set_target_properties(${variant} PROPERTIES PREFIX "" OUTPUT_NAME ${level})
      if(NOT P_NO_INSTALL)
        install(TARGETS ${variant} LIBRARY DESTINATION "${LITHE_PLUGIN_SUBDIR}/${isa_dir}"
                COMPONENT runtime)
      endif()
      list(APPEND variants ${variant})
      if(NOT TARGET ${target}_objects)
        add_library(${target}_objects ALIAS ${variant}_objects)
      endif()
    endforeach()
    lithe_add_plugin_library(${target} "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/isa_trampoline.c")
    target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
    lithe_target_defaults(${target})
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIR}")
    target_compile_definitions(${target} PRIVATE LITHE_ISA_DIR="${isa_dir}")
    add_dependencies(${target} ${variants})
  else()
    lithe_plugin_objects(${target}_objects "${P_SOURCES}" "${P_LIBS}")
    lithe_plugin_module(${target} ${target}_objects "${P_OUTPUT_DIR}")
  endif()
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${target})
  if(NOT P_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${LITHE_PLUGIN_SUBDIR}" COMPONENT runtime)
  endif()
endfunction()

# A plugin's sources, compiled once, with the SDK and the plugin's libraries as usage
# requirements (so whatever links the objects links those too).
function(lithe_plugin_objects target sources libs)
  add_library(${target} OBJECT ${sources})
  target_link_libraries(${target} PUBLIC lithe::sdk ${libs})
  lithe_target_defaults(${target})
endfunction()

# One loadable module of lithe_add_plugin: lithe_add_plugin_library over the plugin's objects.
function(lithe_plugin_module target objects output_dir)
  lithe_add_plugin_library(${target})
  target_link_libraries(${target} PRIVATE ${objects})
  lithe_target_defaults(${target})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${output_dir}")
endfunction()

# lithe_add_test(<name> <sources>... [LIBS ...] [PLUGINS <target>...]): a Catch2 test executable
# whose TEST_CASEs become CTest tests. Tests find the sources, the build and the built plugins
# through definitions, and the data as every binary does (core/activity catalog.h). PLUGINS: the
# plugin libraries the test loads; they are built first, and with one plugin LITHE_PLUGIN_FILE
# names its .so (the file a conformance test opens through the loader, as a third party's would).
function(lithe_add_test name)
  cmake_parse_arguments(T "" "" "LIBS;PLUGINS" ${ARGN})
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
    LITHE_SOURCE_DIR="${lithe_SOURCE_DIR}"
    LITHE_BINARY_DIR="${lithe_BINARY_DIR}"
    LITHE_PLUGIN_DIR="${LITHE_PLUGIN_OUTPUT_DIR}")
  if(T_PLUGINS)
    add_dependencies(${name} ${T_PLUGINS})
    list(LENGTH T_PLUGINS n)
    if(n EQUAL 1)
      target_compile_definitions(${name} PRIVATE LITHE_PLUGIN_FILE="$<TARGET_FILE:${T_PLUGINS}>")
    endif()
  endif()
  lithe_target_defaults(${name})
  # Each build's tests get a temporary folder of their own: tests keep their files under fixed
  # names in temp_directory_path(), so two builds' suites running at once (release beside debug,
  # a clean clone beside the checkout) would otherwise write into each other's files.
  set(tmp "${lithe_BINARY_DIR}/test-tmp")
  file(MAKE_DIRECTORY "${tmp}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600 ENVIRONMENT "TMPDIR=${tmp}")
endfunction()
