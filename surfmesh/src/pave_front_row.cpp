/// Row generation of the advancing-front paver (Blacker & Stephenson 1991; FASTQ getrow.f, addrow.f,
/// adjrow.f). A row runs from one row-end node to the next (or round a loop without ends); each side
/// node gets one new node on its bisector, a corner three and a reversal five (jutting quads). The
/// size ratio of the new row against the reference sizes decides tucks (shrinking rows: a node with
/// no new node whose neighbours share one, front -2) and wedges (growing rows: a side node made a
/// corner, front +2). Every new quad is checked (shape, crossings and clearance to other fronts,
/// through the front grid) before anything is changed; a row that fails is shortened.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <unordered_map>

#include "detail/pave_front.hpp"
#include "hexloom/core/log.hpp"

namespace hexloom::surfmesh::detail {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 unit(Vec2 v) {
  double l = norm(v);
  return l > 0 ? v * (1.0 / l) : Vec2{1, 0};
}
Vec2 rotate(Vec2 u, double phi) {
  return {u.x * std::cos(phi) - u.y * std::sin(phi), u.x * std::sin(phi) + u.y * std::cos(phi)};
}

/// New node positions for a row node, ordered from its previous-node side to its next-node side.
std::vector<Vec2> offspring(const PaveMesh& m, int n, RowStatus s, double th, double d) {
  const Vec2 x = m.p[n];
  const Vec2 u = unit(m.p[m.nxt[n]] - x);
  std::vector<Vec2> out;
  auto put = [&](double phi, double dist) { out.push_back(x + rotate(u, phi) * dist); };
  if (s == RowStatus::Side) {
    put(th / 2, d / std::max(0.5, std::sin(th / 2)));
  } else if (s == RowStatus::Corner) {
    double a = d / std::max(0.5, std::sin(th / 3));
    put(2 * th / 3, a);
    put(th / 2, std::sqrt(2.0) * a * (th < 1.2 * kPi ? 0.8 : 1.0));
    put(th / 3, a);
  } else {
    double a = d / std::max(0.5, std::sin(th / 4));
    put(3 * th / 4, a);
    put(5 * th / 8, std::sqrt(2.0) * a);
    put(th / 2, a);
    put(3 * th / 8, std::sqrt(2.0) * a);
    put(th / 4, a);
  }
  return out;
}

enum class Kind { End, Side, Corner, Reversal, Tuck };

struct Row {
  std::vector<int> R;  ///< row nodes (B, interior..., E), or the whole loop for a circle
  bool circle = false;
  std::vector<Kind> kind;
};

/// A node reference: >= 0 an existing node, < 0 the new point -(h+1).
using Handle = int;

struct Plan {
  std::vector<Vec2> pts;
  std::vector<int> pt_src;     ///< row index of the source of each new point
  std::vector<double> pt_d;    ///< layer thickness
  std::vector<std::vector<Handle>> off;  ///< per row index
  std::vector<std::array<Handle, 4>> quads;
  std::vector<int> quad_src;   ///< row index responsible (for shortening)
  std::vector<std::pair<int, Vec2>> moves;  ///< tuck nodes pulled back towards their source
};

struct RowBuilder {
  PaveMesh& m;
  const PaveFrontOptions& opt;
  std::vector<double> th;  ///< angle per loop position (indexed like Row::R through pos)

  Vec2 pos(const Plan& P, Handle h) const { return h >= 0 ? m.p[h] : P.pts[-h - 1]; }

  double layer(int n) const {
    double e = 0.5 * (norm(m.p[m.prv[n]] - m.p[n]) + norm(m.p[m.nxt[n]] - m.p[n]));
    return 0.5 * (e + m.ref[n]);
  }

  /// Plan a row; kinds fixed. Returns false if the row is structurally impossible.
  bool plan(const Row& row, Plan& P) {
    const std::size_t k = row.R.size();
    P = Plan{};
    P.off.assign(k, {});
    auto interior = [&](std::size_t i) { return row.circle || (i > 0 && i + 1 < k); };
    for (std::size_t i = 0; i < k; ++i) {
      if (!interior(i)) continue;
      const int n = row.R[i];
      const Kind kd = row.kind[i];
      if (kd == Kind::Tuck || kd == Kind::End) continue;
      RowStatus s = kd == Kind::Side ? RowStatus::Side : kd == Kind::Corner ? RowStatus::Corner : RowStatus::Reversal;
      const double d = layer(n);
      for (Vec2 x : offspring(m, n, s, th[i], d)) {
        P.pts.push_back(x);
        P.pt_src.push_back(static_cast<int>(i));
        P.pt_d.push_back(d);
        P.off[i].push_back(-static_cast<int>(P.pts.size()));
      }
    }
    // next to a row end the new node leans towards the parallelogram completion of the end quad,
    // so unequal edge lengths on the two sides of the end do not fold it
    if (!row.circle && k >= 3) {
      if (P.off[1].size() == 1) {
        Vec2& x = P.pts[-P.off[1][0] - 1];
        x = (x + m.p[row.R[1]] + m.p[m.prv[row.R[0]]] - m.p[row.R[0]]) * 0.5;
      }
      if (P.off[k - 2].size() == 1) {
        Vec2& x = P.pts[-P.off[k - 2][0] - 1];
        x = (x + m.p[row.R[k - 2]] + m.p[m.nxt[row.R[k - 1]]] - m.p[row.R[k - 1]]) * 0.5;
      }
    }
    // tucks: the two neighbours share one new node (the mean of theirs)
    for (std::size_t i = 0; i < k; ++i) {
      if (row.kind[i] != Kind::Tuck) continue;
      const std::size_t a = (i + k - 1) % k, c = (i + 1) % k;
      if (P.off[a].size() != 1 || P.off[c].size() != 1) return false;
      const Handle ha = P.off[a][0], hc = P.off[c][0];
      P.pts[-ha - 1] = (P.pts[-ha - 1] + P.pts[-hc - 1]) * 0.5;
      P.off[c][0] = ha;  // the point of c is dropped (never referenced)
      const int b = row.R[i];
      if (m.from[b] >= 0) P.moves.push_back({b, (m.p[b] + m.p[m.from[b]]) * 0.5});
    }
    auto first = [&](std::size_t i) -> Handle {
      if (!row.circle && i + 1 == k) return m.nxt[row.R[i]];
      return P.off[i].front();
    };
    auto last = [&](std::size_t i) -> Handle {
      if (!row.circle && i == 0) return m.prv[row.R[i]];
      return P.off[i].back();
    };
    // jutting quads of corners and reversals
    for (std::size_t i = 0; i < k; ++i) {
      const auto& o = P.off[i];
      if (o.size() == 3) {
        P.quads.push_back({row.R[i], o[2], o[1], o[0]});
        P.quad_src.push_back(static_cast<int>(i));
      } else if (o.size() == 5) {
        P.quads.push_back({row.R[i], o[4], o[3], o[2]});
        P.quad_src.push_back(static_cast<int>(i));
        P.quads.push_back({row.R[i], o[2], o[1], o[0]});
        P.quad_src.push_back(static_cast<int>(i));
      }
    }
    const std::size_t pairs = row.circle ? k : k - 1;
    for (std::size_t i = 0; i < pairs; ++i) {
      const std::size_t j = (i + 1) % k;
      if (row.kind[i] == Kind::Tuck) continue;
      if (row.kind[j] == Kind::Tuck) {
        const std::size_t w = (j + 1) % k;
        P.quads.push_back({row.R[i], row.R[j], row.R[w], P.off[i].back()});
        P.quad_src.push_back(static_cast<int>(j));
        continue;
      }
      if (!row.circle && k == 2) {
        // notch: two adjacent ends
        P.quads.push_back({row.R[0], row.R[1], m.nxt[row.R[1]], m.prv[row.R[0]]});
        P.quad_src.push_back(1);
        continue;
      }
      P.quads.push_back({row.R[i], row.R[j], first(j), last(i)});
      P.quad_src.push_back(static_cast<int>(j));
    }
    return true;
  }

  /// Check a plan. Returns -1 if fine, else the row index of the first problem.
  int check(const Row& row, const Plan& P) {
    const int k = static_cast<int>(row.R.size());
    std::unordered_map<int, int> idx;
    for (int i = 0; i < k; ++i) idx[row.R[i]] = i;
    if (!row.circle) {
      int a = row.R[0], e = row.R[k - 1];
      for (int s = 1; s <= 3; ++s) {
        a = m.prv[a];
        e = m.nxt[e];
        idx.emplace(a, -s);
        idx.emplace(e, k - 1 + s);
      }
    }
    auto local = [&](int src, int f) {
      auto it = idx.find(f);
      if (it == idx.end()) return false;
      int dd = std::abs(it->second - src);
      if (row.circle) dd = std::min(dd, k - dd);
      return dd <= 3;
    };
    auto at = [&](Handle h) {
      for (const auto& mv : P.moves)
        if (mv.first == h) return mv.second;
      return pos(P, h);
    };
    int bad = -1;
    static const bool trace = std::getenv("HEXLOOM_PAVE_TRACE") != nullptr;  // debugging aid
    int why = 0;
    // reasons (for the trace): 1 shape, 2 crossing, 3 clearance, 4 aspect ratio, 5 outside the loop, 6 outside the wedge
    auto flag = [&](int src, int reason = 0) {
      if (bad < 0 || src < bad) bad = src, why = reason;
    };
    for (std::size_t q = 0; q < P.quads.size(); ++q) {
      const auto& Q = P.quads[q];
      if (Q[0] == Q[2] || Q[1] == Q[3] || Q[0] == Q[3] || Q[1] == Q[2]) {
        flag(P.quad_src[q]);
        continue;
      }
      const double need = (!row.circle && k == 2) ? std::max(0.3, opt.min_new_quality) : opt.min_new_quality;
      if (pf_quad_quality(at(Q[0]), at(Q[1]), at(Q[2]), at(Q[3])) < need) {
        flag(P.quad_src[q], 1);
        continue;
      }
      {
        double lo = 1e300, hi = 0;
        for (int c = 0; c < 4; ++c) {
          double l = norm(at(Q[(c + 1) % 4]) - at(Q[c]));
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
        if (hi > 4 * lo) {
          flag(P.quad_src[q], 4);
          continue;
        }
      }
      // at existing front nodes the quad must lie inside the front's wedge
      {
        bool out = false;
        for (int c = 0; c < 4 && !out; ++c) {
          const Handle v = Q[c];
          if (v < 0 || !m.on_front(v)) continue;
          bool moved = false;
          for (const auto& mv : P.moves) moved = moved || mv.first == v;
          if (moved) continue;
          const Vec2 pv = at(v);
          const Vec2 e0 = at(m.nxt[v]) - pv;
          auto ccw = [&](Vec2 d) {
            double a = std::atan2(cross(e0, d), dot(e0, d));
            return a < -1e-9 ? a + 2 * kPi : std::max(0.0, a);
          };
          const double wedge = ccw(at(m.prv[v]) - pv) + 1e-6;
          const Vec2 nb = at(Q[(c + 1) % 4]) - pv, na = at(Q[(c + 3) % 4]) - pv;
          const double ab = ccw(nb), aa = ccw(na);
          if (ab > wedge || aa > wedge || ab > aa + 1e-9) {
            out = true;
            if (trace)
              log::debug("pave", "wedge: corner {} of quad {} (node {}) {:.4f} {:.4f} wedge {:.4f}", c, q, v, ab, aa,
                         wedge);
          }
        }
        if (out) {
          flag(P.quad_src[q], 6);
          continue;
        }
      }
      // new edges must not cross front edges
      for (int c = 0; c < 4; ++c) {
        Handle h0 = Q[c], h1 = Q[(c + 1) % 4];
        if (h0 >= 0 && h1 >= 0 && m.on_front(h0) && (m.nxt[h0] == h1 || m.prv[h0] == h1)) continue;
        Vec2 x0 = at(h0), x1 = at(h1);
        Vec2 mid = (x0 + x1) * 0.5;
        double r = 0.5 * norm(x1 - x0) + 2.0 * m.cell;
        bool crossed = false;
        m.near(mid, r, [&](int f) {
          if (crossed) return;
          int g = m.nxt[f];
          if (f == h0 || f == h1 || g == h0 || g == h1) return;
          if (pf_segments_cross(x0, x1, m.p[f], m.p[g])) crossed = true;
        });
        if (crossed) flag(P.quad_src[q], 2);
      }
    }
    // clearance of new points to non-local fronts
    for (std::size_t i = 0; i < P.pts.size(); ++i) {
      const Vec2 x = P.pts[i];
      const double need = 0.45 * P.pt_d[i];
      const int src = P.pt_src[i];
      bool close = false;
      m.near(x, need + m.cell, [&](int f) {
        if (close || local(src, f) || local(src, m.nxt[f])) return;
        if (pf_point_segment_distance(x, m.p[f], m.p[m.nxt[f]]) < need) close = true;
      });
      if (close) flag(src, 3);
    }
    // in a small loop every node is local: new points must lie inside the loop
    if (m.loops[m.loop_of[row.R[0]]].size <= 40) {
      const int id = m.loop_of[row.R[0]];
      for (std::size_t i = 0; i < P.pts.size(); ++i) {
        if (point_in_loop(m, id, P.pts[i]) != (m.loop_area(id) > 0)) flag(P.pt_src[i], 5);
      }
    }
    // tuck moves must keep the old quads valid
    for (const auto& mv : P.moves)
      for (int q : m.nq[mv.first])
        if (m.quality_with(q, mv.first, mv.second) < opt.min_new_quality) flag(idx[mv.first]);
    if (trace && bad >= 0)
      log::debug("pave", "row of {} (circle {}) at ({:.3g}, {:.3g}): refused at {} (reason {}), angle {:.0f} deg, {} edges", k,
                 row.circle ? 1 : 0, m.p[row.R[0]].x, m.p[row.R[0]].y, bad, why, m.angle(row.R[0]) * 180 / kPi,
                 m.edge_count(row.R[0]));
    return bad;
  }

  void commit(const Row& row, const Plan& P, int id, std::vector<int>& touched) {
    const std::size_t k = row.R.size();
    std::vector<int> made(P.pts.size(), -1);
    auto node = [&](Handle h) {
      if (h >= 0) return h;
      int& n = made[-h - 1];
      if (n < 0) {
        const int src = row.R[P.pt_src[-h - 1]];
        const Vec2 x = P.pts[-h - 1];
        const double ref = opt.size_scale ? m.ref[src] * opt.size_scale(x) / opt.size_scale(m.p[src]) : m.ref[src];
        n = m.add_node(x, false, ref, m.depth[src] + 1, src);
        m.thick[n] = P.pt_d[-h - 1];
      }
      return n;
    };
    for (const auto& mv : P.moves) m.p[mv.first] = mv.second;
    for (const auto& Q : P.quads) m.add_quad(node(Q[0]), node(Q[1]), node(Q[2]), node(Q[3]));
    std::vector<int> seq;
    if (!row.circle) seq.push_back(m.prv[row.R[0]]);
    for (std::size_t i = 0; i < k; ++i)
      for (Handle h : P.off[i]) {
        int n = node(h);
        if (seq.empty() || seq.back() != n) seq.push_back(n);
      }
    if (!row.circle) seq.push_back(m.nxt[row.R[k - 1]]);
    if (row.circle && seq.size() > 1 && seq.front() == seq.back()) seq.pop_back();
    for (int n : row.R) m.loop_of[n] = -1;
    const std::size_t L = seq.size();
    if (row.circle) {
      for (std::size_t i = 0; i < L; ++i) {
        m.nxt[seq[i]] = seq[(i + 1) % L];
        m.prv[seq[(i + 1) % L]] = seq[i];
      }
      m.loops[id].head = seq[0];
      m.loops[id].size = static_cast<int>(L);
    } else {
      for (std::size_t i = 0; i + 1 < L; ++i) {
        m.nxt[seq[i]] = seq[i + 1];
        m.prv[seq[i + 1]] = seq[i];
      }
      m.loops[id].head = seq[0];
      m.loops[id].size += static_cast<int>(L) - 2 - static_cast<int>(k);
    }
    for (int n : seq) {
      m.loop_of[n] = id;
      if (m.cell_of[n] == ~0ull || m.key_of(m.p[n]) != m.cell_of[n]) m.grid_insert(n);
    }
    for (const auto& mv : P.moves) touched.push_back(mv.first);
    touched.insert(touched.end(), seq.begin(), seq.end());
  }
};

}  // namespace

bool add_row(PaveMesh& m, int id, int& cursor, const PaveFrontOptions& opt, PaveFrontStats& st,
             std::vector<int>& touched) {
  if (cursor < 0 || m.loop_of[cursor] != id) cursor = m.loops[id].head;
  std::vector<int> nodes;
  nodes.reserve(m.loops[id].size);
  {
    int n = cursor;
    do {
      nodes.push_back(n);
      n = m.nxt[n];
    } while (n != cursor);
  }
  const std::size_t n = nodes.size();
  if (n < 4) return false;
  std::vector<double> th(n);
  std::vector<Kind> kind(n);
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < n; ++i) {
    th[i] = m.angle(nodes[i]);
    RowStatus s = row_status(m, nodes[i], th[i]);
    kind[i] = s == RowStatus::End ? Kind::End : s == RowStatus::Side ? Kind::Side
              : s == RowStatus::Corner ? Kind::Corner : Kind::Reversal;
    if (kind[i] == Kind::End) ends.push_back(i);
  }
  RowBuilder B{m, opt, {}};
  // a notch (two adjacent ends) closes one quad of front: take it first
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const std::size_t i = ends[e], j = (i + 1) % n;
    if (kind[j] != Kind::End || n < 6) continue;
    Row row{{nodes[i], nodes[j]}, false, {Kind::End, Kind::End}};
    B.th = {th[i], th[j]};
    Plan P;
    if (B.plan(row, P) && B.check(row, P) < 0) {
      B.commit(row, P, id, touched);
      cursor = m.nxt[m.prv[touched.back()]];
      ++st.rows;
      return true;
    }
  }
  if (ends.size() == 1) {
    // a teardrop: the node opposite the single end (smallest angle near there) ends the row too
    std::size_t best = (ends[0] + n / 2) % n;
    for (std::size_t t = n / 2 - n / 8; t <= n / 2 + n / 8; ++t) {
      std::size_t c = (ends[0] + t) % n;
      if (th[c] < th[best]) best = c;
    }
    kind[best] = Kind::End;
    const std::size_t first = ends[0];
    ends.assign({std::min(first, best), std::max(first, best)});  // (push_back here trips GCC 12's -Warray-bounds)
  }
  auto try_row = [&](std::size_t which) -> bool {
    B.th.clear();
    Row row;
    if (ends.empty()) {
      row.circle = true;
      row.R = nodes;
      row.kind = kind;
      B.th = th;
    } else {
      const std::size_t b = ends[which], e = ends[(which + 1) % ends.size()];
      for (std::size_t i = b;; i = (i + 1) % n) {
        row.R.push_back(nodes[i]);
        row.kind.push_back(row.R.size() == 1 ? Kind::End : kind[i]);
        B.th.push_back(th[i]);
        if (i == e && row.R.size() > 1) break;
      }
      row.kind.back() = Kind::End;
    }
    const std::size_t k = row.R.size();
    auto interior = [&](std::size_t i) { return row.circle || (i > 0 && i + 1 < k); };
    Plan P;
    if (!B.plan(row, P)) return false;
    // size ratio of the new row: tucks or wedges (FASTQ adjrow.f, decided before the row is built)
    {
      double len = 0, refs = 0;
      int cnt = 0;
      for (std::size_t i = 0; i < k; ++i) {
        std::size_t j = (i + 1) % k;
        if (!interior(i) || !interior(j) || (!row.circle && j == 0)) continue;
        len += norm(B.pos(P, P.off[j].front()) - B.pos(P, P.off[i].back()));
        refs += 0.5 * (m.ref[row.R[i]] + m.ref[row.R[j]]);
        ++cnt;
      }
      const double rho = refs > 0 ? len / refs : 1.0;
      auto eligible = [&](std::size_t i, bool tuck) {
        if (!interior(i) || row.kind[i] != Kind::Side || m.fixed[row.R[i]]) return false;
        if (tuck) {
          if (m.depth[row.R[i]] < 1 || m.edge_count(row.R[i]) != 3 || B.th[i] > kPi) return false;
          for (int s : {-2, -1, 1, 2}) {
            std::size_t j = (i + k + s) % k;
            if (!row.circle && (static_cast<int>(i) + s < 0 || i + s >= k)) return false;
            if (!interior(j) || row.kind[j] != Kind::Side) return false;
          }
          return true;
        }
        if (B.th[i] < kPi) return false;
        for (int s : {-1, 1}) {
          std::size_t j = (i + k + s) % k;
          if (row.kind[j] == Kind::Corner) return false;
        }
        return true;
      };
      const bool tuck = rho < opt.tuck_ratio, wedge = rho > opt.wedge_ratio;
      if ((tuck || wedge) && cnt >= 3) {
        int want = static_cast<int>(std::lround(cnt * (tuck ? 1 - rho : rho - 1) / 2));
        want = std::clamp(want, 1, std::max(1, cnt / 4));
        const double step = static_cast<double>(k) / want;
        int done = 0;
        const std::vector<Kind> saved = row.kind;
        for (int t = 0; t < want; ++t) {
          std::size_t c = static_cast<std::size_t>(step * (t + 0.5)) % k;
          for (std::size_t off = 0; off < k / (2 * want) + 1; ++off) {
            std::size_t i1 = (c + off) % k, i2 = (c + k - off) % k;
            std::size_t pick = eligible(i1, tuck) ? i1 : eligible(i2, tuck) ? i2 : k;
            if (pick == k) continue;
            row.kind[pick] = tuck ? Kind::Tuck : Kind::Corner;
            ++done;
            break;
          }
        }
        if (done > 0) {
          Plan P2;
          if (B.plan(row, P2) && B.check(row, P2) < 0) {
            P = std::move(P2);
            (tuck ? st.tucks : st.wedges) += done;
          } else {
            row.kind = saved;
            B.plan(row, P);
          }
        }
      }
    }
    // check and shorten
    for (int attempt = 0; attempt < 64; ++attempt) {
      int bad = B.check(row, P);
      if (bad < 0) {
        B.commit(row, P, id, touched);
        cursor = row.circle ? m.loops[id].head : touched.back();
        ++st.rows;
        return true;
      }
      if (row.circle) {
        // open the circle: the failing node and the one opposite become row ends
        Row r2;
        // open the circle at the sharpest node near the problem and the sharpest one opposite
        std::size_t b = static_cast<std::size_t>(bad) % k;
        for (std::size_t t = 0; t <= (opt.open_at_sharpest ? 10u : 0u); ++t) {
          std::size_t c = (static_cast<std::size_t>(bad) + k + t - 5) % k;
          if (B.th[c] < B.th[b]) b = c;
        }
        std::size_t e = (b + k / 2) % k;
        for (std::size_t t = 0; opt.open_at_sharpest && t <= k / 4; ++t) {
          std::size_t c = (b + k / 2 + k + t - k / 8) % k;
          if (c != b && c != (b + 1) % k && c != (b + k - 1) % k && B.th[c] < B.th[e]) e = c;
        }
        std::vector<double> th2;
        for (std::size_t i = b;; i = (i + 1) % k) {
          r2.R.push_back(row.R[i]);
          r2.kind.push_back(row.kind[i] == Kind::Tuck ? Kind::Side : row.kind[i]);
          th2.push_back(B.th[i]);
          if (i == e) break;
        }
        r2.kind.front() = r2.kind.back() = Kind::End;
        row = std::move(r2);
        B.th = std::move(th2);
      } else {
        // end the row earlier, at a node that can be a row end (not a flat one)
        std::size_t last = row.R.size() - 1;
        std::size_t e = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, bad)), last - 1);
        while (e >= 1 && B.th[e] > (opt.open_at_sharpest ? 170.0 : 160.0) * kPi / 180.0) --e;
        if (e < 1) return false;
        row.R.resize(e + 1);
        row.kind.resize(e + 1);
        B.th.resize(e + 1);
        for (auto& kd : row.kind)
          if (kd == Kind::Tuck) kd = Kind::Side;
        row.kind.back() = Kind::End;
        if (row.R.size() < 2) return false;
      }
      if (!B.plan(row, P)) return false;
      if (!row.circle && row.R.size() == 2 && B.check(row, P) >= 0) return false;
    }
    return false;
  };
  const std::size_t tries = ends.empty() ? 1 : std::min<std::size_t>(ends.size(), 8);
  for (std::size_t w = 0; w < tries; ++w)
    if (try_row(w)) return true;
  // last resort: one quad on the sharpest pair of adjacent nodes (a notch), whatever their status
  if (n >= 6) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return th[x] + th[(x + 1) % n] < th[y] + th[(y + 1) % n];
    });
    for (std::size_t t = 0; t < std::min<std::size_t>(n, 24); ++t) {
      const std::size_t i = order[t], j = (i + 1) % n;
      Row row{{nodes[i], nodes[j]}, false, {Kind::End, Kind::End}};
      B.th = {th[i], th[j]};
      Plan P;
      if (B.plan(row, P) && B.check(row, P) < 0) {
        B.commit(row, P, id, touched);
        cursor = touched.back();
        ++st.rows;
        return true;
      }
    }
  }
  return false;
}

}  // namespace hexloom::surfmesh::detail
