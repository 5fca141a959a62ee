#pragma once
/// @file face_key.hpp
/// A quad face keyed by its node set (independent of orientation and start node), and its hash, for maps of
/// faces shared by hexes or matched against a boundary.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom {

using FaceKey = std::array<std::uint32_t, 4>;

/// The four node ids sorted.
inline FaceKey face_key(FaceKey k) {
  std::sort(k.begin(), k.end());
  return k;
}

/// The key of a mesh quad.
inline FaceKey face_key(const Quad& q) { return face_key(FaceKey{q[0].v, q[1].v, q[2].v, q[3].v}); }

/// FNV-1a hash of a face key.
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};

}  // namespace hexloom
