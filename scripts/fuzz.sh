#!/usr/bin/env bash
# Builds the fuzz targets (preset clang: libFuzzer, ASan + UBSan) and runs each on one
# core, splitting N seconds (default 60) three ways: the BDDL parser, starting from the 100
# BEHAVIOR-100 activities (data/behavior100) and the malformed corpus; the spec reader (YAML +
# --set), starting from tests/fuzz/spec_seeds; and the plugin descriptor checks
# (PluginLibrary::check_descriptor), starting from tests/fuzz/descriptor_seeds. Exits nonzero on
# a finding; the input is left in build/clang/crashes/. Turn every finding into a test: fix the
# bug, then add the input as a case (BDDL: core/activity/test/malformed/<case>/problem0.bddl with its
# "; expect:" line; specs: tests/fuzz/spec_seeds/regression_<what>.yaml, which
# core/study/test/spec_test.cpp reads too; descriptors: tests/fuzz/descriptor_seeds/regression_<what>,
# which core/host/test/descriptor_replay_test.cpp replays).
#
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail

seconds="${1:-60}"
bddl_seconds=$(( (seconds + 2) / 3 ))
spec_seconds=$(( (seconds - bddl_seconds + 1) / 2 ))
descriptor_seconds=$(( seconds - bddl_seconds - spec_seconds ))
# libFuzzer reads 0 as "no limit".
spec_seconds=$(( spec_seconds > 0 ? spec_seconds : 1 ))
descriptor_seconds=$(( descriptor_seconds > 0 ? descriptor_seconds : 1 ))
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/clang"

# The spec reader loads the built-in plugins, so they are built (instrumented) too. After
# scripts/clang.sh (CI) all of it is built already.
"$root/scripts/build.sh" clang bddl_parser_fuzz spec_reader_fuzz descriptor_fuzz lithe_encoder_hashing \
  lithe_learner_random lithe_simulator_symbolic lithe_activity_bddl lithe_activity_breakfast

# Seeds: every BEHAVIOR-100 definition (data/behavior100) and every malformed case, one file each.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/spec_corpus" "$build/descriptor_corpus" "$build/crashes"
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
./bin/descriptor_fuzz -max_total_time="$descriptor_seconds" -max_len=4096 -timeout=10 \
  -rss_limit_mb=2048 -artifact_prefix="$build/crashes/" \
  -print_final_stats=1 "$build/descriptor_corpus" "$root/tests/fuzz/descriptor_seeds"
