// The rule from geometry of the hex search (geometry.hpp).
#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace hexloom::hexsearch::detail {

namespace {

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 add(const P3& a, const P3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
P3 scale(const P3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const P3& a) { return std::sqrt(dot(a, a)); }

/// corner k of a HEX8: its three neighbours in right-handed order (Verdict's table)
constexpr int kCorner[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
/// the face of a HEX8 that holds corner k and its neighbours i, j: the fourth node (parallelogram completion)
constexpr int kFacesOfHex[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee).
double solid_angle(const P3& a, const P3& b, const P3& c) {
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double num = dot(a, cross(b, c));
  const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * std::atan2(num, den);
}

/// Distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5, closest point).
double point_triangle_distance(const P3& p, const P3& a, const P3& b, const P3& c) {
  const P3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(ap);
  const P3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm(sub(p, add(a, scale(ab, d1 / (d1 - d3)))));
  const P3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm(sub(p, add(a, scale(ac, d2 / (d2 - d6)))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return norm(sub(p, add(b, scale(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))))));
  const double den = 1.0 / (va + vb + vc);
  return norm(sub(p, add(a, add(scale(ab, vb * den), scale(ac, vc * den)))));
}

}  // namespace

double signed_distance(const std::vector<SQuad>& quads, const std::vector<P3>& pos, const P3& p) {
  double d = 1e300, w = 0;
  for (const auto& q : quads) {
    P3 c{0, 0, 0};
    for (auto n : q) c = add(c, pos[n]);
    c = scale(c, 0.25);
    for (int k = 0; k < 4; ++k) {
      const P3& a = pos[q[static_cast<std::size_t>(k)]];
      const P3& b = pos[q[static_cast<std::size_t>((k + 1) & 3)]];
      d = std::min(d, point_triangle_distance(p, a, b, c));
      w += solid_angle(sub(a, p), sub(b, p), sub(c, p));
    }
  }
  return w / (4.0 * M_PI) > 0.5 ? d : -d;
}

double min_corner_sj(const std::array<P3, 8>& x) {
  double m = 1.0;
  for (int k = 0; k < 8; ++k) {
    const P3 e1 = sub(x[static_cast<std::size_t>(kCorner[k][0])], x[static_cast<std::size_t>(k)]);
    const P3 e2 = sub(x[static_cast<std::size_t>(kCorner[k][1])], x[static_cast<std::size_t>(k)]);
    const P3 e3 = sub(x[static_cast<std::size_t>(kCorner[k][2])], x[static_cast<std::size_t>(k)]);
    const double l = norm(e1) * norm(e2) * norm(e3);
    const double sj = l > 1e-300 ? dot(e1, cross(e2, e3)) / l : -1.0;
    m = std::min(m, sj);
  }
  return m;
}

double winding_number(const std::vector<SQuad>& quads, const std::vector<P3>& pos, const P3& p) {
  double w = 0;
  for (const auto& q : quads) {
    P3 c{0, 0, 0};
    for (auto n : q) c = add(c, pos[n]);
    c = sub(scale(c, 0.25), p);
    for (int k = 0; k < 4; ++k)
      w += solid_angle(sub(pos[q[static_cast<std::size_t>(k)]], p), sub(pos[q[static_cast<std::size_t>((k + 1) & 3)]], p), c);
  }
  // quads counter-clockwise seen from outside: the signed solid angles sum to 4 pi around an inside point
  return w / (4.0 * M_PI);
}

double place_new_nodes(const SHex& hex, std::uint32_t first_fresh, const std::vector<SQuad>& front,
                       std::vector<P3>& pos) {
  std::array<bool, 8> known{};
  std::array<P3, 8> x{};
  std::vector<int> fresh;
  double scale_len = 0;
  int known_edges = 0;
  for (int k = 0; k < 8; ++k) {
    known[static_cast<std::size_t>(k)] = hex[static_cast<std::size_t>(k)] < first_fresh;
    if (known[static_cast<std::size_t>(k)]) x[static_cast<std::size_t>(k)] = pos[hex[static_cast<std::size_t>(k)]];
    else fresh.push_back(k);
  }
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 3; ++j) {
      const int n = kCorner[k][j];
      if (known[static_cast<std::size_t>(k)] && known[static_cast<std::size_t>(n)]) {
        scale_len += norm(sub(x[static_cast<std::size_t>(k)], x[static_cast<std::size_t>(n)]));
        ++known_edges;
      }
    }
  scale_len = known_edges ? scale_len / known_edges : 1.0;
  if (fresh.empty()) {
    const double m = min_corner_sj(x);
    P3 c{0, 0, 0};
    for (const auto& p : x) c = add(c, p);
    if (m > 0 && std::abs(winding_number(front, pos, scale(c, 0.125)) - 1.0) > 0.5) return -2;
    return m;
  }
  // first guess: parallelogram completion in the faces, repeated until every new node has a position
  std::array<bool, 8> have = known;
  for (int round = 0; round < 4; ++round)
    for (int k : fresh) {
      if (have[static_cast<std::size_t>(k)]) continue;
      for (const auto& f : kFacesOfHex) {
        int at = -1;
        for (int i = 0; i < 4; ++i)
          if (f[i] == k) at = i;
        if (at < 0) continue;
        const int i = f[(at + 1) & 3], o = f[(at + 2) & 3], j = f[(at + 3) & 3];
        if (have[static_cast<std::size_t>(i)] && have[static_cast<std::size_t>(o)] && have[static_cast<std::size_t>(j)]) {
          x[static_cast<std::size_t>(k)] = sub(add(x[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(j)]), x[static_cast<std::size_t>(o)]);
          have[static_cast<std::size_t>(k)] = true;
          break;
        }
      }
    }
  // the bottom face alone known (one-quad move): offset it inward along its normal by the mean edge length
  for (int k : fresh)
    if (!have[static_cast<std::size_t>(k)]) {
      const P3 n = cross(sub(x[2], x[0]), sub(x[3], x[1]));  // bottom (0,1,2,3) counter-clockwise seen from the top
      const double ln = norm(n);
      const P3 up = ln > 0 ? scale(n, scale_len / ln) : P3{0, 0, scale_len};
      for (int b = 0; b < 4; ++b) x[static_cast<std::size_t>(b + 4)] = known[static_cast<std::size_t>(b + 4)] ? x[static_cast<std::size_t>(b + 4)] : add(x[static_cast<std::size_t>(b)], up);
      break;
    }
  // objective: the smallest corner Jacobian, every new node inside the region
  // a new node keeps a margin from the surface (else the region left has a sliver no later hex can fill well).
  // The local search maximises a soft minimum (-log sum exp(-beta v) / beta) of the 8 corner Jacobians and one
  // term per new node for its margin, so that ties between equally bad terms do not stall it; the move is judged
  // by the hard minimum (value()).
  const double margin = 0.15 * scale_len;
  constexpr double beta = 30.0;
  auto corners = [&](const std::array<P3, 8>& y, std::array<double, 8>& c) {
    for (int k = 0; k < 8; ++k) {
      const P3 e1 = sub(y[static_cast<std::size_t>(kCorner[k][0])], y[static_cast<std::size_t>(k)]);
      const P3 e2 = sub(y[static_cast<std::size_t>(kCorner[k][1])], y[static_cast<std::size_t>(k)]);
      const P3 e3 = sub(y[static_cast<std::size_t>(kCorner[k][2])], y[static_cast<std::size_t>(k)]);
      const double l = norm(e1) * norm(e2) * norm(e3);
      c[static_cast<std::size_t>(k)] = l > 1e-300 ? dot(e1, cross(e2, e3)) / l : -1.0;
    }
  };
  auto soft = [&](const double* v, std::size_t n) {
    double lo = 1e300;
    for (std::size_t i = 0; i < n; ++i) lo = std::min(lo, v[i]);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += std::exp(-beta * (v[i] - lo));
    return lo - std::log(sum) / beta;
  };
  // soft objective; returns -inf-ish early when the corner part alone cannot beat `bar`
  auto soft_value = [&](const std::array<P3, 8>& y, double bar = -1e300) {
    std::array<double, 12> t{};
    std::array<double, 8> c{};
    corners(y, c);
    for (int k = 0; k < 8; ++k) t[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k)];
    const double sc = soft(t.data(), 8);
    if (sc <= bar) return sc;
    std::size_t n = 8;
    for (int k : fresh) {
      const double d = signed_distance(front, pos, y[static_cast<std::size_t>(k)]);
      t[n++] = 0.3 + (d - margin) / margin;
    }
    return soft(t.data(), n);
  };
  auto value = [&](const std::array<P3, 8>& y) {
    double v = min_corner_sj(y);
    for (int k : fresh) {
      const double d = signed_distance(front, pos, y[static_cast<std::size_t>(k)]);
      if (d < margin) v = std::min(v, d < 0 ? -2.0 : -1.0 + d / margin);
    }
    return v;
  };
  // deterministic pattern search over the new nodes' coordinates, from the guess and shrunken/grown copies
  const double factors[3] = {1.0, 0.6, 1.4};
  std::array<P3, 8> overall = x;
  double overall_v = -3;
  for (double fct : factors) {
    std::array<P3, 8> y = x;
    if (fct != 1.0) {
      P3 c{0, 0, 0};
      int nk = 0;
      for (int k = 0; k < 8; ++k)
        if (known[static_cast<std::size_t>(k)]) { c = add(c, x[static_cast<std::size_t>(k)]); ++nk; }
      c = scale(c, 1.0 / nk);
      for (int k : fresh) y[static_cast<std::size_t>(k)] = add(c, scale(sub(x[static_cast<std::size_t>(k)], c), fct));
    }
    double sv = soft_value(y);
    for (double step = 0.25 * scale_len; step > 0.004 * scale_len; step *= 0.5) {
      bool improved = true;
      for (int pass = 0; improved && pass < 200; ++pass) {
        improved = false;
        for (int k : fresh)
          for (int d = 0; d < 3; ++d)
            for (double s : {step, -step}) {
              std::array<P3, 8> z = y;
              z[static_cast<std::size_t>(k)][static_cast<std::size_t>(d)] += s;
              const double vz = soft_value(z, sv + 1e-9);
              if (vz > sv + 1e-9) { y = z; sv = vz; improved = true; }
            }
      }
    }
    double v = value(y);
    // inside the region?
    bool inside = true;
    for (int k : fresh) {
      if (std::abs(winding_number(front, pos, y[static_cast<std::size_t>(k)]) - 1.0) > 0.5) { inside = false; break; }
    }
    if (inside) {
      P3 c{0, 0, 0};
      for (const auto& p : y) c = add(c, p);
      inside = std::abs(winding_number(front, pos, scale(c, 0.125)) - 1.0) <= 0.5;
    }
    if (!inside) v = std::min(v, -2.0);
    if (v > overall_v) { overall_v = v; overall = y; }
    if (overall_v > 0.5) break;
  }
  for (int k : fresh) pos[hex[static_cast<std::size_t>(k)]] = overall[static_cast<std::size_t>(k)];
  return overall_v;
}

}  // namespace hexloom::hexsearch::detail
