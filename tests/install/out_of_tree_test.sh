#!/usr/bin/env bash
# Installs lithe's SDK into a scratch prefix, builds examples/char_trigram_encoder against it
# alone, runs the example's own conformance test, and checks that the lithe runner loads the
# result from --plugin-path.
set -euo pipefail
build=$1 source=$2 work=$3 cxx_flags=${4:-} exe_flags=${5:-} module_flags=${6:-}
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" --component sdk >/dev/null
cmake -S "$source/examples/char_trigram_encoder" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$cxx_flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$exe_flags" -DCMAKE_MODULE_LINKER_FLAGS="$module_flags" >/dev/null
cmake --build "$work/build" >/dev/null
ctest --test-dir "$work/build" --output-on-failure
"$build/bin/lithe" plugin info "$work/build/libchar_trigram.so"
"$build/bin/lithe" --plugin-path "$work/build" plugins --json > "$work/plugins.json"
grep -q '"name": "char_trigram"' "$work/plugins.json"
# Only the entry point is exported.
exported=$(nm -D --defined-only "$work/build/libchar_trigram.so" | awk '{print $3}')
[ "$exported" = "lithe_plugin_entry" ] || { echo "exports: $exported"; exit 1; }
echo "out-of-tree plugin built against the installed SDK and loaded"
