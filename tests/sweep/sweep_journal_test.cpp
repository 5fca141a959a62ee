// `volume <v> scheme sweep` through the journal: source/target syntax, the summary, clear errors.
#include <gtest/gtest.h>

#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "../journal/journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;

TEST(SweepJournal, CylinderSweepsWithGivenSourceAndTarget) {
  Quiet q;
  Session s;
  s.run_text("cylinder height 4 radius 2\nvolume 1 scheme sweep source surface 2 target surface 1\n"
             "volume 1 size 0.5\nmesh volume 1\n",
             "t.jou");
  ASSERT_TRUE(s.mesh.volume_hexes.count(1));
  const std::size_t hexes = s.mesh.volume_hexes.at(1).size();
  EXPECT_EQ(hexes, s.mesh.surface_quads.at(2).size() * 8);  // height 4 at size 0.5: 8 layers
  EXPECT_EQ(s.mesh.surface_quads.at(1).size(), s.mesh.surface_quads.at(2).size());
}

TEST(SweepJournal, FoundSourceAndCurveIntervalGiveTheLayers) {
  Quiet q;
  Session s;
  s.run_text("prism height 2 sides 6 radius 2\nvolume 1 scheme sweep\nvolume 1 size 0.5\nmesh volume 1\n", "t.jou");
  ASSERT_TRUE(s.mesh.volume_hexes.count(1));
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size() % 4, 0u);  // 2 / 0.5 = 4 layers
}

TEST(SweepJournal, NonExtrusionsAreClearErrors) {
  Quiet q;
  Session s;
  s.execute_line("sphere radius 1");
  s.execute_line("volume 1 scheme sweep");
  std::string e = error_of(s, "mesh volume 1");
  EXPECT_NE(e.find("volume 1: cannot sweep"), std::string::npos) << e;
  EXPECT_FALSE(s.mesh.volume_hexes.count(1));
  Session t;
  t.execute_line("brick x 1");
  EXPECT_NE(error_of(t, "volume 1 scheme sweep source surface 99").find("surface 99 does not exist"), std::string::npos);
  t.execute_line("volume 1 scheme polyhedron");
  EXPECT_NE(error_of(t, "mesh volume 1").find("scheme polyhedron"), std::string::npos);
}

TEST(SweepJournal, AutoSweepsExtrusionsButMapsBoxes) {
  Quiet q;
  Session s;
  s.run_text("cylinder height 2 radius 1\nvolume 1 size 0.25\nmesh volume 1\n", "t.jou");
  ASSERT_TRUE(s.mesh.volume_hexes.count(1));
  // swept: 8 layers of the cap's quads, and the two caps carry the same mesh
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), s.mesh.surface_quads.at(1).size() * 8);
  EXPECT_EQ(s.mesh.surface_quads.at(1).size(), s.mesh.surface_quads.at(2).size());
  Session b;
  b.run_text("brick x 2 y 3 z 4\ncurve 1 interval 3\nmesh volume 1\n", "b.jou");
  ASSERT_TRUE(b.mesh.volume_hexes.count(1));
  EXPECT_EQ(b.mesh.volume_hexes.at(1).size(), 3u * 3 * 5);  // map with the hard interval on curve 1
  Session w;
  w.run_text("cylinder height 4 radius 2\nvolume 1 size 1\nvolume 1 scheme weave\nmesh volume 1\n", "w.jou");
  ASSERT_TRUE(w.mesh.volume_hexes.count(1));
  EXPECT_TRUE(w.weaves.count(1));  // woven (a weave record), not swept
  EXPECT_FALSE(s.weaves.count(1));
  EXPECT_FALSE(b.weaves.count(1));
}

TEST(SweepJournal, MergedHalvesSweepConformingly) {
  // the second half finds the shared cut surface meshed by the first and reuses that mesh node for node
  Quiet q;
  Session s;
  s.run_text("cylinder height 4 radius 2\nwebcut volume 1 with plane xplane\nmerge all\nvolume all size 0.5\n"
             "mesh volume all\n",
             "t.jou");
  ASSERT_TRUE(s.mesh.volume_hexes.count(1) && s.mesh.volume_hexes.count(2));
  HexMesh all;
  for (NodeId n : id_range<NodeId>(static_cast<std::uint32_t>(s.mesh.num_nodes()))) all.add_node(s.mesh.position(n));
  for (int v : {1, 2})
    for (const Hex& h : s.mesh.volume_hexes.at(v)) all.add_hex(h);
  EXPECT_TRUE(check_valid(all).empty());
  // faces used by one hex = the outer boundary: every surface's quads except the shared (merged) one
  std::size_t outer = 0;
  for (auto& [f, qs] : s.mesh.surface_quads)
    if (s.model.surface_volumes(f).size() == 1) outer += qs.size();
  FaceMatching fm = match_faces(all);
  std::size_t once = 0;
  for (auto u : fm.uses) once += u == 1 ? 1 : 0;
  EXPECT_EQ(once, outer);
}

TEST(SweepJournal, AStalledWeaveNamesTheSweepForExtrusionsAndRevolutions) {
  Quiet q;
  Session s;  // a hexagonal prism: its weave stalls, it is a straight extrusion
  s.execute_line("set fill off");  // the stall is reported, not filled
  s.execute_line("prism height 2 sides 6 radius 2");
  s.execute_line("volume 1 size 0.75");
  s.execute_line("surface 1 2 scheme pave");  // explicit: no retry with circle caps
  s.execute_line("volume 1 scheme weave");
  std::string e = error_of(s, "mesh volume 1");
  if (e.find("stalled") != std::string::npos) {
    EXPECT_NE(e.find("is a straight extrusion of surface"), std::string::npos) << e;
  }
  Session t;  // the quarter torus: a revolution
  for (const char* l : {"torus major 5 minor 1.5", "webcut volume 1 with plane xplane",
                        "webcut volume all with plane yplane", "delete volume 2 3 4", "volume 1 size 0.75",
                        "surface 3 9 scheme pave", "volume 1 scheme weave"})
    t.execute_line(l);
  std::string r = error_of(t, "mesh volume 1");
  if (r.find("stalled") != std::string::npos) {
    EXPECT_NE(r.find("is a revolution of surface"), std::string::npos) << r;
    EXPECT_EQ(r.find("straight extrusion"), std::string::npos) << r;
  }
  // both weaves stall today; if one starts to mesh, this test no longer checks its hint
  EXPECT_TRUE(e.find("stalled") != std::string::npos || r.find("stalled") != std::string::npos) << e << r;
}

TEST(SweepJournal, AStalledWeaveNamesTheSurfacesWhoseLoopsCrossThemselvesAndTheCircleScheme) {
  // the cylinder at size 0.7 with its caps paved on request: the caps' loops cross themselves, the weave stalls,
  // and the hint names both caps and the scheme that gives them simple loops; following it meshes the volume
  Quiet q;
  Session s;
  for (const char* l : {"set fill off", "cylinder height 4 radius 2", "volume 1 size 0.7", "surface 1 2 scheme pave",
                        "volume 1 scheme weave"})
    s.execute_line(l);
  std::string e = error_of(s, "mesh volume 1");
  ASSERT_NE(e.find("stalled"), std::string::npos) << e;
  EXPECT_NE(e.find("quads crossed twice by one surface loop: surface 1 ("), std::string::npos) << e;
  EXPECT_NE(e.find("'surface 1 2 scheme circle'"), std::string::npos) << e;
  EXPECT_FALSE(s.mesh.volume_hexes.count(1));
  Session t;
  for (const char* l : {"cylinder height 4 radius 2", "volume 1 size 0.7", "surface 1 2 scheme circle",
                        "volume 1 scheme weave", "mesh volume 1"})
    t.execute_line(l);
  ASSERT_TRUE(t.mesh.volume_hexes.count(1));
  EXPECT_GT(t.mesh.volume_hexes.at(1).size(), 0u);
}

TEST(SweepJournal, AStalledWeaveOnAutoPavedDisksIsRetriedWithCircleCaps) {
  // the same cylinder with the caps left to scheme auto (paved): the weave stalls, the caps are remeshed with
  // scheme circle and the weave is tried once more, which meshes the volume (a scheme the user chose is kept:
  // previous test)
  Quiet q;
  Session s;
  for (const char* l : {"cylinder height 4 radius 2", "volume 1 size 0.7", "volume 1 scheme weave", "mesh volume 1"})
    s.execute_line(l);
  ASSERT_TRUE(s.mesh.volume_hexes.count(1));
  EXPECT_GT(s.mesh.volume_hexes.at(1).size(), 0u);
  for (int cap : {1, 2}) {
    ASSERT_TRUE(s.specs.surfaces.count(cap));
    EXPECT_EQ(s.specs.surfaces.at(cap).scheme, surfmesh::Scheme::Circle);
  }
  EXPECT_EQ(surfmesh::auto_scheme(s.model, s.specs, 3), surfmesh::Scheme::Map);  // the side stays mapped
}

TEST(SweepJournal, AStalledWeaveOnAutoPavedFacesWithAHoleIsRetriedWithPolarFaces) {
  // examples/shapes/plate_hole.jou woven: the paved top and bottom (an outer loop and a hole) make the weave
  // stall; they are remeshed with scheme hole and the weave closes
  Quiet q;
  Session s;
  for (const char* l : {"brick x 10 y 10 z 2", "cylinder height 4 radius 2", "subtract volume 2 from volume 1",
                        "volume 1 size 1", "volume 1 scheme weave", "mesh volume 1"})
    s.execute_line(l);
  ASSERT_TRUE(s.mesh.volume_hexes.count(1));
  EXPECT_EQ(s.mesh.volume_hexes.at(1).size(), 240u);
  int holes = 0;
  for (int f : s.model.volume_surfaces(1))
    if (s.specs.surfaces.count(f) && s.specs.surfaces.at(f).scheme == surfmesh::Scheme::Hole) ++holes;
  EXPECT_EQ(holes, 2);
}

TEST(SweepJournal, NoRetryWhenTheUserMeshedTheSurfacesFirst) {
  // surfaces meshed by an earlier command are the user's: a stalled weave does not remesh them
  Quiet q;
  Session s;
  for (const char* l : {"set fill off", "cylinder height 4 radius 2", "volume 1 size 0.7", "volume 1 scheme weave",
                        "mesh surface all"})
    s.execute_line(l);
  const std::size_t cap_quads = s.mesh.surface_quads.at(1).size();
  std::string e = error_of(s, "mesh volume 1");
  EXPECT_NE(e.find("stalled"), std::string::npos) << e;
  EXPECT_EQ(s.mesh.surface_quads.at(1).size(), cap_quads);
  EXPECT_FALSE(s.specs.surfaces.count(1) && s.specs.surfaces.at(1).scheme == surfmesh::Scheme::Circle);
}

TEST(SweepJournal, AFailedRetryLeavesTheSurfacesAsTheCommandFoundThem) {
  // the plate with a hole at size 0.75: the paved faces stall the weave, and so do the polar faces of the retry
  // (a last ring-shaped cavity, docs/weave.md); the paved meshes and the auto schemes are restored and the first
  // stall is reported (at 0.8, the size this test had, interval matching's optimum now gives a weave that closes)
  Quiet q;
  Session s;
  for (const char* l : {"set fill off", "brick x 10 y 10 z 2", "cylinder height 4 radius 2",
                        "subtract volume 2 from volume 1", "volume 1 size 0.75", "volume 1 scheme weave"})
    s.execute_line(l);
  std::string e = error_of(s, "mesh volume 1");
  ASSERT_NE(e.find("stalled"), std::string::npos) << e;
  EXPECT_NE(e.find("scheme hole"), std::string::npos) << e;  // the hint of the first (paved) stall
  EXPECT_NE(e.find("tried with 11 (hole) 12 (hole): volume 1: whisker weaving stalled"), std::string::npos) << e;
  EXPECT_FALSE(s.mesh.volume_hexes.count(1));
  for (int f : s.model.volume_surfaces(1)) {
    EXPECT_TRUE(s.mesh.is_meshed(GeomRef::surface(f))) << "surface " << f;
    EXPECT_FALSE(s.specs.surfaces.count(f) && s.specs.surfaces.at(f).scheme == surfmesh::Scheme::Hole) << f;
  }
  Session t;  // the same journal meshing only the surfaces: the same paved meshes
  for (const char* l : {"brick x 10 y 10 z 2", "cylinder height 4 radius 2", "subtract volume 2 from volume 1",
                        "volume 1 size 0.75", "mesh surface all"})
    t.execute_line(l);
  for (int f : s.model.volume_surfaces(1)) EXPECT_EQ(s.mesh.surface_quads.at(f).size(), t.mesh.surface_quads.at(f).size());
}
