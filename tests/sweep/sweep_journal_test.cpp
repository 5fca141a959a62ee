// `volume <v> scheme sweep` through the journal: source/target syntax, the summary, clear errors.
#include <gtest/gtest.h>

#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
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
  EXPECT_NE(error_of(t, "volume 1 scheme tetmesh").find("not available"), std::string::npos);
}
