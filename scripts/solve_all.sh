#!/usr/bin/env bash
# On demand (minutes, not CI): `lithe solve` on every activity lithe lists, one line each:
# name, result (solved / unsupported / unsolvable / unsolved) and the reason or plan length,
# then the counts. The table of docs/world.md ("Solvability of the 100") comes from this.
#
#   scripts/solve_all.sh [--save DIR] [LITHE [SOLVE OPTIONS...]]
#     e.g. scripts/solve_all.sh build/release/bin/lithe --seed 0
#
# --save DIR also keeps everything each run printed, so that two builds can be compared with
# `diff -r` (docs/development.md): DIR/<activity>.out (stdout), .err (stderr) and .rc (exit
# code), DIR/activities.txt (`lithe activities`) and DIR/summary.txt (the table printed here).
# With --json among the solve options the result is read from the JSON.
set -euo pipefail
save=
if [ "${1:-}" = --save ]; then
  save=${2:?--save needs a folder}
  shift 2
  mkdir -p "$save"
fi
lithe=${1:-"$(dirname "$0")/../build/release/bin/lithe"}
shift || true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$lithe" activities >"$tmp/activities"
[ -z "$save" ] || cp "$tmp/activities" "$save/activities.txt"
declare -A count
{
  for name in $(awk 'NR > 1 && NF > 0 && $0 !~ /^ / && $6 != "" {print $1}' "$tmp/activities" |
    grep -v '^[0-9]'); do
    rc=0
    "$lithe" solve "$name" "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
    if [ -n "$save" ]; then
      cp "$tmp/out" "$save/$name.out"
      cp "$tmp/err" "$save/$name.err"
      echo "$rc" >"$save/$name.rc"
    fi
    out=$(cat "$tmp/out" "$tmp/err")
    result=$(printf '%s\n' "$out" | sed -n -e 's/^result: //p' -e 's/^  "result": "\([^"]*\)",\{0,1\}$/\1/p')
    detail=$(printf '%s\n' "$out" |
      grep -m1 -E '^(plan|no plan|unsupported): |^  "(plan_length|reason)": ' || true)
    [ -n "$result" ] || { result=error; detail=$(printf '%s\n' "$out" | tail -1); }
    count[$result]=$((${count[$result]:-0} + 1))
    printf '%-44s %-12s %s\n' "$name" "$result" "$detail"
  done
  for r in "${!count[@]}"; do echo "$r: ${count[$r]}"; done | sort
} | if [ -n "$save" ]; then tee "$save/summary.txt"; else cat; fi
