// The journal commands of the schemes users name and of mesh editing: `scheme tetprimitive|sphere|submap|tetmesh|
// polyhedron`, `surface <ids> scheme trimesh`, `refine`, `node <ids> move`, `nodeset <id> move`: what they set,
// what they make, and their errors.
#include <gtest/gtest.h>

#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using hexloom::journal::test::error_of;
using hexloom::journal::test::Quiet;

TEST(SchemeCommands, SphereOptionsAreParsedAndChecked) {
  Quiet q;
  Session s;
  s.execute_line("create sphere radius 1");
  s.execute_line("volume 1 scheme sphere graded_interval 5 az_interval 10 bias 1.1 fraction 0.4");
  EXPECT_EQ(s.volume_schemes.at(1), VolumeScheme::Sphere);
  EXPECT_EQ(s.scheme_options.at(1).graded_interval, 5);
  EXPECT_EQ(s.scheme_options.at(1).az_interval, 10);
  EXPECT_DOUBLE_EQ(s.scheme_options.at(1).bias, 1.1);
  EXPECT_DOUBLE_EQ(s.scheme_options.at(1).fraction, 0.4);
  EXPECT_NE(error_of(s, "volume 1 scheme sphere az_interval 0").find("az_interval must be at least 1"), std::string::npos);
  EXPECT_NE(error_of(s, "volume 1 scheme sphere fraction 1.5").find("fraction must be between 0 and 1"), std::string::npos);
  EXPECT_NE(error_of(s, "volume 1 scheme sphere colour 2").find("graded_interval, az_interval, bias or fraction"),
            std::string::npos);
  s.execute_line("volume 1 scheme sphere graded_interval 2 az_interval 3");
  s.execute_line("mesh volume 1");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 27u + 6 * 9 * 2);
}

TEST(SchemeCommands, TetprimitiveTetmeshAndTrimesh) {
  Quiet q;
  Session s;
  s.run_text("pyramid height 1 sides 3 radius 1 top 0\nvolume 1 scheme tetprimitive\nvolume 1 interval 2\nmesh volume 1\n",
             "t.jou");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 4u);
  Session t;
  t.run_text("brick x 1\nvolume 1 scheme tetmesh\nvolume 1 size 0.5\nmesh volume 1\n", "t.jou");
  EXPECT_FALSE(t.mesh.volume_tets.at(1).empty());
  EXPECT_EQ(t.mesh.surface_tris.at(1).size(), 8u);
  Session u;
  u.run_text("brick x 1\nsurface 1 scheme trimesh\nsurface 1 size 0.25\nmesh surface 1\n", "t.jou");
  EXPECT_EQ(u.mesh.surface_tris.at(1).size(), 32u);
  EXPECT_FALSE(u.mesh.surface_quads.count(1));
  u.execute_line("surface 1 scheme map");
  EXPECT_FALSE(u.trimesh_surfaces.count(1));
  Session w;
  w.execute_line("brick x 1");
  w.execute_line("volume 1 scheme polyhedron");
  EXPECT_NE(error_of(w, "mesh volume 1").find("scheme polyhedron"), std::string::npos);
  EXPECT_NE(error_of(w, "volume 1 scheme hexdominant").find("tetprimitive, sphere, tetmesh"), std::string::npos);
}

TEST(EditCommands, RefineAsPeridigmWritesIt) {
  Quiet q;
  Session s;
  s.run_text("brick x 1\nvolume 1 interval 2\nmesh volume 1\nrefine volume 1 numsplit 1 bias 1 depth 1 smooth\n", "t.jou");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 64u);
  s.execute_line("refine volume 1 numsplit 2");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 64u * 27);
  EXPECT_NE(error_of(s, "refine volume 1 numsplit 1 bias 2").find("bias 2 is not supported"), std::string::npos);
  EXPECT_NE(error_of(s, "refine volume 1 numsplit 0").find("numsplit must be at least 1"), std::string::npos);
  Session t;
  t.execute_line("brick x 1");
  EXPECT_NE(error_of(t, "refine volume 1").find("refine volume 1: it is not meshed"), std::string::npos);
}

TEST(EditCommands, NodeAndNodesetMoves) {
  Quiet q;
  Session s;
  s.run_text("brick x 1\nvolume 1 interval 1\nmesh volume 1\nnodeset 3 surface 1\n", "t.jou");
  const Vec3 p = s.mesh.position(NodeId(0));
  s.execute_line("node 1 move 0.1 0 0");
  EXPECT_NEAR(s.mesh.position(NodeId(0)).x, p.x + 0.1, 1e-15);
  s.execute_line("node 1 move y 0.05");
  EXPECT_NEAR(s.mesh.position(NodeId(0)).y, p.y + 0.05, 1e-15);
  EXPECT_NE(error_of(s, "node 99 move 1 0 0").find("node 99 does not exist"), std::string::npos);
  const std::vector<NodeId> top = s.mesh.nodes_of(GeomRef::surface(1));
  s.execute_line("nodeset 3 move 0 0 1");
  for (NodeId n : top) EXPECT_NEAR(s.mesh.position(n).z, 1.5, 1e-15);
  EXPECT_NE(error_of(s, "nodeset 3 move 0 0 -5").find("would be inverted"), std::string::npos);
  for (NodeId n : top) EXPECT_NEAR(s.mesh.position(n).z, 1.5, 1e-15);  // nothing moved
  EXPECT_NE(error_of(s, "nodeset 7 move 1 0 0").find("nodeset 7 does not exist"), std::string::npos);
}

TEST(SettingCommands, SetBudgetScalesThePhaseBudgetsAndAStoppedWeaveNamesIt) {
  Quiet q;
  Session s;
  s.execute_line("set budget untangle 2.5");
  EXPECT_DOUBLE_EQ(s.budget_untangle, 2.5);
  EXPECT_NE(error_of(s, "set budget weave 0").find("set budget: 0 is not a budget factor"), std::string::npos);
  EXPECT_NE(error_of(s, "set budget paving 2").find("weave|closure|untangle"), std::string::npos);
  s.execute_line("brick x 4");
  s.execute_line("volume 1 interval 4");
  s.execute_line("volume 1 scheme weave");
  s.execute_line("set fill off");
  s.execute_line("set budget weave 1e-9");
  s.execute_line("set budget closure 1e-9");
  const std::string err = error_of(s, "mesh volume 1");
  EXPECT_NE(err.find("volume 1: whisker weaving stalled"), std::string::npos) << err;
  EXPECT_NE(err.find("'set budget weave 4e-09' allows 4 times the moves and time"), std::string::npos) << err;
  EXPECT_NE(err.find("'set budget closure 4e-09'"), std::string::npos) << err;
  EXPECT_FALSE(s.mesh.volume_hexes.count(1));
  // the default budgets mesh it
  s.execute_line("set budget weave 1");
  s.execute_line("set budget closure 1");
  s.execute_line("mesh volume 1");
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 64u);
}

TEST(SizingSettings, ArcIntervalsAndThinSectionAreSetAndChecked) {
  Quiet q;
  Session s;
  EXPECT_EQ(s.specs.arc_intervals, 2);
  EXPECT_DOUBLE_EQ(s.specs.thin_section_refine, 4);
  s.execute_line("set auto size arc intervals 4");
  EXPECT_EQ(s.specs.arc_intervals, 4);
  s.execute_line("set auto size thin section 2.5");
  EXPECT_DOUBLE_EQ(s.specs.thin_section_refine, 2.5);
  s.execute_line("set auto size thin section off");
  EXPECT_DOUBLE_EQ(s.specs.thin_section_refine, 1);
  EXPECT_NE(error_of(s, "set auto size arc intervals -1").find("not a count per quarter circle"), std::string::npos);
  EXPECT_NE(error_of(s, "set auto size thin section 0.5").find("not a refinement limit"), std::string::npos);
  // 4 per quarter turn: a full circle of radius 0.1 in a 10-brick gets 16 intervals at size auto
  s.run_text("brick x 10\ncylinder height 12 radius 0.1\nsubtract volume 2 from volume 1\nvolume 1 size auto factor 5\n"
             "mesh surface all\n",
             "t.jou");
  int circles = 0;
  for (int c : s.model.ids(geom::EntityType::Curve))
    if (s.model.curve_kind(c) == geom::CurveKind::Circle) {
      EXPECT_EQ(static_cast<int>(s.mesh.curve_nodes.at(c).size()) - 1, 16) << "curve " << c;
      ++circles;
    }
  EXPECT_EQ(circles, 2);
  std::size_t quads = 0;
  for (int f : s.model.volume_surfaces(1)) quads += s.mesh.surface_quads.at(f).size();
  EXPECT_EQ(quads % 2, 0u) << "volume 1's surface mesh is even";
}

TEST(SizingSettings, TinyPaveBudgetNamesTheSurfaceAndTheIndirectMethodMeshesIt) {
  std::vector<std::string> warnings;
  log::Sink old = log::set_sink([&](log::Level l, std::string_view, std::string_view msg) {
    if (l == log::Level::Warning) warnings.emplace_back(msg);
  });
  Session s;
  EXPECT_DOUBLE_EQ(s.specs.pave_budget, 1);
  const std::string bad = error_of(s, "set budget pave 0");
  const std::string bad_alias = error_of(s, "set pave budget -1");
  EXPECT_DOUBLE_EQ(s.specs.pave_budget, 1) << "a refused factor leaves the setting";
  // `set budget pave` is the documented form, `set pave budget` its alias: both set the same factor
  s.execute_line("set pave budget 3");
  EXPECT_DOUBLE_EQ(s.specs.pave_budget, 3);
  s.execute_line("set budget pave 1e-9");
  EXPECT_DOUBLE_EQ(s.specs.pave_budget, 1e-9);
  EXPECT_NE(bad_alias.find("set pave budget: -1 is not a budget factor"), std::string::npos) << bad_alias;
  EXPECT_NE(bad.find("set budget pave: 0 is not a budget factor"), std::string::npos) << bad;
  // a 4 x 4 plate with a hole: its two plane faces are paved; with no budget the advancing front stops at once
  s.run_text("brick x 4 y 4 z 1\ncylinder height 2 radius 0.5\nsubtract volume 2 from volume 1\nvolume 1 size 0.25\n"
             "mesh surface all\n",
             "t.jou");
  log::set_sink(old);
  EXPECT_NE(bad.find("not a budget factor"), std::string::npos) << bad;
  int named = 0;
  for (int f : s.model.volume_surfaces(1))
    if (s.model.surface_loops(f).size() == 2) {
      const std::string key = fmt::format("pave surface {}: the paving budget", f);
      bool found = false;
      for (const std::string& w : warnings) found = found || (w.find(key) != std::string::npos &&
                                                              w.find("using the indirect method") != std::string::npos);
      EXPECT_TRUE(found) << key;
      named += found ? 1 : 0;
      EXPECT_FALSE(s.mesh.surface_quads.at(f).empty());
    }
  EXPECT_EQ(named, 2);
  std::size_t quads = 0;
  for (int f : s.model.volume_surfaces(1)) quads += s.mesh.surface_quads.at(f).size();
  EXPECT_EQ(quads % 2, 0u);
}

// `mesh surface` names the surfaces whose worst quad is below scaled Jacobian 0.3, worst first, in one warning: a
// parallelogram with a 11.3 degree corner (mapped: every quad a copy of its shape, sin 11.3 = 0.196) is named, a
// square meshed with it is not.
TEST(SchemeCommands, MeshSurfaceNamesTheSurfacesBelowScaledJacobianPointThree) {
  std::vector<std::string> warnings;
  log::Sink old = log::set_sink([&](log::Level l, std::string_view, std::string_view msg) {
    if (l == log::Level::Warning) warnings.emplace_back(msg);
  });
  Session s;
  for (const char* line : {"create vertex 0 0 0", "create vertex 1 0 0", "create vertex 2 0.2 0", "create vertex 1 0.2 0",
                           "create surface vertex 1 2 3 4", "create vertex 0 0 1", "create vertex 1 0 1",
                           "create vertex 1 1 1", "create vertex 0 1 1", "create surface vertex 5 6 7 8",
                           "surface all size 0.25", "surface all scheme map", "mesh surface all"})
    s.execute_line(line);
  log::set_sink(old);
  ASSERT_TRUE(s.mesh.is_meshed(GeomRef::surface(1)));
  ASSERT_TRUE(s.mesh.is_meshed(GeomRef::surface(2)));
  ASSERT_EQ(warnings.size(), 1u) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_NE(warnings[0].find("1 of 2 surfaces meshed has quads below scaled Jacobian 0.3: surface 1 (0.19"),
            std::string::npos)
      << warnings[0];
  EXPECT_EQ(warnings[0].find("surface 2"), std::string::npos) << warnings[0];
}
