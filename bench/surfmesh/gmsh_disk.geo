// Disk of radius 5 (hexloom: top face of cylinder height 2 radius 5).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.4 ];
Disk(1) = {0, 0, 0, 5};
Include "gmsh_options.geo";
