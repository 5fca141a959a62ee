/// Constrained Delaunay triangulation and refinement: Bowyer-Watson insertion (A. Bowyer, "Computing
/// Dirichlet tessellations", Comput. J. 24, 1981; D. F. Watson, ibid.), segment recovery by flips
/// (S. W. Sloan, "A fast algorithm for generating constrained Delaunay triangulations", 1993), and
/// circumcentre refinement (L. P. Chew 1989; J. Ruppert, "A Delaunay refinement algorithm for quality
/// 2-dimensional mesh generation", J. Algorithms 18, 1995), here without splitting boundary segments.
#include "detail/delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace hexloom::surfmesh::detail {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

/// > 0 when d is inside the circumcircle of the counter-clockwise triangle abc.
double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x, cdy = c.y - d.y;
  double ad = adx * adx + ady * ady, bd = bdx * bdx + bdy * bdy, cd = cdx * cdx + cdy * cdy;
  return adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
}

bool circumcircle(Vec2 a, Vec2 b, Vec2 c, Vec2& cc, double& r) {
  Vec2 ba = b - a, ca = c - a;
  double d = 2 * cross(ba, ca);
  if (std::abs(d) < 1e-300) return false;
  double b2 = dot(ba, ba), c2 = dot(ca, ca);
  Vec2 o{(ca.y * b2 - ba.y * c2) / d, (ba.x * c2 - ca.x * b2) / d};
  cc = a + o;
  r = norm(o);
  return true;
}

class Tri {
 public:
  explicit Tri(std::vector<Vec2>& P) : P_(P) {}
  std::vector<std::array<int, 3>> v, n;
  std::vector<std::array<char, 3>> c;
  std::vector<char> alive;
  int last = 0;

  int add(std::array<int, 3> vv) {
    v.push_back(vv);
    n.push_back({-1, -1, -1});
    c.push_back({0, 0, 0});
    alive.push_back(1);
    mark_.push_back(0);
    return static_cast<int>(v.size()) - 1;
  }

  /// Walk to the triangle containing p. -1 if a boundary (or, if `stop`, a constrained edge) blocks.
  int locate(Vec2 p, int t, bool stop) const {
    if (t < 0 || !alive[t]) t = last;
    for (std::size_t steps = 0; steps < 4 * v.size() + 100; ++steps) {
      bool moved = false;
      for (int k = 0; k < 3; ++k) {
        int i = (k + static_cast<int>(steps)) % 3;
        int a = v[t][(i + 1) % 3], b = v[t][(i + 2) % 3];
        if (orient(P_[a], P_[b], p) < 0) {
          if (n[t][i] < 0 || (stop && c[t][i])) return -1;
          t = n[t][i];
          moved = true;
          break;
        }
      }
      if (!moved) return t;
    }
    return -1;
  }

  /// The triangle that contains p best (largest minimum signed distance to its edges), by a scan of
  /// all triangles: the fallback when the walk is caught in a cycle among nearly flat triangles.
  int find(Vec2 p) const {
    int best = -1;
    double best_d = -1e300;
    for (std::size_t t = 0; t < v.size(); ++t) {
      if (!alive[t]) continue;
      double d = 1e300;
      for (int i = 0; i < 3; ++i) {
        Vec2 a = P_[v[t][(i + 1) % 3]], b = P_[v[t][(i + 2) % 3]];
        d = std::min(d, orient(a, b, p) / std::max(1e-300, norm(b - a)));
      }
      if (d > best_d) best_d = d, best = static_cast<int>(t);
    }
    return best;
  }

  /// Bowyer-Watson insertion of point pi found in triangle t0. With `encroach`, refuse points inside
  /// the diametral circle of a constrained cavity edge. @return false (nothing changed) if refused.
  bool insert(int pi, int t0, bool encroach) {
    const Vec2 p = P_[pi];
    ++stamp_;
    cavity_.clear();
    cavity_.push_back(t0);
    mark_[t0] = stamp_;
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      int t = cavity_[k];
      for (int i = 0; i < 3; ++i) {
        int u = n[t][i];
        if (u < 0 || c[t][i] || mark_[u] == stamp_) continue;
        if (incircle(P_[v[u][0]], P_[v[u][1]], P_[v[u][2]], p) > 0) {
          mark_[u] = stamp_;
          cavity_.push_back(u);
        }
      }
    }
    // the cavity boundary as seen from p; a point on a cavity edge (collinear boundary nodes, or an
    // incircle test lost to rounding against the huge super-triangle) takes in the triangle across it
    for (bool grown = true; grown;) {
      grown = false;
      edges_.clear();
      for (std::size_t k = 0; k < cavity_.size() && !grown; ++k) {
        const int t = cavity_[k];
        for (int i = 0; i < 3; ++i) {
          int u = n[t][i];
          if (u >= 0 && mark_[u] == stamp_) continue;
          int a = v[t][(i + 1) % 3], b = v[t][(i + 2) % 3];
          if (orient(P_[a], P_[b], p) <= 1e-14 * (dot(P_[b] - P_[a], P_[b] - P_[a]))) {
            if (u < 0 || c[t][i] || dot(P_[a] - p, P_[b] - p) >= 0) return false;
            mark_[u] = stamp_;
            cavity_.push_back(u);
            grown = true;
            break;
          }
          if (encroach && (c[t][i] || u < 0) && dot(P_[a] - p, P_[b] - p) < 0) return false;
          edges_.push_back({a, b, u, c[t][i]});
        }
      }
    }
    // new triangles reuse the cavity slots
    std::vector<int>& slots = slots_;
    slots.assign(cavity_.begin(), cavity_.end());
    while (slots.size() < edges_.size()) slots.push_back(add({0, 0, 0}));
    for (std::size_t k = edges_.size(); k < slots.size(); ++k) alive[slots[k]] = 0;
    starts_.clear();
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      int t = slots[k];
      const Edge& e = edges_[k];
      v[t] = {e.a, e.b, pi};
      n[t] = {-1, -1, e.outer};
      c[t] = {0, 0, e.cons};
      alive[t] = 1;
      starts_.push_back({e.a, t});
      if (e.outer >= 0)
        for (int j = 0; j < 3; ++j)
          if (v[e.outer][j] != e.a && v[e.outer][j] != e.b) n[e.outer][j] = t;
    }
    std::sort(starts_.begin(), starts_.end());
    auto tri_starting = [&](int a) {
      auto it = std::lower_bound(starts_.begin(), starts_.end(), std::pair<int, int>{a, -1});
      return it != starts_.end() && it->first == a ? it->second : -1;
    };
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      int t = slots[k];
      int tb = tri_starting(v[t][1]);  // (b, x, p): shares edge (b, p)
      n[t][0] = tb;
      if (tb >= 0) n[tb][1] = t;
    }
    last = slots[0];
    created_.assign(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(edges_.size()));
    return true;
  }
  /// Triangles made by the last successful insert().
  [[nodiscard]] const std::vector<int>& created() const { return created_; }

  int index_of(int t, int vert) const {
    for (int i = 0; i < 3; ++i)
      if (v[t][i] == vert) return i;
    return -1;
  }

  /// Flip the edge opposite vertex i of t. @return false if the quad is not strictly convex.
  bool flip(int t, int i) {
    int u = n[t][i];
    if (u < 0) return false;
    int a = v[t][i], b = v[t][(i + 1) % 3], cc = v[t][(i + 2) % 3];
    int j = -1;
    for (int k = 0; k < 3; ++k)
      if (n[u][k] == t) j = k;
    if (j < 0) return false;
    int d = v[u][j];
    if (orient(P_[a], P_[b], P_[d]) <= 0 || orient(P_[a], P_[d], P_[cc]) <= 0) return false;
    int Nca = n[t][(i + 1) % 3], Nab = n[t][(i + 2) % 3];
    char Cca = c[t][(i + 1) % 3], Cab = c[t][(i + 2) % 3];
    int Nbd = n[u][(j + 1) % 3], Ndc = n[u][(j + 2) % 3];
    char Cbd = c[u][(j + 1) % 3], Cdc = c[u][(j + 2) % 3];
    // u's vertex after d is cc, then b: edge opposite (j+1) is (b,d); opposite (j+2) is (d,cc)
    v[t] = {a, b, d};
    n[t] = {Nbd, u, Nab};
    c[t] = {Cbd, 0, Cab};
    v[u] = {a, d, cc};
    n[u] = {Ndc, Nca, t};
    c[u] = {Cdc, Cca, 0};
    if (Nbd >= 0)
      for (int k = 0; k < 3; ++k)
        if (n[Nbd][k] == u) n[Nbd][k] = t;
    if (Nca >= 0)
      for (int k = 0; k < 3; ++k)
        if (n[Nca][k] == t) n[Nca][k] = u;
    return true;
  }

  /// Mark segment (a,b) constrained if it is an edge. @return true if found.
  bool mark_edge(int a, int b) {
    bool found = false;
    for (std::size_t t = 0; t < v.size(); ++t) {
      if (!alive[t]) continue;
      for (int i = 0; i < 3; ++i) {
        int p = v[t][(i + 1) % 3], q = v[t][(i + 2) % 3];
        if ((p == a && q == b) || (p == b && q == a)) c[t][i] = 1, found = true;
      }
    }
    return found;
  }

  bool recover(int a, int b) {
    for (int iter = 0; iter < 100000; ++iter) {
      if (mark_edge(a, b)) return true;
      bool flipped = false;
      for (std::size_t t = 0; t < v.size() && !flipped; ++t) {
        if (!alive[t]) continue;
        for (int i = 0; i < 3 && !flipped; ++i) {
          int p = v[t][(i + 1) % 3], q = v[t][(i + 2) % 3];
          if (p == a || p == b || q == a || q == b || c[t][i]) continue;
          double o1 = orient(P_[a], P_[b], P_[p]), o2 = orient(P_[a], P_[b], P_[q]);
          double o3 = orient(P_[p], P_[q], P_[a]), o4 = orient(P_[p], P_[q], P_[b]);
          if (o1 * o2 < 0 && o3 * o4 < 0 && flip(static_cast<int>(t), i)) flipped = true;
        }
      }
      if (!flipped) return false;
    }
    return false;
  }

 private:
  struct Edge {
    int a, b, outer;
    char cons;
  };
  std::vector<Vec2>& P_;
  std::vector<int> mark_, cavity_, slots_, created_;
  std::vector<Edge> edges_;
  std::vector<std::pair<int, int>> starts_;
  int stamp_ = 0;
};

bool inside_loops(Vec2 p, const std::vector<Vec2>& P, const std::vector<std::vector<int>>& loops) {
  int wn = 0;
  for (const auto& L : loops)
    for (std::size_t k = 0; k < L.size(); ++k) {
      Vec2 a = P[L[k]], b = P[L[(k + 1) % L.size()]];
      if (a.y <= p.y) {
        if (b.y > p.y && orient(a, b, p) > 0) ++wn;
      } else if (b.y <= p.y && orient(a, b, p) < 0) {
        --wn;
      }
    }
  return wn != 0;
}

}  // namespace

bool triangulate_domain(Triangulation& T, const std::vector<std::vector<int>>& loops, bool refine) {
  std::vector<Vec2>& P = T.points;
  const int nb = static_cast<int>(P.size());
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Vec2& p : P) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double span = std::max(x1 - x0, y1 - y0) + 1e-12;
  const Vec2 mid{(x0 + x1) / 2, (y0 + y1) / 2};
  P.push_back(mid + Vec2{-20 * span, -20 * span});
  P.push_back(mid + Vec2{20 * span, -20 * span});
  P.push_back(mid + Vec2{0, 20 * span});
  T.size.resize(P.size(), span);
  Tri tri(P);
  tri.add({nb, nb + 1, nb + 2});
  for (const auto& L : loops)
    for (int pi : L) {
      int t = tri.locate(P[pi], tri.last, false);
      if (t < 0) t = tri.find(P[pi]);
      if (t < 0 || !tri.insert(pi, t, false)) return false;
    }
  for (const auto& L : loops)
    for (std::size_t k = 0; k < L.size(); ++k)
      if (!tri.recover(L[k], L[(k + 1) % L.size()])) return false;
  // drop the outside
  for (std::size_t t = 0; t < tri.v.size(); ++t) {
    if (!tri.alive[t]) continue;
    const auto& vv = tri.v[t];
    bool super = vv[0] >= nb || vv[1] >= nb || vv[2] >= nb;
    Vec2 g = (P[vv[0]] + P[vv[1]] + P[vv[2]]) * (1.0 / 3.0);
    if (super || !inside_loops(g, P, loops)) tri.alive[t] = 0;
  }
  for (std::size_t t = 0; t < tri.v.size(); ++t) {
    if (!tri.alive[t]) continue;
    for (int i = 0; i < 3; ++i)
      if (tri.n[t][i] >= 0 && !tri.alive[tri.n[t][i]]) tri.n[t][i] = -1, tri.c[t][i] = 1;
    tri.last = static_cast<int>(t);
  }
  if (refine) {
    double est = 0;
    for (std::size_t t = 0; t < tri.v.size(); ++t) {
      if (!tri.alive[t]) continue;
      const auto& vv = tri.v[t];
      double s = (T.size[vv[0]] + T.size[vv[1]] + T.size[vv[2]]) / 3;
      est += 0.5 * std::abs(orient(P[vv[0]], P[vv[1]], P[vv[2]])) / (0.433 * s * s);
    }
    const std::size_t cap = static_cast<std::size_t>(4 * est) + 1000;
    std::deque<int> queue;
    for (std::size_t t = 0; t < tri.v.size(); ++t)
      if (tri.alive[t]) queue.push_back(static_cast<int>(t));
    std::size_t inserted = 0;
    while (!queue.empty() && inserted < cap) {
      int t = queue.front();
      queue.pop_front();
      if (!tri.alive[t]) continue;
      const auto vv = tri.v[t];
      Vec2 a = P[vv[0]], b = P[vv[1]], c = P[vv[2]];
      Vec2 cc;
      double r;
      if (!circumcircle(a, b, c, cc, r)) continue;
      double s = (T.size[vv[0]] + T.size[vv[1]] + T.size[vv[2]]) / 3;
      double lmin = std::min({norm(b - a), norm(c - b), norm(a - c)});
      bool big = r > 0.62 * s;
      bool skinny = r > 1.25 * lmin && r > 0.3 * s;
      if (!big && !skinny) continue;
      Vec2 g = (a + b + c) * (1.0 / 3.0);
      // when the circumcentre encroaches a boundary edge of t (which may not be split), try the apex of
      // a well-shaped triangle on that edge instead
      Vec2 apex = g;
      for (int i = 0; i < 3; ++i)
        if (tri.c[t][i] || tri.n[t][i] < 0) {
          Vec2 pa = P[vv[(i + 1) % 3]], pb = P[vv[(i + 2) % 3]], e = pb - pa;
          apex = (pa + pb) * 0.5 + Vec2{-e.y, e.x} * 0.8;
        }
      for (Vec2 cand : {cc, apex, g}) {
        int loc = tri.locate(cand, t, true);
        if (loc < 0) continue;
        const auto& lv = tri.v[loc];
        {
          double dmin = std::min({norm(P[lv[0]] - cand), norm(P[lv[1]] - cand), norm(P[lv[2]] - cand)});
          if (dmin < 0.45 * s) continue;  // too close to an existing point
        }
        // size at the new point: barycentric interpolation in the containing triangle
        Vec2 p0 = P[lv[0]], p1 = P[lv[1]], p2 = P[lv[2]];
        double A = orient(p0, p1, p2);
        double w0 = orient(cand, p1, p2) / A, w1 = orient(p0, cand, p2) / A, w2 = 1 - w0 - w1;
        P.push_back(cand);
        T.size.push_back(w0 * T.size[lv[0]] + w1 * T.size[lv[1]] + w2 * T.size[lv[2]]);
        if (tri.insert(static_cast<int>(P.size()) - 1, loc, true)) {
          ++inserted;
          for (int u : tri.created()) queue.push_back(u);
          break;
        }
        P.pop_back();
        T.size.pop_back();
      }
    }
  }
  T.triangles.clear();
  for (std::size_t t = 0; t < tri.v.size(); ++t)
    if (tri.alive[t]) T.triangles.push_back(tri.v[t]);
  // remove the super-triangle points (they are the last three before refinement points): keep indices
  // stable by leaving them in place; no triangle uses them.
  return true;
}

}  // namespace hexloom::surfmesh::detail
