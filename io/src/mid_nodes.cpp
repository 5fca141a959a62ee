#include "mid_nodes.hpp"

#include <algorithm>

#include "hexloom/mesh/numbering.hpp"

namespace hexloom::io::detail {

MidNodes::MidNodes(const ModelMesh& mesh, const geom::Model& model, ExodusModel& ex)
    : mesh_(mesh), model_(model), ex_(ex), next_global_(static_cast<std::int64_t>(mesh.num_nodes()) + 1) {
  for (const auto& [c, nodes] : mesh.curve_nodes) {
    if (nodes.size() < 2) continue;
    // arc length of each node from the start vertex; the end nodes are the curve's ends (a closed curve's last node
    // is its first: its arc length is the length, not 0)
    std::vector<double> s(nodes.size(), 0.0);
    const double length = model.curve_length(c);
    for (std::size_t i = 1; i + 1 < nodes.size(); ++i) s[i] = model.curve_length_at_point(c, mesh.position(nodes[i]));
    s.back() = length;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      NodeId a = nodes[i], b = nodes[i + 1];
      double sa = s[i], sb = s[i + 1];
      if (b < a) std::swap(sa, sb);
      curve_edge_.emplace(edge_key(a, b), CurveEdge{c, sa, sb});
    }
  }
  for (const auto& [sid, quads] : mesh.surface_quads)
    for (const Quad& q : quads) {
      surface_face_.emplace(face_key(q), sid);
      for (int e = 0; e < 4; ++e) surface_edge_.emplace(edge_key(q[e], q[(e + 1) % 4]), sid);
    }
  for (const auto& [sid, tris] : mesh.surface_tris)
    for (const Tri& t : tris)
      for (int e = 0; e < 3; ++e) surface_edge_.emplace(edge_key(t[e], t[(e + 1) % 3]), sid);
}

// On a line or a plane the chord's midpoint (the Coons centre) is already on the geometry: no projection.
bool MidNodes::straight(int curve) {
  auto [it, fresh] = straight_.try_emplace(curve, false);
  if (fresh) it->second = model_.curve_kind(curve) == geom::CurveKind::Line;
  return it->second;
}

bool MidNodes::planar(int surface) {
  auto [it, fresh] = planar_.try_emplace(surface, false);
  if (fresh) it->second = model_.surface_kind(surface) == geom::SurfaceKind::Plane;
  return it->second;
}

std::uint64_t MidNodes::edge_key(NodeId a, NodeId b) {
  std::uint64_t lo = std::min(a.v, b.v), hi = std::max(a.v, b.v);
  return (hi << 32) | lo;
}

std::array<std::uint32_t, 8> MidNodes::cell_key(const Hex& h) {
  std::array<std::uint32_t, 8> k;
  for (int i = 0; i < 8; ++i) k[i] = h[i].v;
  std::sort(k.begin(), k.end());
  return k;
}

std::int64_t MidNodes::add(const Vec3& p) {
  ex_.coords.push_back(p);
  ex_.node_map.push_back(next_global_++);
  return static_cast<std::int64_t>(ex_.coords.size());
}

std::int64_t MidNodes::edge(NodeId a, NodeId b) {
  const std::uint64_t k = edge_key(a, b);
  if (auto it = edge_node_.find(k); it != edge_node_.end()) return it->second;
  const Vec3 chord_mid = (mesh_.position(a) + mesh_.position(b)) / 2;
  Vec3 p = chord_mid;
  if (auto c = curve_edge_.find(k); c != curve_edge_.end()) {
    if (!straight(c->second.curve)) p = model_.curve_point_at_length(c->second.curve, (c->second.s0 + c->second.s1) / 2);
  } else if (auto s = surface_edge_.find(k); s != surface_edge_.end()) {
    if (!planar(s->second)) p = model_.project_to_surface(s->second, chord_mid).point;
  }
  const std::int64_t n = add(p);
  edge_node_.emplace(k, n);
  return n;
}

std::int64_t MidNodes::face(const Quad& q) {
  const FaceKey k = face_key(q);
  if (auto it = face_node_.find(k); it != face_node_.end()) return it->second;
  Vec3 mids{}, corners{};
  for (int e = 0; e < 4; ++e) {
    mids += pos(edge(q[e], q[(e + 1) % 4]));
    corners += mesh_.position(q[e]);
  }
  Vec3 p = mids / 2 - corners / 4;
  if (auto s = surface_face_.find(k); s != surface_face_.end() && !planar(s->second))
    p = model_.project_to_surface(s->second, p).point;
  const std::int64_t n = add(p);
  face_node_.emplace(k, n);
  return n;
}

std::int64_t MidNodes::cell(const Hex& h) {
  const auto k = cell_key(h);
  if (auto it = cell_node_.find(k); it != cell_node_.end()) return it->second;
  Vec3 faces{}, mids{}, corners{};
  for (const auto& f : hexdesc::face_nodes) faces += pos(face({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}));
  for (const auto& e : hexdesc::edge_nodes) mids += pos(edge(h[e[0]], h[e[1]]));
  for (NodeId n : h) corners += mesh_.position(n);
  const std::int64_t n = add(faces / 2 - mids / 4 + corners / 8);
  cell_node_.emplace(k, n);
  return n;
}

std::optional<std::int64_t> MidNodes::find_edge(NodeId a, NodeId b) const {
  if (auto it = edge_node_.find(edge_key(a, b)); it != edge_node_.end()) return it->second;
  return std::nullopt;
}

std::optional<std::int64_t> MidNodes::find_face(const Quad& q) const {
  if (auto it = face_node_.find(face_key(q)); it != face_node_.end()) return it->second;
  return std::nullopt;
}

std::optional<std::int64_t> MidNodes::find_cell(const Hex& h) const {
  if (auto it = cell_node_.find(cell_key(h)); it != cell_node_.end()) return it->second;
  return std::nullopt;
}

}  // namespace hexloom::io::detail
