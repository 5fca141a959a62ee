// `volume <v> scheme sphere [graded_interval <n>] [az_interval <m>] [bias <b>] [fraction <f>]`: a hex mesh of a whole
// sphere or a hollow sphere. The spherical surfaces are cubed spheres (C. Ronchi, R. Iacono, P. S. Paolucci, "The
// cubed sphere", J. Comput. Phys. 124, 1996: the equiangular grid of the six faces of a cube, m x m quads each,
// projected radially); a solid sphere has a core cube of m^3 hexes (its corners at `fraction` of the radius) and n
// radial layers from the core's surface to the sphere; a hollow sphere has n layers between its two spheres. Layer
// thicknesses grow by `bias` outward.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "named_schemes.hpp"
#include "structured.hpp"

namespace hexloom::volmesh::detail {

namespace {

struct SphereFace {
  int surface = 0;
  Vec3 centre;
  double radius = 0;
};

/// Centre and radius of a whole spherical surface (from its box, checked at an interior point).
SphereFace sphere_face(const geom::Model& model, int v, int f) {
  const char* kinds[] = {"plane", "cylinder", "cone", "sphere", "torus", "spline surface", "surface"};
  const geom::SurfaceKind kind = model.surface_kind(f);
  if (kind != geom::SurfaceKind::Sphere)
    throw MeshError(fmt::format("volume {}: scheme sphere needs a whole sphere or a hollow sphere; surface {} is a {}", v,
                                f, kinds[static_cast<int>(kind)]));
  const BBox b = model.bbox(geom::EntityType::Surface, f);
  const Vec3 ext = b.size();
  SphereFace s{f, b.center(), ext.x / 2};
  const double tol = 1e-6 * std::max(1.0, s.radius);
  const geom::Projection p = model.surface_interior_point(f);
  if (std::abs(ext.y - ext.x) > 1e-4 * ext.x || std::abs(ext.z - ext.x) > 1e-4 * ext.x ||
      std::abs(distance(p.point, s.centre) - s.radius) > 1e3 * tol)
    throw MeshError(fmt::format("volume {}: scheme sphere needs whole spheres; surface {} is a part of a sphere (a "
                                "sphere octant or other part: use scheme tetprimitive or map)",
                                v, f));
  s.radius = distance(p.point, s.centre);
  return s;
}

/// The two spheres of a hollow sphere share their centre (to 1e-6 of the larger radius).
bool concentric(const SphereFace& a, const SphereFace& b) {
  return distance(a.centre, b.centre) <= 1e-6 * std::max(a.radius, b.radius);
}

/// Cube lattice direction of integer point k in [0, m]^3: the equiangular coordinates tan(pi/4 (2k/m - 1)).
Vec3 cube_point(const std::array<int, 3>& k, int m) {
  Vec3 p;
  for (int a = 0; a < 3; ++a) p[a] = std::tan(std::numbers::pi / 4 * (2.0 * k[static_cast<std::size_t>(a)] / m - 1.0));
  return p;
}

bool on_cube_surface(const std::array<int, 3>& k, int m) {
  for (int a : k)
    if (a == 0 || a == m) return true;
  return false;
}

/// The cubed-sphere mesh of surface `s`, or (when it is meshed) its nodes matched to the cubed sphere's by position.
/// @return the node of each cube-surface lattice point.
std::map<std::array<int, 3>, NodeId> sphere_surface(const geom::Model& model, ModelMesh& mesh, int v,
                                                    const SphereFace& s, int m, std::vector<std::string>& messages) {
  std::map<std::array<int, 3>, NodeId> node;
  const bool meshed = mesh.is_meshed(GeomRef::surface(s.surface));
  std::unordered_map<long long, std::vector<NodeId>> bucket;  // existing nodes by a coarse position hash
  const double cell = s.radius / (4.0 * m);
  auto hash = [&](const Vec3& p) {
    auto q = [&](double x) { return static_cast<long long>(std::floor(x / cell)); };
    return (q(p.x) * 73856093LL) ^ (q(p.y) * 19349663LL) ^ (q(p.z) * 83492791LL);
  };
  if (meshed) {
    const auto it = mesh.surface_quads.find(s.surface);
    if (it == mesh.surface_quads.end() || it->second.size() != static_cast<std::size_t>(6 * m * m))
      throw MeshError(fmt::format("volume {}: surface {} is meshed, but not as the cubed sphere of {} x {} quads per "
                                  "cube face that this scheme sphere needs (give the same az_interval to both volumes)",
                                  v, s.surface, m, m));
    for (NodeId x : mesh.nodes_of(GeomRef::surface(s.surface))) bucket[hash(mesh.position(x))].push_back(x);
  }
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j)
      for (int k = 0; k <= m; ++k) {
        const std::array<int, 3> key{i, j, k};
        if (!on_cube_surface(key, m)) continue;
        const Vec3 p = s.centre + normalized(cube_point(key, m)) * s.radius;
        if (!meshed) {
          node[key] = mesh.add_node(p, GeomRef::surface(s.surface));
          continue;
        }
        NodeId best;
        double best_d = 1e-6 * s.radius;
        // the point may sit near a cell boundary: look in the neighbouring cells too
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              auto b = bucket.find(hash(p + Vec3{dx * cell, dy * cell, dz * cell}));
              if (b == bucket.end()) continue;
              for (NodeId x : b->second)
                if (const double d = distance(mesh.position(x), p); d < best_d) {
                  best_d = d;
                  best = x;
                }
            }
        if (!best.valid())
          throw MeshError(fmt::format("volume {}: surface {} is meshed, but its nodes are not those of the cubed sphere "
                                      "of {} x {} quads per cube face that this scheme sphere makes",
                                      v, s.surface, m, m));
        node[key] = best;
      }
  if (meshed) return node;
  // the quads, along the surface's normal (as the surface mesher orients them)
  const geom::Projection ip = model.surface_interior_point(s.surface);
  const double sense = dot(model.surface_normal(s.surface, ip.u, ip.v), ip.point - s.centre) > 0 ? 1.0 : -1.0;
  std::vector<Quad> quads;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= 1; ++side) {
      const int b = (axis + 1) % 3, d = (axis + 2) % 3;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
          auto at = [&](int ii, int jj) {
            std::array<int, 3> k{};
            k[static_cast<std::size_t>(axis)] = side * m;
            k[static_cast<std::size_t>(b)] = ii;
            k[static_cast<std::size_t>(d)] = jj;
            return node.at(k);
          };
          Quad q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          const Vec3 p0 = mesh.position(q[0]), p1 = mesh.position(q[1]), p2 = mesh.position(q[2]), p3 = mesh.position(q[3]);
          if (dot(cross(p2 - p0, p3 - p1), (p0 + p2) * 0.5 - s.centre) * sense < 0) std::swap(q[1], q[3]);
          quads.push_back(q);
        }
    }
  mesh.surface_quads[s.surface] = std::move(quads);
  messages.push_back(fmt::format("surface {}: cubed sphere, {} quads", s.surface, 6 * m * m));
  return node;
}

/// Fractions 0 = s_0 < ... < s_n = 1 of n layers, each `bias` times as thick as the one inside it.
std::vector<double> layer_fractions(int n, double bias) {
  std::vector<double> s{0.0};
  double w = 1, total = 0;
  std::vector<double> widths;
  for (int i = 0; i < n; ++i, w *= bias) {
    widths.push_back(w);
    total += w;
  }
  double acc = 0;
  for (double x : widths) s.push_back((acc += x) / total);
  s.back() = 1.0;
  return s;
}

}  // namespace

bool concentric_whole_spheres(const geom::Model& model, int v, int a, int b) {
  try {
    return concentric(sphere_face(model, v, a), sphere_face(model, v, b));
  } catch (const MeshError&) {
    return false;  // not a whole sphere
  }
}

NamedSchemeResult sphere_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v,
                                const SchemeOptions& o) {
  const std::vector<int> surfs = model.volume_surfaces(v);
  if (surfs.empty() || surfs.size() > 2)
    throw MeshError(fmt::format("volume {}: scheme sphere needs a whole sphere (one spherical surface) or a hollow "
                                "sphere (two); it has {} surfaces",
                                v, surfs.size()));
  std::vector<SphereFace> faces;
  for (int f : surfs) faces.push_back(sphere_face(model, v, f));
  std::sort(faces.begin(), faces.end(), [](const SphereFace& a, const SphereFace& b) { return a.radius > b.radius; });
  const SphereFace& outer = faces.front();
  const bool hollow = faces.size() == 2;
  if (hollow && !concentric(faces[0], faces[1]))
    throw MeshError(fmt::format("volume {}: scheme sphere needs concentric spheres; surfaces {} and {} have centres {} "
                                "apart",
                                v, faces[0].surface, faces[1].surface, distance(faces[0].centre, faces[1].centre)));
  if (!(o.fraction > 0 && o.fraction < 1))
    throw MeshError(fmt::format("volume {}: scheme sphere: fraction must be between 0 and 1, got {}", v, o.fraction));
  if (!(o.bias > 0)) throw MeshError(fmt::format("volume {}: scheme sphere: bias must be positive, got {}", v, o.bias));
  const double inner_r = hollow ? faces[1].radius : o.fraction * outer.radius;
  const double size = volume_mesh_size(model, specs, v);
  const int m = o.az_interval > 0 ? o.az_interval
                                  : std::max(1, static_cast<int>(std::lround(std::numbers::pi / 2 * outer.radius / size)));
  const int layers = o.graded_interval > 0 ? o.graded_interval
                                           : std::max(1, static_cast<int>(std::lround((outer.radius - inner_r) / size)));
  NamedSchemeResult r;
  const auto outer_nodes = sphere_surface(model, mesh, v, outer, m, r.messages);
  std::map<std::array<int, 3>, NodeId> inner_nodes;
  if (hollow) inner_nodes = sphere_surface(model, mesh, v, faces[1], m, r.messages);

  const std::unordered_map<std::uint32_t, NodeId> g2l = start_from_boundary(model, mesh, v, r);
  HexMesh& hm = r.hexes;
  auto local = [&](NodeId g) {
    auto it = g2l.find(g.v);
    if (it == g2l.end()) throw MeshError(fmt::format("volume {}: a sphere node is not on its boundary mesh", v));
    return it->second;
  };
  const GeomRef inside = GeomRef::volume(v);
  const Vec3 c = outer.centre;
  const std::vector<double> s = layer_fractions(layers, o.bias);
  // layer[l][lattice point]: l = 0 the core's surface (or the inner sphere), l = layers the sphere
  std::vector<std::map<std::array<int, 3>, NodeId>> layer(static_cast<std::size_t>(layers + 1));
  std::map<std::array<int, 3>, NodeId> core;
  const double a = inner_r / std::sqrt(3.0);  // the core cube's half-width (corners at inner_r)
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j)
      for (int k = 0; k <= m; ++k) {
        const std::array<int, 3> key{i, j, k};
        const bool surf = on_cube_surface(key, m);
        const Vec3 dir = cube_point(key, m);
        if (!hollow && !surf) core[key] = hm.add_node(c + dir * a, inside);
        if (!surf) continue;
        const Vec3 p_in = hollow ? c + normalized(dir) * inner_r : c + dir * a;
        const Vec3 p_out = c + normalized(dir) * outer.radius;
        for (int l = 0; l <= layers; ++l) {
          NodeId id;
          if (l == layers) id = local(outer_nodes.at(key));
          else if (l == 0 && hollow) id = local(inner_nodes.at(key));
          else id = hm.add_node(p_in + (p_out - p_in) * s[static_cast<std::size_t>(l)], inside);
          layer[static_cast<std::size_t>(l)][key] = id;
          if (l == 0 && !hollow) core[key] = id;
        }
      }
  if (!hollow)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
          auto at = [&](int di, int dj, int dk) { return core.at({i + di, j + dj, k + dk}); };
          Hex h{at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0), at(0, 0, 1), at(1, 0, 1), at(1, 1, 1), at(0, 1, 1)};
          hm.add_hex(positively_oriented(hm, h), inside);
        }
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= 1; ++side) {
      const int b = (axis + 1) % 3, d = (axis + 2) % 3;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
          auto key = [&](int ii, int jj) {
            std::array<int, 3> k{};
            k[static_cast<std::size_t>(axis)] = side * m;
            k[static_cast<std::size_t>(b)] = ii;
            k[static_cast<std::size_t>(d)] = jj;
            return k;
          };
          const std::array<std::array<int, 3>, 4> q{key(i, j), key(i + 1, j), key(i + 1, j + 1), key(i, j + 1)};
          for (int l = 0; l < layers; ++l) {
            const auto& lo = layer[static_cast<std::size_t>(l)];
            const auto& hi = layer[static_cast<std::size_t>(l + 1)];
            Hex h{lo.at(q[0]), lo.at(q[1]), lo.at(q[2]), lo.at(q[3]), hi.at(q[0]), hi.at(q[1]), hi.at(q[2]), hi.at(q[3])};
            hm.add_hex(positively_oriented(hm, h), inside);
          }
        }
    }
  r.method = hollow ? fmt::format("sphere: hollow, {} x {} x 6 quads per layer, {} layers", m, m, layers)
                    : fmt::format("sphere: core {}x{}x{}, {} x {} x 6 quads per layer, {} layers", m, m, m, m, m, layers);
  return r;
}

}  // namespace hexloom::volmesh::detail
