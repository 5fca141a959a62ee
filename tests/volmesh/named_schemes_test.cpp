// The schemes users name, through volmesh::mesh_volumes: tetprimitive (a tet, a sphere octant), sphere (whole and
// hollow), tetmesh and trimesh (Netgen's tets inside the triangulated surface, next to a hex neighbour), polyhedron
// (refused); counts, volumes against the analytic values, node positions on the geometry, and the errors.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "hexloom/volmesh/tri_tet.hpp"

using namespace hexloom;
using volmesh::VolumeScheme;

namespace {

constexpr double kPi = std::numbers::pi;

struct Case {
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  volmesh::Options opts;
  volmesh::Result run(int v, VolumeScheme scheme, volmesh::SchemeOptions so = {}) {
    volmesh::VolumeRequest rq{v, scheme};
    rq.scheme_options = so;
    return volmesh::mesh_volumes(model, mesh, specs, {rq}, opts);
  }
  std::string error(int v, VolumeScheme scheme, volmesh::SchemeOptions so = {}) {
    volmesh::Result r = run(v, scheme, so);
    EXPECT_FALSE(r.ok());
    return r.volumes.empty() ? std::string() : r.volumes.back().report.error;
  }
};

/// Signed volume of a hex by its faces split about their centres (exact for planar faces).
double hex_volume(const HexMesh& m, const Hex& h) {
  Vec3 c{};
  for (NodeId n : h) c += m.position(n);
  c = c / 8;
  double v = 0;
  for (const auto& f : hexdesc::face_nodes) {
    Vec3 fc{};
    for (int k = 0; k < 4; ++k) fc += m.position(h[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])]) / 4;
    for (int k = 0; k < 4; ++k)
      v += dot(fc - c, cross(m.position(h[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])]) - c,
                             m.position(h[static_cast<std::size_t>(f[static_cast<std::size_t>((k + 1) % 4)])]) - c)) /
           6;
  }
  return v;
}

double mesh_volume(const HexMesh& m) {
  double v = 0;
  for (const Hex& h : m.hexes()) v += hex_volume(m, h);
  return v;
}

/// The volume's result is valid, bounded by its surface mesh, stored, with no inverted hex.
void expect_valid(const Case& s, const volmesh::VolumeResult& r) {
  ASSERT_TRUE(r.report.error.empty()) << r.report.error;
  const auto errs = check_valid(r.hexes, &r.boundary, true);
  EXPECT_TRUE(errs.empty()) << errs.front();
  EXPECT_EQ(primal::count_inverted(r.hexes).inverted, 0u);
  EXPECT_EQ(s.mesh.volume_hexes.at(r.report.volume).size(), r.hexes.num_hexes());
  EXPECT_EQ(r.report.messages.back().text.rfind(fmt::format("Volume {} meshed: ", r.report.volume), 0), 0u);
}

TEST(Tetprimitive, ATetIsFourHexesAtTheMinimumInterval) {
  Case s;
  const int v = s.model.pyramid(2, 3, 1, 0);  // a tet: equilateral base of circumradius 1, apex 2 above
  s.specs.volumes[v].intervals = 2;
  volmesh::Result r = s.run(v, VolumeScheme::Tetprimitive);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.report.scheme, VolumeScheme::Tetprimitive);
  EXPECT_EQ(vr.hexes.num_hexes(), 4u);
  EXPECT_EQ(vr.boundary.num_quads(), 12u);  // three per surface
  EXPECT_EQ(vr.hexes.num_nodes(), 15u);     // 4 vertices, 6 midpoints, 4 surface centroids, the centre
  for (int f : s.model.volume_surfaces(v)) EXPECT_EQ(s.mesh.surface_quads.at(f).size(), 3u);
  const double analytic = 3 * std::sqrt(3.0) / 4 * 2 / 3;  // base area * height / 3
  EXPECT_NEAR(mesh_volume(vr.hexes), analytic, 1e-6 * analytic);
  EXPECT_NEAR(s.model.volume_measure(v), analytic, 1e-6 * analytic);
}

TEST(Tetprimitive, LargerIntervalsGiveFourStructuredBlocks) {
  Case s;
  const int v = s.model.pyramid(2, 3, 1, 0);
  s.specs.volumes[v].intervals = 6;  // n = 3 per half curve
  volmesh::Result r = s.run(v, VolumeScheme::Tetprimitive);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 4u * 27);
  EXPECT_EQ(vr.boundary.num_quads(), 4u * 3 * 9);
  EXPECT_EQ(vr.report.method, "tetprimitive: 4 blocks of 3x3x3");
  const double analytic = 3 * std::sqrt(3.0) / 4 * 2 / 3;
  EXPECT_NEAR(mesh_volume(vr.hexes), analytic, 1e-6 * analytic);
}

TEST(Tetprimitive, ASphereOctantHasItsNodesOnTheSphere) {
  Case s;
  geom::SphereOptions o;
  o.x = o.y = o.z = 1;
  const int v = s.model.sphere(1.0, o);
  s.specs.volumes[v].intervals = 8;
  volmesh::Result r = s.run(v, VolumeScheme::Tetprimitive);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 4u * 64);
  int spherical = 0;
  for (int f : s.model.volume_surfaces(v)) {
    if (s.model.surface_kind(f) != geom::SurfaceKind::Sphere) continue;
    ++spherical;
    for (NodeId n : s.mesh.nodes_of(GeomRef::surface(f))) EXPECT_NEAR(norm(s.mesh.position(n)), 1.0, 1e-7);
  }
  EXPECT_EQ(spherical, 1);
  // the faceted octant: measured 0.51489 against pi/6 = 0.52360 (-1.7 %) at 8 intervals per curve (hexcheck.py)
  const double analytic = kPi / 6;
  EXPECT_NEAR(mesh_volume(vr.hexes), analytic, 0.025 * analytic);
  EXPECT_GT(primal::count_inverted(vr.hexes).min_sj, 0.2);
}

TEST(Tetprimitive, NeighboursShareTheirSurfaceMesh) {
  Case s;
  geom::SphereOptions a, b;
  a.x = a.y = a.z = 1;
  b.x = -1;
  b.y = b.z = 1;
  const int v1 = s.model.sphere(1.0, a), v2 = s.model.sphere(1.0, b);
  ASSERT_EQ(s.model.merge_all() > 0, true);
  s.specs.volumes[v1].intervals = s.specs.volumes[v2].intervals = 4;
  ASSERT_TRUE(s.run(v1, VolumeScheme::Tetprimitive).ok());
  volmesh::Result r = s.run(v2, VolumeScheme::Tetprimitive);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  expect_valid(s, r.volumes.front());
  EXPECT_EQ(s.mesh.volume_hexes.at(v2).size(), 32u);
}

TEST(Tetprimitive, OtherVolumesAndOddIntervalsAreClearErrors) {
  Case s;
  const int brick = s.model.brick(1, 1, 1);
  std::string e = s.error(brick, VolumeScheme::Tetprimitive);
  EXPECT_NE(e.find("volume 1: scheme tetprimitive needs a volume bounded by four three-sided surfaces"), std::string::npos)
      << e;
  EXPECT_NE(e.find("it has 6 surfaces"), std::string::npos) << e;
  EXPECT_FALSE(s.mesh.is_meshed(GeomRef::volume(brick)));
  Case t;
  const int tet = t.model.pyramid(2, 3, 1, 0);
  const int c = t.model.volume_curves(tet).front();
  t.specs.curves[c].intervals = 3;
  t.specs.curves[c].hard = true;
  e = t.error(tet, VolumeScheme::Tetprimitive);
  EXPECT_NE(e.find("needs the same even interval count on its six curves"), std::string::npos) << e;
  EXPECT_NE(e.find(fmt::format("curve {} has the hard count 3", c)), std::string::npos) << e;
}

TEST(SphereScheme, AWholeSphereIsACoreAndLayers) {
  Case s;
  const int v = s.model.sphere(2.0);
  volmesh::SchemeOptions o;
  o.az_interval = 4;
  o.graded_interval = 3;
  volmesh::Result r = s.run(v, VolumeScheme::Sphere, o);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 64u + 6 * 16 * 3);
  EXPECT_EQ(vr.boundary.num_quads(), 6u * 16);
  EXPECT_EQ(vr.hexes.num_nodes(), 5u * 5 * 5 + 3u * (6 * 16 + 2));  // the core lattice, three shells of 98 nodes
  for (NodeId n : s.mesh.nodes_of(GeomRef::surface(s.model.volume_surfaces(v).front())))
    EXPECT_NEAR(norm(s.mesh.position(n)), 2.0, 1e-9);
  // 96 flat quads on the sphere: measured 31.33 against 33.51 (-6.5 %, hexcheck.py)
  const double analytic = 4.0 / 3 * kPi * 8;
  EXPECT_NEAR(mesh_volume(vr.hexes), analytic, 0.08 * analytic);
  EXPECT_LT(mesh_volume(vr.hexes), analytic);  // inscribed
  EXPECT_GT(primal::count_inverted(vr.hexes).min_sj, 0.3);
}

TEST(SphereScheme, AHollowSphereIsLayersAndConvergesToItsVolume) {
  Case s;
  geom::SphereOptions so;
  so.inner_radius = 1;
  const int v = s.model.sphere(2.0, so);
  volmesh::SchemeOptions o;
  o.az_interval = 12;
  o.graded_interval = 4;
  volmesh::Result r = s.run(v, VolumeScheme::Sphere, o);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 6u * 144 * 4);
  EXPECT_EQ(vr.boundary.num_quads(), 2u * 6 * 144);
  const double analytic = 4.0 / 3 * kPi * (8 - 1);  // measured 29.102 against 29.322 (-0.75 %, hexcheck.py)
  EXPECT_NEAR(mesh_volume(vr.hexes), analytic, 0.01 * analytic);
  EXPECT_GT(primal::count_inverted(vr.hexes).min_sj, 0.5);
}

TEST(SphereScheme, ACoreAndAShellShareTheSphereBetweenThem) {
  Case s;
  const int core = s.model.sphere(1.0);
  geom::SphereOptions so;
  so.inner_radius = 1;
  const int shell = s.model.sphere(2.0, so);
  ASSERT_GT(s.model.merge_all(), 0);
  volmesh::SchemeOptions o;
  o.az_interval = 4;
  o.graded_interval = 2;
  ASSERT_TRUE(s.run(core, VolumeScheme::Sphere, o).ok());
  volmesh::Result r = s.run(shell, VolumeScheme::Sphere, o);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  expect_valid(s, r.volumes.front());
  // the shell's inner nodes are the core's surface nodes
  std::set<std::uint32_t> core_nodes, shell_nodes;
  for (const Hex& h : s.mesh.volume_hexes.at(core))
    for (NodeId n : h) core_nodes.insert(n.v);
  for (const Hex& h : s.mesh.volume_hexes.at(shell))
    for (NodeId n : h) shell_nodes.insert(n.v);
  std::size_t common = 0;
  for (auto n : shell_nodes) common += core_nodes.count(n);
  EXPECT_EQ(common, 6u * 16 + 2);
  // another az_interval on the shell cannot use the core's surface mesh
  Case t;
  const int c2 = t.model.sphere(1.0);
  const int s2 = t.model.sphere(2.0, so);
  ASSERT_GT(t.model.merge_all(), 0);
  ASSERT_TRUE(t.run(c2, VolumeScheme::Sphere, o).ok());
  o.az_interval = 6;
  const std::string e = t.error(s2, VolumeScheme::Sphere, o);
  EXPECT_NE(e.find("not as the cubed sphere of 6 x 6 quads per cube face"), std::string::npos) << e;
}

TEST(SphereScheme, OtherVolumesAreClearErrors) {
  Case s;
  const int v = s.model.brick(1, 1, 1);
  std::string e = s.error(v, VolumeScheme::Sphere);
  EXPECT_NE(e.find("volume 1: scheme sphere needs a whole sphere (one spherical surface) or a hollow sphere (two); it "
                   "has 6 surfaces"),
            std::string::npos)
      << e;
  Case t;
  geom::SphereOptions o;
  o.z = 1;
  const int hemi = t.model.sphere(1.0, o);
  e = t.error(hemi, VolumeScheme::Sphere);
  EXPECT_NE(e.find("is a part of a sphere"), std::string::npos) << e;

}

TEST(Polyhedron, IsRefusedWithAClearError) {
  Case s;
  const int v = s.model.brick(1, 1, 1);
  const std::string e = s.error(v, VolumeScheme::Polyhedron);
  EXPECT_NE(e.find("volume 1: scheme polyhedron"), std::string::npos) << e;
  EXPECT_NE(e.find("not available in hexloom"), std::string::npos) << e;
}

double tets_volume(const ModelMesh& m, int v, double* min_shape = nullptr) {
  double sum = 0, mn = 1;
  for (const Tet& t : m.volume_tets.at(v)) {
    const std::array<Vec3, 4> x{m.position(t[0]), m.position(t[1]), m.position(t[2]), m.position(t[3])};
    sum += dot(cross(x[1] - x[0], x[2] - x[0]), x[3] - x[0]) / 6;
    mn = std::min(mn, volmesh::tet_shape(x));
  }
  if (min_shape) *min_shape = mn;
  return sum;
}

TEST(Tetmesh, ABrickIsFilledWithPositiveTetsInsideItsTriangles) {
  Case s;
  const int v = s.model.brick(2, 1, 1);
  s.specs.volumes[v].size = 0.25;
  volmesh::Result r = s.run(v, VolumeScheme::Tetmesh);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  EXPECT_EQ(r.volumes.front().report.scheme, VolumeScheme::Tetmesh);
  ASSERT_TRUE(s.mesh.volume_tets.count(v));
  EXPECT_FALSE(s.mesh.volume_hexes.count(v));
  EXPECT_TRUE(s.mesh.is_meshed(GeomRef::volume(v)));
  double min_shape = 0;
  EXPECT_NEAR(tets_volume(s.mesh, v, &min_shape), 2.0, 1e-9);
  EXPECT_GT(min_shape, 0.1);
  // every surface is triangles: its 8x4 (or 4x4) quads split in two
  for (int f : s.model.volume_surfaces(v)) {
    EXPECT_FALSE(s.mesh.surface_quads.count(f));
    ASSERT_TRUE(s.mesh.surface_tris.count(f));
  }
  EXPECT_EQ(s.mesh.surface_tris.at(1).size(), 2u * 8 * 4);
  // the tets' boundary faces are exactly the surface triangles
  std::map<std::array<std::uint32_t, 3>, int> faces;
  for (const Tet& t : s.mesh.volume_tets.at(v))
    for (auto f : {std::array{t[0], t[1], t[3]}, std::array{t[1], t[2], t[3]}, std::array{t[0], t[3], t[2]},
                   std::array{t[0], t[2], t[1]}}) {
      std::array<std::uint32_t, 3> k{f[0].v, f[1].v, f[2].v};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  std::size_t boundary = 0, tris = 0;
  for (auto& [k, n] : faces) {
    EXPECT_LE(n, 2);
    boundary += n == 1;
  }
  for (int f : s.model.volume_surfaces(v)) tris += s.mesh.surface_tris.at(f).size();
  EXPECT_EQ(boundary, tris);
  s.mesh.delete_mesh(GeomRef::volume(v));
  EXPECT_FALSE(s.mesh.is_meshed(GeomRef::volume(v)));
}

TEST(Tetmesh, TetsShareTheNodesOfAHexNeighbour) {
  Case s;
  const int a = s.model.brick(1, 1, 1);
  const int b = s.model.brick(1, 1, 1);
  s.model.move({b}, {1, 0, 0});
  ASSERT_GT(s.model.merge_all(), 0);
  s.specs.default_size = 0.25;
  ASSERT_TRUE(s.run(a, VolumeScheme::Map).ok());
  volmesh::Result r = s.run(b, VolumeScheme::Tetmesh);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  EXPECT_NE(r.volumes.front().report.method.find("1 quad-meshed surface split"), std::string::npos)
      << r.volumes.front().report.method;
  // the shared surface keeps its quads, and every one of their nodes is a tet node
  int shared = 0;
  for (int f : s.model.volume_surfaces(b))
    if (s.model.surface_volumes(f).size() == 2) shared = f;
  ASSERT_NE(shared, 0);
  EXPECT_EQ(s.mesh.surface_quads.at(shared).size(), 16u);
  std::set<std::uint32_t> tet_nodes;
  for (const Tet& t : s.mesh.volume_tets.at(b))
    for (NodeId n : t) tet_nodes.insert(n.v);
  for (NodeId n : s.mesh.nodes_of(GeomRef::surface(shared))) EXPECT_TRUE(tet_nodes.count(n.v));
  EXPECT_NEAR(tets_volume(s.mesh, b), 1.0, 1e-9);
  // a hex scheme next to the triangulated surfaces of the tet volume is refused clearly
  const int c = s.model.brick(1, 1, 1);
  s.model.move({c}, {2, 0, 0});
  ASSERT_GT(s.model.merge_all(), 0);
  const std::string e = s.error(c, VolumeScheme::Tetprimitive);
  EXPECT_NE(e.find("is meshed with triangles"), std::string::npos) << e;
}

TEST(Trimesh, SplitsEveryQuadAlongItsShorterDiagonal) {
  Case s;
  const int v = s.model.brick(1, 1, 1);
  (void)v;
  s.specs.surfaces[1].intervals = 3;
  const auto reps = volmesh::trimesh_surfaces(s.model, s.mesh, s.specs, {1});
  ASSERT_EQ(reps.size(), 1u);
  EXPECT_EQ(reps[0].quads_split, 9u);
  EXPECT_EQ(s.mesh.surface_tris.at(1).size(), 18u);
  EXPECT_FALSE(s.mesh.surface_quads.count(1));
  double area = 0;
  for (const Tri& t : s.mesh.surface_tris.at(1)) {
    const Vec3 n = cross(s.mesh.position(t[1]) - s.mesh.position(t[0]), s.mesh.position(t[2]) - s.mesh.position(t[0]));
    EXPECT_GT(n.z, 0);  // surface 1 is the +z face: its triangles face +z
    area += norm(n) / 2;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
  EXPECT_THROW(volmesh::trimesh_surfaces(s.model, s.mesh, s.specs, {99}), GeometryError);
}

}  // namespace

namespace {

TEST(VolumeSubmap, AnLBlockIsItsBoxesOnOneLattice) {
  Case s;
  const int a = s.model.brick(2, 2, 1);
  const int b = s.model.brick(1, 1, 1);
  s.model.move({b}, {0.5, 0.5, 0});
  s.model.subtract({b}, {a});
  s.specs.volumes[a].size = 0.5;
  volmesh::Result r = s.run(a, VolumeScheme::Submap);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 4u * 4 * 2 - 2 * 2 * 2);
  EXPECT_NEAR(mesh_volume(vr.hexes), 3.0, 1e-12);
  EXPECT_NEAR(primal::count_inverted(vr.hexes).min_sj, 1.0, 1e-12);
  EXPECT_EQ(vr.report.method, "submap: 3 boxes of 5 slabs (2+2 x 2+2 x 2)");
  // every curve is meshed from its start vertex, its end nodes at its vertices
  for (int c : s.model.volume_curves(a)) {
    const auto& cn = s.mesh.curve_nodes.at(c);
    const auto cv = s.model.curve_vertices(c);
    EXPECT_EQ(cn.front(), s.mesh.vertex_node.at(cv[0]));
    EXPECT_EQ(cn.back(), s.mesh.vertex_node.at(cv[1]));
    EXPECT_NEAR(static_cast<double>(cn.size() - 1), s.model.curve_length(c) / 0.5, 1e-9);
  }
}

TEST(VolumeSubmap, ACubeWithACornerCutAwayIsNotAnExtrusionButSubmaps) {
  Case s;
  const int a = s.model.brick(2, 2, 2);
  const int b = s.model.brick(1, 1, 1);
  s.model.move({b}, {0.5, 0.5, 0.5});
  s.model.subtract({b}, {a});
  s.specs.volumes[a].size = 0.5;
  volmesh::Result r = s.run(a, VolumeScheme::Submap);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes.front();
  expect_valid(s, vr);
  EXPECT_EQ(vr.hexes.num_hexes(), 64u - 8);
  EXPECT_NEAR(mesh_volume(vr.hexes), 7.0, 1e-12);
}

TEST(VolumeSubmap, CurvedAndSlantedVolumesAreClearErrors) {
  Case s;
  const int v = s.model.cylinder(1, 1);
  std::string e = s.error(v, VolumeScheme::Submap);
  EXPECT_NE(e.find("scheme submap needs an axis-aligned rectilinear volume"), std::string::npos) << e;
  EXPECT_NE(e.find("is not a plane normal to x, y or z"), std::string::npos) << e;
  Case t;
  const int w = t.model.brick(1, 1, 1);
  t.model.rotate({w}, 30, geom::Axis::Z);
  e = t.error(w, VolumeScheme::Submap);
  EXPECT_NE(e.find("is not a plane normal to x, y or z"), std::string::npos) << e;
}

}  // namespace
