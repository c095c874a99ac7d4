lithe_add_plugin(encoder hashing SOURCES hashing_encoder.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(hashing_encoder_test hashing_encoder_test.cpp hashing_encoder.cpp
                 LIBS lithe_sdk_testing)
endif()
