#!/usr/bin/env bash
# End-to-end timing of the woven brick through the CLI (issue 16): n^3 hexes, `scheme weave`, meshed and exported.
# Prints, per size, the wall time, the time per hex and the peak RSS of the whole run (/usr/bin/time -v), then the
# phases as the code's own timers measure them (`hexloom --timing`): seconds, microseconds per hex and the peak RSS
# at the end of each phase.
# usage: bench/e2e/woven_brick.sh [-t THREADS] [-m] [path/to/hexloom] [n ...]
#   default n: 20 50 100 (8e3, 1.25e5, 1e6 hexes); -t: --threads for hexloom (default: every core);
#   -m: the mapped brick (no scheme line) instead of the woven one.
set -euo pipefail
threads=()
scheme="volume 1 scheme weave"
while getopts "t:m" o; do
  case $o in
    t) threads=(--threads "$OPTARG") ;;
    m) scheme="" ;;
    *) sed -n 2,8p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe=${1:-build/release/apps/hexloom}
shift || true
sizes=${*:-20 50 100}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# $(date -u +%FT%TZ) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), ${threads[*]:-all cores}, $(git -C "$(dirname "$0")" rev-parse --short HEAD 2>/dev/null || echo '?')"
for n in $sizes; do
  {
    echo "brick x 100"
    echo "volume 1 interval $n"
    [ -n "$scheme" ] && echo "$scheme"
    echo "mesh volume 1"
    echo "export mesh \"$tmp/b.e\" overwrite"
  } > "$tmp/b.jou"
  /usr/bin/time -v "$exe" "${threads[@]}" --timing "$tmp/b.jou" > "$tmp/out.txt" 2> "$tmp/err.txt" || {
    echo "n=$n: hexloom failed"; cat "$tmp/out.txt" "$tmp/err.txt"; exit 1; }
  hexes=$((n * n * n))
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/{split($2, t, ":"); s = 0; for (i = 1; i <= length(t); ++i) s = s * 60 + t[i]; print s}' "$tmp/err.txt")
  rss=$(awk -F': ' '/Maximum resident set size/{printf "%.0f", $2 / 1024}' "$tmp/err.txt")
  printf "\n%d hexes: wall %.2f s, %.2f us/hex, peak RSS %s MB (%.0f B/hex)\n" "$hexes" "$wall" \
    "$(echo "$wall * 1000000 / $hexes" | bc -l)" "$rss" "$(echo "$rss * 1048576 / $hexes" | bc -l)"
  printf "  %-42s %9s %9s %9s\n" phase seconds us/hex "peak MB"
  awk -v n="$hexes" '/Command being timed/ { f = 0 }
                     f && NF >= 4 { name = substr($0, 1, 44); sub(/ +$/, "", name);
                        printf "  %-42s %9.3f %9.3f %9s\n", name, $(NF-2), $(NF-2) * 1e6 / n, $NF }
                     /^phase +seconds/ { f = 1 }' "$tmp/err.txt"
done
