// Whole sphere of radius 3 (two poles, a periodic seam).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.3 ];
Sphere(1) = {0, 0, 0, 3};
Include "gmsh_options.geo";
