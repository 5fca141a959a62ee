#!/usr/bin/env bash
# The filled shapes of docs/fill.md through the CLI: per shape the summary line (hexes, min / mean scaled Jacobian,
# time) and the CPU seconds of the run. Pass two binaries to compare them shape by shape (paired runs, one after
# the other). Usage (from the checkout's root): bench/fill/fill_shapes.sh [BINARY [BINARY2]]
set -uo pipefail
bins=("${1:-build/release/apps/hexloom}")
[ $# -ge 2 ] && bins+=("$2")
dir=$(mktemp -d)
declare -A shapes=(
  [pyramid]="pyramid height 2 sides 4 radius 1.5 top 0\nvolume 1 size 0.4\nvolume 1 scheme weave"
  [cone]="frustum height 3 radius 1.5 top 0\nvolume 1 size 0.4\nvolume 1 scheme weave"
  [paved_cylinder_0.5]="cylinder height 4 radius 2\nvolume 1 size 0.5\nsurface 1 2 scheme pave\nvolume 1 scheme weave"
  [paved_cylinder_0.25]="cylinder height 4 radius 2\nvolume 1 size 0.25\nsurface 1 2 scheme pave\nvolume 1 scheme weave"
  [quarter_torus_0.3]="torus major 3 minor 0.75\nwebcut volume 1 with plane xplane\nwebcut volume all with plane yplane\ndelete volume 2 3 4\nvolume 1 size 0.3\nsurface all scheme pave\nvolume 1 scheme weave"
  [torus]="torus major 3 minor 1\nvolume 1 size 0.5\nvolume 1 scheme weave"
  [hollow_sphere]="sphere radius 2\nsphere radius 1\nsubtract volume 2 from volume 1\nvolume 1 size 0.4\nvolume 1 scheme weave"
  [forced_brick]="brick x 2 y 1 z 1\nvolume 1 size 0.5\nvolume 1 scheme fill"
)
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for name in pyramid cone paved_cylinder_0.5 paved_cylinder_0.25 quarter_torus_0.3 torus hollow_sphere forced_brick; do
  printf '%b\nmesh volume 1\n' "${shapes[$name]}" > "$dir/$name.jou"
  for b in "${bins[@]}"; do
    out=$( { /usr/bin/time -f "cpu %U+%S s" "$b" "$dir/$name.jou"; } 2>&1 )
    echo "$name [$b]: $(grep -E 'Volume 1 meshed' <<<"$out" | sed -E 's/.*meshed: //') | $(tail -1 <<<"$out")"
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
