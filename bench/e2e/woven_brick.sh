#!/usr/bin/env bash
# End-to-end timing of the woven brick through the CLI (issue 16): n^3 hexes, `scheme weave`, meshed and exported.
# Prints, per size, the wall time, the CPU time, the time per hex and the peak RSS of the whole run
# (/usr/bin/time), then the phases as the code's own timers measure them (`hexloom --timing`): wall and CPU seconds
# (CPU of the whole process, every thread), CPU microseconds per hex and the peak RSS at the end of each phase.
# With -r R every size runs R times and every figure is the median of the R runs (the machine is shared: prefer
# the CPU columns and medians).
# usage: bench/e2e/woven_brick.sh [-t THREADS] [-m] [-r RUNS] [path/to/hexloom] [n ...]
#   default n: 20 50 100 (8e3, 1.25e5, 1e6 hexes); -t: --threads for hexloom (default: every core);
#   -m: the mapped brick (no scheme line) instead of the woven one; -r: runs per size (default 1).
set -euo pipefail
threads=()
scheme="volume 1 scheme weave"
runs=1
while getopts "t:mr:" o; do
  case $o in
    t) threads=(--threads "$OPTARG") ;;
    m) scheme="" ;;
    r) runs=$OPTARG ;;
    *) sed -n 2,10p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe=${1:-build/release/apps/hexloom}
shift || true
sizes=${*:-20 50 100}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# $(date -u +%FT%TZ) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), ${threads[*]:-all cores}," \
  "${scheme:-mapped}, $runs run(s) per size (medians), $(git -C "$(dirname "$0")" rev-parse --short HEAD 2>/dev/null || echo '?')"
for n in $sizes; do
  {
    echo "brick x 100"
    echo "volume 1 interval $n"
    [ -n "$scheme" ] && echo "$scheme"
    echo "mesh volume 1"
    echo "export mesh \"$tmp/b.e\" overwrite"
  } > "$tmp/b.jou"
  for ((k = 1; k <= runs; ++k)); do
    /usr/bin/time -f "TIME wall %e user %U sys %S maxrss %M" "$exe" "${threads[@]}" --timing "$tmp/b.jou" \
      > "$tmp/out.txt" 2> "$tmp/err$k.txt" || { echo "n=$n: hexloom failed"; cat "$tmp/out.txt" "$tmp/err$k.txt"; exit 1; }
  done
  python3 - "$((n * n * n))" "$tmp"/err*.txt <<'PY'
import re, statistics, sys
hexes = int(sys.argv[1])
med = statistics.median
runs = []
for path in sys.argv[2:]:
    rows, order, total, on = {}, [], None, False
    for line in open(path):
        if line.startswith("TIME "):
            f = line.split()
            total = dict(wall=float(f[2]), cpu=float(f[4]) + float(f[6]), rss=float(f[8]) / 1024)
        elif line.startswith("phase ") and "cpu s" in line:
            on = True
        elif on and line.strip():
            m = re.match(r"^(.*?)\s+([\d.]+)\s+([\d.]+)\s+(\d+)\s+([\d.]+)$", line.rstrip())
            if m:
                rows[m.group(1)] = (float(m.group(2)), float(m.group(3)), float(m.group(5)))
                order.append(m.group(1))
    runs.append((total, rows, order))
t = {k: med([r[0][k] for r in runs]) for k in ("wall", "cpu", "rss")}
print(f"\n{hexes} hexes: wall {t['wall']:.2f} s, CPU {t['cpu']:.2f} s, {t['cpu'] * 1e6 / hexes:.2f} CPU us/hex, "
      f"peak RSS {t['rss']:.0f} MB ({t['rss'] * 1048576 / hexes:.0f} B/hex)")
print(f"  {'phase':<42} {'wall s':>9} {'cpu s':>9} {'cpu us/hex':>10} {'peak MB':>8}")
for name in runs[0][2]:
    vals = [r[1][name] for r in runs if name in r[1]]
    w, c, p = (med(v[i] for v in vals) for i in range(3))
    print(f"  {name:<42} {w:9.3f} {c:9.3f} {c * 1e6 / hexes:10.3f} {p:8.0f}")
PY
  rm -f "$tmp"/err*.txt
done
