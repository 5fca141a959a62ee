#!/usr/bin/env bash
# CLI timing harness: mesh and export mapped bricks of n^3 hexes through the hexloom executable.
# usage: bench/e2e/mapped_brick.sh [path/to/hexloom] [n ...]   (default n: 22 47 100 -> ~1e4, 1e5, 1e6 hexes)
set -euo pipefail
exe=${1:-build/release/apps/hexloom}
shift || true
sizes=${*:-22 47 100}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf "%10s %10s %12s %14s %10s\n" hexes wall_s us_per_hex mesh_s max_rss_MB
for n in $sizes; do
  cat > "$tmp/b.jou" <<JOU
brick x $n
volume 1 interval $n
mesh volume 1
export mesh "b.e" overwrite
JOU
  out=$( { /usr/bin/time -f "TIME %e %M" "$exe" "$tmp/b.jou"; } 2>&1 )
  wall=$(echo "$out" | awk '/^TIME/{print $2}')
  rss=$(echo "$out" | awk '/^TIME/{printf "%.0f", $3/1024}')
  mesh=$(echo "$out" | sed -nE 's/.*meshed: .* ([0-9.]+) s \(map.*/\1/p')
  hexes=$((n*n*n))
  printf "%10d %10s %12.3f %14s %10s\n" "$hexes" "$wall" "$(echo "$wall*1000000/$hexes" | bc -l)" "$mesh" "$rss"
done
