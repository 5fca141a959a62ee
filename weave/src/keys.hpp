#pragma once
/// @file keys.hpp
/// Internal: edge keys (face keys: mesh/face_key.hpp), hex contacts and a small disjoint-set forest, shared
/// by the STC builder, the weaver and the constructive closure.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "hexloom/mesh/face_key.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::weave::detail {

/// Undirected edge key.
inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  if (b < a) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Disjoint sets with path halving; unite keeps the smaller id as the root.
struct Dsu {
  std::vector<std::uint32_t> p;
  explicit Dsu(std::size_t n) : p(n) {
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

/// Whether two hexes (HEX8 node order) meet as cells of an embedded mesh can: in one node, in an edge of both or
/// in a face of both (or not at all). Any other contact (three shared nodes, two that are not an edge, a face
/// plus a node) leaves one of the two inverted whatever the node positions.
inline bool hexes_meet_properly(const std::array<std::uint32_t, 8>& a, const std::array<std::uint32_t, 8>& b) {
  unsigned ma = 0, mb = 0;
  int shared = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      if (a[i] == b[j]) {
        ma |= 1u << i;
        mb |= 1u << j;
        ++shared;
      }
  auto is_edge = [](unsigned m) {
    for (const auto& e : hexdesc::edge_nodes)
      if (m == ((1u << e[0]) | (1u << e[1]))) return true;
    return false;
  };
  auto is_face = [](unsigned m) {
    for (const auto& fn : hexdesc::face_nodes)
      if (m == ((1u << fn[0]) | (1u << fn[1]) | (1u << fn[2]) | (1u << fn[3]))) return true;
    return false;
  };
  return shared <= 1 || (shared == 2 && is_edge(ma) && is_edge(mb)) || (shared == 4 && is_face(ma) && is_face(mb));
}

/// For `items` sorted by key, the pair_key of every two ids that share a key (each pair once per shared key).
template <class Key>
void pairs_sharing_a_key(const std::vector<std::pair<Key, std::uint32_t>>& items, std::vector<std::uint64_t>& out) {
  for (std::size_t i = 0; i < items.size();) {
    std::size_t j = i;
    while (j < items.size() && items[j].first == items[i].first) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b) out.push_back(pair_key(items[a].second, items[b].second));
    i = j;
  }
}

}  // namespace hexloom::weave::detail
