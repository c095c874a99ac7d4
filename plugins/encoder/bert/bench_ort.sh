#!/usr/bin/env bash
# Runs bench_ort.py (ONNX Runtime on one thread; arguments: CHECKPOINT TEXTS_FILE --batch B...).
# onnxruntime-node 1.20.1 is installed from npm into $LITHE_ORT_WORK (default /tmp/lithe_ort) on
# first use, with --ignore-scripts: the CPU libraries ship inside the package, the install
# script would only fetch GPU binaries. The export needs Debian's python3-torch.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
WORK=${LITHE_ORT_WORK:-/tmp/lithe_ort}
if ! /usr/bin/python3 -c "import torch" 2>/dev/null; then
  echo "bench_ort.sh: needs Debian's python3-torch (apt-get install --no-install-recommends python3-torch)" >&2
  exit 3
fi
command -v node >/dev/null || { echo "bench_ort.sh: needs node and npm (apt-get install nodejs npm)" >&2; exit 3; }
if [ ! -d "$WORK/node_modules/onnxruntime-node" ]; then
  mkdir -p "$WORK"
  (cd "$WORK" && npm install --ignore-scripts --no-audit --no-fund onnxruntime-node@1.20.1 >&2)
fi
export OMP_NUM_THREADS=1
exec /usr/bin/python3 "$HERE/bench_ort.py" "$1" "$2" "$WORK/node_modules" "${@:3}"
