#!/usr/bin/env bash
# The whole test suite built with clang 14 under AddressSanitizer and UndefinedBehaviorSanitizer
# (preset clang). The same build holds the fuzz targets (scripts/fuzz.sh) and the compile
# commands clang-tidy reads (scripts/tidy.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh clang
ctest --preset clang -E '^ppo_end_to_end_test:|^cli:mpi_'
# ppo_end_to_end_test (30k PPO steps through the study runner) runs in the release suite only:
# under the sanitizers it would take minutes. The cli:mpi_* tests too: Open MPI's own allocations
# are reported as leaks (scripts/sanitize.sh).
