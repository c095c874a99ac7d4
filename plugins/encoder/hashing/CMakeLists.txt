lithe_add_plugin(encoder hashing SOURCES hashing_encoder.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(hashing_encoder_test hashing_encoder_test.cpp
                 LIBS lithe_encoder_hashing_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_encoder_hashing)
endif()
