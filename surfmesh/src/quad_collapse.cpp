/// The diagonal collapse of one quad of a meshed face (detail/quad_collapse.hpp): the quad (a, b, c, d) goes,
/// a and c become one node at their midpoint, so the face has one quad fewer and the same boundary.
#include "detail/quad_collapse.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "detail/surface_domain.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace hexloom::surfmesh::detail {
namespace {

using NodeQuads = std::unordered_map<std::uint32_t, std::vector<std::size_t>>;
using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge undirected(NodeId a, NodeId b) { return a.v < b.v ? Edge{a.v, b.v} : Edge{b.v, a.v}; }

/// The face's quads and, for each node, the quads it is in.
struct Face {
  const std::vector<Quad>& quads;
  NodeQuads nq;
  GeomRef self;
  const ModelMesh& mesh;
  Face(const ModelMesh& m, int surface)
      : quads(m.surface_quads.at(surface)), self(GeomRef::surface(surface)), mesh(m) {
    for (std::size_t q = 0; q < quads.size(); ++q)
      for (NodeId n : quads[q]) nq[n.v].push_back(q);
  }
  [[nodiscard]] bool interior(NodeId n) const { return mesh.node_owner(n) == self; }
  [[nodiscard]] std::size_t valence(NodeId n) const { return nq.at(n.v).size(); }
};

/// The corners of quad q from corner i: (a, b, c, d), a and c the diagonal that merges.
std::array<NodeId, 4> corners(const Quad& Q, int i) { return {Q[i], Q[i + 1], Q[i + 2], Q[(i + 3) % 4]}; }

/// The topological checks of collapsing quad q along diagonal i (see best_quad_collapse). On success
/// `merged` gets the quads (indices) that contain the merged node afterwards, with c renamed a.
bool topology_ok(const Face& f, std::size_t q, int i, std::vector<std::size_t>& merged) {
  const auto [a, b, c, d] = corners(f.quads[q], i);
  if (!f.interior(a) || !f.interior(c)) return false;  // the boundary (curve meshes) stays as it is
  if (f.valence(a) + f.valence(c) - 2 < 3) return false;
  for (NodeId x : {b, d})  // b and d lose quad q
    if (f.valence(x) - 1 < (f.interior(x) ? 3u : 2u)) return false;
  std::vector<std::size_t> touched;
  for (NodeId n : {a, b, c, d}) {
    const auto& l = f.nq.at(n.v);
    touched.insert(touched.end(), l.begin(), l.end());
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::erase(touched, q);
  // the touched quads after the merge: every quad with a node among a (= c), b, d
  std::vector<Quad> after;
  merged.clear();
  for (std::size_t t : touched) {
    Quad R = f.quads[t];
    bool has_a = false;
    for (NodeId& n : R) {
      if (n == c) n = a;
      has_a = has_a || n == a;
    }
    for (int x = 0; x < 4; ++x)
      for (int y = 0; y < x; ++y)
        if (R[x] == R[y]) return false;  // a and c were in another quad too
    after.push_back(R);
    if (has_a) merged.push_back(t);
  }
  // the edges at a, b, d: each in at most two quads and at most once in each direction
  std::set<Edge> directed;
  std::map<Edge, int> uses;
  auto at_abd = [&](NodeId n) { return n == a || n == b || n == d; };
  for (const Quad& R : after)
    for (int k = 0; k < 4; ++k) {
      const NodeId u = R[k], w = R[(k + 1) % 4];
      if (!at_abd(u) && !at_abd(w)) continue;
      if (!directed.insert({u.v, w.v}).second || ++uses[undirected(u, w)] > 2) return false;
    }
  // no two quads share two edges (a doublet, or two quads glued along a fold)
  for (std::size_t x = 0; x < after.size(); ++x)
    for (std::size_t y = 0; y < x; ++y) {
      int shared = 0;
      for (int k = 0; k < 4; ++k) {
        const Edge e = undirected(after[x][k], after[x][(k + 1) % 4]);
        for (int j = 0; j < 4; ++j)
          if (undirected(after[y][j], after[y][(j + 1) % 4]) == e) ++shared;
      }
      if (shared >= 2) return false;
    }
  return true;
}

/// The lowest scaled Jacobian of the quads `merged` with corners c renamed a and a at `x`; the normal of each
/// quad is `normal(centroid)`.
template <class Normal>
double merged_quality(const Face& f, NodeId a, NodeId c, const Vec3& x, const std::vector<std::size_t>& merged,
                      Normal&& normal) {
  double worst = 1;
  for (std::size_t t : merged) {
    std::array<Vec3, 4> p;
    Vec3 centre;
    for (int k = 0; k < 4; ++k) {
      const NodeId n = f.quads[t][k];
      p[k] = (n == a || n == c) ? x : f.mesh.position(n);
      centre += p[k] * 0.25;
    }
    worst = std::min(worst, quad_scaled_jacobian_about(p, normal(centre)));
  }
  return worst;
}

}  // namespace

std::optional<QuadCollapse> best_quad_collapse(const geom::Model& model, const ModelMesh& mesh, int surface) {
  if (!mesh.surface_quads.count(surface)) return std::nullopt;
  const Face f(mesh, surface);
  // rank by the quality at the unprojected midpoint about the collapsed quad's own normal (no geometry queries),
  // then measure the best few on the surface
  struct Candidate {
    std::size_t q;
    int i;
    double rough;
  };
  std::vector<Candidate> cands;
  std::vector<std::size_t> merged;
  for (std::size_t q = 0; q < f.quads.size(); ++q)
    for (int i = 0; i < 2; ++i) {
      if (!topology_ok(f, q, i, merged)) continue;
      const auto [a, b, c, d] = corners(f.quads[q], i);
      const Vec3 pa = mesh.position(a), pb = mesh.position(b), pc = mesh.position(c), pd = mesh.position(d);
      const Vec3 n = normalized(cross(pc - pa, pd - pb));
      const double rough = merged_quality(f, a, c, (pa + pc) * 0.5, merged, [&](const Vec3&) { return n; });
      if (rough > 0) cands.push_back({q, i, rough});
    }
  std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    return x.rough != y.rough ? x.rough > y.rough : (x.q != y.q ? x.q < y.q : x.i < y.i);
  });
  const SurfaceDomain dom(model, surface);
  auto normal = [&](const Vec3& p) { return dom.planar() ? dom.normal({}) : dom.normal(dom.to2d(p)); };
  std::optional<QuadCollapse> best;
  constexpr std::size_t kMeasured = 8;  // measured on the surface; more only while none of them is valid there
  for (std::size_t k = 0; k < cands.size() && (k < kMeasured || !best); ++k) {
    const auto [a, b, c, d] = corners(f.quads[cands[k].q], cands[k].i);
    topology_ok(f, cands[k].q, cands[k].i, merged);
    const Vec3 x = dom.project((mesh.position(a) + mesh.position(c)) * 0.5);
    const double quality = merged_quality(f, a, c, x, merged, normal);
    if (quality > 0 && (!best || quality > best->quality)) best = QuadCollapse{surface, cands[k].q, cands[k].i, x, quality};
  }
  return best;
}

void apply_quad_collapse(ModelMesh& mesh, const QuadCollapse& c) {
  std::vector<Quad>& quads = mesh.surface_quads.at(c.surface);
  const Quad Q = quads.at(c.quad);
  const NodeId keep = Q[c.diagonal], gone = Q[c.diagonal + 2];
  quads.erase(quads.begin() + static_cast<std::ptrdiff_t>(c.quad));
  for (Quad& R : quads)
    for (NodeId& n : R)
      if (n == gone) n = keep;
  mesh.set_position(keep, c.at);
}

}  // namespace hexloom::surfmesh::detail
