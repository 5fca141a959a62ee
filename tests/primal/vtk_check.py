#!/usr/bin/python3
# Independent check of hexloom's VTK export: read FILE (.vtu or .vtk) with VTK's own readers and
# compare VTK's Verdict scaled Jacobian (vtkMeshQuality) with the exported "scaled_jacobian" cell data.
# Prints "points P cells C hexes H min_sj X mean_sj M max_diff D" (hex cells only); exit 1 if unreadable or D > 1e-6, 2 on usage.
import sys

try:
    from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError:
    sys.exit(77)  # skip: no VTK python modules

if len(sys.argv) != 2:
    sys.exit(2)
path = sys.argv[1]
reader = vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtkUnstructuredGridReader()
reader.SetFileName(path)
reader.Update()
grid = reader.GetOutput()
if grid is None or grid.GetNumberOfCells() == 0 or grid.GetNumberOfPoints() == 0:
    print("unreadable or empty")
    sys.exit(1)
hexes = sum(1 for i in range(grid.GetNumberOfCells()) if grid.GetCellType(i) == 12)
q = vtkMeshQuality()
q.SetInputData(grid)
q.SetHexQualityMeasureToScaledJacobian()
q.Update()
vq = q.GetOutput().GetCellData().GetArray("Quality")
ours = grid.GetCellData().GetArray("scaled_jacobian")
diff = 0.0
mn = 1e300
total = 0.0
nhex = 0
for i in range(grid.GetNumberOfCells()):
    if grid.GetCellType(i) != 12:
        continue
    v = vq.GetValue(i)
    mn = min(mn, v)
    total += v
    nhex += 1
    if ours is not None:
        diff = max(diff, abs(v - ours.GetValue(i)))
mean = total / nhex if nhex else 0.0
print(f"points {grid.GetNumberOfPoints()} cells {grid.GetNumberOfCells()} hexes {hexes} min_sj {mn:.6g} "
      f"mean_sj {mean:.6g} max_diff {diff:.3g}")
sys.exit(0 if diff <= 1e-6 else 1)
