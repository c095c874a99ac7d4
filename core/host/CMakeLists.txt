# The plugin host: load and check plugin libraries, keep the registries, validate parameters.
add_library(lithe_host STATIC
  src/files.cpp
  src/library.cpp
  src/registry.cpp
  src/sentence_encoder.cpp
  src/sha256.cpp
  src/spec_error.cpp
  src/yaml_load.cpp
  src/yaml_params.cpp)
add_library(lithe::host ALIAS lithe_host)
target_include_directories(lithe_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lithe_host PUBLIC lithe_sdk yaml-cpp PRIVATE Boost::headers ${CMAKE_DL_LIBS})
target_compile_definitions(lithe_host PRIVATE LITHE_PLUGIN_RELDIR="../${LITHE_PLUGIN_SUBDIR}")
lithe_target_defaults(lithe_host)
# The digest is optimised in every build: the unoptimised sanitizer builds digest each plugin
# library a study names (tens of megabytes there), which took most of a small study's time.
set_source_files_properties(src/sha256.cpp PROPERTIES COMPILE_OPTIONS -O2)

if(LITHE_BUILD_TESTS)
  add_subdirectory(test)
endif()
