// Mesh options shared by the gmsh_*.geo comparison faces (bench/surfmesh/gmsh_compare.sh).
// Parameters (override with gmsh -setnumber): size (target edge length), recomb (Mesh.RecombinationAlgorithm:
// 3 Blossom full-quad, 1 Blossom), subdiv (Mesh.SubdivisionAlgorithm: 1 all-quad subdivision).
DefineConstant[ recomb = 3, subdiv = 0 ];
Mesh.Algorithm = 6;  // Frontal-Delaunay; 8 (Frontal-Delaunay for quads) crashes in Debian's Gmsh 4.8.4
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = recomb;
Mesh.SubdivisionAlgorithm = subdiv;
Mesh.CharacteristicLengthMin = size;
Mesh.CharacteristicLengthMax = size;
Mesh.CharacteristicLengthFromCurvature = 0;
Mesh.CharacteristicLengthExtendFromBoundary = 1;
