#pragma once
// Internal: the rule from geometry (SearchOptions::positions): corner Jacobians of a hex, the winding number of a
// closed quad surface, and the placement of the new nodes of a glued hex.
#include <array>
#include <cstdint>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch::detail {

using P3 = std::array<double, 3>;

/// The smallest of the 8 corner scaled Jacobians of a hex (Exodus HEX8 order); 1 for a cube, <= 0 when inverted.
double min_corner_sj(const std::array<P3, 8>& x);

/// The winding number of the closed surface `quads` (node positions `pos`, by id) around point p: 1 inside a
/// surface with outward quads, 0 outside. Each quad is taken as four triangles about its centroid.
double winding_number(const std::vector<SQuad>& quads, const std::vector<P3>& pos, const P3& p);


/// The distance from p to the surface, negative outside (winding number below 1/2).
double signed_distance(const std::vector<SQuad>& quads, const std::vector<P3>& pos, const P3& p);

/// Places the nodes hex[k] >= first_fresh (pos is sized to hold them) so that the hex's smallest corner scaled
/// Jacobian is as large as the deterministic local search finds, with each new node and the hex's centre inside
/// the region bounded by `front` (the surface before the move). Returns that Jacobian (or -2 when a new node cannot
/// be put inside); pos gets the positions.
double place_new_nodes(const SHex& hex, std::uint32_t first_fresh, const std::vector<SQuad>& front,
                       std::vector<P3>& pos);

}  // namespace hexloom::hexsearch::detail
