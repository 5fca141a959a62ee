#!/usr/bin/env bash
# Compare hexloom's Pave scheme with Gmsh's quad meshing on the issue's paving faces.
#
# Usage: bench/surfmesh/gmsh_compare.sh [build_dir]   (default build/surfmesh)
# Needs the targets surfmesh_quality_cases and surfmesh_gmsh_quality built in build_dir, and the
# Debian package gmsh. hexloom: surfmesh_quality_cases paves the faces of
# tests/surfmesh/geometry_test.cpp (SurfMeshPaveQuality.*) at the same sizes. Gmsh: the same faces as
# bench/surfmesh/gmsh_<case>.geo (OpenCASCADE kernel, Frontal-Delaunay + Blossom full-quad
# recombination, options in gmsh_options.geo). Where Gmsh refuses full-quad recombination (periodic
# faces), Blossom recombination plus the all-quad subdivision at twice the size (the subdivision halves
# the edges) is used instead. surfmesh_gmsh_quality reads Gmsh's .msh and measures its quads like
# hexloom's surface_quality() (scaled Jacobian about the analytic surface normal).
# Prints a Markdown table (the one in docs/surfmesh.md).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build/surfmesh}
ours_exe=$build/bench/surfmesh/surfmesh_quality_cases
tool=$build/bench/surfmesh/surfmesh_gmsh_quality
for exe in "$ours_exe" "$tool"; do
  [[ -x $exe ]] || { echo "gmsh_compare.sh: $exe is missing (build it first)" >&2; exit 1; }
done
command -v gmsh > /dev/null || { echo "gmsh_compare.sh: gmsh is not installed (apt-get install gmsh)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$ours_exe" > "$work/ours.csv"

now() { date +%s.%N; }

echo "Gmsh $(gmsh --version 2>&1 | head -n 1) (Mesh.Algorithm 6 Frontal-Delaunay + Blossom full-quad recombination; measured by surfmesh_gmsh_quality)"
echo
echo "| face | size | hexloom quads | hexloom min SJ | hexloom mean SJ | hexloom s | Gmsh quads | Gmsh min SJ | Gmsh mean SJ | Gmsh triangles left | Gmsh s (whole run) | Gmsh mode |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
# case and size, as in bench/surfmesh/quality_cases.cpp
for entry in plate_3_holes:0.5 disk:0.4 cylinder_side:0.4 hemisphere:0.3 sphere:0.3 torus:0.5; do
  name=${entry%%:*}
  size=${entry#*:}
  geo=$here/gmsh_$name.geo
  msh=$work/$name.msh
  mode=""
  sec=0
  # full-quad first; the fallback at twice the size when Gmsh refuses it
  for attempt in "3 0 $size full-quad" "1 1 $(awk -v s="$size" 'BEGIN { print 2 * s }') blossom+subdivision"; do
    read -r recomb subdiv h label <<< "$attempt"
    t0=$(now)
    if gmsh "$geo" -2 -format msh41 -o "$msh" -v 0 -setnumber size "$h" -setnumber recomb "$recomb" \
         -setnumber subdiv "$subdiv" > "$work/$name.log" 2>&1; then
      t1=$(now)
      sec=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
      mode=$label
      break
    fi
  done
  if [[ -z $mode ]]; then
    echo "| $name | $size | (Gmsh failed: $(tail -n 1 "$work/$name.log")) |"
    continue
  fi
  IFS=, read -r gq gmin gmean gtri _ < <("$tool" "$name" "$msh")
  IFS=, read -r _ oq omin omean _ osec < <(grep "^$name," "$work/ours.csv")
  printf "| %s | %s | %s | %.3f | %.3f | %.3f | %s | %.3f | %.3f | %s | %s | %s |\n" \
    "$name" "$size" "$oq" "$omin" "$omean" "$osec" "$gq" "$gmin" "$gmean" "$gtri" "$sec" "$mode"
done
