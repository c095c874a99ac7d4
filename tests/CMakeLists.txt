# What belongs to no one library (docs/architecture.md, "Tests"): the fixture plugins several
# libraries' tests load, and the installation as its users get it. Every library's own tests sit
# beside it (<folder>/test/, plugins in their folder).
add_subdirectory(fixtures/plugins)

# A third-party plugin, built against the installed SDK only.
add_test(NAME install:out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/out_of_tree
                 # The third party builds with this build's flags (sanitizers in debug).
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:out_of_tree_plugin PROPERTIES TIMEOUT 300)
# What a third-party author does, from the full installed prefix only (docs/new_plugin.md).
add_test(NAME install:third_party_author
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/third_party_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/third_party
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:third_party_author PROPERTIES TIMEOUT 300)

# The whole installation, moved after installing, finds its data and plugins relative to itself.
add_test(NAME install:relocated
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/relocated_install_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/relocated
                 "${CMAKE_BUILD_TYPE}" "${LITHE_BUILD_PYTHON}")
set_tests_properties(install:relocated PROPERTIES TIMEOUT 300)

# The Debian package of this build, unpacked into a scratch root.
add_test(NAME install:deb_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_package_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/deb_package
                 ${PROJECT_VERSION}
                 # The example builds with this build's flags (sanitizers in debug).
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:deb_package PROPERTIES TIMEOUT 300)

# lithe as a parent project's subfolder (add_subdirectory): configures, builds a plugin.
add_test(NAME install:add_subdirectory
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/add_subdirectory_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/add_subdirectory
                 "${CMAKE_BUILD_TYPE}"
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(install:add_subdirectory PROPERTIES TIMEOUT 300)
# The examples build with this build's compiler too: a clang-sanitized runner cannot load a
# GCC-sanitized plugin (two ASan runtimes).
set_tests_properties(install:out_of_tree_plugin install:third_party_author
                     install:add_subdirectory PROPERTIES ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER}")
set_tests_properties(install:deb_package PROPERTIES ENVIRONMENT
                     "CXX=${CMAKE_CXX_COMPILER};LITHE_BUILD_PYTHON=${LITHE_BUILD_PYTHON}")
