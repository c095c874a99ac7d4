#!/usr/bin/env bash
# lithe run over 2 MPI ranks writes exactly the files one process writes, and both ranks ran
# runs (dynamic assignment). Arguments: BUILD_DIR WORK_DIR MPIRUN
set -euo pipefail
build=$1 work=$2 mpirun=$3
lithe="$build/bin/lithe"
rm -rf "$work"
mkdir -p "$work"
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
# The summary table once (rank 0), and the same as one process's.
if [ "$(grep -c '^activity' "$work/two.out")" != 1 ]; then
  echo "expected one summary table (rank 0's), got:" >&2
  cat "$work/two.out" >&2
  fail=1
fi
grep -q "6 runs done, 0 resumed, 0 failed" "$work/two.out" || {
  echo "rank 0 did not report all 6 runs:" >&2
  cat "$work/two.out" >&2
  fail=1
}
grep -q "on 2 MPI ranks" "$work/two.err" || { echo "no MPI progress line" >&2; fail=1; }
for rank in 0 1; do
  grep -q ": scratch/[a-z_]*/run_[0-9]* done in .* on rank $rank" "$work/two.err" || {
    echo "rank $rank ran no run (assignment is not dynamic?):" >&2
    cat "$work/two.err" >&2
    fail=1
  }
done
# Every result file identical (result.json records wall time; the lock and figures are not results).
diff -r -x .lock -x result.json -x figures "$work/one" "$work/two" >"$work/diff" || {
  echo "2 ranks differ from 1 process:" >&2
  head -40 "$work/diff" >&2
  fail=1
}
for f in results.json summary.csv summary.json; do
  [ -s "$work/two/$f" ] || { echo "missing $f" >&2; fail=1; }
done
[ "$fail" = 0 ] && echo "mpi: 2 ranks identical to 1 process"
exit "$fail"
