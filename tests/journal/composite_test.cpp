// Virtual topology in the journal: `composite create curve|surface`, `composite delete`, the automatic pass before
// surface meshing (`set composite auto on|off`, `set composite fraction f`), and what meshing makes of composites.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "hexloom/geom/composite.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using geom::EntityType;
using hexloom::journal::test::error_of;
using hexloom::journal::test::Quiet;

namespace {

/// Closed, even boundary of a volume and a valid model: every mutating test ends with this.
void expect_valid(Session& s, int volume) {
  EXPECT_TRUE(check_valid(s.model).empty());
  std::vector<NodeId> l2g;
  QuadMesh q = surfmesh::volume_boundary_quads(s.model, s.mesh, volume, l2g);  // throws if open or odd
  EXPECT_EQ(q.num_quads() % 2, 0u);
}

/// Shortest edge of the quads of a surface.
double min_edge(const Session& s, int surface) {
  double m = 1e300;
  for (const Quad& q : s.mesh.surface_quads.at(surface))
    for (int k = 0; k < 4; ++k) m = std::min(m, distance(s.mesh.position(q[k]), s.mesh.position(q[(k + 1) % 4])));
  return m;
}

/// The curve whose midpoint is p (0 if none).
int curve_at(const geom::Model& m, const Vec3& p) {
  for (int c : m.ids(EntityType::Curve))
    if (norm(m.curve_point_at_length(c, m.curve_length(c) / 2) - p) < 1e-9) return c;
  return 0;
}

}  // namespace

TEST(CompositeCommands, CurveOfTwoPiecesOfASplitCurveMeshesLikeTheUnsplitCurve) {
  Quiet q;
  Session ref;  // the unsplit brick
  ref.execute_line("brick x 1");
  ref.execute_line("volume 1 size 0.1");
  ref.execute_line("mesh volume 1");
  const int c1 = curve_at(ref.model, {0.5, 0, 0.5});
  ASSERT_GT(c1, 0);
  const size_t ref_nodes = ref.mesh.curve_nodes.at(c1).size();

  Session s;
  s.execute_line("brick x 1");
  s.execute_line("split curve 1 fraction 0.35");
  ASSERT_EQ(s.model.count(EntityType::Curve), 13);
  ASSERT_EQ(s.model.count(EntityType::Vertex), 9);
  s.execute_line("composite create curve 13 14");
  const int c = s.model.last_id(EntityType::Curve);
  EXPECT_EQ(c, 15);  // the next curve id
  EXPECT_TRUE(geom::is_composite(s.model, EntityType::Curve, c));
  EXPECT_EQ(s.model.count(EntityType::Curve), 12);  // 13 and 14 hidden, 15 shown
  EXPECT_EQ(s.model.count(EntityType::Vertex), 8);  // the joining vertex hidden
  EXPECT_TRUE(s.model.exists(EntityType::Curve, 13));  // members stay addressable
  EXPECT_NEAR(s.model.curve_length(c), 1.0, 1e-12);
  EXPECT_EQ(s.model.curve_kind(c), geom::CurveKind::Line);
  const auto sc = s.model.surface_curves(1);
  EXPECT_NE(std::find(sc.begin(), sc.end(), c), sc.end());
  EXPECT_EQ(std::find(sc.begin(), sc.end(), 13), sc.end());
  const int hidden = geom::composite_of(s.model, EntityType::Vertex, 9) ? 9 : 0;
  ASSERT_EQ(hidden, 9);
  const Vec3 hv = s.model.vertex_position(9);

  s.execute_line("volume 1 size 0.1");
  s.execute_line("mesh volume 1");
  const auto& nodes = s.mesh.curve_nodes.at(c);
  EXPECT_EQ(nodes.size(), ref_nodes);
  EXPECT_EQ(nodes.size(), 11u);
  double closest = 1e300;
  for (NodeId n : nodes) closest = std::min(closest, distance(s.mesh.position(n), hv));
  EXPECT_NEAR(closest, 0.05, 1e-9);  // nodes every 0.1 from the ends; the hidden vertex is at 0.35
  // equal spacing by arc length over the chain
  for (size_t i = 1; i < nodes.size(); ++i)
    EXPECT_NEAR(distance(s.mesh.position(nodes[i]), s.mesh.position(nodes[i - 1])), 0.1, 1e-9);
  EXPECT_FALSE(s.mesh.vertex_node.count(9));
  expect_valid(s, 1);
}

TEST(CompositeCommands, CompositeCurveIgnoresTheHiddenVertexPosition) {
  Quiet q;
  Session s;  // the joining vertex at 0.37: with 10 intervals no node can be there
  s.execute_line("brick x 1");
  s.execute_line("split curve 1 fraction 0.37");
  s.execute_line("composite create curve 13 14");
  s.execute_line("curve 15 interval 4");
  s.execute_line("mesh curve 15");
  const auto& nodes = s.mesh.curve_nodes.at(15);
  ASSERT_EQ(nodes.size(), 5u);
  const Vec3 hv = s.model.vertex_position(9);
  for (NodeId n : nodes) EXPECT_GT(distance(s.mesh.position(n), hv), 0.1);
  EXPECT_TRUE(check_valid(s.model).empty());
}

TEST(CompositeCommands, ErrorsNameTheEntityAndLeaveTheModelUnchanged) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("split curve 1 fraction 0.5");
  auto unchanged = [&] {
    EXPECT_EQ(s.model.count(EntityType::Curve), 13);
    EXPECT_EQ(s.model.count(EntityType::Vertex), 9);
    EXPECT_TRUE(geom::composite_ids(s.model, EntityType::Curve).empty());
    EXPECT_TRUE(check_valid(s.model).empty());
  };
  EXPECT_NE(error_of(s, "composite create curve 13 99").find("curve 99"), std::string::npos);
  unchanged();
  EXPECT_NE(error_of(s, "composite create curve 13").find("at least two curves"), std::string::npos);
  unchanged();
  // curves 2 and 6 of the brick share no vertex
  EXPECT_NE(error_of(s, "composite create curve 2 6").find("not one chain"), std::string::npos);
  unchanged();
  // curves 2 and 3 meet at a brick corner that a third curve uses
  const std::string e = error_of(s, "composite create curve 2 3");
  EXPECT_NE(e.find("is also used by curves"), std::string::npos) << e;
  unchanged();
  EXPECT_NE(error_of(s, "composite delete curve 13").find("curve 13 is not a composite"), std::string::npos);
  EXPECT_NE(error_of(s, "set composite fraction 2").find("between 0 and 1"), std::string::npos);
  s.execute_line("mesh curve 13");
  EXPECT_NE(error_of(s, "composite create curve 13 14").find("curve 13 is meshed"), std::string::npos);
  unchanged();
  s.execute_line("delete mesh curve 13");
  s.execute_line("composite create curve 13 14");
  EXPECT_NE(error_of(s, "composite create curve 13 14").find("curve 13 is already in composite curve 15"),
            std::string::npos);
  s.execute_line("composite delete curve 15");
  unchanged();
}

TEST(CompositeCommands, AutoPassCompositesAShortCurveAndCanBeTurnedOff) {
  Quiet q;
  double edge[2], sj[2];
  for (int on = 0; on < 2; ++on) {
    Session s;
    std::vector<std::string> lines;
    log::Sink old = log::set_sink([&](log::Level, std::string_view, std::string_view m) { lines.emplace_back(m); });
    if (!on) s.execute_line("set composite auto off");
    s.execute_line("brick x 1");
    s.execute_line("split curve 1 fraction 0.01");  // a 0.01 piece at size 0.1
    s.execute_line("volume 1 size 0.1");
    s.execute_line("mesh volume 1");
    log::set_sink(old);
    const bool reported = std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
      return l == "composite curve 15 from curves 13 14 (curve 14 is 0.01 long, size 0.1)";
    });
    EXPECT_EQ(reported, on == 1);
    edge[on] = std::min(min_edge(s, 1), min_edge(s, 6));
    sj[on] = std::min(surfmesh::surface_quality(s.model, s.mesh, 1).min_scaled_jacobian,
                      surfmesh::surface_quality(s.model, s.mesh, 6).min_scaled_jacobian);
    expect_valid(s, 1);
  }
  EXPECT_NEAR(edge[0], 0.01, 1e-9);  // without the pass the 0.01 piece is an element edge
  EXPECT_NEAR(edge[1], 0.1, 1e-9);   // with it every edge has the size
  EXPECT_GE(sj[1], 0.3);
  EXPECT_GE(sj[0], 0.3);  // the mapped faces stay square-ish either way; the tiny edge is the cost
}

namespace {
/// A unique temporary directory for one test's files.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    char tmpl[] = "/tmp/hexloom_composite_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};
size_t side_count(const io::ExodusModel& ex, int id) {
  for (const auto& s : ex.side_sets)
    if (s.id == id) return s.elems.size();
  return 0;
}
size_t node_count(const io::ExodusModel& ex, int id) {
  for (const auto& s : ex.node_sets)
    if (s.id == id) return s.nodes.size();
  return 0;
}
}  // namespace

TEST(CompositeCommands, SurfaceOfTwoCoplanarFacesMeshesAsOneFaceAndSetsOnTheMembersGetTheirQuads) {
  Quiet q;
  TempDir dir;
  Session s;
  s.execute_line("set composite auto off");  // the composites are made by hand here
  s.execute_line("brick x 1");
  s.execute_line("split surface 1 across location 0.13 -0.5 0.5 location 0.13 0.5 0.5");
  ASSERT_EQ(s.model.count(EntityType::Surface), 7);
  const int inner = curve_at(s.model, {0.13, 0, 0.5});
  ASSERT_GT(inner, 0);
  s.execute_line("composite create surface 7 8");
  EXPECT_EQ(s.model.last_id(EntityType::Surface), 9);
  EXPECT_EQ(s.model.count(EntityType::Surface), 6);
  EXPECT_NEAR(s.model.surface_area(9), 1.0, 1e-12);
  EXPECT_EQ(geom::composite_of(s.model, EntityType::Curve, inner), 9);  // the curve between them is hidden
  EXPECT_EQ(s.model.count(EntityType::Curve), 15 - 1);  // 12 - 2 split + 4 pieces + 1 across, one hidden
  EXPECT_EQ(s.model.surface_loops(9).size(), 1u);
  EXPECT_EQ(s.model.surface_loops(9)[0].size(), 6u);  // two split sides: 1, 13, 14, 3, 15, 16 (in some order)
  s.execute_line("composite create curve 13 14");
  s.execute_line("composite create curve 15 16");
  EXPECT_EQ(s.model.surface_loops(9)[0].size(), 4u);
  EXPECT_EQ(s.model.count(EntityType::Vertex), 8);
  s.execute_line("volume 1 size 0.1");
  s.execute_line("mesh volume 1");
  ASSERT_EQ(s.mesh.surface_quads.at(9).size(), 100u);
  EXPECT_FALSE(s.mesh.surface_quads.count(7));
  EXPECT_FALSE(s.mesh.curve_nodes.count(inner));
  // a uniform 10 x 10 grid: no node column at the hidden curve x = 0.13
  for (const Quad& qd : s.mesh.surface_quads.at(9))
    for (NodeId n : qd) {
      const double x = s.mesh.position(n).x;
      EXPECT_NEAR(x * 10 - std::round(x * 10), 0, 1e-9) << x;
    }
  EXPECT_EQ(surfmesh::surface_quality(s.model, s.mesh, 9).min_scaled_jacobian, 1.0);
  // sets on the original surfaces and on a member curve: the composite's quads and nodes on each
  s.execute_line("block 1 volume 1");
  s.execute_line("sideset 1 surface 7");
  s.execute_line("sideset 2 surface 8");
  s.execute_line("nodeset 3 surface 8");
  s.execute_line("nodeset 4 curve 13");
  const std::string f = (dir.path / "c.e").string();
  s.execute_line("export mesh '" + f + "' overwrite");
  const io::ExodusModel ex = io::read_exodus(f);
  const bool seven_left = s.model.project_to_surface(7, {-0.4, 0, 0.5}).distance < 1e-9;
  EXPECT_EQ(side_count(ex, seven_left ? 1 : 2), 60u);  // quads with centroids at x < 0.13: 6 columns
  EXPECT_EQ(side_count(ex, seven_left ? 2 : 1), 40u);
  EXPECT_EQ(node_count(ex, 3), seven_left ? 5u * 11 : 7u * 11);
  const double l13 = s.model.curve_length(13);
  EXPECT_EQ(node_count(ex, 4), size_t(std::lround(l13 * 10)) + 1);
  // a set on the hidden vertex or the inner curve cannot be resolved: the export says which and why
  s.execute_line("nodeset 5 curve " + std::to_string(inner));
  const std::string e = error_of(s, "export mesh '" + f + "' overwrite");
  EXPECT_NE(e.find("nodeset 5: curve " + std::to_string(inner) + " is inside composite surface 9"), std::string::npos)
      << e;
  expect_valid(s, 1);
}

TEST(CompositeCommands, SurfaceOfAPlaneAndAFilletMeshesProjectedOnTheMembers) {
  Quiet q;
  Session s;
  s.execute_line("brick x 4 y 3 z 2");
  s.execute_line("tweak curve 1 fillet radius 0.5");
  ASSERT_EQ(s.model.surface_kind(7), geom::SurfaceKind::Cylinder);
  s.execute_line("composite create surface 1 7");
  EXPECT_FALSE(geom::composite_planar(s.model, 8));
  s.execute_line("volume 1 size 0.25");
  s.execute_line("mesh surface all");
  const auto& quads = s.mesh.surface_quads.at(8);
  EXPECT_GT(quads.size(), 150u);
  for (const Quad& qd : quads)
    for (NodeId n : qd) EXPECT_LT(s.model.project_to_surface(8, s.mesh.position(n)).distance, 1e-6);
  const auto sq = surfmesh::surface_quality(s.model, s.mesh, 8);
  EXPECT_GE(sq.min_scaled_jacobian, 0.3);
  // quads on both members
  int on_fillet = 0;
  for (const Quad& qd : quads) {
    Vec3 c;
    for (NodeId n : qd) c += s.mesh.position(n) * 0.25;
    on_fillet += geom::composite_member_at(s.model, EntityType::Surface, 8, c) == 7;
  }
  EXPECT_GT(on_fillet, 10);
  expect_valid(s, 1);
}

TEST(CompositeCommands, SurfaceErrorsNameTheSurfacesAndLeaveTheModelUnchanged) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("brick x 1");
  s.execute_line("volume 2 move x 3");
  auto unchanged = [&] {
    EXPECT_EQ(s.model.count(EntityType::Surface), 12);
    EXPECT_TRUE(geom::composite_ids(s.model, EntityType::Surface).empty());
    EXPECT_TRUE(check_valid(s.model).empty());
  };
  EXPECT_NE(error_of(s, "composite create surface 1 2").find("not one connected patch"), std::string::npos);
  unchanged();
  EXPECT_NE(error_of(s, "composite create surface 1 7").find("bound different volumes"), std::string::npos);
  unchanged();
  // the top and two opposite sides: the sides turn 90 degrees from the mean normal
  const std::string e = error_of(s, "composite create surface 1 3 5");
  EXPECT_NE(e.find("turns 90 degrees away"), std::string::npos) << e;
  unchanged();
  EXPECT_NE(error_of(s, "composite create surface 1 99").find("surface 99"), std::string::npos);
  unchanged();
  s.execute_line("composite create surface 1 3");
  EXPECT_NE(error_of(s, "mesh surface 3").find("surface 3 is part of composite surface 13"), std::string::npos);
  EXPECT_NE(error_of(s, "composite create surface 3 4").find("surface 3 is already in composite surface 13"),
            std::string::npos);
  s.execute_line("composite delete surface 13");
  unchanged();
  Session me;
  me.execute_line("brick x 1");
  me.execute_line("mesh surface 1");
  EXPECT_NE(error_of(me, "composite create surface 1 3").find("surface 1 is meshed"), std::string::npos);
  EXPECT_TRUE(geom::composite_ids(me.model, EntityType::Surface).empty());
  EXPECT_TRUE(check_valid(me.model).empty());
  Session c;
  c.execute_line("cylinder height 2 radius 1");
  EXPECT_NE(error_of(c, "composite create surface 1 3").find("surface 3 is periodic"), std::string::npos);
  EXPECT_TRUE(check_valid(c.model).empty());
}

TEST(CompositeCommands, AutoPassCompositesASliverFaceAndItsShortCurves) {
  Quiet q;
  double edge[2];
  size_t faces[2];
  for (int on = 0; on < 2; ++on) {
    Session s;
    std::vector<std::string> lines;
    log::Sink old = log::set_sink([&](log::Level, std::string_view, std::string_view m) { lines.emplace_back(m); });
    if (!on) s.execute_line("set composite auto off");
    s.execute_line("brick x 1");
    s.execute_line("split surface 1 across location 0.49 -0.5 0.5 location 0.49 0.5 0.5");  // a 0.01 strip
    s.execute_line("volume 1 size 0.1");
    s.execute_line("mesh volume 1");
    log::set_sink(old);
    int made = 0;
    for (const std::string& l : lines) made += l.rfind("composite ", 0) == 0;
    EXPECT_EQ(made, on ? 3 : 0);  // the strip with its neighbour, then the two 0.01 pieces of the split sides
    if (on) {
      EXPECT_NE(std::find(lines.begin(), lines.end(),
                          "composite surface 9 from surfaces 7 8 (surface 8 is 0.0099 wide, size 0.1)"),
                lines.end());
      EXPECT_EQ(s.model.count(EntityType::Surface), 6);
    }
    double m = 1e300;
    for (int f : s.model.volume_surfaces(1)) m = std::min(m, min_edge(s, f));
    edge[on] = m;
    faces[on] = s.model.volume_surfaces(1).size();
    expect_valid(s, 1);
  }
  EXPECT_EQ(faces[0], 7u);
  EXPECT_EQ(faces[1], 6u);
  EXPECT_NEAR(edge[0], 0.01, 1e-9);  // the strip is one row of 0.01-wide quads without the pass
  EXPECT_NEAR(edge[1], 0.1, 1e-9);
}

TEST(CompositeCommands, AutoPassAbsorbsASmallChamferSoTheTopFaceIsNotForcedIntoAPoorCorner) {
  Quiet q;
  double sj[2], edge[2];
  for (int on = 0; on < 2; ++on) {
    Session s;
    if (!on) s.execute_line("set composite auto off");
    s.execute_line("brick x 1");
    const int c = curve_at(s.model, {0.5, 0.5, 0});  // a vertical edge
    ASSERT_GT(c, 0);
    s.execute_line("tweak curve " + std::to_string(c) + " chamfer radius 0.01");
    s.execute_line("volume 1 size 0.1");
    s.execute_line("mesh surface all");
    sj[on] = std::min(surfmesh::surface_quality(s.model, s.mesh, 1).min_scaled_jacobian,
                      surfmesh::surface_quality(s.model, s.mesh, 2).min_scaled_jacobian);
    double m = 1e300;
    for (int f : s.model.volume_surfaces(1)) m = std::min(m, min_edge(s, f));
    edge[on] = m;
    EXPECT_EQ(s.model.volume_surfaces(1).size(), on ? 6u : 7u);
    expect_valid(s, 1);
  }
  EXPECT_LT(sj[0], 0.75);   // measured 0.707: the 135-degree corners of the chamfer
  EXPECT_LT(edge[0], 0.02);  // the 0.0141-wide chamfer face
  EXPECT_GE(sj[1], 0.9);    // measured 0.995
  EXPECT_GT(edge[1], 0.05);
}

TEST(CompositeCommands, AutoPassHealsTheStepOfTwoBricksUnitedWithASmallOffset) {
  Quiet q;
  double sj[2], edge[2];
  size_t hexes[2];
  for (int on = 0; on < 2; ++on) {
    Session s;
    if (!on) s.execute_line("set composite auto off");
    s.execute_line("brick x 1");
    s.execute_line("brick x 1");
    s.execute_line("move volume 2 x 1 y 0.001");  // a 1e-3 step on the +y and -y sides
    s.execute_line("unite volume all");
    ASSERT_EQ(s.model.count(EntityType::Surface), 10);
    s.execute_line("volume all size 0.1");
    s.execute_line("mesh volume all");
    const int v = s.model.ids(EntityType::Volume).front();
    sj[on] = 1;
    double m = 1e300;
    for (int f : s.model.volume_surfaces(v)) {
      sj[on] = std::min(sj[on], surfmesh::surface_quality(s.model, s.mesh, f).min_scaled_jacobian);
      m = std::min(m, min_edge(s, f));
    }
    edge[on] = m;
    hexes[on] = s.mesh.volume_hexes.at(v).size();
    EXPECT_EQ(s.model.volume_surfaces(v).size(), on ? 6u : 10u);
    expect_valid(s, v);
  }
  EXPECT_NEAR(edge[0], 0.001, 1e-6);  // without the pass: the step is an element edge (submapped top, min SJ 0.87)
  EXPECT_LT(sj[0], 0.9);
  EXPECT_GT(edge[1], 0.09);           // with it: one mapped 10 x 10 x 20 box
  EXPECT_GE(sj[1], 0.99);
  EXPECT_EQ(hexes[1], 2000u);
}

TEST(CompositeCommands, SideSetsAndNodeSetsOnTheMemberCurvesOfA2DModelSplitTheCompositesEdges) {
  Quiet q;
  TempDir dir;
  Session s;
  s.execute_line("create surface rectangle width 1 height 1 zplane");
  s.execute_line("split curve 1 fraction 0.35");  // curves 5 (0.65) and 6 (0.35)
  s.execute_line("composite create curve 5 6");
  ASSERT_TRUE(geom::is_composite(s.model, EntityType::Curve, 7));
  s.execute_line("surface 1 size 0.1");
  s.execute_line("mesh surface 1");
  ASSERT_EQ(s.mesh.curve_nodes.at(7).size(), 11u);
  s.execute_line("block 1 surface 1");
  s.execute_line("sideset 1 curve 5");
  s.execute_line("sideset 2 curve 6");
  s.execute_line("sideset 3 curve 7");
  s.execute_line("nodeset 4 curve 5");
  const std::string f = (dir.path / "r.e").string();
  s.execute_line("export mesh '" + f + "' dimension 2 overwrite");
  const io::ExodusModel ex = io::read_exodus(f);
  // the edges of the composite by their midpoints: 0.05 .. 0.95 from the start; curve 6 holds the first 0.35
  EXPECT_EQ(side_count(ex, 1), 6u);
  EXPECT_EQ(side_count(ex, 2), 4u);
  EXPECT_EQ(side_count(ex, 3), 10u);
  EXPECT_EQ(node_count(ex, 4), 7u);
  // a block of a member curve is refused, naming the block and the composite
  s.execute_line("block 2 curve 5");
  const std::string e = error_of(s, "export mesh '" + f + "' dimension 2 overwrite");
  EXPECT_NE(e.find("block 2: curve 5 is in composite curve 7"), std::string::npos) << e;
  EXPECT_TRUE(check_valid(s.model).empty());
}
