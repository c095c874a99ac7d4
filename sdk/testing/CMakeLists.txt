# Conformance suites any plugin (in-tree or third-party) runs from its own test.
add_library(lithe_sdk_testing STATIC src/conformance.cpp)
add_library(lithe::sdk_testing ALIAS lithe_sdk_testing)
target_include_directories(lithe_sdk_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lithe_sdk_testing PUBLIC lithe_sdk)
set_target_properties(lithe_sdk_testing PROPERTIES EXPORT_NAME sdk_testing)
lithe_target_defaults(lithe_sdk_testing)
