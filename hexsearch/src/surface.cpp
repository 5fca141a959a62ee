// Closed quad spheres: checks, canonical codes, known small surfaces, a random generator.
#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "hexloom/hexsearch/search.hpp"
#include "surface_ops.hpp"

namespace hexloom::hexsearch {

namespace detail {

void Adjacency::build(const std::vector<SQuad>& q) {
  keys.clear();
  keys.reserve(q.size() * 4);
  for (std::uint32_t i = 0; i < q.size(); ++i)
    for (std::uint32_t k = 0; k < 4; ++k) keys.push_back({edge_key(q[i][k], q[i][(k + 1) & 3]), i * 4 + k});
  std::sort(keys.begin(), keys.end());
}

std::int64_t Adjacency::find(std::uint32_t a, std::uint32_t b) const {
  const std::uint64_t key = edge_key(a, b);
  auto it = std::lower_bound(keys.begin(), keys.end(), std::pair<std::uint64_t, std::uint32_t>{key, 0});
  if (it == keys.end() || it->first != key) return -1;
  return it->second;
}

void nodes_and_valences(const std::vector<SQuad>& q, std::vector<std::uint32_t>& uniq, std::vector<std::uint32_t>& val) {
  std::vector<std::uint32_t> nodes;
  nodes.reserve(q.size() * 4);
  for (const auto& f : q) nodes.insert(nodes.end(), f.begin(), f.end());
  std::sort(nodes.begin(), nodes.end());
  uniq.clear();
  val.clear();
  for (std::size_t i = 0; i < nodes.size();) {
    std::size_t j = i;
    while (j < nodes.size() && nodes[j] == nodes[i]) ++j;
    uniq.push_back(nodes[i]);
    val.push_back(static_cast<std::uint32_t>(j - i));
    i = j;
  }
}

std::string check_surface(const std::vector<SQuad>& q, std::vector<std::uint32_t>* valence_out,
                          std::vector<std::uint32_t>* nodes_out) {
  if (q.empty()) return "the surface is empty";
  for (std::size_t i = 0; i < q.size(); ++i)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (q[i][a] == q[i][b]) return "quad " + std::to_string(i) + " repeats node " + std::to_string(q[i][a]);
  Adjacency adj;
  adj.build(q);
  for (std::size_t e = 1; e < adj.keys.size(); ++e)
    if (adj.keys[e].first == adj.keys[e - 1].first) {
      const auto k = adj.keys[e].first;
      return "edge " + std::to_string(k >> 32) + "-" + std::to_string(k & 0xffffffffu) +
             " is in two quads with the same orientation";
    }
  // neighbours across each side: present, distinct, not the quad itself
  std::vector<std::uint32_t> nb(q.size() * 4);
  for (std::uint32_t i = 0; i < q.size(); ++i)
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::int64_t r = adj.find(q[i][(k + 1) & 3], q[i][k]);
      if (r < 0)
        return "edge " + std::to_string(q[i][k]) + "-" + std::to_string(q[i][(k + 1) & 3]) + " is open";
      nb[i * 4 + k] = static_cast<std::uint32_t>(r);
    }
  for (std::uint32_t i = 0; i < q.size(); ++i)
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::uint32_t qk = nb[i * 4 + k] / 4;
      if (qk == i) return "quad " + std::to_string(i) + " is its own neighbour";
      for (std::uint32_t l = k + 1; l < 4; ++l)
        if (nb[i * 4 + l] / 4 == qk)
          return "quads " + std::to_string(i) + " and " + std::to_string(qk) + " share two edges";
    }
  // nodes, valences
  std::vector<std::uint32_t> val;
  std::vector<std::uint32_t> uniq;
  nodes_and_valences(q, uniq, val);
  auto index_of = [&](std::uint32_t n) {
    return static_cast<std::size_t>(std::lower_bound(uniq.begin(), uniq.end(), n) - uniq.begin());
  };
  for (std::size_t v = 0; v < uniq.size(); ++v)
    if (val[v] < 3) return "node " + std::to_string(uniq[v]) + " is in " + std::to_string(val[v]) + " quads";
  if (uniq.size() != q.size() + 2)
    return "not a sphere: " + std::to_string(uniq.size()) + " nodes, " + std::to_string(q.size()) +
           " quads (Euler characteristic " + std::to_string(static_cast<long>(uniq.size()) - static_cast<long>(q.size())) +
           ")";
  // one fan per node: walk around each node and count its quads
  std::vector<char> seen_corner(q.size() * 4, 0);
  for (std::uint32_t i = 0; i < q.size(); ++i)
    for (std::uint32_t c = 0; c < 4; ++c) {
      if (seen_corner[i * 4 + c]) continue;
      const std::uint32_t v = q[i][c];
      std::uint32_t qi = i, ci = c, steps = 0;
      do {
        seen_corner[qi * 4 + ci] = 1;
        ++steps;
        // edge v -> q[qi][ci+1] is side ci; the quad across has q[ci+1] -> v, v at its position l + 1
        const std::uint32_t r = nb[qi * 4 + ci];
        qi = r / 4;
        ci = ((r & 3) + 1) & 3;
        if (q[qi][ci] != v) return "internal: fan walk lost node " + std::to_string(v);
      } while (!(qi == i && ci == c) && steps <= q.size());
      if (steps != val[index_of(v)])
        return "node " + std::to_string(v) + " is pinched (its " + std::to_string(val[index_of(v)]) +
               " quads make more than one fan)";
    }
  // connected
  std::vector<char> reached(q.size(), 0);
  std::vector<std::uint32_t> stack{0};
  reached[0] = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::uint32_t j = nb[i * 4 + k] / 4;
      if (!reached[j]) { reached[j] = 1; ++count; stack.push_back(j); }
    }
  }
  if (count != q.size()) return "the surface is not connected";
  if (valence_out) *valence_out = std::move(val);
  if (nodes_out) *nodes_out = std::move(uniq);
  return {};
}

}  // namespace detail

std::string check_sphere(const std::vector<SQuad>& quads) { return detail::check_surface(quads, nullptr, nullptr); }

std::uint32_t next_free_node(const std::vector<SQuad>& quads) {
  std::uint32_t m = 0;
  for (const auto& f : quads)
    for (auto n : f) m = std::max(m, n + 1);
  return m;
}

std::string canonical_code(const std::vector<SQuad>& q, bool mirror) {
  return detail::canonical(q, mirror, nullptr, nullptr);
}

std::string detail::canonical(const std::vector<SQuad>& q, bool mirror, std::vector<std::uint32_t>* node_of_label,
                              int* direction) {
  if (q.empty()) return {};
  // compact node labels and valences
  std::vector<std::uint32_t> val;
  std::vector<std::uint32_t> uniq;
  nodes_and_valences(q, uniq, val);
  const std::size_t nq = q.size();
  std::vector<std::array<std::uint32_t, 4>> lq(nq);
  for (std::size_t i = 0; i < nq; ++i)
    for (int k = 0; k < 4; ++k)
      lq[i][k] = static_cast<std::uint32_t>(std::lower_bound(uniq.begin(), uniq.end(), q[i][k]) - uniq.begin());
  detail::Adjacency adj;
  adj.build(lq);
  std::vector<std::uint32_t> nb(nq * 4, 0);
  for (std::uint32_t i = 0; i < nq; ++i)
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::int64_t r = adj.find(lq[i][(k + 1) & 3], lq[i][k]);
      nb[i * 4 + k] = r < 0 ? 0 : static_cast<std::uint32_t>(r);
    }
  // start darts: those whose four valences (in traversal order) are smallest
  struct Dart { std::uint32_t quad, corner; int dir; };
  std::vector<Dart> starts;
  std::array<std::uint32_t, 4> best_inv{~0u, ~0u, ~0u, ~0u};
  for (int dir : {1, -1}) {
    if (dir < 0 && !mirror) break;
    for (std::uint32_t i = 0; i < nq; ++i)
      for (std::uint32_t c = 0; c < 4; ++c) {
        std::array<std::uint32_t, 4> inv;
        for (int k = 0; k < 4; ++k) inv[k] = val[lq[i][(c + 4 + dir * k) & 3]];
        if (inv < best_inv) { best_inv = inv; starts.clear(); }
        if (inv == best_inv) starts.push_back({i, c, dir});
      }
  }
  std::string best;
  std::string code;
  std::vector<std::int32_t> label(uniq.size());
  std::vector<char> visited(nq);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> queue;
  for (const Dart& d : starts) {
    std::fill(label.begin(), label.end(), -1);
    std::fill(visited.begin(), visited.end(), 0);
    code.clear();
    queue.clear();
    queue.push_back({d.quad, d.corner});
    visited[d.quad] = 1;
    std::int32_t next = 0;
    bool smaller = best.empty();
    bool abandon = false;
    for (std::size_t head = 0; head < queue.size() && !abandon; ++head) {
      const auto [i, c] = queue[head];
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t n = lq[i][(c + 4 + d.dir * k) & 3];
        if (label[n] < 0) label[n] = next++;
        const char ch = static_cast<char>(label[n]);
        if (!smaller) {
          const char b = best[code.size()];
          if (static_cast<unsigned char>(ch) > static_cast<unsigned char>(b)) { abandon = true; break; }
          if (static_cast<unsigned char>(ch) < static_cast<unsigned char>(b)) smaller = true;
        }
        code.push_back(ch);
      }
      if (abandon) break;
      for (int k = 0; k < 4; ++k) {
        std::uint32_t r, start;
        if (d.dir > 0) {
          r = nb[i * 4 + ((c + k) & 3)];
          start = ((r & 3) + 1) & 3;
        } else {
          r = nb[i * 4 + ((c + 4 - k - 1) & 3)];
          start = r & 3;
        }
        const std::uint32_t j = r / 4;
        if (!visited[j]) { visited[j] = 1; queue.push_back({j, start}); }
      }
    }
    if (!abandon && smaller) {
      best = code;
      if (node_of_label) {
        node_of_label->assign(uniq.size(), 0);
        for (std::size_t n = 0; n < uniq.size(); ++n) (*node_of_label)[static_cast<std::size_t>(label[n])] = uniq[n];
      }
      if (direction) *direction = d.dir;
    }
  }
  return best;
}

// ---- known surfaces ----------------------------------------------------------------------------------------

namespace {

/// Builds surfaces from diced triangles and split quads with shared edge midpoints.
struct Builder {
  std::vector<SQuad> quads;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mids;
  std::uint32_t next;
  explicit Builder(std::uint32_t first_free) : next(first_free) {}
  std::uint32_t mid(std::uint32_t a, std::uint32_t b) {
    auto key = std::minmax(a, b);
    auto [it, inserted] = mids.try_emplace({key.first, key.second}, next);
    if (inserted) ++next;
    return it->second;
  }
  /// a triangle, counter-clockwise seen from outside, diced into 3 quads
  void dice(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const std::uint32_t mab = mid(a, b), mbc = mid(b, c), mca = mid(c, a), g = next++;
    quads.push_back({a, mab, g, mca});
    quads.push_back({mab, b, mbc, g});
    quads.push_back({g, mbc, c, mca});
  }
  /// a quad, counter-clockwise seen from outside, split 2x2
  void split(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    const std::uint32_t mab = mid(a, b), mbc = mid(b, c), mcd = mid(c, d), mda = mid(d, a), o = next++;
    quads.push_back({a, mab, o, mda});
    quads.push_back({mab, b, mbc, o});
    quads.push_back({o, mbc, c, mcd});
    quads.push_back({mda, o, mcd, d});
  }
};

// cube corners: bit 0 = x, bit 1 = y, bit 2 = z; faces counter-clockwise seen from outside
constexpr std::array<std::array<std::uint32_t, 4>, 6> kCubeFaces{{
    {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};

}  // namespace

std::vector<SQuad> hex_surface() {
  std::vector<SQuad> out;
  for (const auto& f : kCubeFaces) out.push_back({f[0], f[1], f[2], f[3]});
  return out;
}

std::vector<SQuad> diced_tet_surface() {
  Builder b(4);
  b.dice(0, 2, 1);
  b.dice(0, 1, 3);
  b.dice(1, 2, 3);
  b.dice(0, 3, 2);
  return b.quads;
}

std::vector<SQuad> cube_2x2_surface() {
  Builder b(8);
  for (const auto& f : kCubeFaces) b.split(f[0], f[1], f[2], f[3]);
  return b.quads;
}

std::vector<SQuad> apex_cell_surface() {
  // apex N = 0, centre S = 1, apex-edge midpoints e_i = 2 + i, triangle centroids f_i = 6 + i
  std::vector<SQuad> q;
  auto e = [](int i) { return static_cast<std::uint32_t>(2 + (i + 4) % 4); };
  auto f = [](int i) { return static_cast<std::uint32_t>(6 + (i + 4) % 4); };
  for (int i = 0; i < 4; ++i) q.push_back({0, e(i), f(i), e(i + 1)});
  for (int i = 0; i < 4; ++i) q.push_back({e(i), f(i - 1), 1, f(i)});
  return q;
}

std::vector<SQuad> schneiders_surface() {
  // base corners 0..3 (counter-clockwise seen from above), apex 4; the base is seen from below (outside)
  Builder b(5);
  b.split(0, 3, 2, 1);
  for (std::uint32_t i = 0; i < 4; ++i) b.dice(i, (i + 1) % 4, 4);
  return b.quads;
}

std::vector<SQuad> slab_cell_surface(bool mirror) {
  std::vector<SQuad> q{
      // top z = 1 (outward +z)
      {11, 15, 19, 18}, {15, 12, 16, 19}, {19, 16, 13, 17}, {18, 19, 17, 14},
      // sides, each two full-height quads
      {0, 4, 15, 11}, {4, 1, 12, 15},    // y = 0
      {1, 5, 16, 12}, {5, 2, 13, 16},    // x = 1
      {2, 6, 17, 13}, {6, 3, 14, 17},    // y = 1
      {3, 7, 18, 14}, {7, 0, 11, 18},    // x = 0
      // bottom z = 0 (outward -z): triangles A = (a, b, c) and B = (a, c, e), diced
      {0, 8, 9, 4}, {4, 9, 5, 1}, {5, 9, 8, 2},
      {2, 8, 10, 6}, {6, 10, 7, 3}, {7, 10, 8, 0}};
  if (mirror)
    for (auto& f : q) std::swap(f[1], f[3]);
  return q;
}

std::vector<std::array<double, 3>> slab_cell_nodes(bool mirror, double fold) {
  const double h = fold;
  std::vector<std::array<double, 3>> p{
      {0, 0, 0}, {1, 0, h}, {1, 1, 0}, {0, 1, h}, {0.5, 0, h / 2}, {1, 0.5, h / 2}, {0.5, 1, h / 2}, {0, 0.5, h / 2},
      {0.5, 0.5, 0}, {2.0 / 3.0, 1.0 / 3.0, h / 3}, {1.0 / 3.0, 2.0 / 3.0, h / 3},
      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0.5, 0, 1}, {1, 0.5, 1}, {0.5, 1, 1}, {0, 0.5, 1}, {0.5, 0.5, 1}};
  if (mirror)
    for (auto& x : p) x[0] = 1.0 - x[0];
  return p;
}

// ---- random spheres ------------------------------------------------------------------------------------------

namespace {

/// Quads around node v in counter-clockwise order, with the corner of v in each.
std::vector<std::pair<std::uint32_t, std::uint32_t>> fan(const std::vector<SQuad>& q, const detail::Adjacency& adj,
                                                         std::uint32_t v) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  std::uint32_t qi = ~0u, ci = 0;
  for (std::uint32_t i = 0; i < q.size() && qi == ~0u; ++i)
    for (std::uint32_t c = 0; c < 4; ++c)
      if (q[i][c] == v) { qi = i; ci = c; break; }
  if (qi == ~0u) return out;
  const std::uint32_t q0 = qi, c0 = ci;
  do {
    out.push_back({qi, ci});
    const std::int64_t r = adj.find(q[qi][(ci + 1) & 3], v);
    if (r < 0 || out.size() > q.size()) return {};
    qi = static_cast<std::uint32_t>(r) / 4;
    ci = ((static_cast<std::uint32_t>(r) & 3) + 1) & 3;
  } while (!(qi == q0 && ci == c0));
  return out;
}

}  // namespace

std::vector<SQuad> random_sphere(std::size_t target, std::uint32_t seed, int flips) {
  std::mt19937 rng(seed);
  // the 2x2 cube (24 quads, nodes of valence 3 and 4) is the start: a hex's surface has no node to open
  std::vector<SQuad> q;
  std::uint32_t next = 0;
  int flips_done = 0;
  for (int attempt = 0; attempt < 400000 && (q.empty() || q.size() != target || flips_done < flips); ++attempt) {
    if (attempt % 20000 == 0 && (q.empty() || q.size() != target)) {
      // (re)start: random walks towards 6 or 8 quads can get stuck far from them
      q = target == 6 ? hex_surface() : cube_2x2_surface();
      next = next_free_node(q);
      flips_done = 0;
    }
    detail::Adjacency adj;
    adj.build(q);
    std::vector<SQuad> t = q;
    const unsigned op = q.size() > target ? (rng() % 4 ? 0u : 2u) : q.size() < target ? (rng() % 4 ? 1u : 2u) : 2u;
    if (op == 0) {
      // diagonal collapse: quad (a, b, c, d) removed, c merged into a
      const std::uint32_t qi = static_cast<std::uint32_t>(rng() % q.size()), k = rng() % 4;
      const std::uint32_t a = q[qi][k], c = q[qi][(k + 2) & 3];
      t.erase(t.begin() + qi);
      for (auto& f : t)
        for (auto& n : f)
          if (n == c) n = a;
      if (!detail::check_surface(t, nullptr, nullptr).empty()) continue;
    } else if (op == 1) {
      // node split: a node of valence >= 4 opened into two joined by a new quad (inverse of the collapse)
      const std::uint32_t qi = static_cast<std::uint32_t>(rng() % q.size()), ci = rng() % 4;
      const std::uint32_t v = q[qi][ci];
      auto f = fan(q, adj, v);
      const std::size_t d = f.size();
      if (d < 4) continue;
      const std::size_t i = rng() % d;
      const std::size_t span = 2 + rng() % (d - 3);  // quads given to the new copy, 2 .. d - 2
      const std::size_t j = (i + span) % d;
      // the edge between quads f[i-1] and f[i] leaves v towards the node before v in f[i]
      const std::uint32_t ui = q[f[i].first][(f[i].second + 3) & 3];
      const std::uint32_t uj = q[f[j].first][(f[j].second + 3) & 3];
      const std::uint32_t v2 = next;
      for (std::size_t s = 0; s < span; ++s) {
        const auto [fq, fc] = f[(i + s) % d];
        t[fq][fc] = v2;
      }
      bool ok = false;
      for (const SQuad& nq : {SQuad{v, ui, v2, uj}, SQuad{v, uj, v2, ui}}) {
        auto tt = t;
        tt.push_back(nq);
        if (detail::check_surface(tt, nullptr, nullptr).empty()) { t = std::move(tt); ok = true; break; }
      }
      if (!ok) continue;
      ++next;
    } else {
      // flip: re-split the hexagon of two quads sharing an edge along one of its two other diagonals
      const std::uint32_t qi = static_cast<std::uint32_t>(rng() % q.size()), k = rng() % 4;
      const std::uint32_t a = q[qi][k], b = q[qi][(k + 1) & 3];
      const std::int64_t r = adj.find(b, a);
      if (r < 0) continue;
      const std::uint32_t qj = static_cast<std::uint32_t>(r) / 4, l = static_cast<std::uint32_t>(r) & 3;
      // hexagon counter-clockwise: b, c, d, a (from qi), e, f (from qj)
      const std::uint32_t c = q[qi][(k + 2) & 3], dd = q[qi][(k + 3) & 3];
      const std::uint32_t e = q[qj][(l + 2) & 3], ff = q[qj][(l + 3) & 3];
      const std::array<std::uint32_t, 6> h{b, c, dd, a, e, ff};
      const std::uint32_t s = 1 + rng() % 2;  // the new diagonal h[s] - h[s+3]
      t[qi] = {h[s], h[s + 1], h[s + 2], h[(s + 3) % 6]};
      t[qj] = {h[(s + 3) % 6], h[(s + 4) % 6], h[(s + 5) % 6], h[s]};
      if (!detail::check_surface(t, nullptr, nullptr).empty()) continue;
      if (q.size() == target) ++flips_done;
    }
    q = std::move(t);
  }
  // compact the node ids to 0 .. V-1
  std::vector<std::uint32_t> nodes;
  for (const auto& f : q) nodes.insert(nodes.end(), f.begin(), f.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  for (auto& f : q)
    for (auto& n : f) n = static_cast<std::uint32_t>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin());
  return q;
}

}  // namespace hexloom::hexsearch
