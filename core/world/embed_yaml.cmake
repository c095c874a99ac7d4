# cmake -DIN=file.yaml -DOUT=file.cpp -P embed_yaml.cmake: the YAML text as a C++ string.
file(READ ${IN} text)
file(WRITE ${OUT} "// Generated from ${IN}; do not edit.\nnamespace lithe::world {\nextern const char* const kBuiltinCategoriesYaml;\nconst char* const kBuiltinCategoriesYaml = R\"lithe_yaml(${text})lithe_yaml\";\n}  // namespace lithe::world\n")
