// A whole torus left to `scheme auto` (one toroidal surface without curves): its tube's cross-section is an O-grid
// (a k x k square at its centre, corners at half the tube radius, and L rings out to the tube circle, 4k intervals
// around it) revolved in N steps about the torus axis. The torus surface is the O-grid's circle revolved, a mapped
// 4k x N grid of quads with every node on the torus; the hexes are fully structured. The weave stalls on a torus and
// the fill then gives many more hexes of lower quality (docs/schemes.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "named_schemes.hpp"
#include "structured.hpp"

namespace hexloom::volmesh::detail {

namespace {

/// The torus of a toroidal surface from its parametrisation (u about the axis, v about the tube): the tube centre at
/// u is the mean of P(u, v) over v; those centres lie on a circle (centre, axis, major radius R); r is the distance
/// of P to its tube centre.
struct TorusFrame {
  Vec3 centre, axis, e1, e2;
  double R = 0, r = 0;
};

TorusFrame torus_frame(const geom::Model& model, int f) {
  const geom::UVBox b = model.surface_uv_bounds(f);
  constexpr int K = 16;
  std::vector<Vec3> tube(K);
  for (int i = 0; i < K; ++i) {
    const double u = b.u0 + (b.u1 - b.u0) * i / K;
    Vec3 s{};
    for (int j = 0; j < K; ++j) s += model.surface_point(f, u, b.v0 + (b.v1 - b.v0) * j / K);
    tube[static_cast<std::size_t>(i)] = s / K;
  }
  TorusFrame t;
  for (const Vec3& c : tube) t.centre += c;
  t.centre = t.centre / K;
  t.axis = normalized(cross(tube[0] - t.centre, tube[K / 4] - t.centre));
  t.e1 = normalized(tube[0] - t.centre);
  t.e2 = cross(t.axis, t.e1);
  for (const Vec3& c : tube) t.R += distance(c, t.centre) / K;
  double r = 0;
  for (int j = 0; j < K; ++j) r += distance(model.surface_point(f, b.u0, b.v0 + (b.v1 - b.v0) * j / K), tube[0]) / K;
  t.r = r;
  return t;
}

}  // namespace

bool is_whole_torus(const geom::Model& model, int v) {
  const std::vector<int> surfs = model.volume_surfaces(v);
  return surfs.size() == 1 && model.surface_kind(surfs[0]) == geom::SurfaceKind::Torus &&
         surfmesh::bounded_by_seams_only(model, surfs[0]);  // not a part of a torus
}

NamedSchemeResult torus_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v) {
  if (!is_whole_torus(model, v))
    throw MeshError(fmt::format("volume {}: the torus scheme needs a whole torus (one toroidal surface)", v));
  const int f = model.volume_surfaces(v).front();
  if (mesh.is_meshed(GeomRef::surface(f)))
    throw MeshError(fmt::format("volume {}: surface {} is meshed already; the torus scheme makes its own", v, f));
  const TorusFrame t = torus_frame(model, f);
  if (!(t.R > t.r && t.r > 0))
    throw MeshError(fmt::format("volume {}: surface {} is no ring torus (major {} minor {})", v, f, t.R, t.r));
  const double size = volume_mesh_size(model, specs, v);
  int k = std::max(1, static_cast<int>(std::lround(std::numbers::pi / 2 * t.r / size)));  // per quarter tube
  const double a = 0.5 * t.r / std::sqrt(2.0);  // the square's half width: its corners at half the tube radius
  const int L = std::max(1, static_cast<int>(std::lround((t.r - 0.5 * t.r) / size)));
  int N = std::max(3, static_cast<int>(std::lround(2 * std::numbers::pi * t.R / size)));
  // an automatic size follows the curvature rules of the curves (surfmesh::curvature_intervals): a quarter of the tube
  // circle, and the outer equator (radius R + r, whose chords have the largest sagitta) for the steps
  std::optional<surfmesh::SizeRequest> req = surfmesh::owners_size(model, specs.volumes, {v}, 1.0);
  if (!req) req = surfmesh::owners_size(model, specs.surfaces, {f}, 1.0);
  if (!req) req = surfmesh::fallback_size(model, specs);
  if (req->automatic) {
    const double quarter = std::numbers::pi / 2;
    k = std::max(k, surfmesh::curvature_intervals(model, specs, {v}, quarter * t.r, quarter).count());
    N = std::max(N, surfmesh::curvature_intervals(model, specs, {v}, 2 * std::numbers::pi * (t.R + t.r),
                                                  2 * std::numbers::pi).count());
  }

  // the cross-section: 2-D points (x away from the axis, y along it) and quads
  std::vector<std::array<double, 2>> pts;
  std::vector<std::array<int, 4>> quads2;
  auto sq = [&](int i, int j) { return i * (k + 1) + j; };  // square grid (i along x, j along y)
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) pts.push_back({a * (-1 + 2.0 * i / k), a * (-1 + 2.0 * j / k)});
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) quads2.push_back({sq(i, j), sq(i + 1, j), sq(i + 1, j + 1), sq(i, j + 1)});
  // the square's perimeter counter-clockwise from its corner (a, -a): 4k points, the ring's inner row
  std::vector<int> perim;
  for (int j = 0; j < k; ++j) perim.push_back(sq(k, j));
  for (int i = k; i > 0; --i) perim.push_back(sq(i, k));
  for (int j = k; j > 0; --j) perim.push_back(sq(0, j));
  for (int i = 0; i < k; ++i) perim.push_back(sq(i, 0));
  const int P = 4 * k;
  std::vector<std::vector<int>> ring(static_cast<std::size_t>(L + 1));
  ring[0] = perim;
  for (int l = 1; l <= L; ++l)
    for (int p = 0; p < P; ++p) {
      const std::array<double, 2> s = pts[static_cast<std::size_t>(perim[static_cast<std::size_t>(p)])];
      const double th = -std::numbers::pi / 4 + 2 * std::numbers::pi * p / P;
      const double w = static_cast<double>(l) / L;
      const std::array<double, 2> o{t.r * std::cos(th), t.r * std::sin(th)};
      ring[static_cast<std::size_t>(l)].push_back(static_cast<int>(pts.size()));
      pts.push_back({s[0] + (o[0] - s[0]) * w, s[1] + (o[1] - s[1]) * w});
    }
  for (int l = 0; l < L; ++l)
    for (int p = 0; p < P; ++p) {
      const auto& in = ring[static_cast<std::size_t>(l)];
      const auto& out = ring[static_cast<std::size_t>(l + 1)];
      const std::size_t p0 = static_cast<std::size_t>(p), p1 = static_cast<std::size_t>((p + 1) % P);
      quads2.push_back({in[p0], in[p1], out[p1], out[p0]});
    }
  const std::vector<int>& rim = ring[static_cast<std::size_t>(L)];

  auto place = [&](const std::array<double, 2>& q, int s) {
    const double phi = 2 * std::numbers::pi * s / N;
    return t.centre + (t.e1 * std::cos(phi) + t.e2 * std::sin(phi)) * (t.R + q[0]) + t.axis * q[1];
  };
  // the surface: the rim revolved, nodes projected onto the torus (they are on it up to the frame's accuracy)
  std::unordered_map<long long, NodeId> surface_node;  // key: rim index * N + step
  for (int p = 0; p < P; ++p)
    for (int s = 0; s < N; ++s) {
      const Vec3 at = model.project_to_surface(f, place(pts[static_cast<std::size_t>(rim[static_cast<std::size_t>(p)])], s)).point;
      surface_node[static_cast<long long>(p) * N + s] = mesh.add_node(at, GeomRef::surface(f));
    }
  std::vector<Quad> squads;
  const geom::Projection ip = model.surface_interior_point(f);
  const Vec3 nrm_ref = model.surface_normal(f, ip.u, ip.v);
  // the normal points away from the tube's centre circle (or towards it, for a reversed face): decide once
  const Vec3 tube_c = t.centre + normalized(ip.point - t.centre - t.axis * dot(ip.point - t.centre, t.axis)) * t.R;
  const double sense = dot(nrm_ref, ip.point - tube_c) > 0 ? 1.0 : -1.0;
  for (int p = 0; p < P; ++p)
    for (int s = 0; s < N; ++s) {
      auto node = [&](int pp, int ss) { return surface_node.at(static_cast<long long>(pp % P) * N + ss % N); };
      Quad q{node(p, s), node(p + 1, s), node(p + 1, s + 1), node(p, s + 1)};
      const Vec3 p0 = mesh.position(q[0]), p1 = mesh.position(q[1]), p2 = mesh.position(q[2]), p3 = mesh.position(q[3]);
      const Vec3 mid = (p0 + p2) * 0.5;
      const Vec3 rc = mid - t.centre;
      const Vec3 on_circle = t.centre + normalized(rc - t.axis * dot(rc, t.axis)) * t.R;
      if (dot(cross(p2 - p0, p3 - p1), mid - on_circle) * sense < 0) std::swap(q[1], q[3]);
      squads.push_back(q);
    }
  mesh.surface_quads[f] = std::move(squads);

  NamedSchemeResult r;
  r.messages.push_back(fmt::format("surface {}: mapped {} x {} around the torus, {} quads", f, P, N, P * N));
  const std::unordered_map<std::uint32_t, NodeId> g2l = start_from_boundary(model, mesh, v, r);
  HexMesh& hm = r.hexes;
  const GeomRef inside = GeomRef::volume(v);
  // 3-D node of 2-D point i at step s: the rim's from the surface, the others new
  std::vector<int> rim_index(pts.size(), -1);
  for (int p = 0; p < P; ++p) rim_index[static_cast<std::size_t>(rim[static_cast<std::size_t>(p)])] = p;
  std::vector<NodeId> node3(pts.size() * static_cast<std::size_t>(N));
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int s = 0; s < N; ++s) {
      NodeId id;
      if (rim_index[i] >= 0) {
        const NodeId g = surface_node.at(static_cast<long long>(rim_index[i]) * N + s);
        auto it = g2l.find(g.v);
        if (it == g2l.end()) throw MeshError(fmt::format("volume {}: a torus node is not on its boundary mesh", v));
        id = it->second;
      } else {
        id = hm.add_node(place(pts[i], s), inside);
      }
      node3[i * static_cast<std::size_t>(N) + static_cast<std::size_t>(s)] = id;
    }
  for (const auto& q : quads2)
    for (int s = 0; s < N; ++s) {
      auto at = [&](int c, int ss) {
        return node3[static_cast<std::size_t>(q[static_cast<std::size_t>(c)]) * static_cast<std::size_t>(N) +
                     static_cast<std::size_t>(ss % N)];
      };
      Hex h{at(0, s), at(1, s), at(2, s), at(3, s), at(0, s + 1), at(1, s + 1), at(2, s + 1), at(3, s + 1)};
      hm.add_hex(positively_oriented(hm, h), inside);
    }
  r.method = fmt::format("torus: O-grid {}x{} + {} rings of {}, revolved in {} steps", k, k, L, P, N);
  return r;
}

}  // namespace hexloom::volmesh::detail
