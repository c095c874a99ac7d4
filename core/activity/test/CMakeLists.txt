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
