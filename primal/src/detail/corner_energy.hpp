#pragma once
// Per-corner energies of the hex smoothers (internal). Corner table of Verdict (smoothing-notes.md §1).
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <span>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/adjacency.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal::detail {

/// Corner c: the three nodes spanning A_c = [P_k0 - P_c, P_k1 - P_c, P_k2 - P_c] (right-handed on the unit cube).
inline constexpr int kCornerCols[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                          {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

/// A corner tet that involves local node l, and the role of l in it (-1 apex, else column index).
struct Involve {
  int corner;
  int role;
};
constexpr std::array<std::array<Involve, 4>, 8> make_involve() {
  std::array<std::array<Involve, 4>, 8> t{};
  for (int l = 0; l < 8; ++l) {
    int k = 0;
    t[l][k++] = {l, -1};
    for (int c = 0; c < 8; ++c)
      for (int r = 0; r < 3; ++r)
        if (kCornerCols[c][r] == l) t[l][k++] = {c, r};
  }
  return t;
}
inline constexpr auto kInvolve = make_involve();

/// Regularised determinant chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, cancellation-free for D < 0.
inline double chi(double d, double eps) {
  double r = std::sqrt(eps * eps + d * d);
  return d >= 0 ? 0.5 * (d + r) : eps * eps / (2.0 * (r - d));
}
inline double chi_prime(double d, double eps) { return 0.5 + 0.5 * d / std::sqrt(eps * eps + d * d); }

struct EnergyParams {
  ShapeEnergy kind = ShapeEnergy::MeanRatio;
  double theta = 0;  ///< volume-term weight
  double eps = 1e-9;
  double sj_guard = 0;  ///< > 0: a move may not lower the node's min corner SJ below min(current, sj_guard)
};

/// x^(-1/3) for a positive normal x, within 4 ulp (test CornerEnergy.InverseCubeRootIsExact): the exponent bits
/// give a first guess within 3.5 %, four Newton steps on y^-3 = x (each squares the error) the rest. Three times as
/// cheap as 1 / std::cbrt, whose glibc version splits and rebuilds the exponent (frexp, scalbn); the untangler's
/// global phase spent a third of its time there.
inline double inv_cbrt(double x) {
  double y = std::bit_cast<double>(0x553ef0ff289dd796ULL - std::bit_cast<std::uint64_t>(x) / 3);
  const double x3 = x * (1.0 / 3.0);
  for (int k = 0; k < 4; ++k) y *= 4.0 / 3.0 - x3 * (y * y * y);
  return y;
}

/// Energy of one corner with columns a[0..2], given the reciprocals of the target corner volume `s` and of the target
/// edge length squared `h2`. If `grad` is non-null, writes dE/da_k into grad[0..2]. With r = sqrt(eps^2 + D^2),
/// chi' = chi / r, and chi (r - D) = eps^2 / 2: one square root, no cube root call, few divisions.
inline double corner_energy_inv(const Vec3 a[3], double inv_s, double inv_h2, const EnergyParams& p, Vec3* grad) {
  const Vec3 c[3] = {cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1])};
  const double D = dot(a[0], c[0]) * inv_s;
  const double e2 = p.eps * p.eps;
  const double r = std::sqrt(e2 + D * D);
  const double x = D >= 0 ? 0.5 * (D + r) : e2 / (2.0 * (r - D));
  const double inv_x = D >= 0 ? 1.0 / x : 2.0 * (r - D) / e2;
  const double inv_r = 1.0 / r;  // chi' / chi
  const double g = (D * D + 1.0) * inv_x;
  double e = 0, dEdD = 0;
  Vec3 lin[3];  // dE/da_k apart from the D-dependent cofactor part
  if (p.kind == ShapeEnergy::MeanRatio) {
    const double fa = (dot(a[0], a[0]) + dot(a[1], a[1]) + dot(a[2], a[2])) * inv_h2;
    const double y = inv_cbrt(x), w = y * y;  // chi^(-2/3)
    const double f = fa * w;
    e = (1.0 - p.theta) * f;
    if (grad) {
      for (int k = 0; k < 3; ++k) lin[k] = a[k] * ((1.0 - p.theta) * 2.0 * inv_h2 * w);
      dEdD = (1.0 - p.theta) * (-2.0 / 3.0) * f * inv_r;
    }
  } else {
    const double n[3] = {dot(a[0], a[0]), dot(a[1], a[1]), dot(a[2], a[2])};
    const double fa = (n[0] + n[1] + n[2]) * inv_h2;
    const double inv_h4 = inv_h2 * inv_h2;
    const double fc = (dot(c[0], c[0]) + dot(c[1], c[1]) + dot(c[2], c[2])) * inv_h4;
    const double k2 = fa * fc * inv_x * inv_x;
    e = (1.0 - p.theta) * k2 / 9.0;
    if (grad) {
      const double w = (1.0 - p.theta) / 9.0 * inv_x * inv_x;
      for (int k = 0; k < 3; ++k) {
        Vec3 dfc{};
        for (int j = 0; j < 3; ++j)
          if (j != k) dfc += (a[k] * n[j] - a[j] * dot(a[k], a[j])) * 2.0;
        lin[k] = (a[k] * (2.0 * inv_h2) * fc + dfc * (fa * inv_h4)) * w;
      }
      dEdD = (1.0 - p.theta) / 9.0 * (-2.0) * k2 * inv_r;
    }
  }
  e += p.theta * g;
  if (grad) {
    dEdD += p.theta * (2.0 * D * inv_x - g * inv_r);
    for (int k = 0; k < 3; ++k) grad[k] = lin[k] + c[k] * (dEdD * inv_s);
  }
  return e;
}

/// Energy of one corner with columns a[0..2]; `s` = target corner volume, `h2` = target edge length squared.
/// If `grad` is non-null, writes dE/da_k into grad[0..2].
inline double corner_energy(const Vec3 a[3], double s, double h2, const EnergyParams& p, Vec3* grad) {
  return corner_energy_inv(a, 1.0 / s, 1.0 / h2, p, grad);
}

/// Symmetric 3x3 matrix helpers for the local Newton step.
struct Sym3 {
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  void add_outer(const Vec3& u, const Vec3& v, double w) {  // += w (u v^T + v u^T) / 2 ... symmetric part
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] += 0.5 * w * (u[r] * v[c] + v[r] * u[c]);
  }
  void add_diag(double w) {
    for (int r = 0; r < 3; ++r) m[r][r] += w;
  }
};

/// Energy, gradient and Hessian of one corner with respect to the displacement of one of its nodes.
/// `role` is -1 when the node is the corner's apex (all columns move by -delta), else the column index k
/// (column k moves by +delta). D = det/s is affine in the displacement, so the Hessian is exact.
inline double corner_energy_node(const Vec3 a[3], int role, double s, double h2, const EnergyParams& p, Vec3& grad,
                                 Sym3& H) {
  const Vec3 c[3] = {cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1])};
  const double D = dot(a[0], c[0]) / s;
  const double r2 = p.eps * p.eps + D * D, r = std::sqrt(r2);
  const double x = chi(D, p.eps), xp = 0.5 + 0.5 * D / r, xpp = 0.5 * p.eps * p.eps / (r2 * r);
  const Vec3 G = role < 0 ? -(c[0] + c[1] + c[2]) / s : c[role] / s;
  // Fa = |A|^2 / h2 and its derivatives.
  const double fa = (dot(a[0], a[0]) + dot(a[1], a[1]) + dot(a[2], a[2])) / h2;
  const Vec3 gfa = role < 0 ? -(a[0] + a[1] + a[2]) * (2.0 / h2) : a[role] * (2.0 / h2);
  const double hfa = (role < 0 ? 6.0 : 2.0) / h2;  // times identity
  double P, psi, psi1, psi2, w;
  Vec3 gP;
  Sym3 HP;
  if (p.kind == ShapeEnergy::MeanRatio) {
    P = fa;
    gP = gfa;
    HP.add_diag(hfa);
    const double x13 = std::cbrt(x);
    psi = 1.0 / (x13 * x13);
    psi1 = -(2.0 / 3.0) * psi / x * xp;
    psi2 = (10.0 / 9.0) * psi / (x * x) * xp * xp - (2.0 / 3.0) * psi / x * xpp;
    w = 1.0 - p.theta;
  } else {
    const double h4 = h2 * h2;
    const double fc = (dot(c[0], c[0]) + dot(c[1], c[1]) + dot(c[2], c[2])) / h4;
    Vec3 gfc{};
    Sym3 hfc;
    if (role < 0) {
      for (int j = 0; j < 3; ++j) {
        Vec3 u = a[(j + 1) % 3] - a[(j + 2) % 3];
        gfc += cross(u, c[j]) * (2.0 / h4);
        hfc.add_diag(2.0 * dot(u, u) / h4);
        hfc.add_outer(u, u, -2.0 / h4);
      }
    } else {
      const Vec3& ak = a[role];
      for (int d = 1; d <= 2; ++d) {
        const Vec3& u = a[(role + d) % 3];
        gfc += (ak * dot(u, u) - u * dot(u, ak)) * (2.0 / h4);
        hfc.add_diag(2.0 * dot(u, u) / h4);
        hfc.add_outer(u, u, -2.0 / h4);
      }
    }
    P = fa * fc;
    gP = gfa * fc + gfc * fa;
    HP = hfc;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) HP.m[i][j] *= fa;
    HP.add_diag(hfa * fc);
    HP.add_outer(gfa, gfc, 2.0);
    psi = 1.0 / (x * x);
    psi1 = -2.0 * psi / x * xp;
    psi2 = 6.0 * psi / (x * x) * xp * xp - 2.0 * psi / x * xpp;
    w = (1.0 - p.theta) / 9.0;
  }
  // Volume term g(D) = (D^2 + 1) / chi.
  const double u = D * D + 1.0;
  const double g = u / x;
  const double g1 = 2.0 * D / x - u * xp / (x * x);
  const double g2 = 2.0 / x - 4.0 * D * xp / (x * x) - u * xpp / (x * x) + 2.0 * u * xp * xp / (x * x * x);
  grad = (gP * psi + G * (P * psi1)) * w + G * (p.theta * g1);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H.m[i][j] += w * psi * HP.m[i][j];
  H.add_outer(gP, G, 2.0 * w * psi1);
  H.add_outer(G, G, w * P * psi2 + p.theta * g2);
  return w * P * psi + p.theta * g;
}

/// Per-hex target sizes (cube of the mean edge length and its square), from current positions.
struct HexTargets {
  std::vector<double> s, h2;
};
HexTargets hex_targets(const HexMesh& m);

/// Corner determinants over target volume: minimum over the hex's 8 corners.
double hex_min_corner_D(const std::vector<Vec3>& x, const Hex& h, double s);

/// Local energy of the node at `node` over its uses (positions in `x`); gradient wrt that node if `grad`.
double node_energy(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses,
                   const HexTargets& t, const EnergyParams& p, Vec3* grad);

/// Local energy, gradient and exact Hessian of node n over its uses.
double node_energy_hessian(const std::vector<Vec3>& x, const std::vector<Hex>& hexes, std::span<const NodeUse> uses,
                           const HexTargets& t, const EnergyParams& p, Vec3& grad, Sym3& H);

/// Energy of a whole hex (its 8 corners).
double hex_energy(const std::vector<Vec3>& x, const Hex& h, double s, double h2, const EnergyParams& p);


/// Relax one node by a damped Newton step with back-tracking on its local energy.
/// @return the distance moved (0 if no step was accepted).
double relax_node(std::vector<Vec3>& x, const std::vector<Hex>& hexes, const MeshAdjacency& adj, NodeId n,
                  bool sliding, const Projector& proj, const HexTargets& t, const EnergyParams& p);

}  // namespace hexloom::primal::detail
