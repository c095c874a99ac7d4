#!/usr/bin/env bash
# Formatting check: every C and C++ file git tracks against .clang-format (clang-format 14).
# Fails listing the files that differ; `scripts/format.sh --fix` rewrites them in place.
# Needs only clang-format, no build (seconds).
#
#   scripts/format.sh [--fix]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null  # clang-format, on a fresh machine
mode=(--dry-run --Werror)
if [ "${1:-}" = "--fix" ]; then mode=(-i); fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.c' '*.h' '*.cc' '*.cpp' '*.hpp')
else  # a source tarball
  mapfile -t files < <(find . -path ./build -prune -o -type f \
    \( -name '*.c' -o -name '*.h' -o -name '*.cc' -o -name '*.cpp' -o -name '*.hpp' \) -print)
fi
if ! clang-format --version | grep -q 'version 14\.'; then
  echo "format: warning: $(clang-format --version) is not clang-format 14, which CI uses;" \
       "its output may differ" >&2
fi
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if ! clang-format "${mode[@]}" "${files[@]}" 2>"$report"; then
  grep -E '^[^ ].*: (error|warning):' "$report" | cut -d: -f1 | sort | uniq -c |
    awk '{print "format: " $2 " (" $1 " place(s))"}' >&2
  echo "format: the files above differ from .clang-format; scripts/format.sh --fix rewrites them" >&2
  exit 1
fi
echo "format: ${#files[@]} files match .clang-format"
