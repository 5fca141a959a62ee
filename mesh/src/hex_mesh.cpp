#include "hexloom/mesh/hex_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/face_key.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom {

namespace {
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

FaceMatching match_faces(const HexMesh& m) {
  const std::size_t nf = m.num_hexes() * 6;
  FaceMatching fm;
  fm.neighbour.assign(nf, HexFace{});
  fm.uses.assign(nf, 1);
  // bucket faces by their smallest node (counting sort), then compare sorted keys inside a bucket
  std::vector<std::array<std::uint32_t, 4>> keys(nf);
  std::vector<std::uint32_t> off(m.num_nodes() + 1, 0);
  for (HexId h : id_range<HexId>(m.num_hexes()))
    for (int f = 0; f < 6; ++f) {
      auto k = face_key(m.face_nodes(h, f));
      keys[h.idx() * 6 + f] = k;
      ++off[k[0] + 1];
    }
  for (std::size_t i = 0; i < m.num_nodes(); ++i) off[i + 1] += off[i];
  std::vector<std::uint32_t> order(nf);
  std::vector<std::uint32_t> fill(off.begin(), off.end() - 1);
  for (std::uint32_t i = 0; i < nf; ++i) order[fill[keys[i][0]]++] = i;
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    for (std::uint32_t a = off[n]; a < off[n + 1]; ++a) {
      std::uint32_t fa = order[a];
      for (std::uint32_t b = a + 1; b < off[n + 1]; ++b) {
        std::uint32_t fb = order[b];
        if (keys[fa] != keys[fb]) continue;
        ++fm.uses[fa];
        ++fm.uses[fb];
        if (!fm.neighbour[fa].hex.valid()) fm.neighbour[fa] = {HexId(fb / 6), static_cast<int>(fb % 6)};
        if (!fm.neighbour[fb].hex.valid()) fm.neighbour[fb] = {HexId(fa / 6), static_cast<int>(fa % 6)};
      }
    }
  }
  return fm;
}

NodeId HexMesh::add_node(const Vec3& p, GeomRef owner) {
  node_owner_.push_back(owner);
  return pos_.push_back(p);
}

void HexMesh::reserve(std::size_t nodes, std::size_t hexes) {
  pos_.raw().reserve(nodes);
  node_owner_.raw().reserve(nodes);
  hexes_.raw().reserve(hexes);
  hex_owner_.raw().reserve(hexes);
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

const FaceMatching& given_or_matched(const HexMesh& m, const FaceMatching* given, std::optional<FaceMatching>& own) {
  if (given && given->uses.size() == 6 * m.num_hexes()) return *given;
  return own.emplace(match_faces(m));
}

std::vector<HexFace> boundary_faces(const FaceMatching& fm) {
  std::vector<HexFace> out;
  for (std::size_t i = 0; i < fm.uses.size(); ++i)
    if (fm.uses[i] == 1) out.push_back({HexId(i / 6), static_cast<int>(i % 6)});
  return out;
}

std::vector<HexFace> HexMesh::boundary_faces() const { return hexloom::boundary_faces(match_faces(*this)); }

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

std::vector<std::string> check_valid(const HexMesh& m, const QuadMesh* boundary, bool require_owners,
                                     const FaceMatching* faces) {
  std::vector<std::string> out;
  auto report = [&](std::string s) {
    if (out.size() < 50) out.push_back(std::move(s));
  };
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    const Hex& n = m.hex(h);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (n[i] == n[j]) report(fmt::format("hex {} repeats node {}", h.v, n[i].v));
  }
  if (require_owners)
    for (HexId h : id_range<HexId>(m.num_hexes()))
      if (m.hex_owner(h).dim != 3) report(fmt::format("hex {} is not owned by a volume", h.v));
  std::optional<FaceMatching> own;
  const FaceMatching& fm = given_or_matched(m, faces, own);
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    int shared_with_same[6] = {};
    for (int f = 0; f < 6; ++f) {
      std::size_t i = h.idx() * 6 + f;
      if (fm.uses[i] > 2) report(fmt::format("face {} of hex {} is shared by {} hexes", f + 1, h.v, fm.uses[i]));
      const HexFace& nb = fm.neighbour[i];
      if (!nb.hex.valid()) continue;
      if (nb.hex == h) {
        report(fmt::format("hex {} uses the same face twice", h.v));
        continue;
      }
      if (same_cycle(m.face_nodes(h, f), m.face_nodes(nb.hex, nb.face)) != -1)
        report(fmt::format("hexes {} and {} use their shared face with the same orientation", h.v, nb.hex.v));
      for (int g = 0; g < f; ++g)
        if (fm.neighbour[h.idx() * 6 + g].hex == nb.hex && ++shared_with_same[g] == 1 && nb.hex.v > h.v)
          report(fmt::format("hexes {} and {} share more than one face", h.v, nb.hex.v));
    }
  }
  if (boundary) {
    std::unordered_map<FaceKey, Quad, FaceKeyHash> bq;
    bq.reserve(boundary->num_quads() * 2);
    for (const Quad& q : boundary->quads()) bq[face_key(q)] = q;
    std::size_t matched = 0;
    for (std::size_t i = 0; i < fm.uses.size(); ++i) {
      if (fm.uses[i] != 1) continue;
      HexId h(i / 6);
      int f = static_cast<int>(i % 6);
      Quad q = m.face_nodes(h, f);
      auto it = bq.find(face_key(q));
      if (it == bq.end()) {
        report(fmt::format("boundary face {} of hex {} is not a quad of the surface mesh", f + 1, h.v));
      } else {
        ++matched;
        if (same_cycle(it->second, q) != 1)
          report(fmt::format("boundary face {} of hex {} is oriented against its surface quad", f + 1, h.v));
      }
    }
    if (require_owners)
      for (QuadId q : id_range<QuadId>(boundary->num_quads()))
        if (boundary->quad_owner(q).dim != 2) report(fmt::format("boundary quad {} is not owned by a surface", q.v));
    if (matched != bq.size())
      report(fmt::format("{} of {} surface quads are not boundary faces of the hex mesh", bq.size() - matched, bq.size()));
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
