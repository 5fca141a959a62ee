#!/usr/bin/env bash
# Architecture check (run by ctest): every layer includes only its own headers and those of the layers
# in its DEPENDENCIES file; OpenCASCADE headers only in geom/src; exodusII.h only in io/src.
set -u
cd "$(dirname "$0")/.."
fail=0
for layer in core hexsearch mesh quality geom surfmesh weave primal sweep fill volmesh io journal; do
  [ -d "$layer" ] || continue
  if [ ! -f "$layer/DEPENDENCIES" ]; then echo "$layer: no DEPENDENCIES file"; fail=1; continue; fi
  allowed=" $layer $(tr '\n' ' ' < "$layer/DEPENDENCIES") "
  while IFS= read -r line; do
    file=${line%%:*}
    dep=$(echo "$line" | sed -E 's|.*#include "hexloom/([a-z]+)/.*|\1|')
    case "$allowed" in *" $dep "*) ;; *) echo "$file includes hexloom/$dep, not in $layer/DEPENDENCIES"; fail=1 ;; esac
  done < <(grep -rnE '#include "hexloom/[a-z]+/' "$layer" 2>/dev/null)
done
occt=$(grep -rlE '#include <(TopoDS|BRep|gp_|Geom|Standard_|TopExp|STEP|IGES|OSD|BOPAlgo|ShapeFix|TopTools)[A-Za-z_]*\.hxx>' \
       --include='*.hpp' --include='*.cpp' --include='*.h' . 2>/dev/null | grep -v '^./geom/src/' | grep -v '^./build')
if [ -n "$occt" ]; then echo "OpenCASCADE headers outside geom/src:"; echo "$occt"; fail=1; fi
exo=$(grep -rl '#include <exodusII.h>' --include='*.hpp' --include='*.cpp' . 2>/dev/null | grep -v '^./io/src/' | grep -v '^./build')
if [ -n "$exo" ]; then echo "exodusII.h outside io/src:"; echo "$exo"; fail=1; fi
[ $fail -eq 0 ] && echo "layering: ok"
exit $fail
