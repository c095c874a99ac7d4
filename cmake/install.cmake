# cmake --install: the runner, the in-tree plugins, and the SDK for third-party plugins
# (find_package(lithe) -> lithe::sdk, lithe::sdk_testing, lithe::lithe, LITHE_PLUGIN_DIR, ...).
include(CMakePackageConfigHelpers)
# Not lithe/sdk/detail/: the host's side of the bridge, which plugins never include.
install(DIRECTORY sdk/include/ sdk/testing/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT sdk PATTERN detail EXCLUDE)
install(TARGETS lithe_sdk lithe_sdk_testing EXPORT litheTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
install(EXPORT litheTargets NAMESPACE lithe:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lithe
        COMPONENT sdk)
# The category table, for authors to read which categories lithe knows (docs/world.md).
set(LITHE_CATEGORIES_INSTALL_FILE "${CMAKE_INSTALL_DATADIR}/lithe/categories.yaml")
install(FILES core/world/data/categories.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/lithe
        COMPONENT sdk)
configure_package_config_file(cmake/litheConfig.cmake.in
  "${PROJECT_BINARY_DIR}/litheConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lithe
  PATH_VARS LITHE_CATEGORIES_INSTALL_FILE LITHE_PLUGIN_SUBDIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/litheConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/litheConfig.cmake" "${PROJECT_BINARY_DIR}/litheConfigVersion.cmake"
        cmake/litheAddPlugin.cmake cmake/plugin.map
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lithe COMPONENT sdk)

# The data and the configs, where the binaries look for them (core/activity catalog.h).
install(DIRECTORY data/behavior100 DESTINATION ${LITHE_DATA_SUBDIR} COMPONENT runtime)
install(DIRECTORY configs DESTINATION ${LITHE_DATA_SUBDIR} COMPONENT runtime)
install(PROGRAMS plugins/encoder/bert/make_fixtures.py plugins/encoder/bert/bench_torch.sh
                 plugins/encoder/bert/convert_pytorch_bin.py plugins/encoder/bert/bench_ort.sh
                 plugins/encoder/bert/bench_ort.py plugins/encoder/bert/bench_ort.js
                 plugins/encoder/bert/bench_torch.py plugins/encoder/bert/precision_gap.py
        DESTINATION ${LITHE_DATA_SUBDIR}/tools/bert COMPONENT runtime)
