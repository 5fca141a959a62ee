#pragma once
/// @file keys.hpp
/// Internal: keys for hashing mesh entities by their nodes (edges, faces) and a small disjoint-set forest, shared
/// by the STC builder and the constructive closure.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace hexloom::weave::detail {

/// Undirected edge key.
inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  if (b < a) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Face key: its four nodes sorted.
inline std::array<std::uint32_t, 4> sorted4(std::array<std::uint32_t, 4> k) {
  std::sort(k.begin(), k.end());
  return k;
}

/// FNV-1a hash of a face key.
struct Key4Hash {
  std::size_t operator()(const std::array<std::uint32_t, 4>& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};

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

}  // namespace hexloom::weave::detail
