#pragma once
/// @file numbering.hpp
/// Local numbering of hexes and quads, defined once. Every layer (weave, primal, quality, Exodus)
/// derives its element orders from these tables. See docs/numbering.md for the figure.
///
///        7-----------6          node i at (x,y,z) =
///       /|          /|          0 (0,0,0)  1 (1,0,0)  2 (1,1,0)  3 (0,1,0)
///      4-----------5 |          4 (0,0,1)  5 (1,0,1)  6 (1,1,1)  7 (0,1,1)
///      | |         | |
///      | 3---------|-2    z     faces (outward, counter-clockwise seen from outside),
///      |/          |/     | y   index f = Exodus HEX8 side f+1:
///      0-----------1      |/    0 -y {0,1,5,4}  1 +x {1,2,6,5}  2 +y {2,3,7,6}
///                         +--x  3 -x {0,4,7,3}  4 -z {0,3,2,1}  5 +z {4,5,6,7}
///
/// This node order is exactly Exodus/VTK HEX8, so connectivity is written without permutation.
#include <array>
#include <cstdint>

namespace hexloom::hexdesc {

inline constexpr int kNodes = 8;
inline constexpr int kFaces = 6;
inline constexpr int kEdges = 12;

/// Unit-cube parametric position of each local node.
inline constexpr std::array<std::array<int, 3>, 8> node_param{{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

/// Face f's nodes, outward orientation. f is the Exodus side number minus one.
inline constexpr std::array<std::array<int, 4>, 6> face_nodes{{
    {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

/// Opposite face of f (the other face of the same chord through the hex).
inline constexpr std::array<int, 6> opposite_face{2, 3, 0, 1, 5, 4};

/// Parametric axis normal to face f (0 = x, 1 = y, 2 = z).
inline constexpr std::array<int, 6> face_axis{1, 0, 1, 0, 2, 2};

/// Edges as node pairs; edges 4a..4a+3 are parallel to axis a (x: 0-3, y: 4-7, z: 8-11).
inline constexpr std::array<std::array<int, 2>, 12> edge_nodes{{
    {0, 1}, {3, 2}, {4, 5}, {7, 6},   // x
    {0, 3}, {1, 2}, {4, 7}, {5, 6},   // y
    {0, 4}, {1, 5}, {2, 6}, {3, 7}}};  // z

/// For each corner: the three neighbour corners along +-x, +-y, +-z (in that axis order).
inline constexpr std::array<std::array<int, 3>, 8> corner_neighbors{{
    {1, 3, 4}, {0, 2, 5}, {3, 1, 6}, {2, 0, 7}, {5, 7, 0}, {4, 6, 1}, {7, 5, 2}, {6, 4, 3}}};

/// Local node index from parametric bits.
constexpr int node_at(int i, int j, int k) {
  for (int n = 0; n < 8; ++n)
    if (node_param[n][0] == i && node_param[n][1] == j && node_param[n][2] == k) return n;
  return -1;
}

}  // namespace hexloom::hexdesc

namespace hexloom::quaddesc {
/// Quad nodes 0..3 counter-clockwise around the outward normal; edge e joins nodes e and (e+1)%4.
/// Opposite edge of e is (e+2)%4 (the two edges crossed by the same dual chord).
inline constexpr std::array<std::array<int, 2>, 4> edge_nodes{{{0, 1}, {1, 2}, {2, 3}, {3, 0}}};
constexpr int opposite_edge(int e) { return (e + 2) % 4; }
}  // namespace hexloom::quaddesc
