#!/usr/bin/env bash
# lithe run over 2 MPI ranks writes exactly the files one process writes, and both ranks ran
# runs (dynamic assignment). Arguments: BUILD_DIR WORK_DIR MPIRUN [STUDY]
#   STUDY scratch (default): 2 activities x 3 runs of the random learner.
#   STUDY transfer: ppo, 2 activities each the other's source, 2 variants, 2 seeds: 4 scratch
#   runs, then 4 baselines and 8 transfer runs from the sources both ranks chose alike (a large
#   learning rate, so that a transfer run's episodes depend on its source policy).
#   STUDY sweep: that kind of study swept over the fine-tuning's learning rate, 2 settings.
set -euo pipefail
build=$1 work=$2 mpirun=$3 study=${4:-scratch}
lithe="$build/bin/lithe"
rm -rf "$work"
mkdir -p "$work"
case "$study" in
  scratch)
    runs=6
    cat >"$work/spec.yaml" <<'SPEC'
lithe: 1
name: mpi_study
activities: [locking_every_window, cleaning_microwave_oven]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 32}
learner: {name: random}
train: {episodes: 200, runs: 3}
threads: 1
SPEC
    ;;
  transfer)
    runs=16
    cat >"$work/spec.yaml" <<'SPEC'
lithe: 1
name: mpi_transfer
study: transfer
seed: 3
activities: [locking_every_window, cleaning_microwave_oven]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 32}
learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 4, learning_rate: 0.003,
          net_arch_pi: [16], net_arch_vf: [16]}
train: {episodes: 10, runs: 2}
transfer: {episodes: 8, windows: [4, 8], seeds: 2,
           variants: {paper: {}, keep: {keep_primitive_head: true}}}
analysis: {resamples: 200, head_episodes: 2}
threads: 1
SPEC
    ;;
  sweep)
    # A grid of 2 settings of the fine-tuning's learning rate: their 2 x 5 runs in one pool.
    runs=10
    cat >"$work/spec.yaml" <<'SPEC'
lithe: 1
name: mpi_sweep
study: transfer
activities: [locking_every_window, cleaning_microwave_oven]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 32}
learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2, net_arch_pi: [16], net_arch_vf: [16]}
train: {episodes: 6, runs: 1}
transfer: {sources: [locking_every_window], targets: [cleaning_microwave_oven], episodes: 6,
           windows: [6], seeds: 2}
analysis: {resamples: 200, head_episodes: 2}
threads: 1
sweep:
  keys:
    transfer.variants.paper.learning_rate: [0.0, 0.003]
SPEC
    ;;
  *)
    echo "unknown study '$study' (scratch, transfer or sweep)" >&2
    exit 2
    ;;
esac

"$lithe" -q run "$work/spec.yaml" --out "$work/one" >"$work/one.out"
"$lithe" -q report "$work/one" >/dev/null

# CI runs as root; two ranks on a machine that may have fewer free cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$mpirun" --oversubscribe -np 2 "$lithe" run "$work/spec.yaml" --out "$work/two" \
  >"$work/two.out" 2>"$work/two.err" || {
  echo "mpirun failed:" >&2
  cat "$work/two.err" >&2
  exit 1
}
"$lithe" -q report "$work/two" >/dev/null

fail=0
# The summary table once (rank 0), and the same as one process's (a sweep's: its best rows).
table='^activity'
[ "$study" = sweep ] && table='^best setting per activity'
if [ "$(grep -c "$table" "$work/two.out")" != 1 ]; then
  echo "expected one summary table (rank 0's), got:" >&2
  cat "$work/two.out" >&2
  fail=1
fi
grep -q "$runs runs done, 0 resumed, 0 failed" "$work/two.out" || {
  echo "rank 0 did not report all $runs runs:" >&2
  cat "$work/two.out" >&2
  fail=1
}
grep -q "on 2 MPI ranks" "$work/two.err" || { echo "no MPI progress line" >&2; fail=1; }
for rank in 0 1; do
  grep -q ": [a-z]*/[a-z_/0-9]* done in .* on rank $rank" "$work/two.err" || {
    echo "rank $rank ran no run (assignment is not dynamic?):" >&2
    cat "$work/two.err" >&2
    fail=1
  }
done
# Every result file identical, the saved policies too (result.json records wall time; the lock
# and figures are not results); progress.csv without its wall and CPU clocks (the time/ columns),
# so ppo's losses are compared as well.
diff -r -x .lock -x result.json -x figures -x progress.csv "$work/one" "$work/two" >"$work/diff" || {
  echo "2 ranks differ from 1 process:" >&2
  head -40 "$work/diff" >&2
  fail=1
}
without_clocks() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /^time\// }
           { line = ""; sep = ""
             for (i = 1; i <= NF; i++) if (keep[i]) { line = line sep $i; sep = "," }
             print line }' "$1"
}
listed() { (cd "$1" && find . -name progress.csv | sort); }
if [ "$(listed "$work/one")" != "$(listed "$work/two")" ]; then
  echo "2 ranks wrote other progress.csv files than 1 process" >&2
  fail=1
fi
progress=0
while IFS= read -r f; do
  progress=$((progress + 1))
  other="$work/two/${f#"$work/one/"}"
  if [ ! -f "$other" ] || ! cmp -s <(without_clocks "$f") <(without_clocks "$other"); then
    echo "2 ranks differ from 1 process in $other (time/ columns aside)" >&2
    fail=1
  fi
done < <(find "$work/one" -name progress.csv | sort)
if [ "$study" = transfer ]; then
  # Rank 1 trained transfer runs too: it planned them from the same source choice as rank 0 (a
  # different one would show in the files compared above).
  grep -q ": transfer/[a-z_/]*[0-9]* done in .* on rank 1" "$work/two.err" || {
    echo "rank 1 ran no transfer run:" >&2
    cat "$work/two.err" >&2
    fail=1
  }
  # Every run updated (ppo updates every 64 steps), and the transfer measures were written.
  [ "$progress" = "$runs" ] || { echo "expected $runs progress.csv files, got $progress" >&2; fail=1; }
  grep -q '"ratio"' "$work/two/results.json" || { echo "results.json has no transfer ratio" >&2; fail=1; }
  for m in ratio_paper_W8 ratio_keep_W8 jump_start_keep; do
    [ -s "$work/two/matrices/$m.csv" ] || { echo "missing matrices/$m.csv" >&2; fail=1; }
  done
fi
files="results.json summary.csv summary.json curves.csv"
[ "$study" = sweep ] && files="results.json report.md settings/setting_1/results.json settings/setting_1/curves.csv"
for f in $files; do
  [ -s "$work/two/$f" ] || { echo "missing $f" >&2; fail=1; }
done
[ "$fail" = 0 ] && echo "mpi: 2 ranks identical to 1 process ($study study, $runs runs)"
exit "$fail"
