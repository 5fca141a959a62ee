/// CUBIT's circle scheme: an O-grid (a mapped centre patch and rings of quads out to the boundary) for
/// faces bounded by a single loop. The rings follow the polar grid whose cells are square when the
/// radius grows by exp(2 pi / N) per ring (the conformal spacing of the exponential map); the patch is
/// a square blended with the scaled loop so that its corners open to about 120 degrees and the three
/// quads at a patch corner share the turn (scaled Jacobian about sin 120 there, sin 90 elsewhere).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "detail/structured.hpp"
#include "hexloom/core/error.hpp"

namespace hexloom::surfmesh::detail {
namespace {

/// Share of the scaled loop in the patch boundary (the rest is the straight square between its
/// corners): 1/3 opens a quarter arc's corner from 90 to about 120 degrees.
constexpr double kRound = 0.35;
/// The patch corners stay between these fractions of the way from the centroid to the loop.
constexpr double kMinScale = 0.4, kMaxScale = 0.8;

Vec2 polygon_centroid(const std::vector<Vec2>& p) {
  // relative to the first point, for accuracy far from the origin
  const Vec2 o = p[0];
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 u = p[i] - o, v = p[(i + 1) % p.size()] - o;
    const double w = cross(u, v);
    a += w, cx += (u.x + v.x) * w, cy += (u.y + v.y) * w;
  }
  if (std::abs(a) < 1e-300) return o;
  return o + Vec2{cx / (3 * a), cy / (3 * a)};
}

/// Interior angle of the loop at node i (material on the left).
double interior_angle(const std::vector<Vec2>& p, std::size_t i) {
  const std::size_t n = p.size();
  const Vec2 in = p[i] - p[(i + n - 1) % n], out = p[(i + 1) % n] - p[i];
  return std::numbers::pi - std::atan2(cross(in, out), dot(in, out));
}

}  // namespace

std::vector<Quad> circle_loop(const SurfaceDomain& dom, ModelMesh& mesh, const BoundaryLoop& loop, double size,
                              CircleLayout* layout) {
  const std::size_t N = loop.nodes.size();
  if (N < 4 || N % 2 != 0)
    throw MeshError(fmt::format("circle surface {}: the boundary has {} intervals; scheme circle needs an even count "
                                "of at least 4",
                                dom.surface(), N));
  const int n = static_cast<int>(N);
  const int a = (n / 2 + 1) / 2, b = n / 2 - a;
  const std::vector<Vec2>& P = loop.uv;
  const Vec2 C = polygon_centroid(P);
  const double perimeter = closed_length(P);
  const double rbar = perimeter / (2 * std::numbers::pi), hb = perimeter / n;
  // the target size in domain units, by the domain's scale along the loop (1 on planes, up to 2 on
  // stereographic sphere caps)
  double perimeter3d = 0;
  for (std::size_t i = 0; i < N; ++i) perimeter3d += distance(mesh.position(loop.nodes[(i + 1) % N]), mesh.position(loop.nodes[i]));
  const double h = size > 0 && perimeter3d > 0 ? size * perimeter / perimeter3d : hb;
  // Rings: with the conformal spacing the patch corners sit at s = exp(-R hb / rbar); take the most
  // rings whose radial distance (1 - s) rbar still rounds to at least R target sizes.
  int rings = 0;
  for (int R = 1; R < 10000; ++R) {
    const double s = std::exp(-R * hb / rbar);
    if (s < kMinScale) break;
    if (std::lround((1 - s) * rbar / h) >= R) rings = R;
  }
  double s = 0;
  if (rings == 0) {  // coarse boundary or a target size far below the boundary's: the smallest patch
    s = std::clamp(std::exp(-hb / rbar), kMinScale, kMaxScale);
    rings = std::max(1, static_cast<int>(std::lround((1 - s) * rbar / h)));
  } else {
    s = std::clamp(std::exp(-rings * hb / rbar), kMinScale, kMaxScale);
  }
  // patch corner 0 at the sharpest geometric vertex (a square's corners become the patch's)
  std::size_t c0 = 0;
  double sharpest = 1e300;
  for (std::size_t i = 0; i < N; ++i)
    if (loop.vertex[i] != 0) {
      const double ang = interior_angle(P, i);
      if (ang < sharpest - 1e-9) sharpest = ang, c0 = i;
    }
  auto at = [&](std::size_t k) { return (c0 + k) % N; };  // k-th node from corner 0
  const std::array<std::size_t, 5> corner{0, static_cast<std::size_t>(a), static_cast<std::size_t>(a + b),
                                          static_cast<std::size_t>(2 * a + b), N};
  // patch boundary, indexed from corner 0: square point blended with the scaled loop
  std::vector<Vec2> inner(N);
  for (int side = 0; side < 4; ++side) {
    const std::size_t k0 = corner[side], k1 = corner[side + 1];
    double len = 0;
    std::vector<double> f(k1 - k0 + 1, 0.0);
    for (std::size_t k = k0; k < k1; ++k) f[k - k0 + 1] = len += norm(P[at(k + 1)] - P[at(k)]);
    const Vec2 A = C + (P[at(k0)] - C) * s, B = C + (P[at(k1)] - C) * s;
    for (std::size_t k = k0; k < k1; ++k) {
      const double t = len > 0 ? f[k - k0] / len : 0;
      const Vec2 square = A * (1 - t) + B * t, scaled = C + (P[at(k)] - C) * s;
      inner[k] = square * (1 - kRound) + scaled * kRound;
    }
  }
  const GeomRef owner = GeomRef::surface(dom.surface());
  // ring r = 0 (patch boundary) .. rings (the loop); radius fraction s^(1 - r / rings)
  std::vector<std::vector<NodeId>> ring(rings + 1, std::vector<NodeId>(N));
  std::vector<std::vector<Vec2>> ring_uv(rings + 1, std::vector<Vec2>(N));
  for (std::size_t k = 0; k < N; ++k) ring[rings][k] = loop.nodes[at(k)], ring_uv[rings][k] = P[at(k)];
  for (int r = 0; r < rings; ++r) {
    const double tau = (std::pow(s, 1.0 - static_cast<double>(r) / rings) - s) / (1 - s);
    for (std::size_t k = 0; k < N; ++k) ring_uv[r][k] = inner[k] + (P[at(k)] - inner[k]) * tau;
  }
  // fold check in the domain before any node is added
  if (auto fold = first_folded_ring_quad(ring_uv))
    throw MeshError(fmt::format("circle surface {}: the O-grid folds (ring {} of {}): the boundary is too far from "
                                "star-shaped about its centroid; use pave",
                                dom.surface(), fold->first + 1, rings));
  for (int r = 0; r < rings; ++r)
    for (std::size_t k = 0; k < N; ++k) ring[r][k] = mesh.add_node(dom.to3d(ring_uv[r][k]), owner);
  std::vector<Quad> quads;
  append_ring_quads(ring, quads);
  BoundaryLoop patch;
  patch.nodes = ring[0];
  patch.uv = ring_uv[0];
  patch.signed_area = signed_area(patch.uv);
  std::vector<Quad> centre = map_loop(dom, mesh, patch, {corner[0], corner[1], corner[2], corner[3]});
  quads.insert(quads.end(), centre.begin(), centre.end());
  if (layout) *layout = {a, b, rings, s};
  return quads;
}

}  // namespace hexloom::surfmesh::detail
