#!/usr/bin/env bash
# Screenshots of study reports in headless Chromium (Debian's `chromium`), to check the figures by
# eye (docs/analysis.md, "Checking the figures by eye"): for each study folder DIR, writes
# DIR/screenshots/report.png (the first HEIGHT pixels of report.html at 1400 wide) and one PNG per
# figure, each SVG drawn by the browser at its own size.
#   scripts/report_screenshots.sh [--height N] DIR...
set -euo pipefail

height=4000
if [ "${1:-}" = "--height" ]; then
  height=$2
  shift 2
fi
[ $# -ge 1 ] || { echo "usage: $0 [--height N] STUDY_DIR..." >&2; exit 2; }
command -v chromium >/dev/null || { echo "$0: needs chromium (apt-get install chromium)" >&2; exit 2; }

shot() {  # shot URL OUT WIDTH HEIGHT
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --screenshot="$2" \
    --window-size="$3,$4" "$1" >/dev/null 2>&1
}

for dir in "$@"; do
  dir=$(cd "$dir" && pwd)
  [ -f "$dir/report.html" ] || { echo "$0: no $dir/report.html" >&2; exit 2; }
  out="$dir/screenshots"
  mkdir -p "$out"
  shot "file://$dir/report.html" "$out/report.png" 1400 "$height"
  n=0
  for svg in "$dir"/figures/*.svg; do
    [ -e "$svg" ] || continue
    # gnuplot's <svg width="W" height="H" ...>: the figure's own size.
    w=$(grep -o -m1 'width="[0-9]*' "$svg" | head -1 | tr -dc 0-9)
    h=$(grep -o -m1 'height="[0-9]*' "$svg" | head -1 | tr -dc 0-9)
    shot "file://$svg" "$out/$(basename "${svg%.svg}").png" "${w:-1000}" "${h:-600}"
    n=$((n + 1))
  done
  echo "$out: report.png and $n figure(s)"
done
