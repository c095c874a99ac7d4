#!/usr/bin/env bash
# The whole test suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (preset debug): memory errors, leaks and undefined behaviour fail the run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh debug
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --preset debug -E '^ppo_end_to_end_test:|^cli:mpi_two_ranks$'
# ppo_end_to_end_test (30k PPO steps through the study runner) runs in the release suite only:
# under the sanitizers it would take minutes. cli:mpi_two_ranks too: Open MPI's own allocations
# (MPI_Init .. MPI_Finalize, and mpirun's) are reported as leaks; lithe launched without mpirun
# never initialises MPI and is checked by every other test.
