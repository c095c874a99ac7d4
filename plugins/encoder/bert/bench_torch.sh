#!/usr/bin/env bash
# Runs bench_torch.py on one thread with Debian's OpenBLAS: python3-torch installed without
# recommends falls back to the reference BLAS (about 10x slower matrix products), which would
# flatter lithe. OpenBLAS is unpacked into $LITHE_TORCH_WORK (default /tmp/lithe_torch), first
# on LD_LIBRARY_PATH, without touching the system's BLAS. Arguments go to bench_torch.py.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
WORK=${LITHE_TORCH_WORK:-/tmp/lithe_torch}
ARCH=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
if ! /usr/bin/python3 -c "import torch" 2>/dev/null; then
  echo "bench_torch.sh: needs Debian's python3-torch (apt-get install --no-install-recommends python3-torch)" >&2
  exit 3
fi
OB="$WORK/openblas/usr/lib/$ARCH/openblas-pthread"
if [ ! -e "$OB/libblas.so.3" ]; then
  mkdir -p "$WORK/debs"
  (cd "$WORK/debs" && rm -f libopenblas0-pthread_*.deb && apt-get download libopenblas0-pthread >&2)
  dpkg-deb -x "$WORK"/debs/libopenblas0-pthread_*.deb "$WORK/openblas"
fi
export LD_LIBRARY_PATH="$OB${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
exec /usr/bin/python3 "$HERE/bench_torch.py" "$@"
