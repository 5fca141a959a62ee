#!/usr/bin/env bash
# Reference all-hex meshes made by Gmsh (Debian package gmsh) for the shapes of the weave tests:
# cylinder (r 1, h 2), quarter torus (R 2, r 0.5, 90 degrees), sphere (r 1). Gmsh meshes tets and
# splits each into 4 hexes (Mesh.SubdivisionAlgorithm = 2), the usual way to get an all-hex mesh out of it.
# Quality: hexloom's Verdict-style scaled Jacobian of the hex cells (bench/primal/vtk_quality.cpp).
# Usage: bench/primal/gmsh_reference.sh [mesh size = 0.35] [out dir = /tmp/hexloom_gmsh] [build dir = build/release] [shape set]
# Shape set "weave" (4th argument): the shapes of the woven CLI examples instead: cylinder height 4 radius 2,
# quarter torus R 5 r 1.5 (examples/shapes/quarter_torus_circle.jou), sphere r 2 (sphere_pave_weave.jou).
set -euo pipefail
size=${1:-0.35}
out=${2:-/tmp/hexloom_gmsh}
here=$(cd "$(dirname "$0")" && pwd)
check="$here/../../${3:-build/release}/bench/primal/primal_vtk_quality"
[ -x "$check" ] || { echo "$check not built (cmake --build <build dir> --target primal_vtk_quality)"; exit 1; }
command -v gmsh >/dev/null || { echo "gmsh not installed (apt-get install gmsh)"; exit 77; }
mkdir -p "$out"
declare -A shapes=(
  [cylinder]='Cylinder(1) = {0, 0, 0, 0, 0, 2, 1};'
  [quarter_torus]='Torus(1) = {0, 0, 0, 2, 0.5, Pi/2};'
  [sphere]='Sphere(1) = {0, 0, 0, 1};'
)
if [ "${4:-}" = weave ]; then
  shapes=(
    [cylinder]='Cylinder(1) = {0, 0, -2, 0, 0, 4, 2};'
    [quarter_torus]='Torus(1) = {0, 0, 0, 5, 1.5, Pi/2};'
    [sphere]='Sphere(1) = {0, 0, 0, 2};'
  )
fi
printf "%-14s %8s %10s %10s %10s\n" shape size hexes min_sj mean_sj
for name in cylinder quarter_torus sphere; do
  geo="$out/$name.geo"
  cat >"$geo" <<GEO
SetFactory("OpenCASCADE");
${shapes[$name]}
Mesh.MeshSizeMax = $size;
Mesh.MeshSizeMin = $size;
Mesh.SubdivisionAlgorithm = 2;
Mesh.SaveAll = 0;
GEO
  gmsh -3 "$geo" -format vtk -o "$out/$name.vtk" -v 1 >/dev/null
  # keep only the hexes (Gmsh also writes the boundary quads and lines)
  line=$("$check" "$out/$name.vtk" || true)
  hexes=$(sed -E 's/.*hexes ([0-9]+).*/\1/' <<<"$line")
  mn=$(sed -E 's/.*min_sj ([^ ]+).*/\1/' <<<"$line")
  mean=$(sed -E 's/.*mean_sj ([^ ]+).*/\1/' <<<"$line")
  printf "%-14s %8s %10s %10s %10s\n" "$name" "$size" "$hexes" "$mn" "$mean"
done
