/// Working mesh and front lists of the advancing-front paver (Blacker & Stephenson 1991, FASTQ's
/// node/edge/front tables recast as arrays; see detail/pave_front_mesh.hpp).
#include "detail/pave_front_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexloom::surfmesh::detail {

double pf_quad_quality(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 v[4] = {a, b, c, d};
  double m = 1.0;
  for (int k = 0; k < 4; ++k) {
    Vec2 e1 = v[(k + 1) % 4] - v[k], e2 = v[(k + 3) % 4] - v[k];
    double l1 = norm(e1), l2 = norm(e2);
    if (l1 <= 0 || l2 <= 0) return -1;
    m = std::min(m, cross(e1, e2) / (l1 * l2));
  }
  return m;
}

bool pf_segments_cross(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  Vec2 r = p1 - p0, s = q1 - q0;
  double den = cross(r, s);
  if (std::abs(den) < 1e-300) return false;
  double t = cross(q0 - p0, s) / den, u = cross(q0 - p0, r) / den;
  const double eps = 1e-9;
  return t > eps && t < 1 - eps && u > eps && u < 1 - eps;
}

double pf_point_segment_distance(Vec2 x, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double l2 = dot(ab, ab);
  double t = l2 > 0 ? std::clamp(dot(x - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(x - (a + ab * t));
}

int PaveMesh::add_node(Vec2 x, bool is_fixed, double ref_size, int row_depth, int source) {
  const int n = num_nodes();
  p.push_back(x);
  fixed.push_back(is_fixed ? 1 : 0);
  ref.push_back(ref_size);
  thick.push_back(0);
  depth.push_back(row_depth);
  from.push_back(source);
  dead.push_back(0);
  nq.emplace_back();
  nxt.push_back(-1);
  prv.push_back(-1);
  loop_of.push_back(-1);
  cell_of.push_back(~0ull);
  return n;
}

int PaveMesh::add_quad(int a, int b, int c, int d) {
  const int q = static_cast<int>(quads.size());
  quads.push_back({a, b, c, d});
  quad_alive.push_back(1);
  for (int v : {a, b, c, d}) nq[v].push_back(q);
  return q;
}

void PaveMesh::kill_quad(int q) {
  if (!quad_alive[q]) return;
  quad_alive[q] = 0;
  for (int v : quads[q]) {
    auto& l = nq[v];
    l.erase(std::remove(l.begin(), l.end(), q), l.end());
  }
}

void PaveMesh::merge_node(int gone, int keep) {
  for (int q : nq[gone]) {
    for (int& v : quads[q])
      if (v == gone) v = keep;
    nq[keep].push_back(q);
  }
  nq[gone].clear();
  dead[gone] = 1;
  loop_of[gone] = -1;
}

void PaveMesh::move(int n, Vec2 x) {
  p[n] = x;
  if (loop_of[n] >= 0 && key_of(x) != cell_of[n]) grid_insert(n);
}

int PaveMesh::edge_count(int n) const {
  int nb[32];
  int k = 0;
  auto add = [&](int v) {
    for (int i = 0; i < k; ++i)
      if (nb[i] == v) return;
    if (k < 32) nb[k++] = v;
  };
  for (int q : nq[n]) {
    const auto& Q = quads[q];
    for (int c = 0; c < 4; ++c)
      if (Q[c] == n) {
        add(Q[(c + 1) % 4]);
        add(Q[(c + 3) % 4]);
      }
  }
  if (loop_of[n] >= 0) {
    add(nxt[n]);
    add(prv[n]);
  }
  return k;
}

double PaveMesh::angle(int n) const {
  Vec2 a = p[prv[n]] - p[n], c = p[nxt[n]] - p[n];
  double ang = std::atan2(cross(c, a), dot(c, a));
  if (ang < 0) ang += 2 * std::numbers::pi;
  return ang;
}

int PaveMesh::make_loop(int head) {
  const int id = static_cast<int>(loops.size());
  loops.push_back({head, 0, true});
  relabel(id);
  return id;
}

void PaveMesh::relabel(int id) {
  int n = loops[id].head, k = 0;
  do {
    loop_of[n] = id;
    ++k;
    n = nxt[n];
  } while (n != loops[id].head && k < 100000000);
  loops[id].size = k;
}

std::vector<int> PaveMesh::loop_nodes(int id) const {
  std::vector<int> out;
  out.reserve(loops[id].size);
  int n = loops[id].head;
  do {
    out.push_back(n);
    n = nxt[n];
  } while (n != loops[id].head);
  return out;
}

double PaveMesh::loop_area(int id) const {
  double a = 0;
  int n = loops[id].head;
  do {
    a += cross(p[n], p[nxt[n]]);
    n = nxt[n];
  } while (n != loops[id].head);
  return 0.5 * a;
}

std::uint64_t PaveMesh::key_of(Vec2 x) const {
  const auto i = static_cast<std::int64_t>(std::floor(x.x / cell)), j = static_cast<std::int64_t>(std::floor(x.y / cell));
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

void PaveMesh::grid_insert(int n) {
  const std::uint64_t k = key_of(p[n]);
  cell_of[n] = k;
  grid[k].push_back(n);
}

double PaveMesh::quality_with(int q, int n, Vec2 x) const {
  Vec2 v[4];
  for (int c = 0; c < 4; ++c) v[c] = quads[q][c] == n ? x : p[quads[q][c]];
  return pf_quad_quality(v[0], v[1], v[2], v[3]);
}

double PaveMesh::quad_quality(int q) const {
  const auto& Q = quads[q];
  return pf_quad_quality(p[Q[0]], p[Q[1]], p[Q[2]], p[Q[3]]);
}

bool point_in_loop(const PaveMesh& m, int id, Vec2 x) {
  bool in = false;
  int n = m.loops[id].head;
  do {
    Vec2 a = m.p[n], b = m.p[m.nxt[n]];
    if ((a.y > x.y) != (b.y > x.y) && x.x < a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    n = m.nxt[n];
  } while (n != m.loops[id].head);
  return in;
}

}  // namespace hexloom::surfmesh::detail
