if(LITHE_BUILD_SIMBODY)
  add_subdirectory(simbody)
endif()
