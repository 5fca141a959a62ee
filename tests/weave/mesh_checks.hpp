#pragma once
// Test helper: the "no two faces sharing more than one edge", which check_valid(HexMesh) does not test.
#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::weave_test {

/// Number of pairs of distinct mesh faces that share two or more edges.
inline std::size_t faces_sharing_two_edges(const HexMesh& m) {
  std::map<std::array<std::uint32_t, 4>, std::uint32_t> face_id;
  std::vector<std::array<std::uint32_t, 4>> faces;
  for (HexId h : id_range<HexId>(m.num_hexes()))
    for (int f = 0; f < 6; ++f) {
      Quad q = m.face_nodes(h, f);
      std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v}, s = k;
      std::sort(s.begin(), s.end());
      if (face_id.try_emplace(s, static_cast<std::uint32_t>(faces.size())).second) faces.push_back(k);
    }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_faces;
  for (std::uint32_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 4; ++k) {
      std::uint32_t a = faces[f][k], b = faces[f][(k + 1) % 4];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> shared;
  std::size_t bad = 0;
  for (auto& [e, fs] : edge_faces)
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (++shared[{std::min(fs[i], fs[j]), std::max(fs[i], fs[j])}] == 2) ++bad;
  return bad;
}

/// Number of hex pairs that share nodes which are not one node, a common edge or a common face of both (no
/// placement makes both such hexes valid). Written independently of the weave's own check.
inline std::size_t improper_hex_pairs(const HexMesh& m) {
  std::map<std::uint32_t, std::vector<std::uint32_t>> at;  // node -> hexes
  for (HexId h : id_range<HexId>(m.num_hexes()))
    for (NodeId v : m.hex(h)) at[v.v].push_back(h.v);
  auto is_edge = [&](HexId h, const std::set<std::uint32_t>& s) {
    for (const auto& e : hexdesc::edge_nodes)
      if (s == std::set<std::uint32_t>{m.hex(h)[e[0]].v, m.hex(h)[e[1]].v}) return true;
    return false;
  };
  auto is_face = [&](HexId h, const std::set<std::uint32_t>& s) {
    for (int f = 0; f < 6; ++f) {
      Quad q = m.face_nodes(h, f);
      if (s == std::set<std::uint32_t>{q[0].v, q[1].v, q[2].v, q[3].v}) return true;
    }
    return false;
  };
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  std::size_t bad = 0;
  for (auto& [v, hs] : at)
    for (std::uint32_t a : hs)
      for (std::uint32_t b : hs) {
        if (a >= b || !seen.insert({a, b}).second) continue;
        std::set<std::uint32_t> na, common;
        for (NodeId x : m.hex(HexId(a))) na.insert(x.v);
        for (NodeId x : m.hex(HexId(b)))
          if (na.count(x.v)) common.insert(x.v);
        const bool ok = common.size() == 1 ||
                        (common.size() == 2 && is_edge(HexId(a), common) && is_edge(HexId(b), common)) ||
                        (common.size() == 4 && is_face(HexId(a), common) && is_face(HexId(b), common));
        if (!ok) ++bad;
      }
  return bad;
}

}  // namespace hexloom::weave_test
