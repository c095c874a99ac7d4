lithe_add_plugin(encoder wordnet SOURCES wordnet_encoder.cpp)

if(LITHE_BUILD_TESTS)
  lithe_add_test(wordnet_encoder_test wordnet_encoder_test.cpp
                 LIBS lithe_encoder_wordnet_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_encoder_wordnet)
endif()
