#pragma once
// Internal: directed-edge lookup and the full surface check shared by the search and the generator.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

namespace hexloom::hexsearch::detail {

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

/// Directed edges of a quad list: find(a, b) = 4 * quad + side of the side a -> b, or -1.
struct Adjacency {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  void build(const std::vector<SQuad>& q);
  [[nodiscard]] std::int64_t find(std::uint32_t a, std::uint32_t b) const;
};

/// The sorted distinct nodes of `q` and the number of quads at each.
void nodes_and_valences(const std::vector<SQuad>& q, std::vector<std::uint32_t>& nodes, std::vector<std::uint32_t>& valence);

/// Empty when `q` is a closed, oriented, simple quad sphere; then the sorted node ids and their valences.
std::string check_surface(const std::vector<SQuad>& q, std::vector<std::uint32_t>* valence,
                          std::vector<std::uint32_t>* nodes);

/// canonical_code, and the labelling it chose: node_of_label[l] is the node labelled l, direction is +1 when the
/// code was read counter-clockwise (the surface as given), -1 when read from its mirror image.
std::string canonical(const std::vector<SQuad>& q, bool mirror, std::vector<std::uint32_t>* node_of_label,
                      int* direction);

}  // namespace hexloom::hexsearch::detail
