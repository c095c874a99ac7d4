#!/usr/bin/env bash
# Quick start, part 1: set up, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
build/release/bin/lithe run configs/quickstart.yaml --out results/quickstart "$@"
