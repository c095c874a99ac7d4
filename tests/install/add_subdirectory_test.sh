#!/usr/bin/env bash
# lithe inside a parent project (add_subdirectory), as a project vendoring it would use it: the
# parent configures with lithe's sources as a subfolder, builds an in-tree plugin (built by
# lithe_add_plugin) and a plugin of its own (lithe_add_plugin_library, the installed helper),
# and this build's lithe loads both. Only those targets are built, through ccache when there
# is one, to keep it fast.
set -euo pipefail
build=$1 source=$2 work=$3 build_type=${4:-Release} cxx_flags=${5:-} exe_flags=${6:-} module_flags=${7:-}
rm -rf "$work"
mkdir -p "$work/parent"
cat > "$work/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(lithe_parent LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
add_subdirectory("$source" lithe)
lithe_add_plugin_library(parent_trigram "$source/examples/char_trigram_encoder/char_trigram.cpp")
CMAKE
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$work/parent" -B "$work/build" -G Ninja "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE="$build_type" -DLITHE_BUILD_TESTS=OFF -DLITHE_BUILD_SIMBODY=OFF \
  -DLITHE_ISA_LEVELS= -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$exe_flags" \
  -DCMAKE_MODULE_LINKER_FLAGS="$module_flags" >"$work/configure.log"
cmake --build "$work/build" --target lithe_encoder_hashing parent_trigram >"$work/build.log"
# lithe's build layout sits in its own binary folder, not the parent's.
plugin="$work/build/lithe/lib/lithe/plugins/liblithe_encoder_hashing.so"
[ -f "$plugin" ] || { echo "no $plugin"; exit 1; }
for so in "$plugin" "$work/build/libparent_trigram.so"; do
  exported=$(nm -D --defined-only "$so" | awk '{print $3}')
  [ "$exported" = "lithe_plugin_entry" ] || { echo "$so exports: $exported"; exit 1; }
done
"$build/bin/lithe" --plugin-path "$work/build" plugin info "$plugin" | grep -q hashing
"$build/bin/lithe" --plugin-path "$work/build" plugins --json > "$work/plugins.json"
grep -q '"name": "char_trigram"' "$work/plugins.json"
echo "lithe configured and built a plugin as a parent project's subfolder"
