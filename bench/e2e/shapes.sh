#!/usr/bin/env bash
# Mesh every journal in examples/shapes/ with the hexloom CLI, export, and check with the independent
# hexcheck.py; prints one row per shape (hexes, min/mean scaled Jacobian, time, verdict).
# usage: bench/e2e/shapes.sh [path/to/hexloom] [tools dir] [journal dir (default examples/shapes)]
set -uo pipefail
cd "$(dirname "$0")/../.."
exe=$(realpath "${1:-build/release/apps/hexloom}")
tools=$(realpath "${2:-../shared/tools}")
jdir=${3:-examples/shapes}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf "%-16s %-9s %8s %8s %8s %8s  %s\n" shape result hexes min_sj mean_sj time_s check
for j in "$jdir"/*.jou; do
  name=$(basename "$j" .jou)
  cp "$j" "$tmp/$name.jou"
  echo "export mesh \"$name.e\" overwrite" >> "$tmp/$name.jou"
  start=$(date +%s.%N)
  out=$(timeout 300 "$exe" "$tmp/$name.jou" 2>&1)
  rc=$?
  t=$(echo "$(date +%s.%N) - $start" | bc)
  if [ $rc -ne 0 ]; then
    why=$(echo "$out" | grep -m1 "error:" | sed -E 's/.*error: //' | cut -c1-70)
    printf "%-16s %-9s %8s %8s %8s %8.2f  %s\n" "$name" failed - - - "$t" "$why"
    continue
  fi
  chk=$(/usr/bin/python3 "$tools/hexcheck.py" "$tmp/$name.e" 2>&1)
  hexes=$(echo "$chk" | sed -nE 's/.*: ([0-9]+) hexes.*/\1/p' | head -1)
  sj=$(echo "$chk" | sed -nE 's/.*scaled Jacobian min ([-0-9.]+) mean ([-0-9.]+).*/\1 \2/p' | head -1)
  verdict=$(echo "$chk" | tail -1 | sed 's/^ *//')
  printf "%-16s %-9s %8s %8s %8s %8.2f  %s\n" "$name" meshed "$hexes" ${sj:-- -} "$t" "$verdict"
done
