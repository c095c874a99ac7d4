#!/usr/bin/env bash
# clang-tidy with the checks of .clang-tidy (docs/development.md says why each is on) over lithe's
# own sources, using the clang preset's compile commands (build/clang/compile_commands.json,
# configured here when missing; no build needed). Fails on any finding.
#
#   scripts/tidy.sh [PATH-REGEX]     e.g. scripts/tidy.sh 'core/host/', scripts/tidy.sh 'tests/'
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/clang
if [ ! -f "$build/compile_commands.json" ]; then
  scripts/setup.sh
  cmake --preset clang >/dev/null
fi
# The generated headers some sources include.
cmake --build "$build" --target lithe_git_revision >/dev/null
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
# lithe's sources, not its tests (they are a third of the translation units and the heaviest,
# Catch2 in each; CI time) nor what the build generates (build/clang/core/world/...). The
# argument is a Python regex on the path relative to the tree.
files="^$PWD/(${1:-(?!.*_test\.cpp$)(sdk|core|plugins|runner|bench)/})"
run-clang-tidy -j "${LITHE_TIDY_JOBS:-2}" -quiet -p "$build" "$files" >"$log" 2>&1 || status=$?
# The findings with their context (not the command line run-clang-tidy echoes for every file).
grep -vE '^[^ ]*clang-tidy[-0-9]* |^[0-9]+ warnings? generated\.$' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "tidy: clang-tidy findings above (.clang-tidy; docs/development.md)" >&2
  exit 1
fi
echo "tidy: no findings"
