# ICU gives the Unicode tables BertTokenizer relies on (categories, NFC/NFD, full lower-casing):
# writing those by hand would be a worse copy of a well-kept library.
find_package(ICU REQUIRED COMPONENTS uc)
set(bert_sources bert_encoder.cpp bert_model.cpp fp32_linear.cpp int8_linear.cpp safetensors.cpp
                 wordpiece.cpp)
# GCC 12 warns falsely inside its own AVX-512 intrinsics as Eigen uses them (-march=x86-64-v4).
set_source_files_properties(bert_model.cpp fp32_linear.cpp int8_linear.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
set(bert_libs Eigen3::Eigen ICU::uc nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The forward pass is matrix products: build it per x86-64 level (Eigen picks SIMD at compile time).
lithe_add_plugin(encoder bert SOURCES ${bert_sources} LIBS ${bert_libs} ISA_VARIANTS)

if(LITHE_BUILD_TESTS)
  lithe_add_test(bert_encoder_test bert_encoder_test.cpp fp32_linear_test.cpp int8_linear_test.cpp
                 LIBS lithe_encoder_bert_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_encoder_bert)
  target_compile_definitions(bert_encoder_test PRIVATE
    BERT_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
endif()
