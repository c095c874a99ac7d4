# lithe_add_plugin_library(<target> <sources>...): a loadable lithe plugin (a MODULE library
# with hidden symbols, so it exports only lithe_plugin_entry), linked to lithe::sdk.
function(lithe_add_plugin_library target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE lithe::sdk)
  set_target_properties(${target} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_link_options(${target} PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/plugin.map")
endfunction()

# lithe_add_plugin_test(NAME <test> PLUGIN <target> COMMAND <lithe arguments>...): a CTest test
# running the installed lithe with the plugin's folder on its plugin path, e.g.
#   lithe_add_plugin_test(NAME check PLUGIN my_activity COMMAND activity check my_activity)
# passes when the command exits 0 (`lithe activity check` runs the activity and simulator
# conformance suites on the completed activity).
function(lithe_add_plugin_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;PLUGIN" "COMMAND")
  if(NOT arg_NAME OR NOT arg_PLUGIN OR NOT arg_COMMAND)
    message(FATAL_ERROR "lithe_add_plugin_test: give NAME, PLUGIN and COMMAND")
  endif()
  if(NOT TARGET lithe::lithe)
    message(FATAL_ERROR "lithe_add_plugin_test: no lithe runner in this lithe installation "
                        "(${LITHE_EXECUTABLE}); install all of lithe, not --component sdk")
  endif()
  add_test(NAME ${arg_NAME}
           COMMAND lithe::lithe --plugin-path $<TARGET_FILE_DIR:${arg_PLUGIN}> ${arg_COMMAND})
endfunction()
