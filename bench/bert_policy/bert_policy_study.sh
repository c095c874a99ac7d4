#!/usr/bin/env bash
# The paper's setting with a DistilBERT-sized policy encoder, on a subset small enough to time
# (docs/benchmarks.md, "A bert policy encoder"): two activities, scratch runs and one transfer
# pair, with ppo reading bert's vectors. Runs the same study once per cache configuration:
# every cache off (cache_size: 0), every run's cache its own (cache_shared: false, as before
# the shared cache), the shared cache; prints each one's wall time and cache figures as JSON
# lines, and checks that all of them gave the same episodes and policies.
#
#   bench/bert_policy/bert_policy_study.sh [CHECKPOINT] [EPISODES]
#
# CHECKPOINT defaults to a random DistilBERT-sized one made in $WORK (make_fixtures.py --base
# --layout distilbert, Debian's python3-torch); EPISODES (default 64) per scratch run, half per
# transfer run. LITHE (default build/release/bin/lithe), WORK (default /tmp/lithe_bert_policy),
# THREADS (default 2), PRECISION (default fp32: bert's `precision`), TEXT_UNIT (default text:
# the encoder's `text_unit`, sentence to encode each fact on its own), CONFIGS (default
# "false true": which of off, false, true to run; the comparison needs two of them).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
LITHE=${LITHE:-$ROOT/build/release/bin/lithe}
WORK=${WORK:-/tmp/lithe_bert_policy}
THREADS=${THREADS:-2}
CKPT=${1:-$WORK/distilbert-base}
EPISODES=${2:-64}
mkdir -p "$WORK"
export TEXT_UNIT=${TEXT_UNIT:-text}
if [ ! -f "$CKPT/model.safetensors" ]; then
  /usr/bin/python3 "$ROOT/plugins/encoder/bert/make_fixtures.py" --base --layout distilbert "$CKPT"
fi
CONFIGS=${CONFIGS:-false true}
export PRECISION=${PRECISION:-fp32}
for shared in $CONFIGS; do
  case $shared in
    off) cache="cache_size: 0" ;;
    false | true) cache="cache_shared: $shared" ;;
    *) echo "CONFIGS: '$shared' is not one of off, false, true" >&2; exit 2 ;;
  esac
  out="$WORK/out_shared_$shared"
  rm -rf "$out"
  cat >"$WORK/spec_$shared.yaml" <<YAML
lithe: 1
name: bert_policy_subset
seed: 0
study: transfer
activities: [locking_every_window, cleaning_microwave_oven]
simulator: {name: symbolic}
encoder: {name: bert, checkpoint: $CKPT, $cache, precision: $PRECISION, text_unit: $TEXT_UNIT}
learner: {name: ppo}
train: {episodes: $EPISODES, runs: 2}
transfer: {sources: [locking_every_window], episodes: $((EPISODES / 2)), windows: [$((EPISODES / 4)), $((EPISODES / 2))], seeds: 1}
threads: $THREADS
YAML
  start=$(date +%s.%N)
  "$LITHE" run "$WORK/spec_$shared.yaml" --out "$out" >"$WORK/run_$shared.log" 2>&1
  end=$(date +%s.%N)
  /usr/bin/python3 - "$out" "$shared" "$start" "$end" <<'PY'
import glob, json, os, sys
out, shared, start, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
runs = []
for f in sorted(glob.glob(os.path.join(out, "**", "result.json"), recursive=True)):
    r = json.load(open(f))
    c = r.get("encoder_cache") or {}
    runs.append({"run": os.path.relpath(os.path.dirname(f), out), "seconds": round(r["wall_seconds"], 1),
                 "steps": r["stats"].get("total_steps"), "misses": c.get("misses"),
                 "hit_rate": round(c.get("hit_rate", 0), 3), "shared": c.get("shared")})
metrics = json.load(open(os.path.join(out, "results.json")))["metrics"]["encoder_cache"].get("policy")  # none with cache_size: 0
print(json.dumps({"cache": shared, "text_unit": os.environ["TEXT_UNIT"], "precision": os.environ.get("PRECISION", "fp32"), "wall_seconds": round(end - start, 1),
                  "runs": runs, "results_json": metrics}))
PY
done
# Every configuration run against the first one.
set -- $CONFIGS
first=$1
shift
for other in "$@"; do
  if diff -r -x .lock -x result.json -x figures -x progress.csv -x spec.yaml -x results.json \
       -x 'report.*' -x provenance.json "$WORK/out_shared_$first" "$WORK/out_shared_$other" >"$WORK/diff"; then
    echo "{\"identical\": true, \"compared\": [\"$first\", \"$other\"]}"
  else
    echo "{\"identical\": false, \"compared\": [\"$first\", \"$other\"]}"; head -20 "$WORK/diff" >&2; exit 1
  fi
done
