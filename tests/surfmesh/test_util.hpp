#pragma once
// Shared checks for the surfmesh tests.
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"

namespace hexloom::surfmesh::test {

/// Signed volume enclosed by a closed quad mesh (each quad split in two triangles).
inline double enclosed_volume(const QuadMesh& qm) {
  double v = 0;
  for (const Quad& q : qm.quads()) {
    const Vec3 &a = qm.position(q[0]), &b = qm.position(q[1]), &c = qm.position(q[2]), &d = qm.position(q[3]);
    v += dot(a, cross(b, c)) / 6.0 + dot(a, cross(c, d)) / 6.0;
  }
  return v;
}

/// The closed surface mesh of a volume: valid, closed, outward, even, enclosing the volume's measure within
/// `volume_tol` (relative).
inline void expect_closed_outward(const geom::Model& m, const ModelMesh& mm, int volume, double volume_tol = 0.05) {
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  auto problems = check_valid(qm, true);
  EXPECT_TRUE(problems.empty()) << "volume " << volume << ": " << (problems.empty() ? "" : problems.front());
  EXPECT_TRUE(qm.is_closed());
  EXPECT_EQ(qm.num_quads() % 2, 0u) << "odd quad count on volume " << volume;
  double vol = enclosed_volume(qm);
  EXPECT_GT(vol, 0) << "surface mesh of volume " << volume << " is not outward";
  EXPECT_NEAR(vol, m.volume_measure(volume), volume_tol * m.volume_measure(volume));
}

/// Every node of the closed surface mesh of a volume lies on the geometry entity that owns it (vertex,
/// curve or surface) within `tol`. @return the largest distance found.
inline double max_node_distance_to_owner(const geom::Model& m, const ModelMesh& mm, int volume) {
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  double worst = 0;
  for (NodeId g : l2g) {
    const GeomRef o = mm.node_owner(g);
    const Vec3 p = mm.position(g);
    double d = 1e300;
    switch (o.dim) {
      case 0: d = distance(p, m.vertex_position(o.id)); break;
      case 1: d = m.project_to_curve(o.id, p).distance; break;
      case 2: d = m.project_to_surface(o.id, p).distance; break;
      default: break;
    }
    EXPECT_LT(d, 1e299) << "node " << g.v << " of volume " << volume << " has no geometry owner";
    worst = std::max(worst, d);
  }
  return worst;
}

/// The Done-when check on a volume: even quad count, watertight (every edge in exactly two
/// quads, valid, outward) and every node on its geometry within 1e-6 of the model size.
inline void expect_done_when(const geom::Model& m, const ModelMesh& mm, int volume, double volume_tol = 0.05) {
  expect_closed_outward(m, mm, volume, volume_tol);
  std::vector<NodeId> l2g;
  QuadMesh qm = volume_boundary_quads(m, mm, volume, l2g);
  for (std::size_t e = 0; e < qm.num_edges(); ++e)
    ASSERT_EQ(qm.edge_quads(EdgeId(e)).size(), 2u) << "volume " << volume << ": edge " << e << " not shared by two quads";
  EXPECT_LT(max_node_distance_to_owner(m, mm, volume), 1e-6 * m.model_bbox().diagonal()) << "volume " << volume;
}

/// The quarter torus of the examples (major radius 5, minor 1.5, webcut by the X and Y planes).
/// @return the volume kept under the original id.
inline int quarter_torus(geom::Model& m) {
  const int t = m.torus(5, 1.5);
  m.webcut({t}, geom::Plane::axis_plane(geom::Axis::X));
  m.webcut({t}, geom::Plane::axis_plane(geom::Axis::Y));
  return t;
}

/// The planar faces of volume v (the caps of a cylinder or a quarter torus, the faces of a brick).
inline std::vector<int> plane_faces(const geom::Model& m, int v) {
  std::vector<int> out;
  for (int s : m.volume_surfaces(v))
    if (m.surface_kind(s) == geom::SurfaceKind::Plane) out.push_back(s);
  return out;
}

/// Specs giving `surfaces` the scheme `scheme` (left unset for Auto) and nothing else.
inline MeshSpecs scheme_specs(const std::vector<int>& surfaces, Scheme scheme) {
  MeshSpecs specs;
  if (scheme != Scheme::Auto)
    for (int s : surfaces) specs.surfaces[s].scheme = scheme;
  return specs;
}

/// Specs for meshing a volume's surfaces: volume v sized `size`, `surfaces` with `scheme`.
inline MeshSpecs volume_specs(int v, double size, const std::vector<int>& surfaces, Scheme scheme) {
  MeshSpecs specs = scheme_specs(surfaces, scheme);
  specs.volumes[v].size = size;
  return specs;
}

/// Meshes surface s alone with `scheme` at the default size `size`. @return the reports (one expected).
inline std::vector<SurfaceMeshReport> mesh_alone(const geom::Model& m, ModelMesh& mm, int s, Scheme scheme,
                                                 double size) {
  MeshSpecs specs = scheme_specs({s}, scheme);
  specs.default_size = size;
  return mesh_surfaces(m, mm, specs, {s});
}

/// The scheme's name parses in lower and upper case and prints back in lower case.
inline void expect_scheme_name(Scheme scheme, const std::string& lower) {
  std::string upper = lower;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  EXPECT_EQ(parse_scheme(lower), scheme);
  EXPECT_EQ(parse_scheme(upper), scheme);
  EXPECT_EQ(to_string(scheme), lower);
}

/// The mesh of surface s alone is valid and its open boundary is exactly the curve meshes of `curves`.
inline void expect_bounded_by_curves(const ModelMesh& mm, int s, const std::vector<int>& curves,
                                     const std::string& what) {
  using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;
  auto key = [](NodeId a, NodeId b) { return a.v < b.v ? EdgeKey{a.v, b.v} : EdgeKey{b.v, a.v}; };
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads({{s, false}}, l2g);
  auto problems = check_valid(qm, false);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  std::set<EdgeKey> open, curve;
  for (std::size_t e = 0; e < qm.num_edges(); ++e)
    if (qm.edge_quads(EdgeId(e)).size() == 1) {
      const auto& ed = qm.edge(EdgeId(e));
      open.insert(key(l2g[ed.a.v], l2g[ed.b.v]));
    }
  for (int c : curves) {
    const auto& cn = mm.curve_nodes.at(c);
    for (std::size_t i = 0; i + 1 < cn.size(); ++i) curve.insert(key(cn[i], cn[i + 1]));
  }
  EXPECT_EQ(open, curve) << "the open boundary of the " << what << " is not the curve meshes";
}

/// Surface s: nothing inverted, exactly `irregular` irregular nodes, every node on the surface.
inline void expect_on_surface_uninverted(const geom::Model& m, const ModelMesh& mm, int s, std::size_t irregular) {
  SurfaceQuality q = surface_quality(m, mm, s);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.irregular_nodes, irregular);
  EXPECT_LT(q.max_distance_to_surface, 1e-6 * m.model_bbox().diagonal());
}

/// Meshing surface s alone with `specs` is refused with a MeshError naming "<scheme> surface <s>:" and
/// containing `why`; nothing is meshed.
inline void expect_scheme_refused(const geom::Model& m, const MeshSpecs& specs, int s, const std::string& scheme,
                                  const std::string& why) {
  ModelMesh mm;
  try {
    mesh_surfaces(m, mm, specs, {s});
    ADD_FAILURE() << "surface " << s << " was meshed with scheme " << scheme << " (expected a MeshError)";
  } catch (const MeshError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(scheme + " surface " + std::to_string(s) + ":"), std::string::npos) << w;
    EXPECT_NE(w.find(why), std::string::npos) << w;
  }
  EXPECT_FALSE(mm.is_meshed(GeomRef::surface(s)));
  EXPECT_TRUE(mm.surface_quads.empty());
}

}  // namespace hexloom::surfmesh::test
