#include "detail/surface_crossings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <unordered_map>

namespace hexloom::surfmesh::detail {
namespace {

/// The point where segment p-q passes through the interior of triangle (a, b, c), if it does (Moller-Trumbore, with a
/// margin of 1e-9 in the barycentric and segment parameters: touching at an edge or a corner does not count).
std::optional<Vec3> segment_through_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                                             const Vec3& c) {
  constexpr double eps = 1e-9;
  const Vec3 e1 = b - a, e2 = c - a, d = q - p;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  if (std::abs(det) <= 1e-14 * norm(e1) * norm(e2) * norm(d)) return std::nullopt;  // parallel to the plane
  const double f = 1 / det;
  const Vec3 s = p - a;
  const double u = f * dot(s, h);
  if (u <= eps || u >= 1 - eps) return std::nullopt;
  const Vec3 k = cross(s, e1);
  const double v = f * dot(d, k);
  if (v <= eps || u + v >= 1 - eps) return std::nullopt;
  const double t = f * dot(e2, k);
  if (t <= eps || t >= 1 - eps) return std::nullopt;
  return p + d * t;
}

/// Whether two triangles of mesh nodes cross: with no common node, an edge of one through the other's interior; with
/// one common node, the edge opposite it in one through the other (edges at the common node meet the other triangle
/// there); with a common edge, the two folded onto each other (less than 1 degree apart about that edge).
std::optional<Vec3> triangles_cross(const ModelMesh& mesh, const std::array<NodeId, 3>& a,
                                    const std::array<NodeId, 3>& b) {
  int common = 0, ia = -1, ib = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++common, ia = i, ib = j;
  const std::array<Vec3, 3> pa{mesh.position(a[0]), mesh.position(a[1]), mesh.position(a[2])};
  const std::array<Vec3, 3> pb{mesh.position(b[0]), mesh.position(b[1]), mesh.position(b[2])};
  if (common == 0) {
    for (int e = 0; e < 3; ++e) {
      if (auto h = segment_through_triangle(pa[e], pa[(e + 1) % 3], pb[0], pb[1], pb[2])) return h;
      if (auto h = segment_through_triangle(pb[e], pb[(e + 1) % 3], pa[0], pa[1], pa[2])) return h;
    }
    return std::nullopt;
  }
  if (common == 1) {
    if (auto h = segment_through_triangle(pa[(ia + 1) % 3], pa[(ia + 2) % 3], pb[0], pb[1], pb[2])) return h;
    return segment_through_triangle(pb[(ib + 1) % 3], pb[(ib + 2) % 3], pa[0], pa[1], pa[2]);
  }
  if (common == 2) {
    int ca = -1, cb = -1;  // the vertices off the common edge
    for (int i = 0; i < 3; ++i) {
      if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2]) ca = i;
      if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) cb = i;
    }
    const Vec3 p0 = pa[(ca + 1) % 3], e = normalized(pa[(ca + 2) % 3] - p0);
    Vec3 u = pa[ca] - p0, w = pb[cb] - p0;
    u = u - e * dot(u, e);
    w = w - e * dot(w, e);
    const double lu = norm(u), lw = norm(w);
    if (lu <= 0 || lw <= 0) return std::nullopt;
    if (dot(u, w) / (lu * lw) > std::cos(std::numbers::pi / 180)) return (pa[ca] + pb[cb]) * 0.5;
  }
  return std::nullopt;
}

}  // namespace

std::vector<QuadCrossing> volume_surface_crossings(const geom::Model& model, const ModelMesh& mesh, int volume,
                                                   std::size_t limit, std::size_t* outside_grid) {
  struct QuadRef {
    int surface;
    std::size_t index;
    std::array<NodeId, 4> n;
    Vec3 lo, hi;
  };
  std::vector<QuadRef> quads;
  double edge_sum = 0;
  for (int s : model.volume_surfaces(volume)) {
    auto it = mesh.surface_quads.find(s);
    if (it == mesh.surface_quads.end()) continue;
    for (std::size_t i = 0; i < it->second.size(); ++i) {
      const Quad& q = it->second[i];
      QuadRef r{s, i, {q[0], q[1], q[2], q[3]}, mesh.position(q[0]), mesh.position(q[0])};
      for (int k = 0; k < 4; ++k) {
        const Vec3 p = mesh.position(q[k]);
        r.lo = {std::min(r.lo.x, p.x), std::min(r.lo.y, p.y), std::min(r.lo.z, p.z)};
        r.hi = {std::max(r.hi.x, p.x), std::max(r.hi.y, p.y), std::max(r.hi.z, p.z)};
        edge_sum += norm(mesh.position(q[(k + 1) % 4]) - p);
      }
      quads.push_back(r);
    }
  }
  std::vector<QuadCrossing> out;
  if (quads.empty() || edge_sum <= 0) return out;
  const double cell = edge_sum / static_cast<double>(4 * quads.size());
  const auto c = [cell](double x) { return static_cast<long>(std::floor(x / cell)); };
  auto key = [](long x, long y, long z) {
    return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
           static_cast<std::uint64_t>(z & 0x1FFFFF);
  };
  // the four triangles of both diagonal splits of a quad
  static constexpr std::array<std::array<int, 3>, 4> kTri{{{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}}};
  // whether quads A and B cross (appended to `out`)
  auto test_pair = [&](const QuadRef& A, const QuadRef& B) {
    std::vector<NodeId> common;
    for (NodeId x : A.n)
      for (NodeId y : B.n)
        if (x == y) common.push_back(x);
    std::optional<Vec3> hit;
    if (common.size() >= 3) {
      // two quads sharing two edges: the node between them is in these two quads only, which fold onto each
      // other about it (a coarse quad of a cylinder closing three nodes of a rim that lies in a plane face's
      // plane, 27 degrees from the cylinder). Not at a geometric vertex where only two faces meet at a sharp
      // angle: there no refinement changes it.
      NodeId mid;
      for (NodeId m : common) {
        int edges = 0;  // edges of A from m to another common node (2 for the middle one)
        for (int k = 0; k < 4; ++k)
          if (A.n[k] == m)
            for (NodeId o : {A.n[(k + 1) % 4], A.n[(k + 3) % 4]})
              edges += std::find(common.begin(), common.end(), o) != common.end() ? 1 : 0;
        if (edges == 2) mid = m;
      }
      if (!mid.valid() || mesh.node_owner(mid).dim == 0) return;
      hit = mesh.position(mid);
    }
    for (int ta = 0; ta < 4 && !hit; ++ta)
      for (int tb = 0; tb < 4 && !hit; ++tb) {
        std::array<NodeId, 3> na{A.n[kTri[ta][0]], A.n[kTri[ta][1]], A.n[kTri[ta][2]]};
        std::array<NodeId, 3> nb{B.n[kTri[tb][0]], B.n[kTri[tb][1]], B.n[kTri[tb][2]]};
        hit = triangles_cross(mesh, na, nb);
      }
    if (!hit) return;
    out.push_back({A.surface, B.surface, A.index, B.index, A.n, B.n, *hit});
  };
  auto overlap = [](const QuadRef& A, const QuadRef& B, Vec3& lo) {
    lo = {std::max(A.lo.x, B.lo.x), std::max(A.lo.y, B.lo.y), std::max(A.lo.z, B.lo.z)};
    const Vec3 hi{std::min(A.hi.x, B.hi.x), std::min(A.hi.y, B.hi.y), std::min(A.hi.z, B.hi.z)};
    return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
  };
  // A quad much larger than the mean edge (a coarse face beside fine fillets) would fill (L / cell)^3 cells: such
  // quads stay out of the grid and are tested against every quad (they are few: their boxes span thousands of cells
  // of the mean edge)
  constexpr long kMaxCellsPerQuad = 4096;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  std::vector<std::uint32_t> big;
  for (std::uint32_t q = 0; q < quads.size(); ++q) {
    const long nx = c(quads[q].hi.x) - c(quads[q].lo.x) + 1, ny = c(quads[q].hi.y) - c(quads[q].lo.y) + 1,
               nz = c(quads[q].hi.z) - c(quads[q].lo.z) + 1;
    if (nx > kMaxCellsPerQuad || ny > kMaxCellsPerQuad || nz > kMaxCellsPerQuad || nx * ny * nz > kMaxCellsPerQuad) {
      big.push_back(q);
      continue;
    }
    for (long x = c(quads[q].lo.x); x <= c(quads[q].hi.x); ++x)
      for (long y = c(quads[q].lo.y); y <= c(quads[q].hi.y); ++y)
        for (long z = c(quads[q].lo.z); z <= c(quads[q].hi.z); ++z) grid[key(x, y, z)].push_back(q);
  }
  for (const auto& [k, members] : grid) {
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        const QuadRef& A = quads[members[i]];
        const QuadRef& B = quads[members[j]];
        Vec3 lo;
        if (!overlap(A, B, lo)) continue;
        if (key(c(lo.x), c(lo.y), c(lo.z)) != k) continue;  // each pair once: in the cell of its overlap's low corner
        test_pair(A, B);
        if (out.size() >= limit) return out;
      }
  }
  if (outside_grid) *outside_grid = big.size();
  std::vector<bool> is_big(quads.size(), false);
  for (std::uint32_t q : big) is_big[q] = true;
  for (std::uint32_t a : big)
    for (std::uint32_t b = 0; b < quads.size(); ++b) {
      if (b == a || (is_big[b] && b < a)) continue;  // a pair of big quads once
      Vec3 lo;
      if (!overlap(quads[a], quads[b], lo)) continue;
      test_pair(quads[a], quads[b]);
      if (out.size() >= limit) return out;
    }
  return out;
}

}  // namespace hexloom::surfmesh::detail
