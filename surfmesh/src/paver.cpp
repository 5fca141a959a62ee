/// The Pave scheme: advancing-front paving (Blacker & Stephenson 1991, detail/pave_front.hpp) first;
/// if it fails on a face, the indirect method below, with a warning naming the surface and the reason.
/// The method used is recorded per surface (last_pave_method) and logged.
///
/// The fallback is *not* the advancing-front paving of Blacker & Stephenson (1991); it is the indirect method
/// of splitting a triangulation (e.g. S. Ramaswami et al., and the "tri to quad" split used by Gmsh's
/// older recombination fallback): every other boundary node becomes a vertex of a constrained,
/// refined Delaunay triangulation (detail/delaunay.hpp) whose boundary edges then have the skipped
/// boundary nodes as midpoints; each triangle is split into 3 quads through its centroid and edge
/// midpoints. This always gives an all-quad, conforming mesh when every loop has an even node count,
/// and a quad count of 3 x triangles, whose parity is that of half the boundary count (used by the
/// volume parity constraint of interval matching). A length-weighted Laplacian with an inversion guard
/// then smooths the free nodes, in the 2-D domain, before they are placed on the surface.
#include "detail/paver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>
#include <numbers>

#include "detail/delaunay.hpp"
#include "detail/pave_front.hpp"
#include "detail/structured.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include <mutex>
#include <string>

namespace hexloom::surfmesh::detail {
namespace {

struct EdgeHash {
  std::size_t operator()(const std::pair<int, int>& e) const noexcept {
    return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.first)) << 32) ^
                                      static_cast<std::uint32_t>(e.second));
  }
};
template <class V>
using EdgeMap = std::unordered_map<std::pair<int, int>, V, EdgeHash>;

/// Compressed rows of integers (node -> neighbours, node -> quads).
struct Csr {
  std::vector<int> off, val;
  std::span<const int> operator[](std::size_t i) const {
    return {val.data() + off[i], static_cast<std::size_t>(off[i + 1] - off[i])};
  }
};

/// Interleave the bits of two 32-bit integers (Morton / Z order).
std::uint64_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint64_t v) {
    v = (v | (v << 16)) & 0x0000FFFF0000FFFFull;
    v = (v | (v << 8)) & 0x00FF00FF00FF00FFull;
    v = (v | (v << 4)) & 0x0F0F0F0F0F0F0F0Full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

double turn_angle(Vec2 prev, Vec2 p, Vec2 next) {
  // interior angle at p with the region on the left (0..2pi)
  Vec2 a = prev - p, b = next - p;
  double ang = std::atan2(cross(b, a), dot(b, a));
  if (ang < 0) ang += 2 * std::numbers::pi;
  return ang;
}

/// Min over corners of the sine of the corner angle (the 2-D scaled Jacobian).
double quad_sj(const std::vector<Vec2>& P, const std::array<int, 4>& q) {
  double m = 1.0;
  for (int k = 0; k < 4; ++k) {
    Vec2 a = P[q[(k + 1) % 4]] - P[q[k]], b = P[q[(k + 3) % 4]] - P[q[k]];
    double la = norm(a), lb = norm(b);
    if (la == 0 || lb == 0) return -1;
    m = std::min(m, cross(a, b) / (la * lb));
  }
  return m;
}

bool quad_ok(const std::vector<Vec2>& P, const std::array<int, 4>& q) {
  for (int k = 0; k < 4; ++k) {
    Vec2 a = P[q[(k + 1) % 4]] - P[q[k]], b = P[q[(k + 3) % 4]] - P[q[k]];
    double la = norm(a), lb = norm(b);
    if (la == 0 || lb == 0 || cross(a, b) / (la * lb) < 0.05) return false;
  }
  return true;
}

std::mutex g_method_mutex;
std::map<int, PaveMethod> g_method;

void record(int surface, PaveMethod m) {
  std::lock_guard<std::mutex> lock(g_method_mutex);
  g_method[surface] = m;
}

/// A paved face before its new nodes are added to the mesh: 2-D points, the mesh node of each
/// boundary point (invalid for new points), quads in local indices.
struct LocalQuads {
  std::vector<Vec2> P;
  std::vector<NodeId> gid;
  std::vector<std::array<int, 4>> quads;
  [[nodiscard]] double min_quality() const {
    double m = 1;
    for (const auto& q : quads) m = std::min(m, quad_sj(P, q));
    return m;
  }
  [[nodiscard]] double mean_quality() const {
    double m = 0;
    for (const auto& q : quads) m += quad_sj(P, q);
    return quads.empty() ? 0 : m / static_cast<double>(quads.size());
  }
};

/// Add the new points to the mesh (on the surface) and return the quads.
std::vector<Quad> commit(const SurfaceDomain& dom, ModelMesh& mesh, LocalQuads& L) {
  for (std::size_t i = 0; i < L.P.size(); ++i)
    if (!L.gid[i].valid()) L.gid[i] = mesh.add_node(dom.to3d(L.P[i]), GeomRef::surface(dom.surface()));
  std::vector<Quad> out;
  out.reserve(L.quads.size());
  for (const auto& q : L.quads) out.push_back({L.gid[q[0]], L.gid[q[1]], L.gid[q[2]], L.gid[q[3]]});
  return out;
}

/// Which nodes of each loop the indirect method makes triangulation vertices: 0 the even ones, 1 the odd ones; it
/// prefers sharp turns as vertices (they cannot be edge midpoints without folding).
std::vector<int> preferred_vertex_offsets(const std::vector<BoundaryLoop>& loops) {
  std::vector<int> offs;
  for (const BoundaryLoop& L : loops) {
    const std::size_t N = L.nodes.size();
    double score[2] = {0, 0};
    for (std::size_t k = 0; k < N; ++k) {
      double a = turn_angle(L.uv[(k + N - 1) % N], L.uv[k], L.uv[(k + 1) % N]);
      score[k % 2] += std::abs(a - std::numbers::pi) * (a > std::numbers::pi ? 2.0 : 1.0);
    }
    offs.push_back(score[1] > score[0] ? 1 : 0);
  }
  return offs;
}

/// The coarse polygons of the indirect method cannot be triangulated with these vertex offsets.
struct UntriangulableOffsets {};

/// The indirect method (see the file comment) with the given vertex offsets per loop.
LocalQuads indirect_pave_loops_at(const std::vector<BoundaryLoop>& loops,
                                  const std::vector<int>& offsets) {
  Triangulation T;
  std::vector<std::vector<int>> cloops;
  // local quad-mesh nodes: 2-D position, fixed flag, mesh node (boundary)
  std::vector<Vec2> P;
  std::vector<char> fixed;
  std::vector<NodeId> gid;
  std::vector<int> coarse_local;                // triangulation point -> local node
  EdgeMap<int> edge_mid;  // (tri point a, tri point b) -> local node
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const BoundaryLoop& L = loops[l];
    const std::size_t N = L.nodes.size();
    const std::size_t off = static_cast<std::size_t>(offsets[l]);
    std::vector<int> cl;
    const std::size_t base_local = P.size();
    for (std::size_t k = 0; k < N; ++k) {
      P.push_back(L.uv[k]);
      fixed.push_back(1);
      gid.push_back(L.nodes[k]);
    }
    for (std::size_t k = off; k < N; k += 2) {
      int ti = static_cast<int>(T.points.size());
      T.points.push_back(L.uv[k]);
      double e1 = norm(L.uv[(k + 1) % N] - L.uv[k]) + norm(L.uv[(k + 2) % N] - L.uv[(k + 1) % N]);
      double e0 = norm(L.uv[k] - L.uv[(k + N - 1) % N]) + norm(L.uv[(k + N - 1) % N] - L.uv[(k + N - 2) % N]);
      T.size.push_back(0.5 * (e0 + e1));
      coarse_local.push_back(static_cast<int>(base_local + k));
      cl.push_back(ti);
    }
    for (std::size_t m = 0; m < cl.size(); ++m) {
      int a = cl[m], b = cl[(m + 1) % cl.size()];
      int mid = static_cast<int>(base_local + (off + 2 * m + 1) % N);
      edge_mid[{a, b}] = mid;
      edge_mid[{b, a}] = mid;
    }
    cloops.push_back(std::move(cl));
  }
  const std::size_t nb = T.points.size();
  if (!triangulate_domain(T, cloops)) throw UntriangulableOffsets{};
  // interior triangulation points -> local nodes
  coarse_local.resize(T.points.size(), -1);
  for (std::size_t i = nb; i < T.points.size(); ++i) {
    if (i < nb + 3) continue;  // super-triangle corners
    coarse_local[i] = static_cast<int>(P.size());
    P.push_back(T.points[i]);
    fixed.push_back(0);
    gid.push_back(NodeId());
  }
  auto local_of = [&](int ti) {
    int l = coarse_local[ti];
    HEXLOOM_ASSERT(l >= 0, "pave: triangle uses a super-triangle point");
    return l;
  };
  auto mid_of = [&](int a, int b) {
    auto it = edge_mid.find({a, b});
    if (it != edge_mid.end()) return it->second;
    int m = static_cast<int>(P.size());
    P.push_back((T.points[a] + T.points[b]) * 0.5);
    fixed.push_back(0);
    gid.push_back(NodeId());
    edge_mid[{a, b}] = m;
    edge_mid[{b, a}] = m;
    return m;
  };
  // Ears: a triangle holding two boundary edges at a vertex v where the boundary is nearly straight
  // would give a quad with a flat angle at v (the corner it cuts is an edge midpoint). Flip its third
  // edge so that v is shared by two triangles.
  {
    EdgeMap<std::pair<int, int>> etri;  // directed edge -> (triangle, local index)
    auto rebuild = [&]() {
      etri.clear();
      for (std::size_t t = 0; t < T.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
          etri[{T.triangles[t][k], T.triangles[t][(k + 1) % 3]}] = {static_cast<int>(t), k};
    };
    rebuild();
    auto is_boundary = [&](int a, int b) { return edge_mid.count({a, b}) != 0; };
    for (std::size_t t = 0; t < T.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        auto& tr = T.triangles[t];
        int v = tr[k], a = tr[(k + 1) % 3], b = tr[(k + 2) % 3];
        if (!is_boundary(b, v) || !is_boundary(v, a)) continue;
        Vec2 pm = P[edge_mid.at({b, v})], pn = P[edge_mid.at({v, a})], pv = T.points[v];
        double ang = std::abs(std::atan2(cross(pn - pv, pm - pv), dot(pn - pv, pm - pv)));
        if (ang < 150.0 * std::numbers::pi / 180.0) continue;
        auto it = etri.find({b, a});  // neighbour across the third edge (a, b)
        if (it == etri.end()) continue;
        int u = it->second.first;
        auto& tu = T.triangles[u];
        int y = tu[0] + tu[1] + tu[2] - a - b;
        // new triangles (v, a, y) and (v, y, b) must be counter-clockwise
        if (cross(T.points[a] - pv, T.points[y] - pv) <= 0 || cross(T.points[y] - pv, T.points[b] - pv) <= 0) continue;
        for (int j = 0; j < 3; ++j) {
          etri.erase({tr[j], tr[(j + 1) % 3]});
          etri.erase({tu[j], tu[(j + 1) % 3]});
        }
        tr = {v, a, y};
        tu = {v, y, b};
        for (int j = 0; j < 3; ++j) {
          etri[{tr[j], tr[(j + 1) % 3]}] = {static_cast<int>(t), j};
          etri[{tu[j], tu[(j + 1) % 3]}] = {u, j};
        }
        break;
      }
    }
  }
  // Greedy recombination of triangle pairs into coarse quads (best-shaped pairs first), then every
  // coarse element is split through its centre and edge midpoints: triangles into 3 quads, quads into 4.
  const std::size_t nt = T.triangles.size();
  EdgeMap<int> edge_tri;  // directed edge (a,b) -> triangle holding it
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) edge_tri[{T.triangles[t][k], T.triangles[t][(k + 1) % 3]}] = static_cast<int>(t);
  struct Pair {
    double score;
    int t1, t2;
    std::array<int, 4> quad;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = T.triangles[t][k], b = T.triangles[t][(k + 1) % 3], c = T.triangles[t][(k + 2) % 3];
      auto it = edge_tri.find({b, a});
      if (it == edge_tri.end() || it->second < static_cast<int>(t)) continue;
      const auto& u = T.triangles[it->second];
      int d = u[0] + u[1] + u[2] - a - b;
      std::array<int, 4> q{a, d, b, c};
      double sc = 1.0;
      for (int j = 0; j < 4; ++j) {
        Vec2 e1 = T.points[q[(j + 1) % 4]] - T.points[q[j]], e2 = T.points[q[(j + 3) % 4]] - T.points[q[j]];
        sc = std::min(sc, cross(e1, e2) / (norm(e1) * norm(e2)));
      }
      // a coarse quad holding two boundary edges at a nearly straight boundary vertex gives a flat quad
      for (int j = 0; j < 4; ++j) {
        int pv = q[(j + 3) % 4], cv = q[j], nv = q[(j + 1) % 4];
        auto mp = edge_mid.find({pv, cv}), mn = edge_mid.find({cv, nv});
        if (mp == edge_mid.end() || mn == edge_mid.end()) continue;
        Vec2 o = T.points[cv], e1 = P[mn->second] - o, e2 = P[mp->second] - o;
        if (std::abs(std::atan2(cross(e1, e2), dot(e1, e2))) > 150.0 * std::numbers::pi / 180.0) sc = -1;
      }
      if (sc > 0.5) pairs.push_back({sc, static_cast<int>(t), it->second, q});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.score > y.score; });
  std::vector<char> used(nt, 0);
  std::vector<std::vector<int>> coarse;
  for (const Pair& pr : pairs) {
    if (used[pr.t1] || used[pr.t2]) continue;
    used[pr.t1] = used[pr.t2] = 1;
    coarse.push_back({pr.quad.begin(), pr.quad.end()});
  }
  for (std::size_t t = 0; t < nt; ++t)
    if (!used[t]) coarse.push_back({T.triangles[t].begin(), T.triangles[t].end()});
  std::vector<std::array<int, 4>> quads;
  quads.reserve(4 * coarse.size());
  for (const auto& el : coarse) {
    const std::size_t k = el.size();
    Vec2 c;
    for (int v : el) c += T.points[v] * (1.0 / static_cast<double>(k));
    int g = static_cast<int>(P.size());
    P.push_back(c);
    fixed.push_back(0);
    gid.push_back(NodeId());
    std::vector<int> mids(k);
    for (std::size_t i = 0; i < k; ++i) mids[i] = mid_of(el[i], el[(i + 1) % k]);
    for (std::size_t i = 0; i < k; ++i) quads.push_back({local_of(el[i]), mids[i], g, mids[(i + k - 1) % k]});
  }
  // renumber the local nodes and quads in Morton order (cache locality of the smoothing sweeps)
  {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Vec2& p : P) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    const double sx = 4e9 / std::max(1e-300, x1 - x0), sy = 4e9 / std::max(1e-300, y1 - y0);
    auto key_of = [&](Vec2 p) {
      return morton(static_cast<std::uint32_t>((p.x - x0) * sx), static_cast<std::uint32_t>((p.y - y0) * sy));
    };
    std::vector<std::uint64_t> key(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) key[i] = key_of(P[i]);
    std::vector<int> order(P.size()), inv(P.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    for (std::size_t i = 0; i < order.size(); ++i) inv[order[i]] = static_cast<int>(i);
    std::vector<Vec2> P2(P.size());
    std::vector<char> f2(P.size());
    std::vector<NodeId> g2(P.size());
    for (std::size_t i = 0; i < order.size(); ++i) P2[i] = P[order[i]], f2[i] = fixed[order[i]], g2[i] = gid[order[i]];
    P.swap(P2);
    fixed.swap(f2);
    gid.swap(g2);
    for (auto& q : quads)
      for (int& v : q) v = inv[v];
    std::sort(quads.begin(), quads.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
  }
  // smoothing: length-weighted Laplacian over edge neighbours, moves refused if a quad degrades badly
  Csr nbr, node_quads;
  {
    const std::size_t n = P.size();
    std::vector<int> cnt(n + 1, 0);
    for (const auto& q : quads)
      for (int v : q) ++cnt[v + 1];
    node_quads.off.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) node_quads.off[i + 1] = node_quads.off[i] + cnt[i + 1];
    node_quads.val.resize(node_quads.off[n]);
    std::vector<int> fill(node_quads.off.begin(), node_quads.off.end() - 1);
    for (std::size_t q = 0; q < quads.size(); ++q)
      for (int v : quads[q]) node_quads.val[fill[v]++] = static_cast<int>(q);
    // edge neighbours: the two quad neighbours of each corner, deduplicated per node
    nbr.off.assign(n + 1, 0);
    std::vector<int> tmp;
    for (std::size_t i = 0; i < n; ++i) {
      tmp.clear();
      for (int q : node_quads[i])
        for (int k = 0; k < 4; ++k)
          if (quads[q][k] == static_cast<int>(i)) tmp.push_back(quads[q][(k + 1) % 4]), tmp.push_back(quads[q][(k + 3) % 4]);
      std::sort(tmp.begin(), tmp.end());
      tmp.erase(std::unique(tmp.begin(), tmp.end()), tmp.end());
      nbr.val.insert(nbr.val.end(), tmp.begin(), tmp.end());
      nbr.off[i + 1] = static_cast<int>(nbr.val.size());
    }
  }
  double mean_len = 0;
  std::size_t n_len = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int j : nbr[i]) mean_len += norm(P[j] - P[i]), ++n_len;
  mean_len /= std::max<std::size_t>(1, n_len);
  // Gauss-Seidel sweeps until no node moves more than 1% of the mean edge length (FASTQ uses 3%)
  for (int sweep = 0; sweep < 20; ++sweep) {
    double moved = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (fixed[i] || nbr[i].empty()) continue;
      Vec2 acc;
      double wsum = 0;
      for (int j : nbr[i]) {
        Vec2 d = P[j] - P[i];
        double w = norm(d);
        acc += d * w;
        wsum += w;
      }
      if (wsum <= 0) continue;
      Vec2 old = P[i];
      Vec2 step = acc * (1.0 / wsum);
      P[i] = old + step;
      bool ok = true;
      for (int q : node_quads[i])
        if (!quad_ok(P, quads[q])) ok = false;
      if (!ok) {
        P[i] = old + step * 0.5;
        ok = true;
        for (int q : node_quads[i])
          if (!quad_ok(P, quads[q])) ok = false;
        if (!ok) P[i] = old;
      }
      moved = std::max(moved, norm(P[i] - old));
    }
    if (moved < 0.01 * mean_len) break;
  }
  // optimisation pass: free nodes of poor quads move to maximise the worst scaled Jacobian around them
  for (int pass = 0; pass < 4; ++pass) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (fixed[i] || node_quads[i].empty()) continue;
      auto worst = [&]() {
        double w = 1.0;
        for (int q : node_quads[i]) w = std::min(w, quad_sj(P, quads[q]));
        return w;
      };
      double cur = worst();
      if (cur > 0.7) continue;
      double h = 0;
      for (int j : nbr[i]) h += norm(P[j] - P[i]);
      h = 0.2 * h / nbr[i].size();
      // the node stays within its star: around an inverted quad the worst Jacobian can keep growing (towards 0)
      // as the node runs away (one went 70 units out of a 20-wide plate with 25 holes)
      const Vec2 start = P[i];
      const double reach = 2.5 * h;
      for (int it = 0; it < 30 && h > 1e-6; ++it) {
        bool improved = false;
        for (Vec2 d : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}, Vec2{0.7, 0.7}, Vec2{-0.7, 0.7},
                       Vec2{0.7, -0.7}, Vec2{-0.7, -0.7}}) {
          Vec2 old = P[i];
          if (norm(old + d * h - start) > reach) continue;
          P[i] = old + d * h;
          double w = worst();
          if (w > cur + 1e-9) {
            cur = w;
            improved = true;
            break;
          }
          P[i] = old;
        }
        if (!improved) h *= 0.5;
      }
    }
  }
  return LocalQuads{std::move(P), std::move(gid), std::move(quads)};
}

/// The indirect method: with the preferred vertex offsets, else (the coarse polygons of every other node cross or
/// touch: a coarse annulus whose hole's vertices land on the outer polygon's chords) with one loop's offset flipped
/// at a time, then all of them.
LocalQuads indirect_pave_loops(const SurfaceDomain& dom, const std::vector<BoundaryLoop>& loops) {
  const std::vector<int> pref = preferred_vertex_offsets(loops);
  std::vector<std::vector<int>> tries{pref};
  for (std::size_t l = 0; l < loops.size(); ++l) {
    tries.push_back(pref);
    tries.back()[l] ^= 1;
  }
  if (loops.size() > 1) {
    tries.push_back(pref);
    for (int& o : tries.back()) o ^= 1;
  }
  // the first choice that triangulates into quads that do not fold in 2-D, else the best that triangulates
  std::optional<LocalQuads> best;
  std::size_t best_t = 0;
  for (std::size_t t = 0; t < tries.size(); ++t) try {
      LocalQuads q = indirect_pave_loops_at(loops, tries[t]);
      if (!best || q.min_quality() > best->min_quality()) best = std::move(q), best_t = t;
      if (best->min_quality() > 0) break;
    } catch (const UntriangulableOffsets&) {
    }
  if (!best)
    throw MeshError(fmt::format("pave surface {}: the boundary could not be triangulated (self-intersecting loops?)",
                                dom.surface()));
  if (best_t > 0)
    log::info("surfmesh", "pave surface {}: indirect method: triangulated with the other vertex choice on {}",
              dom.surface(), best_t <= loops.size() ? fmt::format("loop {}", best_t) : std::string("every loop"));
  return std::move(*best);
}

/// A face of two loops with the same node count as one ring of spokes (the hole scheme with one ring: N quads, the
/// parity of half the boundary count, no new node): the 2-D quads, or nothing when the spokes cross.
std::optional<LocalQuads> one_ring_of_spokes(const SurfaceDomain& dom, ModelMesh& mesh,
                                             const std::vector<BoundaryLoop>& loops) {
  if (loops.size() != 2 || loops[0].nodes.size() != loops[1].nodes.size()) return std::nullopt;
  std::vector<Quad> ring;
  try {
    ring = hole_loops(dom, mesh, loops[0], loops[1], 1);
  } catch (const MeshError&) {
    return std::nullopt;
  }
  LocalQuads L;
  std::unordered_map<std::uint32_t, int> local;
  for (const BoundaryLoop& lp : loops)
    for (std::size_t k = 0; k < lp.nodes.size(); ++k) {
      local[lp.nodes[k].v] = static_cast<int>(L.P.size());
      L.P.push_back(lp.uv[k]);
      L.gid.push_back(lp.nodes[k]);
    }
  for (const Quad& q : ring) L.quads.push_back({local.at(q[0].v), local.at(q[1].v), local.at(q[2].v), local.at(q[3].v)});
  return L;
}

}  // namespace

const char* to_string(PaveMethod m) { return m == PaveMethod::AdvancingFront ? "advancing front" : "indirect"; }

PaveMethod last_pave_method(int surface) {
  std::lock_guard<std::mutex> lock(g_method_mutex);
  auto it = g_method.find(surface);
  return it == g_method.end() ? PaveMethod::None : it->second;
}

void record_pave_method(int surface, PaveMethod m) { record(surface, m); }

PaveOptions& default_pave_options() {
  static PaveOptions o;
  return o;
}

std::vector<Quad> pave_loops(const SurfaceDomain& dom, ModelMesh& mesh, const std::vector<BoundaryLoop>& loops,
                             double target_size) {
  return pave_loops(dom, mesh, loops, target_size, default_pave_options(), nullptr);
}

std::vector<Quad> pave_loops(const SurfaceDomain& dom, ModelMesh& mesh, const std::vector<BoundaryLoop>& loops,
                             double /*target_size*/, const PaveOptions& opt, PaveMethod* used) {
  const int s = dom.surface();
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::size_t N = loops[l].nodes.size();
    if (N % 2 != 0 || N < 6)
      throw MeshError(fmt::format("pave surface {}: loop {} has {} intervals (needs an even count >= 6)", s, l + 1, N));
  }
  if (opt.advancing_front) {
    std::vector<std::vector<Vec2>> uv;
    for (const auto& L : loops) uv.push_back(L.uv);
    // paving is heuristic: four variants of the row rules (circle opening, lighter row smoothing,
    // seam angle, tuck ratio) are tried before giving up
    PaveFrontOptions front = opt.front;
    if (dom.sphere() && dom.stereographic() && !front.size_scale) {
      // conformal domain: quads of one size on the sphere are 1 + (r / 2R)^2 times larger in 2-D
      const double R = dom.sphere_radius();
      front.size_scale = [R](Vec2 x) { return 1 + dot(x, x) / (4 * R * R); };
    }
    // bounded time: 0.5 s plus 3 ms (CPU) per expected quad for all variants together (the expected count is the
    // face's 2-D area over its mean boundary edge squared), with progress lines on long faces
    double budget = 0, expected_quads = 0;
    {
      double area = 0, len = 0;
      std::size_t nb = 0;
      for (const auto& L : loops) {
        area += L.signed_area;
        len += closed_length(L.uv);
        nb += L.uv.size();
      }
      const double e = len / static_cast<double>(std::max<std::size_t>(1, nb));
      const double expected = std::abs(area) / std::max(1e-300, e * e);
      budget = opt.budget_factor * (opt.budget_seconds + opt.budget_per_quad * expected);
      expected_quads = expected;
      front.cpu_deadline = thread_cpu_seconds() + budget;
      front.progress = [s](std::size_t quads, std::size_t expect) {
        log::info("surfmesh", "pave surface {}: {} quads so far (about {} expected)", s, quads, expect);
      };
    }
    const double cpu_start = thread_cpu_seconds();
    std::vector<PaveFrontOptions> variants(5, front);
    for (std::size_t v = 2; v < variants.size(); ++v) variants[v].row_smooth_sweeps = 2;
    for (std::size_t v : {1, 3, 4}) variants[v].open_at_sharpest = !opt.front.open_at_sharpest;
    variants[4].seam_angle = 0.85 * opt.front.seam_angle;
    variants[4].tuck_ratio = 0.75;
    std::string first_reason;
    for (std::size_t attempt = 0; attempt < variants.size(); ++attempt) try {
      PaveFrontResult r = pave_front(uv, variants[attempt]);
      LocalQuads af{std::move(r.points), {}, std::move(r.quads)};
      af.gid.resize(af.P.size());
      std::size_t k = 0;
      for (const auto& L : loops)
        for (NodeId n : L.nodes) af.gid[k++] = n;
      const double q_af = af.min_quality(), m_af = af.mean_quality();
      if (q_af < opt.compare_below || m_af < opt.compare_mean_below) {
        // a poor advancing-front mesh (small, coarse faces): kept unless the indirect method's is good, or
        // both are poor and the indirect one has the higher minimum
        LocalQuads ind = indirect_pave_loops(dom, loops);
        const double q_ind = ind.min_quality(), m_ind = ind.mean_quality();
        const bool ind_good = q_ind >= opt.compare_below && m_ind >= opt.compare_mean_below;
        if (ind_good || q_ind > q_af) {
          log::warn("surfmesh", "pave surface {}: the advancing-front mesh reaches only min {:.3f} / mean {:.3f} (2-D), "
                    "the indirect method {:.3f} / {:.3f}; using the indirect method", s, q_af, m_af, q_ind, m_ind);
          std::vector<Quad> out = commit(dom, mesh, ind);
          record(s, PaveMethod::Indirect);
          if (used) *used = PaveMethod::Indirect;
          return out;
        }
      }
      std::vector<Quad> out = commit(dom, mesh, af);
      const auto& t = r.stats;
      log::info("surfmesh",
                "pave surface {}: advancing front, {} quads ({} rows, {} tucks, {} wedges, {} seams, {} joins, "
                "{} splits, {} closures, {} cleanups)",
                s, out.size(), t.rows, t.tucks, t.wedges, t.seams, t.joins, t.splits, t.closures, t.cleanups);
      record(s, PaveMethod::AdvancingFront);
      if (used) *used = PaveMethod::AdvancingFront;
      return out;
    } catch (const PaveFailure& e) {
      if (attempt == 0) first_reason = e.what();
      if (thread_cpu_seconds() > front.cpu_deadline) {
        // the budget is shared by the variants: the others would stop at once
        log::warn("surfmesh",
                  "pave surface {}: the paving budget ({:.2g} s CPU for about {:.0f} quads; `set budget pave <f>` scales "
                  "it) ran out in variant {} of {} ({}); using the indirect method",
                  s, budget, expected_quads, attempt + 1, variants.size(), e.what());
        break;
      }
      log::info("surfmesh", "pave surface {}: advancing-front variant {} of {} failed ({}, {:.2f} s CPU so far)", s,
                attempt + 1, variants.size(), e.what(), thread_cpu_seconds() - cpu_start);
      if (attempt + 1 < variants.size()) continue;
      log::warn("surfmesh", "pave surface {}: advancing-front paving failed ({}; last variant: {}); using the indirect method",
                s, first_reason, e.what());
    }
  }
  LocalQuads ind;
  try {
    ind = indirect_pave_loops(dom, loops);
  } catch (const MeshError& e) {
    if (!opt.advancing_front) throw;
    // a coarse ring (two loops of N nodes each) whose coarse polygons cannot be triangulated: one ring of N spokes
    if (std::optional<LocalQuads> ring = one_ring_of_spokes(dom, mesh, loops); ring && ring->min_quality() > 0) {
      log::warn("surfmesh", "pave surface {}: {}; meshed as one ring of {} spokes between its two loops (min {:.3f}, "
                "2-D)", s, e.what(), ring->quads.size(), ring->min_quality());
      std::vector<Quad> out = commit(dom, mesh, *ring);
      record(s, PaveMethod::Indirect);
      if (used) *used = PaveMethod::Indirect;
      return out;
    }
    throw MeshError(fmt::format("{} (tried: advancing-front paving in 5 variants, which failed, then the indirect method"
                                "{})", e.what(), loops.size() == 2 ? ", then one ring of spokes" : ""));
  }
  if (opt.advancing_front && ind.min_quality() < opt.compare_below)
    if (std::optional<LocalQuads> ring = one_ring_of_spokes(dom, mesh, loops);
        ring && ring->min_quality() > ind.min_quality()) {
      log::warn("surfmesh", "pave surface {}: the indirect method reaches only min {:.3f} (2-D); one ring of {} spokes "
                "between its two loops {:.3f}: using the ring", s, ind.min_quality(), ring->quads.size(),
                ring->min_quality());
      ind = std::move(*ring);
    }
  std::vector<Quad> out = commit(dom, mesh, ind);
  record(s, PaveMethod::Indirect);
  if (used) *used = PaveMethod::Indirect;
  return out;
}

}  // namespace hexloom::surfmesh::detail
