lithe_add_plugin(encoder wordnet SOURCES wordnet_encoder.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(wordnet_encoder_test wordnet_encoder_test.cpp wordnet_encoder.cpp
                 LIBS lithe_sdk_testing)
endif()
