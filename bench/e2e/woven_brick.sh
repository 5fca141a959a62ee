#!/usr/bin/env bash
# End-to-end timing of the woven brick through the CLI (issue 16): n^3 hexes, `scheme weave`, meshed and exported.
# Prints, per size, the wall time, the CPU time, the time per hex and the peak RSS of the whole run
# (/usr/bin/time), then the phases as the code's own timers measure them (`hexloom --timing`): wall and CPU seconds
# (CPU of the whole process, every thread), CPU microseconds per hex and the peak RSS at the end of each phase.
# With -r R every size runs R times and every figure is the median of the R runs (the machine is shared: prefer
# the CPU columns and medians).
# usage: bench/e2e/woven_brick.sh [-t THREADS] [-s] [-m] [-r RUNS] [path/to/hexloom] [n ...]
#   default n: 20 50 100 (8e3, 1.25e5, 1e6 hexes); -t: --threads for hexloom (default: every core);
#   -s: the speed-up of every phase: each run twice, with --threads 1 and --threads 2 (alternating), and a table
#   of the wall seconds of both and their ratio (on a machine others load, the ratio is that of the free cores);
#   -m: the mapped brick (no scheme line) instead of the woven one; -r: runs per size (default 1).
set -euo pipefail
threads=()
scheme="volume 1 scheme weave"
runs=1
speedup=0
while getopts "t:smr:" o; do
  case $o in
    t) threads=(--threads "$OPTARG") ;;
    s) speedup=1 ;;
    m) scheme="" ;;
    r) runs=$OPTARG ;;
    *) sed -n 2,12p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe=${1:-build/release/apps/hexloom}
shift || true
sizes=${*:-20 50 100}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# $(date -u +%FT%TZ) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $( ((speedup)) && echo "1 and 2 threads" || echo "${threads[*]:-all cores}")," \
  "${scheme:-mapped}, $runs run(s) per size (medians), $(git -C "$(dirname "$0")" rev-parse --short HEAD 2>/dev/null || echo '?')"
for n in $sizes; do
  {
    echo "brick x 100"
    echo "volume 1 interval $n"
    [ -n "$scheme" ] && echo "$scheme"
    echo "mesh volume 1"
    echo "export mesh \"$tmp/b.e\" overwrite"
  } > "$tmp/b.jou"
  run_once() {  # run_once OUTFILE [hexloom options]
    local out=$1
    shift
    /usr/bin/time -f "TIME wall %e user %U sys %S maxrss %M" "$exe" "$@" --timing "$tmp/b.jou" \
      > "$tmp/out.txt" 2> "$out" || { echo "n=$n: hexloom failed"; cat "$tmp/out.txt" "$out"; exit 1; }
  }
  for ((k = 1; k <= runs; ++k)); do
    if ((speedup)); then
      run_once "$tmp/one$k.txt" --threads 1
      run_once "$tmp/two$k.txt" --threads 2
    else
      run_once "$tmp/err$k.txt" "${threads[@]}"
    fi
  done
  if ((speedup)); then
    python3 - "$((n * n * n))" "$tmp"/one*.txt -- "$tmp"/two*.txt <<'PY'
import re, statistics, sys
hexes = int(sys.argv[1])
sep = sys.argv.index("--")
groups = [sys.argv[2:sep], sys.argv[sep + 1:]]
def parse(path):
    rows, order, total, on = {}, [], None, False
    for line in open(path):
        if line.startswith("TIME "):
            f = line.split()
            total = dict(wall=float(f[2]), cpu=float(f[4]) + float(f[6]))
        elif line.startswith("phase ") and "cpu s" in line:
            on = True
        elif on and line.strip():
            m = re.match(r"^(.*?)\s+([\d.]+)\s+([\d.]+)\s+(\d+)\s+([\d.]+)$", line.rstrip())
            if m:
                rows[m.group(1)] = (float(m.group(2)), float(m.group(3)))
                order.append(m.group(1))
    return total, rows, order
runs = [[parse(p) for p in g] for g in groups]
med = statistics.median
tw = [med(r[0]["wall"] for r in g) for g in runs]
tc = [med(r[0]["cpu"] for r in g) for g in runs]
print(f"\n{hexes} hexes, 1 thread -> 2 threads (medians of {len(runs[0])}): wall {tw[0]:.2f} -> {tw[1]:.2f} s "
      f"(speed-up {tw[0] / tw[1]:.2f}), CPU {tc[0]:.2f} -> {tc[1]:.2f} s")
print(f"  {'phase':<42} {'1t wall s':>10} {'2t wall s':>10} {'speed-up':>9}")
for name in runs[0][0][2]:
    w = [med(r[1][name][0] for r in g if name in r[1]) for g in runs]
    print(f"  {name:<42} {w[0]:10.3f} {w[1]:10.3f} {(w[0] / w[1] if w[1] > 0 else float('nan')):9.2f}")
PY
    rm -f "$tmp"/one*.txt "$tmp"/two*.txt
    continue
  fi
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
