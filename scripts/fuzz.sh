#!/usr/bin/env bash
# Builds the BDDL parser fuzz target (preset fuzz: clang, libFuzzer, ASan + UBSan) and runs it
# for N seconds (default 60) on one core, starting from the 100 BEHAVIOR-100 activities and
# the malformed corpus. Exits nonzero on a finding; the input is left in build/fuzz/crashes/.
# Turn every finding into a test: fix the bug, then add the input as a case under
# tests/activity/malformed/<case>/problem0.bddl with its "; expect:" line.
#
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/fuzz"

"$root/scripts/build.sh" fuzz bddl_parser_fuzz

# Seeds: every BEHAVIOR-100 definition (data/behavior100) and every malformed case, one file each.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/crashes"
for f in "$root"/tests/activity/malformed/*/problem0.bddl "$root"/data/behavior100/activities/*/problem0.bddl; do
  cp "$f" "$seeds/$(basename "$(dirname "$f")").bddl"
done

cd "$build"
./bin/bddl_parser_fuzz -max_total_time="$seconds" -max_len=16384 -timeout=10 \
  -rss_limit_mb=2048 -dict="$root/tests/fuzz/bddl.dict" -artifact_prefix="$build/crashes/" \
  -print_final_stats=1 "$build/corpus" "$seeds"
