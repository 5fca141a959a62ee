// A surface point whose tets all share one interior edge gets tets spanned by its surface edges (see tets.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "hexloom/fill/tets.hpp"

namespace hexloom::fill {

namespace {

using Tet = std::array<std::uint32_t, 4>;

double volume6(const std::vector<Vec3>& x, const Tet& t) {
  return dot(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]), x[t[3]] - x[t[0]]);
}

// The smallest triple product of unit edge vectors over a tet's four corners: the corner hex the dicing makes there
// has about this scaled Jacobian at the tet's vertex (negative when the tet is inverted).
double corner_quality(const std::vector<Vec3>& x, const Tet& t) {
  static constexpr int kOther[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  double q = 1.0;
  for (int c = 0; c < 4; ++c) {
    const Vec3& p = x[t[c]];
    const Vec3 a = normalized(x[t[kOther[c][0]]] - p), b = normalized(x[t[kOther[c][1]]] - p),
               d = normalized(x[t[kOther[c][2]]] - p);
    q = std::min(q, dot(cross(a, b), d));
  }
  return q;
}

}  // namespace

std::size_t open_sharp_vertices(TetMesh& m, std::size_t surface_points, double min_gain) {
  const std::vector<Vec3>& x = m.points;
  std::vector<std::vector<std::uint32_t>> at(x.size());
  for (std::uint32_t t = 0; t < m.tets.size(); ++t)
    for (std::uint32_t v : m.tets[t]) at[v].push_back(t);
  std::vector<bool> dead(m.tets.size(), false);
  std::vector<Tet> added;
  std::size_t opened = 0;
  for (std::uint32_t v = 0; v < surface_points; ++v) {
    const std::vector<std::uint32_t>& star = at[v];
    if (star.size() != 3 && star.size() != 4) continue;
    if (std::any_of(star.begin(), star.end(), [&](std::uint32_t t) { return dead[t]; })) continue;
    // the one interior point every tet of the star has
    std::uint32_t p = 0xffffffffu;
    for (std::uint32_t c : m.tets[star[0]])
      if (c != v && c >= surface_points &&
          std::all_of(star.begin(), star.end(), [&](std::uint32_t t) {
            return std::find(m.tets[t].begin(), m.tets[t].end(), c) != m.tets[t].end();
          }))
        p = c;
    if (p == 0xffffffffu) continue;
    // the ring around the edge (v, p): each tet (v, p, a, b) oriented positive gives a -> b
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
    for (std::uint32_t t : star) {
      std::array<std::uint32_t, 2> ab{};
      int k = 0;
      for (std::uint32_t c : m.tets[t])
        if (c != v && c != p) ab[k++] = c;
      if (volume6(x, {v, p, ab[0], ab[1]}) < 0) std::swap(ab[0], ab[1]);
      arcs.emplace_back(ab[0], ab[1]);
    }
    std::vector<std::uint32_t> ring{arcs[0].first, arcs[0].second};
    bool closed = true;
    while (ring.size() < arcs.size()) {
      auto it = std::find_if(arcs.begin(), arcs.end(), [&](const auto& e) { return e.first == ring.back(); });
      if (it == arcs.end()) {
        closed = false;
        break;
      }
      ring.push_back(it->second);
    }
    if (!closed || std::count_if(arcs.begin(), arcs.end(), [&](const auto& e) { return e.first == ring.back(); }) != 1)
      continue;
    double old_q = 1.0;
    for (std::uint32_t t : star) old_q = std::min(old_q, corner_quality(x, m.tets[t]));
    // fans of the ring from each start (one for 3 points, two diagonals for 4): a tet (v, fan triangle) on v's side
    // and (p, fan triangle) on p's, each in the orientation that makes it positive; both must be
    double best = old_q + min_gain;
    std::vector<Tet> choice;
    const std::size_t k = ring.size();
    for (std::size_t s = 0; s < (k == 3 ? 1u : 2u); ++s) {
      std::vector<Tet> cand;
      for (std::size_t i = 1; i + 1 < k; ++i) {
        const std::uint32_t a = ring[s], b = ring[(s + i) % k], c = ring[(s + i + 1) % k];
        const bool flip = volume6(x, {v, a, b, c}) < 0;
        cand.push_back(flip ? Tet{v, a, c, b} : Tet{v, a, b, c});
        cand.push_back(flip ? Tet{p, a, b, c} : Tet{p, a, c, b});
      }
      double q = 1.0;
      for (const Tet& t : cand) q = std::min(q, volume6(x, t) > 0 ? corner_quality(x, t) : -1.0);
      if (q > best) {
        best = q;
        choice = cand;
      }
    }
    if (choice.empty()) continue;
    for (std::uint32_t t : star) dead[t] = true;
    // (the ring points' stars now hold dead tets: they are skipped in this pass)
    added.insert(added.end(), choice.begin(), choice.end());
    ++opened;
  }
  if (opened == 0) return 0;
  std::vector<Tet> kept;
  kept.reserve(m.tets.size() + added.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (!dead[t]) kept.push_back(m.tets[t]);
  kept.insert(kept.end(), added.begin(), added.end());
  m.tets = std::move(kept);
  return opened;
}

}  // namespace hexloom::fill
