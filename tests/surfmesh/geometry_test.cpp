// Every face of the geom primitives and booleans meshes with scheme auto into a closed, outward,
// even surface mesh with nodes on the geometry. Compiled only when geom has the primitives.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "fixtures/paving_faces.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

struct Case {
  const char* name;
  std::function<int(geom::Model&)> make;
  double size;
};

void mesh_and_check(const Case& c) {
  SCOPED_TRACE(c.name);
  geom::Model m;
  int v = c.make(m);
  ModelMesh mm;
  MeshSpecs specs;
  for (int vol : m.ids(geom::EntityType::Volume)) specs.volumes[vol].size = c.size;
  (void)v;
  auto reports = mesh_volume_surfaces(m, mm, specs, m.ids(geom::EntityType::Volume));
  for (const auto& r : reports) {
    SurfaceQuality q = surface_quality(m, mm, r.surface);
    EXPECT_EQ(q.inverted, 0u) << c.name << " surface " << r.surface;
    EXPECT_LT(q.max_distance_to_surface, 1e-6 * m.model_bbox().diagonal()) << c.name << " surface " << r.surface;
    std::cout << c.name << " " << to_string(r) << "\n";
  }
  for (int vol : m.ids(geom::EntityType::Volume)) test::expect_closed_outward(m, mm, vol);
}

TEST(SurfMeshGeometry, CylinderMeshesClosed) {
  mesh_and_check({"cylinder", [](geom::Model& m) { return m.cylinder(10, 3); }, 1.0});
}
TEST(SurfMeshGeometry, FrustumMeshesClosed) {
  mesh_and_check({"frustum", [](geom::Model& m) { return m.frustum(5, 3, 1.5); }, 0.7});
}
TEST(SurfMeshGeometry, PrismMeshesClosed) {
  mesh_and_check({"prism", [](geom::Model& m) { return m.prism(4, 6, 3); }, 0.8});
}
TEST(SurfMeshGeometry, TorusMeshesClosed) {
  mesh_and_check({"torus", [](geom::Model& m) { return m.torus(5, 1.5); }, 0.6});
}
TEST(SurfMeshGeometry, BrickMinusCylinderMeshesClosed) {
  mesh_and_check({"brick-cyl", [](geom::Model& m) {
                    int b = m.brick(10, 10, 4);
                    int c = m.cylinder(6, 2);
                    return m.subtract({c}, {b}).front();
                  }, 1.0});
}
TEST(SurfMeshGeometry, PlateWithThreeHolesMeshesClosed) {
  mesh_and_check({"plate-3-holes", [](geom::Model& m) { return fixtures::plate_with_three_holes(m); }, 1.0});
}
TEST(SurfMeshGeometry, SphereMeshesClosed) {
  mesh_and_check({"sphere", [](geom::Model& m) { return m.sphere(3); }, 0.6});
}

}  // namespace
}  // namespace hexloom::surfmesh

namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshGeometry, HemisphereMeshesClosed) {
  mesh_and_check({"hemisphere", [](geom::Model& m) {
                    geom::SphereOptions o;
                    o.z = 1;
                    return m.sphere(3, o);
                  }, 0.5});
}
TEST(SurfMeshGeometry, HollowSphereMeshesClosed) {
  mesh_and_check({"hollow-sphere", [](geom::Model& m) {
                    geom::SphereOptions o;
                    o.inner_radius = 1.5;
                    return m.sphere(3, o);
                  }, 0.5});
}
TEST(SurfMeshGeometry, SphereOctantMeshesClosed) {
  mesh_and_check({"octant", [](geom::Model& m) {
                    geom::SphereOptions o;
                    o.x = o.y = o.z = 1;
                    return m.sphere(3, o);
                  }, 0.4});
}
}  // namespace
}  // namespace hexloom::surfmesh

// The paving targets: no inverted quad, min scaled Jacobian >= 0.3, mean >= 0.8.
namespace hexloom::surfmesh {
namespace {
void expect_paved_quality(const char* name, geom::Model& m, int surface, double size) {
  SCOPED_TRACE(name);
  ModelMesh mm;
  auto reports = fixtures::pave_one(m, mm, surface, size);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].scheme_used, Scheme::Pave);
  SurfaceQuality q = surface_quality(m, mm, surface);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GE(q.min_scaled_jacobian, 0.3);
  EXPECT_GE(q.mean_scaled_jacobian, 0.8);
  EXPECT_LT(q.max_distance_to_surface, 1e-6 * m.model_bbox().diagonal());
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads({{surface, false}}, l2g);
  EXPECT_TRUE(check_valid(qm, false).empty());
  std::cout << name << ": " << q.quads << " quads, min SJ " << q.min_scaled_jacobian << ", mean "
            << q.mean_scaled_jacobian << ", irregular " << q.irregular_nodes << "\n";
}

TEST(SurfMeshPaveQuality, PlateWithThreeHoles) {
  geom::Model m;
  const int v = fixtures::plate_with_three_holes(m);
  expect_paved_quality("plate with 3 holes", m, fixtures::top_face(m, v), 0.5);
}
TEST(SurfMeshPaveQuality, Disk) {
  geom::Model m;
  m.cylinder(2, 5);
  expect_paved_quality("disk", m, 1, 0.4);
}
TEST(SurfMeshPaveQuality, CylinderSide) {
  geom::Model m;
  m.cylinder(6, 2);
  expect_paved_quality("cylinder side", m, 3, 0.4);
}
TEST(SurfMeshPaveQuality, HemisphereDome) {
  geom::Model m;
  geom::SphereOptions o;
  o.z = 1;
  m.sphere(3, o);
  expect_paved_quality("sphere (hemisphere dome)", m, 1, 0.3);
}
TEST(SurfMeshPaveQuality, Torus) {
  geom::Model m;
  m.torus(5, 1.5);
  expect_paved_quality("torus", m, 1, 0.5);
}
}  // namespace
}  // namespace hexloom::surfmesh

namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshGeometry, ConeMeshesClosed) {
  mesh_and_check({"cone", [](geom::Model& m) { return m.frustum(5, 3, 0); }, 0.6});
}
TEST(SurfMeshGeometry, PyramidMeshesClosed) {
  mesh_and_check({"pyramid", [](geom::Model& m) { return m.pyramid(4, 4, 3, 0); }, 0.6});
}
TEST(SurfMeshGeometry, QuarterTorusByWebcutsMeshesClosed) {
  mesh_and_check({"quarter torus", [](geom::Model& m) {
                    int t = m.torus(5, 1.5);
                    geom::Plane px;
                    px.normal = {1, 0, 0};
                    m.webcut({t}, px);
                    geom::Plane py;
                    py.normal = {0, 1, 0};
                    m.webcut({t}, py);
                    return t;
                  }, 0.5});
}
TEST(SurfMeshGeometry, MergedBricksShareTheirSurfaceMesh) {
  geom::Model m;
  int a = m.brick(2, 2, 2);
  int b = m.brick(2, 2, 2);
  m.move({b}, {2, 0, 0});
  m.imprint_all();
  ASSERT_GE(m.merge_all(), 1);
  ModelMesh mm;
  MeshSpecs specs;
  specs.default_size = 0.5;
  mesh_volume_surfaces(m, mm, specs, {a, b});
  int shared = 0;
  for (int s : m.volume_surfaces(a))
    if (m.surface_volumes(s).size() == 2) shared = s;
  ASSERT_NE(shared, 0);
  EXPECT_EQ(m.surface_sense(shared, a), -m.surface_sense(shared, b));
  test::expect_closed_outward(m, mm, a);
  test::expect_closed_outward(m, mm, b);
  // both volumes together: the shared surface is interior, the rest closed
  std::vector<std::pair<int, bool>> all;
  for (int s : m.ids(geom::EntityType::Surface))
    if (s != shared) all.push_back({s, m.surface_sense(s, m.surface_volumes(s)[0]) < 0});
  std::vector<NodeId> l2g;
  QuadMesh qm = mm.extract_quads(all, l2g);
  EXPECT_TRUE(check_valid(qm, true).empty());
}
}  // namespace
}  // namespace hexloom::surfmesh

namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshGeometry, LShapedBlockSubmapsItsLFaces) {
  geom::Model m;
  int b = m.brick(4, 4, 2);
  int c = m.brick(2, 2, 4);
  m.move({c}, {1, 1, 0});
  int v = m.subtract({c}, {b}).front();
  ModelMesh mm;
  MeshSpecs specs;
  specs.volumes[v].size = 0.5;
  auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  int submapped = 0;
  for (const auto& r : reports) {
    if (r.scheme_used == Scheme::Submap) {
      ++submapped;
      EXPECT_EQ(r.quads, 48u);  // 64 - 16 cells of size 0.5
      EXPECT_EQ(r.irregular_nodes, 0u);  // the re-entrant corner is a boundary node
    }
    EXPECT_GT(r.min_scaled_jacobian, 0.5) << "surface " << r.surface;
  }
  EXPECT_EQ(submapped, 2);
  test::expect_closed_outward(m, mm, v);
}
}  // namespace
}  // namespace hexloom::surfmesh

// Issue 4, "Done when", first item: every face of every primitive and of the two booleans meshes with
// scheme auto, and the closed surface mesh of each volume has an even quad count, is watertight (each
// edge in exactly two quads) and has every node on its geometry within 1e-6 of the model size.
namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshDoneWhen, EveryPrimitiveAndBooleanMeshesWithSchemeAuto) {
  auto plate = [](geom::Model& m) {
    int b = m.brick(20, 20, 2);
    std::vector<int> tools;
    for (Vec3 p : {Vec3{-5, -5, 0}, Vec3{5, -4, 0}, Vec3{0, 5, 0}, Vec3{6, 6, 0}}) {
      int c = m.cylinder(4, 1.5);
      m.move({c}, p);
      tools.push_back(c);
    }
    m.subtract(tools, {b});
  };
  const std::vector<Case> cases{
      {"brick", [](geom::Model& m) { return m.brick(10, 4, 2); }, 0.7},
      {"cylinder", [](geom::Model& m) { return m.cylinder(10, 3); }, 0.8},
      {"sphere", [](geom::Model& m) { return m.sphere(3); }, 0.6},
      {"torus", [](geom::Model& m) { return m.torus(5, 1.5); }, 0.6},
      {"frustum", [](geom::Model& m) { return m.frustum(5, 3, 1.5); }, 0.6},
      {"cone (frustum top 0)", [](geom::Model& m) { return m.frustum(2, 1, 0); }, 0.15},
      {"prism", [](geom::Model& m) { return m.prism(4, 6, 3); }, 0.6},
      {"pyramid", [](geom::Model& m) { return m.pyramid(4, 4, 3, 0); }, 0.5},
      {"pyramid top", [](geom::Model& m) { return m.pyramid(4, 5, 3, 1); }, 0.5},
      {"quarter torus by webcuts", [](geom::Model& m) {
         int t = m.torus(5, 1.5);
         m.webcut({t}, geom::Plane::axis_plane(geom::Axis::X));
         m.webcut({t}, geom::Plane::axis_plane(geom::Axis::Y));
         return t;
       }, 0.5},
      {"brick minus cylinder", [](geom::Model& m) {
         int b = m.brick(10, 10, 4);
         int c = m.cylinder(6, 2);
         return m.subtract({c}, {b}).front();
       }, 0.8},
      {"plate with 4 holes", [&](geom::Model& m) { plate(m); return 1; }, 0.8},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    geom::Model m;
    c.make(m);
    ModelMesh mm;
    MeshSpecs specs;
    for (int s : m.ids(geom::EntityType::Surface)) specs.surfaces[s].scheme = Scheme::Auto;
    for (int vol : m.ids(geom::EntityType::Volume)) specs.volumes[vol].size = c.size;
    const auto vols = m.ids(geom::EntityType::Volume);
    ASSERT_NO_THROW(mesh_volume_surfaces(m, mm, specs, vols)) << c.name;
    for (int s : m.ids(geom::EntityType::Surface)) {
      EXPECT_TRUE(mm.is_meshed(GeomRef::surface(s))) << c.name << " surface " << s;
      EXPECT_EQ(surface_quality(m, mm, s).inverted, 0u) << c.name << " surface " << s;
    }
    for (int vol : vols) test::expect_done_when(m, mm, vol);
  }
}
}  // namespace
}  // namespace hexloom::surfmesh

// Cones (frustum top 0): the apex face is developed into a sector and paved, with a polar patch at
// the apex; the apex is a node of the mesh.
namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshGeometry, ConesOfEveryShapeMeshClosedWithTheApexAsANode) {
  const std::vector<Case> cases{
      {"cubit cone", [](geom::Model& m) { return m.frustum(2, 1, 0); }, 0.1},
      {"moose cone", [](geom::Model& m) { return m.frustum(1, 0.5, 0); }, 0.05},
      {"sharp cone", [](geom::Model& m) { return m.frustum(10, 1, 0); }, 0.25},
      {"flat cone", [](geom::Model& m) { return m.frustum(1, 5, 0); }, 0.5},
      {"elliptic cone", [](geom::Model& m) { return m.frustum(3, 2, 1, 0); }, 0.2},
      {"cone tip by webcut", [](geom::Model& m) {
         int v = m.frustum(2, 1, 0);
         m.webcut({v}, geom::Plane{});
         return v;
       }, 0.08},
      {"half cone by webcut", [](geom::Model& m) {
         int v = m.frustum(2, 1, 0);
         m.webcut({v}, geom::Plane::axis_plane(geom::Axis::X));
         return v;
       }, 0.1},
  };
  for (const Case& c : cases) {
    mesh_and_check(c);
    geom::Model m;
    c.make(m);
    ModelMesh mm;
    MeshSpecs specs;
    specs.default_size = c.size;
    mesh_volume_surfaces(m, mm, specs, m.ids(geom::EntityType::Volume));
    for (int v : m.ids(geom::EntityType::Volume)) test::expect_done_when(m, mm, v);
    // each apex is a mesh node used by at least 3 quads of its cone face (2 would share both their apex edges: a
    // doublet, which no valid hex mesh has on its boundary)
    for (int s : m.ids(geom::EntityType::Surface))
      for (const auto& sg : m.surface_singularities(s)) {
        std::size_t uses = 0;
        for (const Quad& q : mm.surface_quads.at(s))
          for (NodeId n : q)
            if (distance(mm.position(n), sg.point) < 1e-9) ++uses;
        // closed around the apex (a seam runs into it): at least 3 quads; else the apex is a corner
        EXPECT_GE(uses, m.surface_seams(s).empty() ? 1u : 3u) << c.name << " surface " << s;
      }
  }
}

namespace {
/// `scheme` on `surface` must fail with a MeshError naming the surface and containing `why`, leaving it unmeshed.
void expect_refused(geom::Model& m, int surface, Scheme scheme, const std::string& why) {
  ModelMesh mm;
  MeshSpecs specs;
  specs.surfaces[surface].scheme = scheme;
  try {
    mesh_surfaces(m, mm, specs, {surface});
    ADD_FAILURE() << "expected a MeshError for " << to_string(scheme) << " on surface " << surface;
  } catch (const MeshError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("surface " + std::to_string(surface)), std::string::npos) << w;
    EXPECT_NE(w.find(why), std::string::npos) << w;
  }
  EXPECT_FALSE(mm.is_meshed(GeomRef::surface(surface)));
}
}  // namespace

TEST(SurfMeshGeometry, MappingAConeApexFaceIsAClearError) {
  geom::Model m;
  m.frustum(2, 1, 0);
  const int lateral = 2;
  ASSERT_FALSE(m.surface_singularities(lateral).empty());
  EXPECT_EQ(auto_scheme(m, {}, lateral), Scheme::Pave);
  for (Scheme s : {Scheme::Map, Scheme::Submap}) expect_refused(m, lateral, s, "apex");
}

// Map and submap refuse faces with holes (as CUBIT's map does); auto picks pave for them.
TEST(SurfMeshGeometry, FacesWithHolesArePavedByAutoAndRefusedByMapAndSubmap) {
  geom::Model m;
  int b = m.brick(10, 10, 4);
  int c = m.cylinder(6, 2);
  int v = m.subtract({c}, {b}).front();
  std::vector<int> holed;
  for (int s : m.volume_surfaces(v))
    if (m.surface_loops(s).size() > 1) holed.push_back(s);
  ASSERT_EQ(holed.size(), 2u);
  for (int s : holed) {
    EXPECT_EQ(auto_scheme(m, {}, s), Scheme::Pave) << "surface " << s;
    for (Scheme sc : {Scheme::Map, Scheme::Submap}) expect_refused(m, s, sc, "holes");
  }
  ModelMesh mm;
  MeshSpecs specs;
  specs.volumes[v].size = 0.8;
  auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  for (const auto& r : reports) {
    if (std::find(holed.begin(), holed.end(), r.surface) != holed.end()) {
      EXPECT_EQ(r.scheme_used, Scheme::Pave);
    }
  }
  test::expect_done_when(m, mm, v);
}

// B-spline faces from a STEP file: a non-uniformly scaled cylinder and torus (their curved faces
// become B-splines), written to STEP by the geom layer, read back and meshed with scheme auto.
TEST(SurfMeshGeometry, BSplineFacesFromAStepFileMeshClosed) {
  const std::string path = (std::filesystem::temp_directory_path() / "hexloom_surfmesh_bspline.step").string();
  {
    geom::Model src;
    int cyl = src.cylinder(4, 2);
    src.scale({cyl}, Vec3{1.5, 0.8, 1.2}, Vec3{});
    int tor = src.torus(4, 1.2);
    src.scale({tor}, Vec3{1.3, 1.0, 0.7}, Vec3{});
    src.move({tor}, {12, 0, 0});
    geom::ExportOptions eo;
    eo.overwrite = true;
    src.export_file(path, {}, eo);
  }
  geom::Model m;
  auto imported = m.import_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(imported.volumes.size(), 2u);
  int bsplines = 0;
  for (int s : m.ids(geom::EntityType::Surface))
    if (m.surface_kind(s) == geom::SurfaceKind::BSpline) ++bsplines;
  EXPECT_GE(bsplines, 2);
  ModelMesh mm;
  MeshSpecs specs;
  for (int s : m.ids(geom::EntityType::Surface)) specs.surfaces[s].scheme = Scheme::Auto;
  specs.default_size = 0.5;
  auto reports = mesh_volume_surfaces(m, mm, specs, imported.volumes);
  for (const auto& r : reports) {
    EXPECT_EQ(surface_quality(m, mm, r.surface).inverted, 0u) << "surface " << r.surface;
    std::cout << "step " << to_string(r) << "\n";
  }
  for (int v : imported.volumes) test::expect_done_when(m, mm, v);
}
}  // namespace
}  // namespace hexloom::surfmesh

// Collinear boundary nodes on triangular faces once caught the triangulation walk in a cycle
// ("the boundary could not be triangulated"): the pyramid meshes at every size.
namespace hexloom::surfmesh {
namespace {
TEST(SurfMeshGeometry, PyramidMeshesClosedAtManySizes) {
  for (double size : {0.3, 0.45, 0.5, 0.7, 0.8}) {
    SCOPED_TRACE(size);
    geom::Model m;
    int v = m.pyramid(4, 4, 3, 0);
    ModelMesh mm;
    MeshSpecs specs;
    specs.volumes[v].size = size;
    ASSERT_NO_THROW(mesh_volume_surfaces(m, mm, specs, {v}));
    test::expect_done_when(m, mm, v);
  }
}
}  // namespace
}  // namespace hexloom::surfmesh
