# cpack -G DEB (from the release build): lithe_<version>_amd64.deb, the whole installation (runner,
# plugins, SDK headers and CMake package, data, configs) under /usr. Its dependencies are computed
# by dpkg-shlibdeps from what the installed binaries link, not listed by hand.
set(CPACK_PACKAGE_NAME lithe)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "lithe developers <lithe@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # <name>_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python package (/usr/lib/python3/dist-packages/lithe) needs them; the runner does not.
if(LITHE_BUILD_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
