// Square plate 20 x 20 with 3 holes of radius 2 (hexloom: surface 1 of brick 20x20x2 minus 3 cylinders).
SetFactory("OpenCASCADE");
DefineConstant[ size = 0.5 ];
Rectangle(1) = {-10, -10, 0, 20, 20};
Disk(2) = {-5, -5, 0, 2};
Disk(3) = {5, -4, 0, 2};
Disk(4) = {0, 5, 0, 2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2, 3, 4}; Delete; }
Include "gmsh_options.geo";
