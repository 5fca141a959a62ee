// Bezier (Bernstein) bounds of the HEX8 Jacobian determinant with adaptive subdivision (see validity.hpp).
#include "hexloom/primal/validity.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace hexloom::primal {

namespace {
// det J of the trilinear map at parametric (u, v, w) in [0,1]^3 (node order of hexloom::hexdesc).
double det_j(const quality::HexCoords& p, double u, double v, double w) {
  const double U[2] = {1 - u, u}, V[2] = {1 - v, v}, W[2] = {1 - w, w};
  static constexpr int bits[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  Vec3 du{}, dv{}, dw{};
  for (int i = 0; i < 8; ++i) {
    const int a = bits[i][0], b = bits[i][1], c = bits[i][2];
    const double su = a ? 1 : -1, sv = b ? 1 : -1, sw = c ? 1 : -1;
    du += p[i] * (su * V[b] * W[c]);
    dv += p[i] * (sv * U[a] * W[c]);
    dw += p[i] * (sw * U[a] * V[b]);
  }
  return dot(du, cross(dv, dw));
}

struct Box {
  double u0, u1, v0, v1, w0, w1;
};

// Bernstein coefficients of the triquadratic det J on a sub-box, from its 27 samples.
std::array<double, 27> bernstein(const quality::HexCoords& p, const Box& b, double& corner_min) {
  std::array<double, 27> f;
  const double us[3] = {b.u0, 0.5 * (b.u0 + b.u1), b.u1}, vs[3] = {b.v0, 0.5 * (b.v0 + b.v1), b.v1},
               ws[3] = {b.w0, 0.5 * (b.w0 + b.w1), b.w1};
  auto at = [](int i, int j, int k) { return (k * 3 + j) * 3 + i; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) f[at(i, j, k)] = det_j(p, us[i], vs[j], ws[k]);
  corner_min = std::numeric_limits<double>::max();
  for (int k : {0, 2})
    for (int j : {0, 2})
      for (int i : {0, 2}) corner_min = std::min(corner_min, f[at(i, j, k)]);
  // Quadratic Lagrange (0, 1/2, 1) -> Bernstein along each axis: b1 = 2 f(1/2) - (f(0) + f(1)) / 2.
  for (int axis = 0; axis < 3; ++axis)
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        int idx[3];
        for (int t = 0; t < 3; ++t) {
          int ijk[3];
          ijk[axis] = t;
          ijk[(axis + 1) % 3] = a;
          ijk[(axis + 2) % 3] = c;
          idx[t] = at(ijk[0], ijk[1], ijk[2]);
        }
        f[idx[1]] = 2 * f[idx[1]] - 0.5 * (f[idx[0]] + f[idx[2]]);
      }
  return f;
}

HexValidity check_box(const quality::HexCoords& p, const Box& b, int depth, double& min_sample, double* min_coef) {
  double cmin = 0;
  auto c = bernstein(p, b, cmin);
  min_sample = std::min(min_sample, cmin);
  double bmin = *std::min_element(c.begin(), c.end());
  if (min_coef) *min_coef = bmin;
  if (cmin <= 0) return HexValidity::Invalid;
  if (bmin > 0) return HexValidity::Valid;
  if (depth == 0) return HexValidity::Undetermined;
  const double um = 0.5 * (b.u0 + b.u1), vm = 0.5 * (b.v0 + b.v1), wm = 0.5 * (b.w0 + b.w1);
  HexValidity result = HexValidity::Valid;
  for (int s = 0; s < 8; ++s) {
    Box sb{s & 1 ? um : b.u0, s & 1 ? b.u1 : um, s & 2 ? vm : b.v0, s & 2 ? b.v1 : vm,
           s & 4 ? wm : b.w0, s & 4 ? b.w1 : wm};
    HexValidity r = check_box(p, sb, depth - 1, min_sample, nullptr);
    if (r == HexValidity::Invalid) return r;
    if (r == HexValidity::Undetermined) result = r;
  }
  return result;
}
}  // namespace

JacobianCheck hex_jacobian_check(const quality::HexCoords& p, int max_depth) {
  JacobianCheck r;
  r.min_sample = std::numeric_limits<double>::max();
  r.validity = check_box(p, {0, 1, 0, 1, 0, 1}, max_depth, r.min_sample, &r.min_coefficient);
  return r;
}

ValidityReport check_jacobians(const HexMesh& m, int max_depth) {
  ValidityReport r;
  quality::HexCoords c;
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    for (int i = 0; i < 8; ++i) c[i] = m.position(m.hex(h)[i]);
    switch (hex_jacobian_check(c, max_depth).validity) {
      case HexValidity::Valid: ++r.valid; break;
      case HexValidity::Invalid: ++r.invalid; r.invalid_hexes.push_back(h); break;
      case HexValidity::Undetermined: ++r.undetermined; r.undetermined_hexes.push_back(h); break;
    }
  }
  return r;
}

}  // namespace hexloom::primal
