#!/usr/bin/env bash
# Packages the build with `cpack -G DEB`, checks the file name and the computed dependencies,
# unpacks the package into a scratch root (dpkg -x, no root needed) and runs the packaged lithe
# and the out-of-tree plugin example, built against the packaged SDK, from there.
set -euo pipefail
build=$1 source=$2 work=$3 version=$4 cxx_flags=${5:-} exe_flags=${6:-} module_flags=${7:-}
rm -rf "$work"
mkdir -p "$work"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/package" >/dev/null
deb="$work/package/lithe_${version}_amd64.deb"
[ -f "$deb" ] || { ls "$work/package"; exit 1; }
# dpkg-shlibdeps found the Debian packages of the libraries lithe links.
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libstdc++6 libyaml-cpp; do
  [[ "$depends" == *"$lib"* ]] || { echo "Depends lacks $lib: $depends"; exit 1; }
done
dpkg -x "$deb" "$work/root"
usr="$work/root/usr"
unset LITHE_DATA_DIR LITHE_PLUGIN_PATH
cd "$work"
listed=$("$usr/bin/lithe" activities | grep -c "plugin 'bddl'")
[ "$listed" = 100 ] || { echo "packaged lithe listed $listed activities"; exit 1; }
# (Output to files, then grep: grep -q closing the pipe early would fail the writer under pipefail.)
"$usr/bin/lithe" --version > version.txt
grep -q "^lithe $version$" version.txt
# The Python package, where Debian's python3 looks (/usr/lib/python3/dist-packages).
if [ "${LITHE_BUILD_PYTHON:-OFF}" = ON ]; then
  PYTHONPATH="$usr/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import lithe; assert lithe.__version__ == '$version'; lithe.make('storing_food', simulator='symbolic').reset(seed=0)"
fi
# The example plugin, built against the SDK the package installs.
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$source/examples/char_trigram_encoder" -B "$work/example" -G Ninja \
  -DCMAKE_PREFIX_PATH="$usr" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$exe_flags" \
  -DCMAKE_MODULE_LINKER_FLAGS="$module_flags" >/dev/null
cmake --build "$work/example" >/dev/null
ctest --test-dir "$work/example" --output-on-failure >/dev/null
"$usr/bin/lithe" --plugin-path "$work/example" plugins --json > plugins.json
grep -q '"name": "char_trigram"' plugins.json
echo "lithe_${version}_amd64.deb: Depends: $depends; runs from a scratch root"
