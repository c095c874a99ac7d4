#!/usr/bin/env bash
# lithe run over 2 MPI ranks writes exactly the files one process writes, and both ranks ran
# runs (dynamic assignment). Arguments: BUILD_DIR WORK_DIR MPIRUN [STUDY]
#   STUDY scratch (default): 2 activities x 3 runs of the random learner.
#   STUDY transfer: ppo, 2 activities each the other's source, 2 variants, 2 seeds: 4 scratch
#   runs, then 4 baselines and 8 transfer runs from the sources both ranks chose alike (a large
#   learning rate, so that a transfer run's episodes depend on its source policy).
#   STUDY sweep: that kind of study swept over the fine-tuning's learning rate, 2 settings.
#   STUDY allpairs: configs/behavior100.yaml's machinery small (issue 26): 8 activities by rule,
#   every one a source, the targets screened by learned_below after the scratch phase, all their
#   pairs, 2 seeds; besides the 2 ranks, a third copy is killed (SIGKILL) midway through its
#   transfer runs and resumed on 2 ranks, and must give the same files too.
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
  allpairs)
    runs=  # 16 scratch + 16 per kept target: known once excluded.csv says which were kept
    cat >"$work/spec.yaml" <<'SPEC'
lithe: 1
name: mpi_allpairs
study: paper
activities:
  select: [locking_every_window, cleaning_microwave_oven, storing_food, sorting_mail,
           cleaning_shoes, installing_a_printer, locking_every_door, opening_packages,
           making_tea]
  exclude: [making_tea]
simulator: {name: symbolic}
encoder: {name: hashing, dim: 32}
learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2, net_arch_pi: [16], net_arch_vf: [16]}
# No references: the planner's search on these 8 activities would cost more than the runs
# (the scratch and transfer studies above cover the references on 2 ranks).
train: {episodes: 6, runs: 2, references: false}
transfer: {sources: all, targets: {learned_below: 0}, episodes: 3, windows: [3], seeds: 2}
encoders: [{name: hashing, dim: 32}]
analysis: {resamples: 200, head_episodes: 2}
threads: 1
SPEC
    ;;
  *)
    echo "unknown study '$study' (scratch, transfer, sweep or allpairs)" >&2
    exit 2
    ;;
esac

"$lithe" -q run "$work/spec.yaml" --out "$work/one" >"$work/one.out"
"$lithe" -q report "$work/one" >/dev/null

# CI runs as root; two ranks on a machine that may have fewer free cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The study on 2 ranks into $work/$1 ($1.out, $1.err beside it), and its report redrawn.
on_two_ranks() {
  "$mpirun" --oversubscribe -np 2 "$lithe" run "$work/spec.yaml" --out "$work/$1" \
    >"$work/$1.out" 2>"$work/$1.err" || {
    echo "mpirun into $1 failed:" >&2
    cat "$work/$1.err" >&2
    exit 1
  }
  "$lithe" -q report "$work/$1" >/dev/null
}
if [ "$study" = allpairs ]; then
  # The screening: a target is kept exactly when its scratch final reward (summary.csv, the mean
  # over its runs) is below the threshold; the others are in excluded.csv with that reason.
  kept=$(awk -F, 'NR > 1 && $5 < 0' "$work/one/summary.csv" | wc -l)
  dropped=$(grep -c ',transfer.targets,transfer.targets.learned_below 0: scratch already' \
    "$work/one/excluded.csv" || true)
  grep -q '^making_tea,activities,excluded by activities.exclude$' "$work/one/excluded.csv" || {
    echo "excluded.csv does not list making_tea:" >&2
    cat "$work/one/excluded.csv" >&2
    exit 1
  }
  grep -q '^- making_tea (activities): excluded by activities.exclude$' "$work/one/report.md" || {
    echo "report.md does not list what the rules left out" >&2
    exit 1
  }
  if [ "$kept" -lt 2 ] || [ $((kept + dropped)) != 8 ]; then
    echo "screening: $kept targets kept (want at least 2), $dropped dropped, of 8" >&2
    exit 1
  fi
  runs=$((16 + 16 * kept))
  grep -q "$runs runs done, 0 resumed, 0 failed" "$work/one.out" || {
    echo "expected $runs runs for $kept targets:" >&2
    cat "$work/one.out" >&2
    exit 1
  }
  # Killed (SIGKILL, no clean stop) once some transfer runs are complete, resumed on 2 ranks.
  setsid "$lithe" -q run "$work/spec.yaml" --out "$work/killed" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    [ "$(find "$work/killed/transfer" -name result.json 2>/dev/null | wc -l)" -ge 10 ] && break
    sleep 0.1
  done
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null || true
  # The learner's runs (the references, reference/<activity>/, are counted apart).
  done_before=$(find "$work/killed" -name result.json -not -path '*/reference/*' | wc -l)
  if [ "$done_before" -lt 26 ] || [ "$done_before" -ge "$runs" ]; then
    echo "the kill came at $done_before of $runs runs: not midway through the transfer runs" >&2
    exit 1
  fi
  on_two_ranks killed
  grep -q "$((runs - done_before)) runs done, $done_before resumed, 0 failed" "$work/killed.out" || {
    echo "the resume did not redo exactly the $((runs - done_before)) unfinished runs:" >&2
    cat "$work/killed.out" >&2
    exit 1
  }
  diff -r -x .lock -x result.json -x figures -x progress.csv "$work/one" "$work/killed" \
    >"$work/diff" || {
    echo "killed and resumed on 2 ranks differs from 1 process:" >&2
    head -40 "$work/diff" >&2
    exit 1
  }
fi
on_two_ranks two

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
