#pragma once
// Internal: the link of one node of a hex gluing (Rule::manifold_links, search.hpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch::detail {

/// What the link of a node has to be.
enum class LinkState {
  final_interior,  ///< every hex at the node is there and the node is inside: a sphere
  final_boundary,  ///< every hex at the node is there and the node is on the boundary: a disc
  open_disc,       ///< more hexes may come, but the hexes so far bound one fan at the node: a disc
  open_partial,    ///< more hexes may come and the link may still be in pieces (a node of the search's input that
                   ///< is still on the surface): only what can never be repaired is refused
};

/// Why the link of node p in the hexes `at_p` (each containing p once; first = an index to name it by) is not what
/// `state` asks, or that it has a digon (two faces at p through the same two edges at p); empty when fine.
std::string check_link(std::uint32_t p, const std::vector<std::pair<std::size_t, SHex>>& at_p, LinkState state);

}  // namespace hexloom::hexsearch::detail
