#include "hexloom/mesh/hex_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom {

namespace {
/// Face key independent of orientation and start node.
std::array<std::uint32_t, 4> sorted_key(const Quad& q) {
  std::array<std::uint32_t, 4> k{q[0].v, q[1].v, q[2].v, q[3].v};
  std::sort(k.begin(), k.end());
  return k;
}
struct KeyHash {
  std::size_t operator()(const std::array<std::uint32_t, 4>& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};
/// +1 if b is the same cycle as a, -1 if reversed, 0 if not the same node set.
int same_cycle(const Quad& a, const Quad& b) {
  for (int s = 0; s < 4; ++s) {
    if (b[s] != a[0]) continue;
    if (b[(s + 1) % 4] == a[1] && b[(s + 2) % 4] == a[2] && b[(s + 3) % 4] == a[3]) return 1;
    if (b[(s + 3) % 4] == a[1] && b[(s + 2) % 4] == a[2] && b[(s + 1) % 4] == a[3]) return -1;
  }
  return 0;
}
}  // namespace

NodeId HexMesh::add_node(const Vec3& p, GeomRef owner) {
  node_owner_.push_back(owner);
  return pos_.push_back(p);
}

HexId HexMesh::add_hex(const Hex& h, GeomRef owner) {
  for (int i = 0; i < 8; ++i) {
    if (!h[i].valid() || h[i].idx() >= pos_.size())
      throw MeshError(fmt::format("add_hex: node {} does not exist", h[i].v));
    for (int j = 0; j < i; ++j)
      if (h[i] == h[j]) throw MeshError(fmt::format("add_hex: node {} repeated", h[i].v));
  }
  hex_owner_.push_back(owner);
  return hexes_.push_back(h);
}

Quad HexMesh::face_nodes(HexId h, int f) const {
  const Hex& n = hexes_[h];
  const auto& fn = hexdesc::face_nodes[f];
  return {n[fn[0]], n[fn[1]], n[fn[2]], n[fn[3]]};
}

std::vector<HexFace> HexMesh::boundary_faces() const {
  std::unordered_map<std::array<std::uint32_t, 4>, std::pair<HexFace, int>, KeyHash> faces;
  faces.reserve(hexes_.size() * 4);
  for (HexId h : id_range<HexId>(hexes_.size()))
    for (int f = 0; f < 6; ++f) {
      auto [it, ins] = faces.try_emplace(sorted_key(face_nodes(h, f)), std::pair<HexFace, int>{{h, f}, 0});
      ++it->second.second;
    }
  std::vector<HexFace> out;
  for (auto& [k, v] : faces)
    if (v.second == 1) out.push_back(v.first);
  std::sort(out.begin(), out.end(), [](const HexFace& a, const HexFace& b) {
    return a.hex != b.hex ? a.hex < b.hex : a.face < b.face;
  });
  return out;
}

void HexMesh::node_hexes(std::vector<std::uint32_t>& off, std::vector<HexId>& out) const {
  off.assign(pos_.size() + 1, 0);
  for (const Hex& h : hexes_)
    for (NodeId n : h) ++off[n.idx() + 1];
  for (std::size_t i = 0; i < pos_.size(); ++i) off[i + 1] += off[i];
  out.assign(off.back(), HexId());
  std::vector<std::uint32_t> fill(off.begin(), off.end() - 1);
  for (HexId h : id_range<HexId>(hexes_.size()))
    for (NodeId n : hexes_[h]) out[fill[n.idx()]++] = h;
}

BBox HexMesh::bbox() const {
  BBox b;
  for (const Vec3& p : pos_) b.add(p);
  return b;
}

std::vector<std::string> check_valid(const HexMesh& m, const QuadMesh* boundary) {
  std::vector<std::string> out;
  auto report = [&](std::string s) {
    if (out.size() < 50) out.push_back(std::move(s));
  };
  struct Use { HexFace hf; Quad q; };
  std::unordered_map<std::array<std::uint32_t, 4>, std::vector<Use>, KeyHash> faces;
  faces.reserve(m.num_hexes() * 4);
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    const Hex& n = m.hex(h);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (n[i] == n[j]) report(fmt::format("hex {} repeats node {}", h.v, n[i].v));
    for (int f = 0; f < 6; ++f) faces[sorted_key(m.face_nodes(h, f))].push_back({{h, f}, m.face_nodes(h, f)});
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> shared;
  for (auto& [k, uses] : faces) {
    if (uses.size() > 2) report(fmt::format("face of hex {} is shared by {} hexes", uses[0].hf.hex.v, uses.size()));
    if (uses.size() == 2) {
      if (same_cycle(uses[0].q, uses[1].q) != -1)
        report(fmt::format("hexes {} and {} use their shared face with the same orientation", uses[0].hf.hex.v,
                           uses[1].hf.hex.v));
      auto a = uses[0].hf.hex.v, b = uses[1].hf.hex.v;
      if (a == b) report(fmt::format("hex {} uses the same face twice", a));
      if (++shared[{std::min(a, b), std::max(a, b)}] == 2)
        report(fmt::format("hexes {} and {} share more than one face", a, b));
    }
  }
  if (boundary) {
    std::unordered_map<std::array<std::uint32_t, 4>, Quad, KeyHash> bq;
    for (const Quad& q : boundary->quads()) bq[sorted_key(q)] = q;
    std::size_t nbound = 0;
    for (auto& [k, uses] : faces) {
      if (uses.size() != 1) continue;
      ++nbound;
      auto it = bq.find(k);
      if (it == bq.end())
        report(fmt::format("boundary face {} of hex {} is not a quad of the surface mesh", uses[0].hf.face + 1,
                           uses[0].hf.hex.v));
      else if (same_cycle(it->second, uses[0].q) != 1)
        report(fmt::format("boundary face {} of hex {} is oriented against its surface quad", uses[0].hf.face + 1,
                           uses[0].hf.hex.v));
    }
    for (auto& [k, q] : bq) {
      auto it = faces.find(k);
      if (it == faces.end() || it->second.size() != 1)
        report(fmt::format("surface quad {}-{}-{}-{} is not a boundary face of the hex mesh", q[0].v, q[1].v,
                           q[2].v, q[3].v));
    }
    (void)nbound;
  }
  return out;
}

QuadMesh boundary_quads(const HexMesh& m) {
  QuadMesh q;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) q.add_node(m.position(n), m.node_owner(n));
  for (const HexFace& f : m.boundary_faces()) q.add_quad(m.face_nodes(f.hex, f.face));
  return q;
}

}  // namespace hexloom
