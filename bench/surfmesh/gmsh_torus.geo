// Torus of major radius 5 and minor radius 1.5.
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.5 ];
Torus(1) = {0, 0, 0, 5, 1.5};
Include "gmsh_options.geo";
