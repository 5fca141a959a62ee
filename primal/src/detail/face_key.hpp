#pragma once
// Orientation-free face keys and the face -> hex-face uses map (internal).
#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::primal::detail {

using FaceKey = std::array<std::uint32_t, 4>;
inline FaceKey face_key(const Quad& q) {
  FaceKey k{q[0].v, q[1].v, q[2].v, q[3].v};
  std::sort(k.begin(), k.end());
  return k;
}
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};
using FaceUses = std::unordered_map<FaceKey, std::vector<HexFace>, FaceKeyHash>;

/// Every face of every hex, grouped by node set.
inline FaceUses face_uses(const HexMesh& m) {
  FaceUses f;
  f.reserve(m.num_hexes() * 4);
  for (HexId h : id_range<HexId>(m.num_hexes()))
    for (int i = 0; i < 6; ++i) f[face_key(m.face_nodes(h, i))].push_back({h, i});
  return f;
}

/// Every hex face with its key, sorted by key: uses of one face are consecutive (O(n log n), no per-face allocation).
struct FaceRec {
  FaceKey key;
  HexFace hf;
};
inline std::vector<FaceRec> sorted_faces(const HexMesh& m) {
  std::vector<FaceRec> f;
  f.reserve(m.num_hexes() * 6);
  for (HexId h : id_range<HexId>(m.num_hexes()))
    for (int i = 0; i < 6; ++i) f.push_back({face_key(m.face_nodes(h, i)), {h, i}});
  std::sort(f.begin(), f.end(), [](const FaceRec& a, const FaceRec& b) {
    return a.key != b.key ? a.key < b.key : a.hf.hex < b.hf.hex;
  });
  return f;
}
/// Calls fn(first, last) for each run of equal keys in a sorted face list.
template <class Fn>
void for_each_face(const std::vector<FaceRec>& f, Fn&& fn) {
  for (std::size_t i = 0; i < f.size();) {
    std::size_t j = i + 1;
    while (j < f.size() && f[j].key == f[i].key) ++j;
    fn(i, j);
    i = j;
  }
}

}  // namespace hexloom::primal::detail
