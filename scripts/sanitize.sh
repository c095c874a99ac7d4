#!/usr/bin/env bash
# The whole test suite again, built with GCC, AddressSanitizer and UndefinedBehaviorSanitizer
# (preset debug; its test preset sets ASAN_OPTIONS / UBSAN_OPTIONS): memory errors, leaks and
# undefined behaviour fail the run. scripts/clang.sh does the same with clang.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh debug
ctest --preset debug -E '^ppo_end_to_end_test:|^cli:mpi_'
# ppo_end_to_end_test (30k PPO steps through the study runner) runs in the release suite only:
# under the sanitizers it would take minutes. The cli:mpi_* tests too: Open MPI's own allocations
# (MPI_Init .. MPI_Finalize, and mpirun's) are reported as leaks; lithe launched without mpirun
# never initialises MPI and is checked by every other test.
