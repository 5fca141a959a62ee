#pragma once
/// @file structured.hpp
/// Internal: structured schemes. Mapping by transfinite interpolation (Gordon & Hall 1973) and
/// submapping by integer-coordinate decomposition of a rectilinear loop (Whiteley, Carbonera et al.).
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "detail/boundary.hpp"

namespace hexloom::surfmesh::detail {

/// Map a single loop with 4 corners at node positions `corner` (increasing along the loop).
/// Opposite sides must have equal node counts. New interior nodes are added to `mesh`, owned by the surface.
/// @throw MeshError naming the surface when the sides do not match.
std::vector<Quad> map_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop,
                           const std::array<std::size_t, 4>& corner);

/// Submap a single rectilinear loop: `edge_dir[i]` is the direction (0 +i, 1 +j, 2 -i, 3 -j) of the
/// boundary edge from node i to node i+1.
/// Interior nodes are placed by Laplace smoothing from the boundary in the 2-D domain.
/// @throw MeshError when the loop does not close in integer space.
std::vector<Quad> submap_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop,
                              const std::vector<int>& edge_dir);

/// Rows 0..R of closed rings in the 2-D domain, row r + 1 outside row r: the first quad (row r to r + 1, column
/// k to k + 1 cyclic) with a corner that is not strictly convex and counter-clockwise, as (r, k); none if all are.
inline std::optional<std::pair<int, std::size_t>> first_folded_ring_quad(const std::vector<std::vector<Vec2>>& uv) {
  for (std::size_t r = 0; r + 1 < uv.size(); ++r)
    for (std::size_t k = 0; k < uv[r].size(); ++k) {
      const std::size_t k1 = (k + 1) % uv[r].size();
      const std::array<Vec2, 4> q{uv[r][k], uv[r + 1][k], uv[r + 1][k1], uv[r][k1]};
      for (int c = 0; c < 4; ++c)
        if (cross(q[(c + 1) % 4] - q[c], q[(c + 3) % 4] - q[c]) <= 0) return std::pair{static_cast<int>(r), k};
    }
  return std::nullopt;
}

/// The quads between consecutive closed rings of nodes (row r to r + 1, column k to k + 1 cyclic), appended to
/// `out` in the orientation first_folded_ring_quad() checks.
inline void append_ring_quads(const std::vector<std::vector<NodeId>>& ring, std::vector<Quad>& out) {
  for (std::size_t r = 0; r + 1 < ring.size(); ++r)
    for (std::size_t k = 0; k < ring[r].size(); ++k) {
      const std::size_t k1 = (k + 1) % ring[r].size();
      out.push_back({ring[r][k], ring[r + 1][k], ring[r + 1][k1], ring[r][k1]});
    }
}

/// Layout of an O-grid made by circle_loop().
struct CircleLayout {
  int a = 0, b = 0;  ///< centre patch a x b quads, 2 (a + b) = N, a - b in {0, 1}
  int rings = 0;     ///< rings of N quads from the patch boundary to the loop
  double scale = 0;  ///< patch corners at this fraction of the way from the centroid to the loop
};

/// CUBIT's circle scheme on a single loop of N nodes (N even, >= 4): an O-grid of a mapped centre
/// patch a x b (TFI, detail::map_loop) and `rings` rings of N quads out to the loop. The patch is a
/// rounded square about the loop's centroid; the rings are spaced geometrically (radius fractions
/// scale^(1 - k / rings)) so that their quads stay about square from the patch out to the loop, and
/// their count follows the radial distance over the target `size` (at least 1).
/// New nodes lie on the surface (dom.to3d). @param[out] layout if given.
/// @throw MeshError naming the surface for an odd or too small N, or if the O-grid folds in the
/// domain (a loop far from star-shaped about its centroid).
std::vector<Quad> circle_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop, double size,
                              CircleLayout* layout = nullptr);

/// Layout of a polar mesh made by hole_loops().
struct HoleLayout {
  int spokes = 0;      ///< N: intervals of each loop, quads per ring
  int rings = 0;       ///< rings of N quads from the hole to the outer loop
  int offset = 0;      ///< inner node paired with the outer loop's start (counter-clockwise indices)
  double grading = 1;  ///< outer over inner perimeter (the rings' geometric grading)
};

/// CUBIT's hole scheme on a face bounded by two loops of N nodes each (N >= 3): N straight spokes (in the
/// domain) from the outer loop's first vertex on, paired with the hole's nodes at the offset of least
/// twist, cut by `rings` - 1 geometrically graded rings. Either loop may come first and run either way.
/// New nodes lie on the surface (dom.to3d). @param[out] layout if given.
/// @throw MeshError naming the surface for unequal or too small counts, or if spokes cross.
std::vector<Quad> hole_loops(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop_a,
                             const BoundaryLoop& loop_b, int rings, HoleLayout* layout = nullptr);

/// Mesh a face covering a whole sphere as a cubed sphere (equiangular gnomonic projection of a cube
/// with n x n quads per face; C. Ronchi et al., J. Comput. Phys. 124, 1996). 6 n^2 quads.
std::vector<Quad> cubed_sphere(const SurfaceDomain& dom, ModelMesh& mesh, int n);
/// The same with na[a] intervals along axis a of the cube (faces of na[b] x na[c] quads); on a closed_ovoid() domain
/// the nodes are on the ellipsoid of the face's box, projected onto the face.
std::vector<Quad> cubed_sphere(const SurfaceDomain& dom, ModelMesh& mesh, std::array<int, 3> na);

}  // namespace hexloom::surfmesh::detail
