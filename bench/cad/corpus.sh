#!/usr/bin/env bash
# The real-part corpus of issue 13 and its surface-meshing benchmark.
#
# Builds the corpus in OUT/parts:
#   doc_*   the STEP and BREP files of Debian's gmsh-doc package (/usr/share/doc/gmsh-doc, gzipped there);
#   gmsh_*  Gmsh's OpenCASCADE boolean demos written to STEP by `gmsh -0 demo.geo -o part.step` (gmsh package);
#   jou_*   parts built by the journals in bench/cad/parts/*.jou and written with `export step`.
# Then, for every part: `import step|brep "part" heal`, `volume all size auto factor F`, `mesh surface all`, each
# volume's surface quads exported to an Exodus file and checked with quadcheck.py --closed --even.
# Prints one Markdown row per part: volumes, faces, faces meshed, quads, wall time, the slowest face, the worst face
# (min scaled Jacobian), faces below SJ 0.3, the volumes that pass quadcheck, and the first error (if any).
#
# usage: bench/cad/corpus.sh [hexloom] [factor (5)] [out dir (build/cad_corpus)] [tools dir (../shared/tools)]
#        PARTS="gmsh_fillet3 jou_flange" bench/cad/corpus.sh ...   (only these parts)
#        TIMEOUT=300 (seconds per part)
set -uo pipefail
cd "$(dirname "$0")/../.."
src=$(pwd)
exe=$(realpath "${1:-build/release/apps/hexloom}")
factor=${2:-5}
out=$(realpath -m "${3:-build/cad_corpus}")
tools=$(realpath -m "${4:-../shared/tools}")
timeout_s=${TIMEOUT:-300}
mkdir -p "$out/parts" "$out/run_f$factor"
parts="$out/parts"

# --- the corpus -------------------------------------------------------------------------------------------
doc=/usr/share/doc/gmsh-doc
if [ -d "$doc" ]; then
  for f in "$doc/doc/gmsh/demos/api/as1-tu-203.stp.gz" "$doc/doc/gmsh/demos/api/step_boundary_colors.stp.gz" \
           "$doc/doc/gmsh/demos/boolean/component8.step.gz" "$doc/converters/brl-cad/test.brep.gz"; do
    [ -f "$f" ] && [ ! -f "$parts/doc_$(basename "$f" .gz)" ] && zcat "$f" > "$parts/doc_$(basename "$f" .gz)"
  done
else
  echo "corpus: $doc absent (apt-get install gmsh-doc): no doc_* parts" >&2
fi
# Gmsh's boolean demos that make solids (the others are sheets, need other files, or do not write STEP)
demos="boolean chamfer compsolid compsolid2 extrude fillet fillet3 fillet4 fillet_chamfer primitives revolve simple \
simple2 simple3 simple4 simple5 simple6 simple7 thicksolid thrusections transfinite twist periodic spline pipe neuron"
if command -v gmsh > /dev/null && [ -d "$doc/doc/gmsh/demos/boolean" ]; then
  for d in $demos; do
    [ -f "$parts/gmsh_$d.step" ] && continue
    geo="$doc/doc/gmsh/demos/boolean/$d.geo"
    [ -f "$geo" ] || continue
    (cd "$doc/doc/gmsh/demos/boolean" && timeout 120 gmsh -0 "$geo" -o "$parts/gmsh_$d.step" > "$out/parts/gmsh_$d.log" 2>&1) ||
      { echo "corpus: gmsh could not write $d.geo to STEP (see $out/parts/gmsh_$d.log)" >&2; rm -f "$parts/gmsh_$d.step"; }
  done
else
  echo "corpus: gmsh or its demos absent: no gmsh_* parts" >&2
fi
for j in "$src"/bench/cad/parts/*.jou; do
  b=$(basename "$j" .jou)
  [ -f "$parts/jou_$b.step" ] && [ "$parts/jou_$b.step" -nt "$j" ] && continue
  { cat "$j"; echo "export step \"$parts/jou_$b.step\" overwrite"; } > "$out/parts/make_$b.jou"
  "$exe" -q "$out/parts/make_$b.jou" > "$out/parts/make_$b.log" 2>&1 || echo "corpus: $j failed (see $out/parts/make_$b.log)" >&2
done

# --- the benchmark ----------------------------------------------------------------------------------------
run="$out/run_f$factor"
printf "| part | volumes | faces | meshed | quads | time s | slowest face | worst face (min SJ) | faces SJ<0.3 | quadcheck | error |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|\n"
for f in "$parts"/*.step "$parts"/*.stp "$parts"/*.brep; do
  [ -f "$f" ] || continue
  name=$(basename "$f"); name=${name%.*}
  if [ -n "${PARTS:-}" ] && ! grep -qw -- "$name" <<< "$PARTS"; then continue; fi
  kind=step; [[ $f == *.brep ]] && kind=brep
  model=$("$exe" -c "import $kind \"$f\" heal; list model" 2>&1)
  nvol=$(sed -nE 's/^model: [0-9]+ bodies, ([0-9]+) volumes, ([0-9]+) surfaces.*/\1/p' <<< "$model")
  nsurf=$(sed -nE 's/^model: [0-9]+ bodies, ([0-9]+) volumes, ([0-9]+) surfaces.*/\2/p' <<< "$model")
  vols=$(sed -nE 's/^  body [0-9]+: volume ([0-9]+).*/\1/p' <<< "$model")
  jou="$run/$name.jou"
  {
    echo "import $kind \"$f\" heal"
    echo "volume all size auto factor $factor"
    echo "mesh surface all"
    for v in $vols; do
      echo "block $v surface in volume $v"
      echo "export mesh \"$run/${name}_v$v.e\" block $v overwrite"
      echo "delete block $v"
    done
  } > "$jou"
  rm -f "$run/${name}"_v*.e
  start=$(date +%s.%N)
  timeout "$timeout_s" "$exe" "$jou" > "$run/$name.log" 2>&1
  rc=$?
  t=$(echo "$(date +%s.%N) - $start" | bc)
  log="$run/$name.log"
  # "surface 3: pave (advancing front), 95 quads, min scaled jacobian 0.622, mean 0.912, 12 irregular nodes, 0.002 s"
  stats=$(sed -nE 's/^surface ([0-9]+): ([a-z]+)( \([^)]*\))?, ([0-9]+) quads, min scaled jacobian ([-0-9.]+), mean ([-0-9.]+), [0-9]+ irregular nodes, ([0-9.]+) s$/\1 \2 \4 \5 \7/p' "$log" |
    awk '!($1 in last) {order[++n] = $1} {last[$1] = $0} END {for (i = 1; i <= n; ++i) print last[order[i]]}')
  # (a face meshed again, e.g. after faces of its volume crossed in 3-D, counts once: its last summary line)
  meshed=$(grep -c . <<< "$stats"); [ -z "$stats" ] && meshed=0
  quads=$(awk '{q += $3} END {print q + 0}' <<< "$stats")
  slow=$(sort -k5 -g -r <<< "$stats" | awk 'NF {printf "s%s %s %.2f s", $1, $2, $5; exit}')
  worst=$(sort -k4 -g <<< "$stats" | awk 'NF {printf "s%s %s %.3f", $1, $2, $4; exit}')
  below=$(awk 'NF && $4 < 0.3 {n++} END {print n + 0}' <<< "$stats")
  err=""
  if [ $rc -eq 124 ]; then err="timeout after ${timeout_s} s"
  elif [ $rc -ne 0 ]; then err=$(grep -m1 "error:" "$log" | sed -E 's/.*error: //' | cut -c1-160); fi
  qc="-"
  if [ -f "$tools/quadcheck.py" ] && [ -n "$vols" ]; then
    okv=0; nv=0; bad=""
    for v in $vols; do
      nv=$((nv + 1))
      if [ -f "$run/${name}_v$v.e" ] && /usr/bin/python3 "$tools/quadcheck.py" "$run/${name}_v$v.e" --closed --even > "$run/${name}_v$v.qc" 2>&1; then
        okv=$((okv + 1))
      else bad="$bad v$v"; fi
    done
    qc="$okv/$nv"; [ -n "$bad" ] && qc="$qc (fail:$(cut -c1-40 <<< "$bad"))"
  fi
  printf "| %s | %s | %s | %s | %s | %.1f | %s | %s | %s | %s | %s |\n" "$name" "${nvol:-0}" "${nsurf:-0}" "$meshed" "$quads" "$t" \
    "${slow:--}" "${worst:--}" "$below" "$qc" "$(tr '|' '/' <<< "$err")"
done
