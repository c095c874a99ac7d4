# The SDK: the C ABI, the C++ interfaces plugins implement, and the bridge between them.
# Static and position-independent: every plugin and the host carry their own copy, so nothing
# but the C structs in abi.h crosses a library boundary. Its headers need only C++17, so plugin
# authors on C++17 can use them (examples/char_trigram_encoder builds as C++17 and checks it).
# The bridge (src/bridge/) is split by what crosses: errors, parameters, activities, step
# results, exported handles, proxies, the env source, learner callbacks, the descriptor. Its
# export side is the installed lithe/sdk/bridge.h (plugin.h needs it); the host side is in
# include/lithe/sdk/detail/, which is not installed (cmake/install.cmake).
add_library(lithe_sdk STATIC
  src/activity.cpp
  src/bridge/c_activity.cpp
  src/bridge/c_params.cpp
  src/bridge/c_step_result.cpp
  src/bridge/descriptor.cpp
  src/bridge/env_source.cpp
  src/bridge/errors.cpp
  src/bridge/export.cpp
  src/bridge/learner_callbacks.cpp
  src/bridge/proxies.cpp
  src/encoder_cache.cpp
  src/params.cpp
  src/suggest.cpp
  src/types.cpp
  src/validate.cpp)
add_library(lithe::sdk ALIAS lithe_sdk)
target_include_directories(lithe_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lithe_sdk PUBLIC cxx_std_17)
set_target_properties(lithe_sdk PROPERTIES EXPORT_NAME sdk)
lithe_target_defaults(lithe_sdk)

add_subdirectory(testing)
