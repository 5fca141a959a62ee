// Lateral face of a cylinder of height 6 and radius 2 (only the lateral quads are measured).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.4 ];
Cylinder(1) = {0, 0, -3, 0, 0, 6, 2};
Include "gmsh_options.geo";
