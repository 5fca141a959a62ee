#!/usr/bin/env bash
# Issue 13's third done-when item: every part of the real-part corpus through the whole pipeline.
#
# For every part that bench/cad/corpus.sh built in OUT/parts (run corpus.sh first): `import step|brep "part" heal`,
# `volume all size auto factor F`, `volume all scheme auto`, `mesh volume all`, `list volume all` (the CAD volumes),
# `export mesh` (one block per volume), with a time limit per part. The exported file is checked by the independent
# checkers exo_check.py and hexcheck.py (which measures the mesh's volume and scaled Jacobian).
# Prints one Markdown row per part: volumes, volumes meshed, hexes, the path each volume took (from the summary lines
# "Volume N meshed: ... (method)": map / sweep / weave / fill / ...), min and mean scaled Jacobian (hexcheck's), the
# mesh volume against the sum of the CAD volumes, the checkers' verdicts, the wall time and the first error.
# Then one line per volume (when DETAIL=1): its path, hexes, min / mean SJ.
#
# usage: bench/cad/volumes.sh [hexloom] [factor (5)] [out dir (build/cad_corpus)] [tools dir (../shared/tools)]
#        PARTS="gmsh_fillet3 jou_flange" bench/cad/volumes.sh ...   (only these parts)
#        TIMEOUT=300 (seconds per part)
#        EXTRA="set auto size arc intervals 4" (a journal line after the import), TAG=arc4 (its run directory's suffix)
set -uo pipefail
cd "$(dirname "$0")/../.."
exe=$(realpath "${1:-build/release/apps/hexloom}")
factor=${2:-5}
out=$(realpath -m "${3:-build/cad_corpus}")
tools=$(realpath -m "${4:-../shared/tools}")
timeout_s=${TIMEOUT:-300}
parts="$out/parts"
run="$out/vol_f$factor${TAG:+_$TAG}"
mkdir -p "$run"
[ -d "$parts" ] || { echo "volumes: $parts absent: run bench/cad/corpus.sh first" >&2; exit 2; }

printf "| part | volumes | meshed | hexes | paths | min SJ | mean SJ | mesh / CAD volume | exo_check | hexcheck | s | error |\n"
printf "|---|---:|---:|---:|---|---:|---:|---|---|---|---:|---|\n"
for f in "$parts"/*.step "$parts"/*.stp "$parts"/*.brep; do
  [ -f "$f" ] || continue
  name=$(basename "$f"); name=${name%.*}
  if [ -n "${PARTS:-}" ] && ! grep -qw -- "$name" <<< "$PARTS"; then continue; fi
  kind=step; [[ $f == *.brep ]] && kind=brep
  model=$("$exe" -c "import $kind \"$f\" heal; list model" 2>&1)
  vols=$(sed -nE 's/^  body [0-9]+: volume ([0-9]+).*/\1/p' <<< "$model")
  nvol=$(grep -c . <<< "$vols"); [ -z "$vols" ] && nvol=0
  jou="$run/$name.jou"
  exo="$run/$name.e"
  {
    echo "import $kind \"$f\" heal"
    [ -n "${EXTRA:-}" ] && echo "$EXTRA"
    echo "volume all size auto factor $factor"
    echo "volume all scheme auto"
    echo "list volume all"
    echo "mesh volume all"
    for v in $vols; do echo "block $v volume $v"; done
    echo "export mesh \"$exo\" overwrite"
  } > "$jou"
  rm -f "$exo"
  start=$(date +%s.%N)
  timeout "$timeout_s" "$exe" "$jou" > "$run/$name.log" 2>&1
  rc=$?
  t=$(echo "$(date +%s.%N) - $start" | bc)
  log="$run/$name.log"
  # "Volume 1 meshed: 632 hexes, 835 nodes, scaled Jacobian min 0.126 avg 0.530, 2.38 s (weave stalled, fill: tet dicing)"
  lines=$(sed -nE 's/^Volume ([0-9]+) meshed: ([0-9]+) hexes, [0-9]+ nodes, scaled Jacobian min ([-0-9.e+]+) avg ([-0-9.e+]+), ([0-9.]+) s \((.*)\)$/\1|\2|\3|\4|\5|\6/p' "$log")
  meshed=$(grep -c . <<< "$lines"); [ -z "$lines" ] && meshed=0
  hexes=$(awk -F'|' '{h += $2} END {print h + 0}' <<< "$lines")
  # the path of each volume: the first word of its method, "fill" when the fill made it
  paths=$(awk -F'|' 'NF {m = $6; p = m; sub(/[ ,:(].*/, "", p); if (m ~ /fill/) p = "fill"; c[p]++}
                     END {s = ""; for (k in c) s = s (s ? ", " : "") k " " c[k]; print s}' <<< "$lines")
  # `list volume all`: one volume prints "volume 1" then "  volume: 0.97898"; several print one line each,
  # "  volume 1  body 1  centroid (1, 1, 1)  volume 8  surfaces 1 2 ..."
  cad=$(awk '/^volume [0-9]+$/ {inv = 1} inv && /^  volume: / {s += $2; inv = 0}
             /^  volume [0-9]+  body / {for (i = 3; i < NF; i++) if ($i == "volume") s += $(i + 1)}
             END {printf "%.8g", s}' "$log")
  err=""
  if [ $rc -eq 124 ]; then err="timeout after ${timeout_s} s"
  elif [ $rc -ne 0 ]; then err=$(grep -m1 "error:" "$log" | sed -E 's/.*error: //' | cut -c1-200); fi
  ec="-"; hc="-"; minsj="-"; meansj="-"; ratio="-"
  if [ -f "$exo" ]; then
    if /usr/bin/python3 "$tools/exo_check.py" "$exo" --quiet > "$run/$name.exo_check" 2>&1; then ec=ok; else ec=FAIL; fi
    /usr/bin/python3 "$tools/hexcheck.py" "$exo" --json > "$run/$name.hexcheck.json" 2> "$run/$name.hexcheck.err"
    hrc=$?
    read -r hok hmin hmean hvol hfail < <(/usr/bin/python3 - "$run/$name.hexcheck.json" << 'EOF'
import json, sys
try:
    d = json.load(open(sys.argv[1]))
    print("ok" if d.get("ok") else "FAIL", "%.3f" % d["min_sj"], "%.3f" % d["mean_sj"], "%.8g" % d["volume"],
          (";".join(str(x) for x in d.get("failures", [])) or "-").replace(" ", "_")[:80])
except Exception as e:
    print("FAIL - - - unreadable")
EOF
)
    hc=$hok; [ "$hok" != ok ] && hc="FAIL ($hfail)"
    [ $hrc -ne 0 ] && [ "$hok" = ok ] && hc="FAIL (rc $hrc)"
    minsj=$hmin; meansj=$hmean
    if [ "$hvol" != "-" ] && [ -n "$cad" ]; then
      ratio=$(awk -v m="$hvol" -v c="$cad" 'BEGIN {printf "%.5g / %.5g (%+.2f %%)", m, c, 100 * (m - c) / c}')
    fi
  fi
  printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f | %s |\n" "$name" "$nvol" "$meshed" "$hexes" \
    "${paths:--}" "$minsj" "$meansj" "$ratio" "$ec" "$hc" "$t" "$(tr '|' '/' <<< "$err")"
  if [ "${DETAIL:-0}" = 1 ]; then
    awk -F'|' 'NF {printf "  - volume %s: %s hexes, min %s, mean %s, %s s (%s)\n", $1, $2, $3, $4, $5, $6}' <<< "$lines"
  fi
done
