#pragma once
/// @file random_surfaces.hpp
/// Random closed quad meshes of a sphere, with positions, for property tests and benchmarks: the surface of an
/// n x n x n cube projected onto a sphere, then random edge flips (a hexagon of two quads re-split along one of
/// its other diagonals; the count stays) and diagonal collapses (a quad removed by merging two opposite nodes;
/// the count drops by one). Every accepted step keeps the mesh a closed, oriented simple quad sphere: every node
/// in at least three quads, no two quads sharing two edges, Euler characteristic 2. Positions: Laplacian
/// smoothing on the sphere until every quad's two triangles face outward.
#include <cstdint>
#include <string>

#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::fill {

struct RandomSurfaceOptions {
  int cube_intervals = 2;  ///< n: the start has 6 n^2 quads
  int flips = 10;          ///< random edge flips attempted
  int collapses = 0;       ///< diagonal collapses attempted
  bool keep_even = true;   ///< collapses in pairs (an odd result only with keep_even = false)
  std::uint32_t seed = 1;
  double radius = 1.0;
  int smooth_iterations = 200;
};

/// The surface of the cube origin + [0, n edge]^3 as n x n quads per face, counter-clockwise seen from outside (with
/// `inward`, from inside: the wall of a cavity).
QuadMesh cube_surface(int n, double edge = 1.0, Vec3 origin = {0, 0, 0}, bool inward = false);

/// A random quad sphere; throws MeshError if no valid embedding was reached (rare: try another seed).
QuadMesh random_sphere_quads(const RandomSurfaceOptions& opts);

/// Why `m` is not a closed, oriented, simple quad sphere (empty when it is).
std::string check_quad_sphere(const QuadMesh& m);

}  // namespace hexloom::fill
