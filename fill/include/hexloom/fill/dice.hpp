#pragma once
/// @file dice.hpp
/// Dicing: a tetrahedron with its 6 edge midpoints, 4 face centroids and its centroid is 4 hexes, one per
/// corner; a triangle with its edge midpoints and centroid is 3 quads, one per corner. Neighbouring tets share
/// the nodes of their common edges and faces, so a conforming tet mesh becomes a conforming all-hex mesh whose
/// boundary is every boundary triangle diced.
#include <array>
#include <cstdint>
#include <vector>

#include "hexloom/fill/tets.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::fill {

/// Where each diced node came from.
struct DicedNodes {
  std::uint32_t points = 0;  ///< nodes 0..points-1 are the tet mesh's points
  /// node of the midpoint of the edge (a, b), a < b, and of the centroid of the face (sorted a, b, c)
  std::vector<std::pair<std::array<std::uint32_t, 2>, NodeId>> edge_nodes;
  std::vector<std::pair<std::array<std::uint32_t, 3>, NodeId>> face_nodes;
};

/// The all-hex mesh of `t`: 4 hexes per tet (HEX8 order, positive orientation for a positive tet); nodes
/// 0..n-1 are the tet points, then edge midpoints, face centroids and tet centroids.
HexMesh dice(const TetMesh& t, DicedNodes* where = nullptr);

}  // namespace hexloom::fill
