#!/usr/bin/env bash
# Builds the fuzz targets (preset fuzz: clang, libFuzzer, ASan + UBSan) and runs each on one
# core, splitting N seconds (default 60) between them: the BDDL parser, starting from the 100
# BEHAVIOR-100 activities (data/behavior100) and the malformed corpus, and the spec reader (YAML + --set), starting
# from tests/fuzz/spec_seeds. Exits nonzero on a finding; the input is left in
# build/fuzz/crashes/. Turn every finding into a test: fix the bug, then add the input as a case
# (BDDL: core/activity/test/malformed/<case>/problem0.bddl with its "; expect:" line; specs:
# tests/fuzz/spec_seeds/regression_<what>.yaml, which core/study/test/spec_test.cpp reads too).
#
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail

seconds="${1:-60}"
bddl_seconds=$(( (seconds + 1) / 2 ))
spec_seconds=$(( seconds - bddl_seconds ))
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/fuzz"

# The spec reader loads the built-in plugins, so they are built (instrumented) too.
"$root/scripts/build.sh" fuzz bddl_parser_fuzz spec_reader_fuzz lithe_encoder_hashing \
  lithe_learner_random lithe_simulator_symbolic lithe_activity_bddl lithe_activity_breakfast

# Seeds: every BEHAVIOR-100 definition (data/behavior100) and every malformed case, one file each.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/spec_corpus" "$build/crashes"
for f in "$root"/core/activity/test/malformed/*/problem0.bddl "$root"/data/behavior100/activities/*/problem0.bddl; do
  cp "$f" "$seeds/$(basename "$(dirname "$f")").bddl"
done

cd "$build"
./bin/bddl_parser_fuzz -max_total_time="$bddl_seconds" -max_len=16384 -timeout=10 \
  -rss_limit_mb=2048 -dict="$root/tests/fuzz/bddl.dict" -artifact_prefix="$build/crashes/" \
  -print_final_stats=1 "$build/corpus" "$seeds"
./bin/spec_reader_fuzz -max_total_time="$spec_seconds" -max_len=8192 -timeout=10 \
  -rss_limit_mb=2048 -dict="$root/tests/fuzz/spec.dict" -artifact_prefix="$build/crashes/" \
  -print_final_stats=1 "$build/spec_corpus" "$root/tests/fuzz/spec_seeds"
