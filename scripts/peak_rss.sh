#!/usr/bin/env bash
# Peak resident memory of one long `impnav run` (issue 18; docs/robustness.md, "Long runs").
# usage: scripts/peak_rss.sh [IMPNAV_BINARY] [STEPS]
#   defaults: build/release/impnav if built, else build/ci/impnav; 2000000 steps.
# Runs elbow3 with an obstacle at dt = 0.5 ms, every step recorded (record_every: 1), without
# pictures, under /usr/bin/time -v, and prints the peak RSS, the CSV's size and the times.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-}
if [ -z "$bin" ]; then
  for b in "$here/build/release/impnav" "$here/build/ci/impnav"; do
    [ -x "$b" ] && { bin=$b; break; }
  done
fi
[ -x "${bin:-}" ] || { echo "peak_rss.sh: no impnav binary (give its path)" >&2; exit 2; }
steps=${2:-2000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
duration=$(awk -v s="$steps" 'BEGIN { printf "%.6f", s * 0.0005 }')
cat > "$work/long.yaml" <<YAML
name: long
robot: {model: elbow3}
start: [0.25, 0.25, 0.30]
target: [0.50, -0.10, 0.25]
obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]
simulation: {dt: 0.0005, duration: $duration, record_every: 1}
YAML
/usr/bin/time -v "$bin" run "$work/long.yaml" --out "$work/out" --no-plots --quiet \
  2> "$work/time.txt" || { cat "$work/time.txt" >&2; exit 1; }
rss_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time.txt")
wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time.txt")
csv=$(stat -c %s "$work/out/long/trajectory.csv")
rows=$(($(wc -l < "$work/out/long/trajectory.csv") - 1))
echo "binary:        $bin"
echo "steps:         $steps (rows written: $rows)"
echo "trajectory.csv $((csv / 1000000)) MB"
echo "peak RSS:      $((rss_kb / 1024)) MiB ($rss_kb KiB)"
echo "wall time:     $wall"
