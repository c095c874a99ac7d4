# The Python package (docs/python.md): lithe._lithe (pybind11: environments, vector stepping on
# C++ threads, encoders, studies) and the pure-Python half beside it (lithe/*.py: Gymnasium's
# API, spaces, stubs). Built into <build>/lib/python3/dist-packages/lithe, the same place as in
# an installation, so the module finds the plugins and the data the same way built or installed.
# NO_EXTRAS: no link-time optimisation (the libraries it links are built without it).
pybind11_add_module(_lithe MODULE NO_EXTRAS
  src/bind_env.cpp
  src/bind_tools.cpp
  src/convert.cpp
  src/env_core.cpp
  src/module.cpp
  src/session.cpp
  src/vector_core.cpp)
target_link_libraries(_lithe PRIVATE lithe_scene_picture lithe_study lithe_host lithe_activity lithe_sdk ${CMAKE_DL_LIBS})
target_include_directories(_lithe PRIVATE ${LITHE_GENERATED_DIR})
add_dependencies(_lithe lithe_git_revision)
set(python_package_dir "${PROJECT_BINARY_DIR}/${LITHE_PYTHON_SUBDIR}/lithe")
set_target_properties(_lithe PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${python_package_dir}")
file(RELATIVE_PATH plugins_from_python "/${LITHE_PYTHON_SUBDIR}/lithe" "/${LITHE_PLUGIN_SUBDIR}")
target_compile_definitions(_lithe PRIVATE LITHE_VERSION="${PROJECT_VERSION}"
                           LITHE_PLUGIN_FROM_PYTHONDIR="${plugins_from_python}")
lithe_target_defaults(_lithe)

# The pure-Python files, linked into the build tree's package (edits show without a build).
file(GLOB python_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lithe/*.py"
     "${CMAKE_CURRENT_SOURCE_DIR}/lithe/*.pyi" "${CMAKE_CURRENT_SOURCE_DIR}/lithe/py.typed")
file(MAKE_DIRECTORY "${python_package_dir}")
foreach(f ${python_files})
  get_filename_component(name "${f}" NAME)
  file(CREATE_LINK "${f}" "${python_package_dir}/${name}" SYMBOLIC)
endforeach()

install(TARGETS _lithe LIBRARY DESTINATION "${LITHE_PYTHON_SUBDIR}/lithe" COMPONENT runtime)
install(FILES ${python_files} DESTINATION "${LITHE_PYTHON_SUBDIR}/lithe" COMPONENT runtime)

if(LITHE_BUILD_TESTS)
  add_subdirectory(test)
endif()
