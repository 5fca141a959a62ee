#include "hexloom/mesh/quad_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "hexloom/core/error.hpp"

namespace hexloom {

namespace {
std::uint64_t edge_key(NodeId a, NodeId b) {
  if (b < a) std::swap(a, b);
  return (static_cast<std::uint64_t>(a.v) << 32) | b.v;
}
}  // namespace

NodeId QuadMesh::add_node(const Vec3& p, GeomRef owner) {
  adj_valid_ = false;
  node_owner_.push_back(owner);
  return pos_.push_back(p);
}

QuadId QuadMesh::add_quad(const Quad& q, GeomRef owner) {
  for (int i = 0; i < 4; ++i) {
    if (!q[i].valid() || q[i].idx() >= pos_.size())
      throw MeshError(fmt::format("add_quad: node {} does not exist", q[i].v));
    for (int j = 0; j < i; ++j)
      if (q[i] == q[j]) throw MeshError(fmt::format("add_quad: node {} repeated", q[i].v));
  }
  adj_valid_ = false;
  quad_owner_.push_back(owner);
  return quads_.push_back(q);
}

void QuadMesh::build_adjacency() const {
  if (adj_valid_) return;
  edges_.clear();
  quad_edges_.assign(quads_.size(), {});
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(quads_.size() * 2 + 16);
  std::vector<std::uint32_t> count;
  for (QuadId q : id_range<QuadId>(quads_.size())) {
    for (int k = 0; k < 4; ++k) {
      NodeId a = quads_[q][k], b = quads_[q][(k + 1) % 4];
      auto [it, inserted] = index.try_emplace(edge_key(a, b), static_cast<std::uint32_t>(edges_.size()));
      if (inserted) {
        edges_.push_back({std::min(a, b), std::max(a, b)});
        count.push_back(0);
      }
      ++count[it->second];
      quad_edges_[q.idx()][k] = EdgeId(it->second);
    }
  }
  edge_quad_off_.assign(edges_.size() + 1, 0);
  for (std::size_t e = 0; e < edges_.size(); ++e) edge_quad_off_[e + 1] = edge_quad_off_[e] + count[e];
  edge_quad_.assign(edge_quad_off_.back(), QuadId());
  std::vector<std::uint32_t> fill(edge_quad_off_.begin(), edge_quad_off_.end() - 1);
  node_quad_off_.assign(pos_.size() + 1, 0);
  for (const Quad& q : quads_)
    for (NodeId n : q) ++node_quad_off_[n.idx() + 1];
  for (std::size_t i = 0; i < pos_.size(); ++i) node_quad_off_[i + 1] += node_quad_off_[i];
  node_quad_.assign(node_quad_off_.back(), QuadId());
  std::vector<std::uint32_t> nfill(node_quad_off_.begin(), node_quad_off_.end() - 1);
  for (QuadId q : id_range<QuadId>(quads_.size())) {
    for (int k = 0; k < 4; ++k) {
      edge_quad_[fill[quad_edges_[q.idx()][k].idx()]++] = q;
      node_quad_[nfill[quads_[q][k].idx()]++] = q;
    }
  }
  adj_valid_ = true;
}

std::size_t QuadMesh::num_edges() const { build_adjacency(); return edges_.size(); }
const QuadMesh::Edge& QuadMesh::edge(EdgeId e) const { build_adjacency(); return edges_[e.idx()]; }
EdgeId QuadMesh::quad_edge(QuadId q, int k) const { build_adjacency(); return quad_edges_[q.idx()][k]; }
std::span<const QuadId> QuadMesh::edge_quads(EdgeId e) const {
  build_adjacency();
  return {edge_quad_.data() + edge_quad_off_[e.idx()], edge_quad_off_[e.idx() + 1] - edge_quad_off_[e.idx()]};
}
std::span<const QuadId> QuadMesh::node_quads(NodeId n) const {
  build_adjacency();
  return {node_quad_.data() + node_quad_off_[n.idx()], node_quad_off_[n.idx() + 1] - node_quad_off_[n.idx()]};
}
EdgeId QuadMesh::find_edge(NodeId a, NodeId b) const {
  for (QuadId q : node_quads(a))
    for (int k = 0; k < 4; ++k) {
      const Edge& e = edges_[quad_edges_[q.idx()][k].idx()];
      if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) return quad_edges_[q.idx()][k];
    }
  return {};
}
bool QuadMesh::is_closed() const {
  for (std::size_t e = 0; e < num_edges(); ++e)
    if (edge_quads(EdgeId(e)).size() != 2) return false;
  return true;
}
BBox QuadMesh::bbox() const {
  BBox b;
  for (const Vec3& p : pos_) b.add(p);
  return b;
}

std::vector<std::string> check_valid(const QuadMesh& m, bool require_closed) {
  std::vector<std::string> out;
  for (QuadId q : id_range<QuadId>(m.num_quads())) {
    const Quad& n = m.quad(q);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        if (n[i] == n[j]) out.push_back(fmt::format("quad {} repeats node {}", q.v, n[i].v));
  }
  for (std::size_t ei = 0; ei < m.num_edges(); ++ei) {
    EdgeId e(ei);
    auto qs = m.edge_quads(e);
    const auto& ed = m.edge(e);
    if (qs.size() > 2) out.push_back(fmt::format("edge {}-{} is in {} quads", ed.a.v, ed.b.v, qs.size()));
    if (require_closed && qs.size() == 1) out.push_back(fmt::format("edge {}-{} is open", ed.a.v, ed.b.v));
    if (qs.size() == 2) {
      // consistent orientation: the edge is traversed a->b in one quad and b->a in the other
      int dir[2];
      for (int s = 0; s < 2; ++s) {
        const Quad& n = m.quad(qs[s]);
        for (int k = 0; k < 4; ++k)
          if (m.quad_edge(qs[s], k) == e) dir[s] = (n[k] == ed.a) ? 1 : -1;
      }
      if (dir[0] == dir[1])
        out.push_back(fmt::format("quads {} and {} have opposite orientation across edge {}-{}", qs[0].v,
                                  qs[1].v, ed.a.v, ed.b.v));
    }
  }
  return out;
}

}  // namespace hexloom
