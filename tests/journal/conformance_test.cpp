// Conformance with real CUBIT journals: every form of journal-syntax.md §5 ("Grammar looseness that
// real journals rely on") and the literal examples of §2 that hexloom supports, run through a
// journal::Session. Forms that are out of scope must fail with a clear one-line error, never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;

namespace {



/// The error must be one line and mention every word in `words`.
void expect_clear_error(Session& s, const std::string& line, std::initializer_list<const char*> words) {
  std::string e = error_of(s, line);
  ASSERT_FALSE(e.empty()) << "'" << line << "' should fail";
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  for (const char* w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << line << "' -> " << e;
}

/// Every volume mesh of the session, as one HexMesh, passes check_valid.
void expect_valid_mesh(const Session& s) {
  for (const auto& [v, hexes] : s.mesh.volume_hexes) {
    HexMesh m;
    std::map<NodeId, NodeId> local;
    for (const Hex& h : hexes) {
      Hex l;
      for (int k = 0; k < 8; ++k) {
        auto [it, fresh] = local.try_emplace(h[k], NodeId(local.size()));
        if (fresh) m.add_node(s.mesh.position(h[k]));
        l[k] = it->second;
      }
      m.add_hex(l);
    }
    EXPECT_TRUE(check_valid(m).empty()) << "volume " << v;
  }
}

double size_of(const Session& s, int vol, int axis) { return s.model.bbox(EntityType::Volume, vol).size()[axis]; }
double centre_of(const Session& s, int vol, int axis) {
  auto b = s.model.bbox(EntityType::Volume, vol);
  return 0.5 * (b.lo[axis] + b.hi[axis]);
}

}  // namespace

// ---- §5 abbreviations ----

TEST(Conformance, AbbreviatedPrimitives) {
  Quiet q;
  Session s;
  s.execute_line("bri x 10");
  s.execute_line("br x 10");
  s.execute_line("cyl rad 6 z 1");
  ASSERT_EQ(s.model.count(EntityType::Volume), 3);
  EXPECT_NEAR(size_of(s, 2, 0), 10, 1e-9);
  EXPECT_NEAR(size_of(s, 3, 0), 12, 1e-6);
  EXPECT_NEAR(size_of(s, 3, 2), 1, 1e-9);
}

TEST(Conformance, AbbreviatedMeshingCommands) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("vol 1 interval 2");
  ASSERT_TRUE(s.specs.volumes.count(1));
  EXPECT_EQ(s.specs.volumes[1].intervals.value_or(0), 2);
  s.execute_line("surf 1 scheme Map");
  EXPECT_TRUE(s.specs.surfaces.count(1));
  s.execute_line("mesh vol 1");
  EXPECT_EQ(s.mesh.volume_hexes[1].size(), 8u);
  s.execute_line("block 1 vol 1");
  s.execute_line("block 1 elem hex8");
  EXPECT_EQ(s.fe.blocks[1].elem_type, "hex8");
  expect_valid_mesh(s);
}

TEST(Conformance, BlockElemQuad4OnASurface) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("block 1 surface 1");
  s.execute_line("block 1 elem quad4");
  EXPECT_EQ(s.fe.blocks[1].elem_type, "quad4");
}

TEST(Conformance, AbbreviatedSubtract) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("brick x 2");
  s.execute_line("sub 2 from 1");
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_TRUE(s.model.exists(EntityType::Volume, 1));
  EXPECT_FALSE(s.model.exists(EntityType::Volume, 2));
}

TEST(Conformance, DelCurveAllIsAClearError) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  expect_clear_error(s, "del curve all", {"delete", "curve"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  s.execute_line("del vol all");
  EXPECT_EQ(s.model.count(EntityType::Volume), 0);
}

// ---- §5 optional words ----

TEST(Conformance, OptionalCreateWithAndInterval) {
  Quiet q;
  Session s;
  s.execute_line("create brick x 0.036 y 0.01 z 0.01");
  s.execute_line("brick x 10");
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
  s.execute_line("volume all interval size 3.0");
  EXPECT_DOUBLE_EQ(s.specs.volumes[2].size.value_or(0), 3.0);
  s.execute_line("volume all size 2.5");
  EXPECT_DOUBLE_EQ(s.specs.volumes[2].size.value_or(0), 2.5);
  s.execute_line("delete volume 1");
  s.execute_line("webcut body all plane xplane offset {.25 - 0.005}");
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
  s.execute_line("webcut volume all with plane yplane offset 0 noimprint nomerge");
  EXPECT_EQ(s.model.count(EntityType::Volume), 4);
}

TEST(Conformance, EntityTypeDefaultsToBody) {
  Quiet q;
  Session s;
  for (int i = 0; i < 4; ++i) s.execute_line(i % 2 ? "brick x 1" : "brick x 10");
  s.execute_line("subtract 2 from 1");
  s.execute_line("subtract body 4 from body 3");
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(s.model.exists(EntityType::Volume, 1));
  EXPECT_TRUE(s.model.exists(EntityType::Volume, 3));
}

// ---- §5 word order ----

TEST(Conformance, EntityFirstOrLast) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("brick x 1");
  s.execute_line("volume 1 move x 0.003 y 0.0 z 0.0");
  s.execute_line("move volume 2 x 12");
  EXPECT_NEAR(centre_of(s, 1, 0), 0.003, 1e-9);
  EXPECT_NEAR(centre_of(s, 2, 0), 12, 1e-9);
  s.execute_line("volume 1 copy move x 2.0 y 0.0 z 0.0");
  ASSERT_TRUE(s.model.exists(EntityType::Volume, 3));
  EXPECT_NEAR(centre_of(s, 3, 0), 2.003, 1e-9);
  s.execute_line("volume 1 move copy x 5");
  ASSERT_TRUE(s.model.exists(EntityType::Volume, 4));
  EXPECT_NEAR(centre_of(s, 4, 0), 5.003, 1e-9);
  EXPECT_NEAR(centre_of(s, 1, 0), 0.003, 1e-9);
  s.execute_line("volume 3 copy");
  EXPECT_EQ(s.model.count(EntityType::Volume), 5);
  s.execute_line("move volume 2 location 0 0 0.02 include_merged");
  EXPECT_NEAR(centre_of(s, 2, 2), 0.02, 1e-9);
  // surfaces cannot be moved on their own: a clear error, not a crash
  expect_clear_error(s, "surface 1 move copy x 1", {"surface"});
}

TEST(Conformance, RotateAngleBeforeOrAfterAbout) {
  Quiet q;
  Session s;
  for (int i = 0; i < 3; ++i) s.execute_line("brick x 4 y 2 z 1");
  s.execute_line("rotate volume 1 angle 90 about z include_merged");
  s.execute_line("rotate volume 2 about Z angle 90");
  s.execute_line("Body 3 copy rotate 90 about z");
  for (int v : {1, 2, 4}) {
    EXPECT_NEAR(size_of(s, v, 0), 2, 1e-6) << v;
    EXPECT_NEAR(size_of(s, v, 1), 4, 1e-6) << v;
  }
  EXPECT_NEAR(size_of(s, 3, 0), 4, 1e-6);
}

TEST(Conformance, ReflectScaleAndBooleansFromRealJournals) {
  Quiet q;
  Session s;
  s.execute_line("brick x 2");
  s.execute_line("volume 1 move x 2");
  s.execute_line("volume all copy reflect x");
  ASSERT_TRUE(s.model.exists(EntityType::Volume, 2));
  EXPECT_NEAR(centre_of(s, 2, 0), -2, 1e-9);
  s.execute_line("volume all scale 0.5");
  EXPECT_NEAR(size_of(s, 1, 0), 1, 1e-9);
  s.execute_line("unite volume all");
  EXPECT_EQ(s.model.count(EntityType::Body), 1);
  s.execute_line("reset");
  s.execute_line("brick x 2");
  s.execute_line("brick x 2");
  s.execute_line("volume 2 move x 1");
  s.execute_line("intersect volume 1 2 keep");
  EXPECT_EQ(s.model.count(EntityType::Volume), 3);
  s.execute_line("reset");
  s.execute_line("brick x 1");
  s.execute_line("brick x 4");
  s.execute_line("subtract volume 1 from volume 2 keep_tool");
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
}

// ---- §5 positional values ----

TEST(Conformance, PositionalMoveValues) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("volume 1 move 0 -0.5");
  EXPECT_NEAR(centre_of(s, 1, 0), 0, 1e-9);
  EXPECT_NEAR(centre_of(s, 1, 1), -0.5, 1e-9);
  EXPECT_NEAR(centre_of(s, 1, 2), 0, 1e-9);
  s.execute_line("volume 1 move 1 2 3");
  EXPECT_NEAR(centre_of(s, 1, 2), 3, 1e-9);
  expect_clear_error(s, "volume 1 move 1 2 3 4", {"4"});
}

TEST(Conformance, BottomUpCreationNextToASolid) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");  // vertices 1-8 exist: "create vertex" must not be taken for an entity list
  s.execute_line("create vertex 1. 0");
  s.execute_line("create vertex x 0.037 y 0.0 z 0.0");
  EXPECT_EQ(s.model.count(EntityType::Vertex), 10);
  EXPECT_NEAR(s.model.vertex_position(9).x, 1.0, 1e-12);
  EXPECT_NEAR(s.model.vertex_position(10).x, 0.037, 1e-12);
  // a loft is not built: the error names what is expected
  expect_clear_error(s, "create volume loft surface 1 2", {"create volume", "loft", "surface"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_TRUE(check_valid(s.model).empty());
}

// ---- §5 lists and case ----

TEST(Conformance, CommaIdLists) {
  Quiet q;
  Session s;
  for (int i = 0; i < 3; ++i) s.execute_line("brick x 1");
  s.execute_line("volume 1,2,3 size 0.5");
  s.execute_line("curve 1, 2 ,3 interval 4");
  for (int v = 1; v <= 3; ++v) EXPECT_DOUBLE_EQ(s.specs.volumes[v].size.value_or(0), 0.5);
  for (int c = 1; c <= 3; ++c) EXPECT_EQ(s.specs.curves[c].intervals.value_or(0), 4);
  s.execute_line("block 1 volume 1,2");
  EXPECT_EQ(s.fe.blocks[1].entities.size(), 2u);
}

TEST(Conformance, FreeKeywordCaseThroughExport) {
  Quiet q;
  Session s;
  auto dir = std::filesystem::temp_directory_path() / "hexloom_conformance_case";
  std::filesystem::create_directories(dir);
  s.execute_line("Brick X 10 Y 4 Z 2");
  s.execute_line("Webcut Volume 1 With Plane Xplane Offset 0 NoImprint NoMerge");
  s.execute_line("IMPRINT ALL");
  s.execute_line("MERGE ALL");
  s.execute_line("Volume All Size 1");
  s.execute_line("Mesh Volume All");
  s.execute_line("Block 1 Volume 1");
  s.execute_line("Block 2 Volume 2");
  s.execute_line("Block All Element Type HEX8");
  s.execute_line("Nodeset 1 Surface 4");
  s.execute_line("Sideset 2 Surface 6");
  s.execute_line("Sideset 2 Name 'x_pos'");
  s.execute_line("export Genesis '" + (dir / "case.g").string() + "' Overwrite");
  EXPECT_TRUE(std::filesystem::exists(dir / "case.g"));
  EXPECT_EQ(s.mesh.volume_hexes[1].size() + s.mesh.volume_hexes[2].size(), 80u);
  expect_valid_mesh(s);
  std::filesystem::remove_all(dir);
}

TEST(Conformance, TypographicQuotesAreQuotes) {
  // the CUBIT manual prints `Export Genesis ‘block.g’`; pasted journals carry those quotes
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("volume 1 name \u201Ccore\u201D");
  EXPECT_EQ(s.model.find_by_name(EntityType::Volume, "core").value_or(0), 1);
  s.execute_line("title \u2018a title\u2019");
  EXPECT_EQ(s.title, "a title");
}

// ---- §5 comments ----

TEST(Conformance, TrailingAndNonAsciiComments) {
  Quiet q;
  Session s;
  s.execute_line("## Cubit Version 10.2");
  s.execute_line("## Running 06/18/2007 10:26:50 AM");
  s.execute_line("## create brick x 10 x 10 z 10");
  s.execute_line("brick x 2 # a cube, don't mesh yet");
  s.execute_line("nodeset 1 volume 1 # bottom region");
  s.execute_line("sideset 3 surface 4 # \xE5\xBA\x95\xE9\x9D\xA2\xE3\x81\xAE\xE9\xA0\x98\xE5\x9F\x9F (Japanese)");
  s.execute_line("# \xE3\x83\xA1\xE3\x83\x83\xE3\x82\xB7\xE3\x83\xA5\xE7\x94\x9F\xE6\x88\x90");
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_EQ(s.fe.node_sets.count(1), 1u);
  EXPECT_EQ(s.fe.side_sets.count(3), 1u);
}

TEST(Conformance, JunkLineIsAnAmbiguityError) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  expect_clear_error(s, "c#urve ( at 0 0 0 ordinal 1 ordered ) name \"edge_xpos\"", {"'c'", "ambiguous"});
}

// ---- §5 recorded GUI clutter ----

TEST(Conformance, UndoGroupsAndRepeatedCommands) {
  Quiet q;
  Session s;
  s.run_text(
      "undo on\n"
      "undo group begin\n"
      "brick x 10\n"
      "undo group end\n"
      "volume 1 size auto factor 7\n"
      "volume 1 size auto factor 7\n"
      "volume 1 scheme map\n"
      "volume 1 scheme map\n"
      "set echo off\nset journal off\nset info off\n"
      "graphics off\n",
      "gui.jou");
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_EQ(s.volume_schemes[1], VolumeScheme::Map);
}

TEST(Conformance, InlinePythonIsRejectedClearly) {
  Quiet q;
  Session s;
  expect_clear_error(s, "#!python", {"python", "not supported"});
  // and in a file, the error names the line of '#!python', before any Python line is misread
  try {
    s.run_text("brick x 1\n#!python\ncubit.cmd('brick x 2')\n#!cubit\n", "py.jou");
    FAIL() << "should fail";
  } catch (const ReportedError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("py.jou:2: error:", 0), 0u) << e.what();
  }
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  s.execute_line("#!cubit");  // switching (back) to Cubit is a no-op
}

// ---- §2.15 APREPRO in journals ----

TEST(Conformance, ApreproDefinitionsOnCommentLines) {
  Quiet q;
  Session s;
  s.execute_line("#{x=2}");
  s.execute_line("# {dx=20*x}");
  s.execute_line("#{ LENGTH = 10 }");
  s.execute_line("bri x {dx} y {x*5.0} z {LENGTH/2-1}");
  EXPECT_NEAR(size_of(s, 1, 0), 40, 1e-9);
  EXPECT_NEAR(size_of(s, 1, 1), 10, 1e-9);
  EXPECT_NEAR(size_of(s, 1, 2), 4, 1e-9);
  s.execute_line("#{ang = atan2(1,1)*DEG}");
  s.execute_line("brick x {2*cosd(60)}");
  EXPECT_NEAR(size_of(s, 2, 0), 1, 1e-9);
}

TEST(Conformance, ApreproUnitsBeforeUnitsAreUndefinedVariables) {
  // before `Units(...)` a unit is an undefined variable: an error, never a silent 0 (tests/journal/groups_test.cpp
  // has the unit systems)
  Quiet q;
  Session s;
  expect_clear_error(s, "# {dx=20*ft}", {"undefined variable 'ft'", "Units("});
  expect_clear_error(s, "#{HOLE_RADIUS=0.125~in}", {"undefined variable 'in'", "Units("});
  expect_clear_error(s, "brick x {12.0*km}", {"'km'", "Units("});
  s.execute_line("#{Units(\"cgs\")}");
  s.execute_line("#{HOLE_RADIUS=0.125~in}");
  EXPECT_NEAR(std::get<double>(s.aprepro.evaluate("HOLE_RADIUS")), 0.3175, 1e-12);
}

TEST(Conformance, ApreproLoops) {
  Quiet q;
  Session s;
  s.run_text(
      "#{n = 3}\n"
      "#{i = 0}\n"
      "{loop(n)}\n"
      "brick x {i = i + 1}\n"
      "{endloop}\n",
      "loop.jou");
  ASSERT_EQ(s.model.count(EntityType::Volume), 3);
  EXPECT_NEAR(size_of(s, 3, 0), 3, 1e-9);
  // nested, and the '#{...}' spelling
  s.run_text(
      "#{loop(2)}\n"
      "{loop(2)}\n"
      "brick x 1\n"
      "{endloop}\n"
      "#{endloop}\n",
      "nested.jou");
  EXPECT_EQ(s.model.count(EntityType::Volume), 7);
}

TEST(Conformance, ApreproLoopErrorsAreClear) {
  Quiet q;
  Session s;
  try {
    s.run_text("{loop(2)}\nbrick x 1\n", "open.jou");
    FAIL() << "unterminated loop should fail";
  } catch (const ReportedError& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("open.jou:1: error:", 0), 0u) << m;
    EXPECT_NE(m.find("endloop"), std::string::npos) << m;
  }
  EXPECT_EQ(s.model.count(EntityType::Volume), 0);
  // an error inside the loop body names the body line
  Session t;
  try {
    t.run_text("{loop(2)}\nbrick x 1\nbrick q 1\n{endloop}\n", "body.jou");
    FAIL() << "should fail";
  } catch (const ReportedError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("body.jou:3: error:", 0), 0u) << e.what();
  }
  EXPECT_EQ(t.model.count(EntityType::Volume), 1);
  Session u;
  expect_clear_error(u, "{endloop}", {"endloop", "loop"});
}

TEST(Conformance, ApreproConditionals) {
  Quiet q;
  Session s;
  s.run_text(
      "#{fine = 1}\n"
      "#{Ifdef(fine)}\n"
      "brick x 1\n"
      "#{Else}\n"
      "brick x 2\n"
      "#{Endif}\n"
      "#{Ifndef(fine)}\n"
      "brick x 3\n"
      "#{Endif}\n"
      "#{Ifdef(coarse)}\n"
      "brick q 99\n"  // skipped: never parsed
      "#{Endif}\n",
      "if.jou");
  ASSERT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_NEAR(size_of(s, 1, 0), 1, 1e-9);
  expect_clear_error(s, "#{Endif}", {"Endif"});
}

// ---- §2.7 / §2.14: ids, names, playback ----

TEST(Conformance, CompressAndNamesAsRealJournalsWriteThem) {
  Quiet q;
  Session s;
  for (int i = 0; i < 3; ++i) s.execute_line("brick x 1");
  s.execute_line("delete volume 2");
  for (const char* c : {"compress", "compress ids", "compress all", "compress ids all"}) s.execute_line(c);
  EXPECT_TRUE(s.model.exists(EntityType::Volume, 2));
  EXPECT_FALSE(s.model.exists(EntityType::Volume, 3));
  s.execute_line("volume 1 rename \"coil\"");
  s.execute_line("surface 7 name \"fault_surface\"");
  s.execute_line("volume coil size 0.25");
  EXPECT_DOUBLE_EQ(s.specs.volumes[1].size.value_or(0), 0.25);
  s.execute_line("merge tolerance 1e-3");
  s.execute_line("imprint volume all with volume all");
  s.execute_line("merge volume all");
  s.execute_line("reset volume all");
  EXPECT_EQ(s.specs.volumes.count(1), 0u);
}

TEST(Conformance, ChainedPlaybackLikePyLith) {
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / "hexloom_conformance_playback";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "geometry.jou") << "## Cubit Version 16\nreset\nbrick x 10 y 4 z 2\n";
  std::ofstream(dir / "bc.jou") << "nodeset 1 surface 4\nsideset 2 surface 6\nstop\nbrick q 1\n";
  std::ofstream(dir / "main.jou") << "playback 'geometry.jou'\nplayback 'bc.jou'\nvolume 1 size 1\nmesh volume 1\n";
  Session s;
  EXPECT_EQ(s.run_file((dir / "main.jou").string()), 0);
  EXPECT_EQ(s.mesh.volume_hexes[1].size(), 80u);
  EXPECT_EQ(s.fe.node_sets.count(1), 1u);
  expect_valid_mesh(s);
  std::filesystem::remove_all(dir);
}

TEST(Conformance, OutOfScopeFormsFailClearly) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("brick x 1");
  expect_clear_error(s, "chop volume 1 with volume 2", {"unknown command 'chop'"});
  expect_clear_error(s, "import acis 'a.sat'", {"acis"});
  expect_clear_error(s, "sideset 2 surface 6 wrt volume 1", {"'wrt'"});
  expect_clear_error(s, "block 1 description 'd'", {"description"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
}

// ---- §2.15 / §2.16: bare APREPRO lines, ranges, messages ----

TEST(Conformance, BareApreproLinesOnlyDefine) {
  // `{x = 2}` without '#' is common in journals: it defines x and is not a command "2"
  Quiet q;
  Session s;
  s.execute_line("{x = 2}");
  s.execute_line("  {w = x*3} {name = \"core\"}  # two definitions");
  s.execute_line("brick x {w}");
  s.execute_line("volume 1 name '{name}'");
  EXPECT_NEAR(size_of(s, 1, 0), 6, 1e-9);
  EXPECT_EQ(s.model.find_by_name(EntityType::Volume, "core").value_or(0), 1);
  expect_clear_error(s, "{w} x 1", {"unknown command '6'"});  // a value followed by words is still a command
  // a block that yields a command runs it (APREPRO-generated commands)
  s.execute_line("{cmd = \"brick x \" + tostring(x)}");
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  s.execute_line("{cmd}");
  ASSERT_EQ(s.model.count(EntityType::Volume), 2);
  EXPECT_NEAR(size_of(s, 2, 0), 2, 1e-9);
}

TEST(Conformance, RangesSkipAbsentIdsButListedIdsMustExist) {
  // the manual's `List Curve 1 to 50 except 2 4 6` on a model with fewer curves
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  s.execute_line("curve 1 to 50 except 2 4 6 interval 3");
  EXPECT_EQ(s.specs.curves.size(), 9u);
  EXPECT_TRUE(s.specs.curves.count(12));
  EXPECT_FALSE(s.specs.curves.count(2));
  s.execute_line("Surface 1 2 4 to 6 by 2 3 4 5 Scheme Map");
  EXPECT_EQ(s.specs.surfaces.size(), 6u);
  s.execute_line("curve 3 to 8 step 2 interval 5");
  EXPECT_EQ(s.specs.curves[5].intervals.value_or(0), 5);
  EXPECT_EQ(s.specs.curves[8].intervals.value_or(0), 3);
  expect_clear_error(s, "curve 13 interval 2", {"curve 13 does not exist"});
  expect_clear_error(s, "curve 12 13 interval 2", {"curve 13 does not exist"});
  expect_clear_error(s, "volume 5 to 9 size 1", {"no volume", "range"});
}

TEST(Conformance, UnknownEntityTypeNamesTheExpectedTypes) {
  Quiet q;
  Session s;
  s.execute_line("brick x 1");
  expect_clear_error(s, "quality hex all scaled jacobian histogram", {"'hex'", "volume"});
  expect_clear_error(s, "mesh tet all", {"'tet'", "volume"});
}

TEST(Conformance, ApreproIncludeAndCinclude) {
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / "hexloom_conformance_include";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "params.jou") << "#{L = 8}\n{H = L/4}\n";
  std::ofstream(dir / "main.jou") << "{include(\"params.jou\")}\n#{cinclude(\"optional.jou\")}\nbrick x {L} z {H}\n";
  Session s;
  EXPECT_EQ(s.run_file((dir / "main.jou").string()), 0);
  ASSERT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_NEAR(size_of(s, 1, 0), 8, 1e-9);
  EXPECT_NEAR(size_of(s, 1, 2), 2, 1e-9);
  std::ofstream(dir / "bad.jou") << "brick x 1\n{include(\"missing.jou\")}\n";
  try {
    s.run_file((dir / "bad.jou").string());
    FAIL() << "missing include should fail";
  } catch (const ReportedError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("bad.jou:2: error:"), std::string::npos) << m;
    EXPECT_NE(m.find("missing.jou"), std::string::npos) << m;
  }
  std::filesystem::remove_all(dir);
}

TEST(Conformance, ByteOrderMarkIsIgnored) {
  // journals saved by Windows editors start with a UTF-8 byte order mark
  Quiet q;
  Session s;
  EXPECT_EQ(s.run_text("\xEF\xBB\xBFreset\r\nbrick x 3\r\n", "bom.jou"), 0);
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
}

TEST(Conformance, DirectivesWithTrailingCommentsAndNesting) {
  Quiet q;
  Session s;
  s.run_text(
      "#{i = 0}\n"
      "{Loop(3)}   # three bricks\n"
      "#{i = i + 1}\n"
      "#{If(i == 2)}  # the middle one is bigger\n"
      "brick x 5\n"
      "#{Else}\n"
      "brick x 1\n"
      "#{Endif} # if\n"
      "{EndLoop} # loop\n",
      "nest.jou");
  ASSERT_EQ(s.model.count(EntityType::Volume), 3);
  EXPECT_NEAR(size_of(s, 1, 0), 1, 1e-9);
  EXPECT_NEAR(size_of(s, 2, 0), 5, 1e-9);
  EXPECT_NEAR(size_of(s, 3, 0), 1, 1e-9);
  try {
    s.run_text("#{Ifdef(i)}\nbrick x 1\n", "open_if.jou");
    FAIL() << "unterminated Ifdef should fail";
  } catch (const ReportedError& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("open_if.jou:1: error:", 0), 0u) << m;
    EXPECT_NE(m.find("Endif"), std::string::npos) << m;
  }
}

TEST(Conformance, RealLookingJournalReplaysToAnExodusFile) {
  // a journal in the style of the peridigm/moose/pylith ones: auto-journal header, APREPRO on comment
  // lines, abbreviations, GUI clutter, free case, trailing and non-ASCII comments
  Quiet q;
  auto dir = std::filesystem::temp_directory_path() / "hexloom_conformance_real";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "plate.jou")
      << "## Cubit Version 16.08\n"
         "## Running 06/18/2007 10:26:50 AM\n"
         "#{Ifndef(LENGTH)}\n"
         "#{LENGTH = 10}\n"
         "#{Endif}\n"
         "# {WIDTH = LENGTH*0.4}\n"
         "{HEIGHT = 2}\n"
         "reset\n"
         "undo group begin\n"
         "bri x {LENGTH} y {WIDTH} z {HEIGHT}   # plate \xE6\x9D\xBF\n"
         "undo group end\n"
         "Webcut Volume 1 With Plane Xplane Offset 0 NoImprint NoMerge\n"
         "imprint all\n"
         "merge all\n"
         "vol all interval size 1.0\n"
         "vol all interval size 1.0\n"
         "surf 1 to 20 scheme Map\n"
         "mesh vol all\n"
         "block 1 vol 1,2\n"
         "block 1 elem HEX8\n"
         "block 1 name \"plate\"\n"
         "Nodeset 1 Surface 4\n"
         "Sideset 2 Surface 6   # x = +L/2\n"
         "set large exodus file on\n"
         "title 'plate'\n"
         "export Genesis 'plate.g' overwrite\n";
  Session s;
  EXPECT_EQ(s.run_file((dir / "plate.jou").string()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "plate.g"));
  EXPECT_EQ(s.mesh.volume_hexes[1].size() + s.mesh.volume_hexes[2].size(), 80u);
  EXPECT_EQ(s.title, "plate");
  expect_valid_mesh(s);
  std::filesystem::remove_all(dir);
}
