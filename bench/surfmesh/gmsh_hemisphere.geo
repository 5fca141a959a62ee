// Dome of a hemisphere of radius 3, z >= 0 (only the dome quads are measured).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.3 ];
Sphere(1) = {0, 0, 0, 3, 0, Pi / 2, 2 * Pi};
Include "gmsh_options.geo";
