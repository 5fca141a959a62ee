#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;

TEST(Tokens, NumbersStringsComments) {
  auto t = tokenize("brick x 1e-2, y -.5 'a b' \"c\"");
  ASSERT_EQ(t.size(), 7u);
  EXPECT_TRUE(t[2].is_number());
  EXPECT_DOUBLE_EQ(t[2].number(), 0.01);
  EXPECT_DOUBLE_EQ(t[4].number(), -0.5);
  EXPECT_TRUE(t[5].quoted);
  EXPECT_EQ(t[5].text, "a b");
  EXPECT_EQ(strip_comment("nodeset 1 volume 2 # bottom 'x'"), "nodeset 1 volume 2 ");
  EXPECT_EQ(strip_comment("title 'a # b'"), "title 'a # b'");
  EXPECT_FALSE((Token{"inf", false}.is_number()));
  EXPECT_DOUBLE_EQ((Token{"2d3", false}.number()), 2000);
}

TEST(Parser, AbbreviationsAndOptionalCreate) {
  Quiet q;
  Session s;
  s.execute_line("bri x 10");
  s.execute_line("create brick width 2 depth 3 height 4");
  s.execute_line("BRICK X 1 # trailing comment");
  EXPECT_EQ(s.model.ids(geom::EntityType::Volume).size(), 3u);
  s.execute_line("vol 1 size 2");
  ASSERT_TRUE(s.specs.volumes[1].size.has_value());
  EXPECT_DOUBLE_EQ(*s.specs.volumes[1].size, 2.0);
  s.execute_line("curve 1 2 4 to 6 by 2 interval 3");
  EXPECT_TRUE(s.specs.curves.count(4) && s.specs.curves.count(6) && !s.specs.curves.count(5));
  EXPECT_TRUE(s.specs.curves[1].hard);
  s.execute_line("surface all except 2 scheme map");
  EXPECT_EQ(s.specs.surfaces.count(2), 0u);
  EXPECT_EQ(s.specs.surfaces.count(3), 1u);
  s.execute_line("volume 2 scheme weave");
  EXPECT_EQ(s.volume_schemes[2], VolumeScheme::Weave);
}

TEST(Parser, ErrorsNameWhatIsWrong) {
  Quiet q;
  Session s;
  EXPECT_NE(error_of(s, "brik x 10").find("unknown command 'brik'"), std::string::npos);
  EXPECT_NE(error_of(s, "brik x 10").find("brick"), std::string::npos);  // nearest suggestion
  EXPECT_NE(error_of(s, "s 1 size 1").find("ambiguous"), std::string::npos);
  EXPECT_NE(error_of(s, "brick x").find("missing value for x"), std::string::npos);
  EXPECT_NE(error_of(s, "volume 7 size 1").find("volume 7 does not exist"), std::string::npos);
  EXPECT_NE(error_of(s, "brick x {nope}").find("undefined variable 'nope'"), std::string::npos);
  EXPECT_NE(error_of(s, "playback 'does_not_exist.jou'").find("cannot read"), std::string::npos);
  s.execute_line("brick x 1");
  EXPECT_NE(error_of(s, "volume 1 size -1").find("size must be positive"), std::string::npos);
  EXPECT_NE(error_of(s, "brick x 1 q 2").find("got 'q'"), std::string::npos);
}

TEST(Parser, AprereproAndGuiCommandsAreAccepted) {
  Quiet q;
  Session s;
  s.execute_line("#{len = 4}");
  s.execute_line("brick x {len} y {len/2}");
  s.execute_line("undo group begin");
  s.execute_line("graphics off");
  s.execute_line("set journal off");
  s.execute_line("view iso");
  s.execute_line("display");
  s.execute_line("## Cubit Version 16");
  auto b = s.model.bbox(geom::EntityType::Volume, 1);
  EXPECT_NEAR(b.size().x, 4, 1e-9);
  EXPECT_NEAR(b.size().y, 2, 1e-9);
  s.execute_line("#{vid = Id(\"volume\")}");
  EXPECT_EQ(std::get<double>(*s.aprepro.find("vid")), 1.0);
}

TEST(Parser, CommandTableDrivesHelpAndDocs) {
  Quiet q;
  Session s;
  s.execute_line("help brick");
  EXPECT_NE(error_of(s, "help nosuchthing").find("no command"), std::string::npos);
  std::string md = command_reference_markdown();
  for (const auto& c : command_table()) EXPECT_NE(md.find(c.usage), std::string::npos);
}

TEST(Parser, RunFileReportsLineNumbers) {
  Quiet q;
  Session s;
  try {
    s.run_text("brick x 1\n\nbrick q 2\nbrick x 3\n", "t.jou");
    FAIL() << "run_text should have thrown";
  } catch (const ReportedError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.jou:3: error: brick: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(s.model.ids(geom::EntityType::Volume).size(), 1u);  // stopped at the first error
  Session c;
  c.continue_on_error = true;
  EXPECT_EQ(c.run_text("brick x 1\nbrick q 2\nbrick x 3\n", "t.jou"), 1);
  EXPECT_EQ(c.model.ids(geom::EntityType::Volume).size(), 2u);
}

TEST(Parser, ExitEndsNestedPlaybackAndTheSession) {
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / ("hexloom_exit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inner.jou") << "brick x 1\nexit\nbrick x 2\n";
  std::ofstream(dir / "outer.jou") << "playback 'inner.jou'\nbrick x 3\n";
  Session s;
  EXPECT_EQ(s.run_file((dir / "outer.jou").string()), 0);
  EXPECT_EQ(s.model.ids(geom::EntityType::Volume).size(), 1u);
  EXPECT_TRUE(s.exit_requested_);
  std::ofstream(dir / "stop.jou") << "brick x 1\nstop\nbrick x 2\n";
  std::ofstream(dir / "outer2.jou") << "playback 'stop.jou'\nbrick x 3\n";
  Session t;
  t.run_file((dir / "outer2.jou").string());
  EXPECT_EQ(t.model.ids(geom::EntityType::Volume).size(), 2u);  // stop ends only the inner file
  std::filesystem::remove_all(dir);
}

TEST(Parser, ContinueOnErrorCountsFailuresInsidePlaybackAndInclude) {
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / ("hexloom_nested_fail_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inner.jou") << "brick x 1\nbrick q 2\nbogus\nbrick x 3\n";
  std::ofstream(dir / "middle.jou") << "playback 'inner.jou'\n";
  std::ofstream(dir / "outer.jou") << "playback 'middle.jou'\nbrick x 4\n";
  std::ofstream(dir / "incl.jou") << "{include(\"inner.jou\")}\nbrick x 4\n";
  Session c;
  c.continue_on_error = true;
  // the two failing lines of inner.jou, two playbacks deep, are counted by the top-level file
  EXPECT_EQ(c.run_file((dir / "outer.jou").string()), 2);
  EXPECT_EQ(c.model.ids(geom::EntityType::Volume).size(), 3u);  // the rest of each file ran
  Session d;
  d.continue_on_error = true;
  EXPECT_EQ(d.run_file((dir / "incl.jou").string()), 2);
  Session e;
  e.continue_on_error = true;
  std::ofstream(dir / "clean.jou") << "brick x 1\n";
  EXPECT_EQ(e.run_text("playback '" + (dir / "clean.jou").string() + "'\nbrick x 2\n", "t.jou"), 0);
  EXPECT_EQ(e.run_text("playback '" + (dir / "inner.jou").string() + "'\n", "t.jou"), 2);
  EXPECT_EQ(e.run_text("brick x 5\n", "t.jou"), 0) << "a later run does not inherit earlier failures";
  std::filesystem::remove_all(dir);
}

TEST(Parser, DeleteMeshKeepsCurvesThatMeshedSurfacesStillUse) {
  // the curve clean-up that `delete mesh ... propagate` shares with the weave's remeshing retry
  Quiet q;
  Session s;
  for (const char* l : {"brick x 1", "volume 1 interval 2", "mesh surface all"}) s.execute_line(l);
  const std::vector<int> c1 = s.model.surface_curves(1);
  s.execute_line("delete mesh surface 1");
  EXPECT_FALSE(s.mesh.is_meshed(GeomRef::surface(1)));
  for (int c : c1) EXPECT_TRUE(s.mesh.is_meshed(GeomRef::curve(c))) << "curve " << c;  // its neighbours use them
  s.execute_line("delete mesh surface all");
  for (int c : c1) EXPECT_TRUE(s.mesh.is_meshed(GeomRef::curve(c))) << "curve " << c;  // without propagate
  s.execute_line("mesh surface all");
  s.execute_line("delete mesh surface all propagate");  // now no meshed surface uses them
  for (int c : c1) EXPECT_FALSE(s.mesh.is_meshed(GeomRef::curve(c))) << "curve " << c;
}
