#pragma once
/// @file sample_surfaces.hpp
/// Closed quad meshes built in code, for tests, benchmarks and demos of the weave: voxel blocks (bricks, L and
/// T blocks), a cube with irregular surface nodes, a cylinder with mapped side and O-grid caps.
#include <array>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::weave {

/// Boundary quads of a set of unit cells of an nx*ny*nz grid (cell (i,j,k) at index i + nx*(j + ny*k)), outward,
/// scaled by `h`. Quad owners: one surface id per (axis, side, plane); node ids in order of first use.
QuadMesh voxel_surface(int nx, int ny, int nz, const std::vector<bool>& cells, double h = 1.0);
/// Mapped a*b*c brick surface.
QuadMesh brick_surface(int a, int b, int c, double h = 1.0);
/// L block: an (2n x 2n x m) brick without its (n x n x m) corner (x >= n, y >= n).
QuadMesh l_block_surface(int n, int m);
/// T block: a bar (3n x n x m) with a stem (n x 2n x m) under its middle third.
QuadMesh t_block_surface(int n, int m);
/// Cube n*n*n (n even, >= 4) where on each face the two quads at one central edge are re-split along the other
/// diagonal of their hexagon (a quad flip): two valence-3 and two valence-5 nodes per face.
QuadMesh irregular_cube_surface(int n);
/// Cube n*n*n whose six faces each carry a pillowed k*k patch at their centre (a ring of 4k quads around the
/// patch, the surface trace of a sheet wrapped around a block of hexes under it): the patch corners give four
/// valence-5 nodes outside and four valence-3 nodes inside on every face. Needs 1 <= k <= n - 2, n - k even.
QuadMesh pillowed_patch_cube_surface(int n, int k);
/// Cylinder: side mapped (4k around, m layers), caps O-grid (k*k centre square plus one ring), so the caps
/// have four valence-3 nodes each.
QuadMesh cylinder_surface(int k, int m, double radius = 1.0, double height = 1.0);
/// Prism over a regular k-gon, m layers: each cap is the k-gon split into k quads around a centre node of
/// valence k (corner, edge midpoint, centre, previous midpoint); each side has 2 x m quads. The surface of the
/// k*m-hex mesh with an interior edge of valence k along the axis (k = 3: valence-3 surface nodes, k = 5:
/// valence-5).
QuadMesh prism_surface(int k, int m);
/// The two quads at the surface edge from the node at `a` to the node at `b` (a hexagon) re-split into three
/// quads around a new valence-3 node joined to every second hexagon node, starting with `a`: one quad more,
/// which flips the parity of the quad count (an odd count bounds no hex mesh, Mitchell 1996; a weave with knife
/// formation closes it with an odd number of knives). `b` must have valence 4 or more (it loses one edge).
/// Throws MeshError when no node lies at `a` or `b` or the edge is not in two quads.
QuadMesh resplit_quad_pair(const QuadMesh& m, const Vec3& a, const Vec3& b);
/// Rotate every node about `axis` (through the origin) by `degrees`, then translate by `shift`.
QuadMesh rotated(const QuadMesh& m, const std::array<double, 3>& axis, double degrees,
                 const std::array<double, 3>& shift = {0, 0, 0});

}  // namespace hexloom::weave
