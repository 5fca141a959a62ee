/// @file dice.cpp
#include "hexloom/fill/dice.hpp"

#include <algorithm>
#include <unordered_map>

namespace hexloom::fill {
namespace {

struct KeyHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& k) const noexcept {
    std::uint64_t h = k[0];
    h = h * 0x9E3779B97F4A7C15ULL + k[1];
    h = h * 0x9E3779B97F4A7C15ULL + k[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

HexMesh dice(const TetMesh& t, DicedNodes* where) {
  HexMesh out;
  for (const Vec3& p : t.points) out.add_node(p);
  std::unordered_map<std::array<std::uint32_t, 3>, NodeId, KeyHash> edge_node, face_node;
  edge_node.reserve(t.tets.size() * 2);
  face_node.reserve(t.tets.size() * 3);
  auto edge = [&](std::uint32_t a, std::uint32_t b) {
    std::array<std::uint32_t, 3> k{std::min(a, b), std::max(a, b), 0xffffffffu};
    auto [it, fresh] = edge_node.try_emplace(k, NodeId{});
    if (fresh) it->second = out.add_node(0.5 * (t.points[a] + t.points[b]));
    return it->second;
  };
  auto face = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::array<std::uint32_t, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    auto [it, fresh] = face_node.try_emplace(k, NodeId{});
    if (fresh) it->second = out.add_node((t.points[a] + t.points[b] + t.points[c]) / 3.0);
    return it->second;
  };
  const auto P = [](std::uint32_t i) { return NodeId{i}; };
  for (const auto& tet : t.tets) {
    const NodeId centre = out.add_node(0.25 * (t.points[tet[0]] + t.points[tet[1]] + t.points[tet[2]] + t.points[tet[3]]));
    // Each corner with the other three in an order of the same handedness as (a, b, c, d).
    const std::uint32_t a = tet[0], b = tet[1], c = tet[2], d = tet[3];
    const std::array<std::array<std::uint32_t, 4>, 4> corners{{{a, b, c, d}, {b, c, a, d}, {c, a, b, d}, {d, b, a, c}}};
    for (const auto& [p, q, r, s] : corners)
      out.add_hex({P(p), edge(p, q), face(p, q, r), edge(p, r), edge(p, s), face(p, q, s), centre, face(p, r, s)});
  }
  if (where) {
    where->points = static_cast<std::uint32_t>(t.points.size());
    where->edge_nodes.clear();
    where->face_nodes.clear();
    for (const auto& [k, n] : edge_node) where->edge_nodes.push_back({{k[0], k[1]}, n});
    for (const auto& [k, n] : face_node) where->face_nodes.push_back({k, n});
    std::sort(where->edge_nodes.begin(), where->edge_nodes.end());
    std::sort(where->face_nodes.begin(), where->face_nodes.end());
  }
  return out;
}

}  // namespace hexloom::fill
