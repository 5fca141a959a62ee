#!/usr/bin/env bash
# Set up, build, and run the default example journal (examples/brick.jou), then check its Exodus file.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target hexloom
build/release/apps/hexloom examples/brick.jou
echo
tools=../shared/tools
if [ -f "$tools/exo_check.py" ]; then
  echo "Independent checks of examples/brick.e:"
  /usr/bin/python3 "$tools/exo_check.py" examples/brick.e | tail -1
  /usr/bin/python3 "$tools/exo_vtk_check.py" examples/brick.e | tail -1
else
  /usr/bin/python3 -c "import netCDF4; d=netCDF4.Dataset('examples/brick.e'); print('examples/brick.e:', d.dimensions['num_elem'].size, 'elements,', d.dimensions['num_nodes'].size, 'nodes')"
fi
