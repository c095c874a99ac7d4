#!/usr/bin/env bash
# Installs the build into a scratch prefix, moves the prefix elsewhere, and runs the installed
# lithe from an unrelated working directory with LITHE_DATA_DIR unset: the runner and the plugins
# must find the data, the plugins and the configs relative to where they are installed, and
# nothing installed may name the source or build folder.
set -euo pipefail
build=$1 source=$2 work=$3 build_type=${4:-} python=${5:-OFF}
rm -rf "$work"
mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/installed" >/dev/null
mv "$work/installed" "$work/moved"
prefix="$work/moved"
unset LITHE_DATA_DIR LITHE_PLUGIN_PATH
cd "$work/elsewhere"

listed=$("$prefix/bin/lithe" activities | grep -c "plugin 'bddl'")
[ "$listed" = 100 ] || { echo "lithe activities listed $listed activities, not 100"; exit 1; }
# The quick start as installed (a transfer study), shortened to keep CI cheap: 2 scratch runs,
# 4 baselines and 6 transfer runs of 4 episodes, and the 2 scratch activities' reference runs.
"$prefix/bin/lithe" -q run "$prefix/share/lithe/configs/quickstart.yaml" --out results \
  --set train.runs=1 --set train.episodes=4 --set transfer.episodes=4 \
  --set 'transfer.windows=[2, 4]' --set transfer.seeds=1 --set analysis.resamples=100
[ "$(find results -name result.json | wc -l)" = 14 ] || { find results; exit 1; }
[ -f results/results.json ] && [ -f results/report.html ] || { ls results; exit 1; }

# The Python package, from the moved prefix: its plugins and data found relative to it.
if [ "$python" = ON ]; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import lithe, sys
assert lithe.__file__.startswith('$prefix/'), lithe.__file__
assert len(lithe.activities()) >= 100, len(lithe.activities())
env = lithe.make('storing_food', simulator='symbolic', encoder='hashing')
obs, info = env.reset(seed=0)
assert obs.shape == (1024,) and info['action_mask'].any()
print('python: lithe', lithe.__version__, 'from', lithe.__file__)
" || { echo "import lithe from the moved prefix failed"; exit 1; }
fi

# With the data gone, one clear error naming where it looked and the variable.
mv "$prefix/share/lithe/behavior100" "$work/hidden"
if "$prefix/bin/lithe" activities 2>err.txt; then echo "ran without its data"; exit 1; fi
grep -q "$prefix/share/lithe" err.txt && grep -q LITHE_DATA_DIR err.txt || { cat err.txt; exit 1; }
[ "$(grep -c '^error' err.txt)" = 1 ] || { cat err.txt; exit 1; }
LITHE_DATA_DIR="$source/data" "$prefix/bin/lithe" activity show storing_food >/dev/null
mv "$work/hidden" "$prefix/share/lithe/behavior100"

# No absolute path of this machine's source or build folder compiled into anything installed.
# A Debug build's debug information and sanitizer metadata name the source files by path, as
# any -g build's do, so the check is for builds without them (Release, as packaged).
if [ "$build_type" != Debug ]; then
  found=$(grep -rlF -e "$(cd "$source" && pwd -P)" -e "$(cd "$build" && pwd -P)" "$prefix" || true)
  [ -z "$found" ] || { echo "installed files naming the build machine's folders: $found"; exit 1; }
fi
echo "relocated install: 100 activities, quick start run, data found beside the runner"
