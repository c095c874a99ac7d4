#!/usr/bin/env bash
# On demand (minutes, not CI): `lithe solve` on every activity lithe lists, one line each:
# name, result (solved / unsupported / unsolvable / unsolved) and the reason or plan length,
# then the counts. The table of docs/world.md ("Solvability of the 100") comes from this.
#
#   scripts/solve_all.sh [LITHE [SOLVE OPTIONS...]]  e.g. scripts/solve_all.sh build/release/bin/lithe --seed 0
set -euo pipefail
lithe=${1:-"$(dirname "$0")/../build/release/bin/lithe"}
shift || true
declare -A count
for name in $("$lithe" activities | awk 'NR > 1 && NF > 0 && $0 !~ /^ / && $6 != "" {print $1}' |
  grep -v '^[0-9]'); do
  out=$("$lithe" solve "$name" "$@" 2>&1) || true
  result=$(printf '%s\n' "$out" | sed -n 's/^result: //p')
  detail=$(printf '%s\n' "$out" | grep -m1 -E '^(plan|no plan|unsupported): ' || true)
  [ -n "$result" ] || { result=error; detail=$(printf '%s\n' "$out" | tail -1); }
  count[$result]=$(( ${count[$result]:-0} + 1 ))
  printf '%-44s %-12s %s\n' "$name" "$result" "$detail"
done
for r in "${!count[@]}"; do echo "$r: ${count[$r]}"; done | sort
