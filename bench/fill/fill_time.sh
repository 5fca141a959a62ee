#!/usr/bin/env bash
# Time a fill journal through the CLI (with --timing) and print what it reports per phase: the fill's own line (tets
# and smoothing), the smoother's and the worst-element pass's lines, the phase table (wall and CPU seconds, peak
# memory), and wall, CPU seconds and peak memory from /usr/bin/time -v, with the machine's load.
# Usage (from the checkout's root): bench/fill/fill_time.sh [HEXLOOM_BINARY [JOURNAL [hexloom options...]]]
# Defaults: build/release/apps/hexloom and bench/fill/plate_hole_fill.jou; e.g. `... "" "" --threads 1`.
set -euo pipefail
bin=${1:-build/release/apps/hexloom}
jou=${2:-bench/fill/plate_hole_fill.jou}
shift $(( $# > 2 ? 2 : $# ))
dir=$(mktemp -d)
log=$dir/fill_time.log
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -v "$bin" --timing "$@" "$jou" > "$log" 2>&1 || { tail -20 "$log"; echo "hexloom failed (log: $log)"; exit 1; }
grep -E "fill: [0-9]+ tets|untangle:|^smooth |worst-element optimisation|meshed:" "$log" || true
sed -n '/^phase /,/^\s*Command being timed/p' "$log" | grep -v "Command being timed"
grep -E "Elapsed \(wall|User time|System time|Maximum resident" "$log" | sed -E 's/^\s+//'
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "log: $log"
