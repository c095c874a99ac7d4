# lithe_activity: parity with upstream bddl, its semantics, bad input, texts, taxonomy.
lithe_add_test(activity_test
  evaluator_test.cpp
  malformed_test.cpp
  parity_test.cpp
  parser_test.cpp
  semantics_test.cpp
  taxonomy_test.cpp
  text_test.cpp
  LIBS lithe_activity nlohmann_json::nlohmann_json)
add_dependencies(activity_test lithe)  # the parity test runs the real binary

# The public headers must stay C++17 (the Simbody plugin includes them): compile them so.
add_library(activity_headers_cxx17 OBJECT cxx17_headers.cpp)
target_link_libraries(activity_headers_cxx17 PRIVATE lithe_activity)
set_target_properties(activity_headers_cxx17 PROPERTIES CXX_STANDARD 17)
lithe_target_defaults(activity_headers_cxx17)
