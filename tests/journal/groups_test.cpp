// Groups, entity filters and mesh entities in entity lists (issue 14 item 5), and the APREPRO unit systems (item 6).
// Known answers: the ids a list selects on bricks whose numbering is fixed (surface 1 +z, 2 -z, 3 -y, 4 -x, 5 +y,
// 6 +x), the counts of a 2x2x2 mapped brick (27 nodes, 24 faces, 8 hexes), and the exported sets read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <unistd.h>

#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/journal/session.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;
namespace fs = std::filesystem;

namespace {

void expect_error(Session& s, const std::string& line, std::initializer_list<const char*> words) {
  std::string e = error_of(s, line);
  ASSERT_FALSE(e.empty()) << "'" << line << "' should fail";
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  for (const char* w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << line << "' -> " << e;
}

/// Members of a group of one geometry type, sorted.
std::vector<int> members(const Session& s, const std::string& name, EntityType t) {
  for (auto& [id, g] : s.groups)
    if (g.name == name) {
      std::vector<int> out;
      for (auto& [gt, gid] : g.members.geometry)
        if (gt == t) out.push_back(gid);
      std::sort(out.begin(), out.end());
      return out;
    }
  ADD_FAILURE() << "no group " << name;
  return {};
}
const Group& group(const Session& s, const std::string& name) {
  for (auto& [id, g] : s.groups)
    if (g.name == name) return g;
  throw std::runtime_error("no group " + name);
}

double num(Session& s, const std::string& expr) { return std::get<double>(s.aprepro.evaluate(expr)); }

/// Two 10-cubes side by side along x, merged (volume 1 at x in [-5,5], volume 2 at [5,15]).
void two_merged_bricks(Session& s) {
  s.execute_line("brick x 10");
  s.execute_line("brick x 10");
  s.execute_line("volume 2 move x 10");
  s.execute_line("merge all");
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexloom_groups_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Export the session's mesh of the 10-cube in 2x2x2 hexes to dir_/name (without overwrite) and check it: 8 hexes,
  /// 27 nodes, volume 1000, and the given numbers of blocks and sets.
  io::ExodusModel export_brick_2x2x2(Session& s, const std::string& name, std::size_t blocks, std::size_t node_sets,
                                     std::size_t side_sets) {
    const fs::path f = dir_ / name;
    s.execute_line("export mesh '" + f.string() + "'");
    hexloom::test::ExodusExpect want;
    want.elems = 8;
    want.nodes = 27;
    want.blocks = blocks;
    want.node_sets = node_sets;
    want.side_sets = side_sets;
    want.volume = 1000;
    return hexloom::test::expect_valid_exodus(f, want).model;
  }
  fs::path dir_;
};

}  // namespace

// ---- groups of geometry ----

TEST(Groups, AddRemoveRenameAndDelete) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("group \"sides\" add surface 3 to 6");
  EXPECT_EQ(members(s, "sides", EntityType::Surface), (std::vector<int>{3, 4, 5, 6}));
  s.execute_line("group \"sides\" remove surface 4");
  EXPECT_EQ(members(s, "sides", EntityType::Surface), (std::vector<int>{3, 5, 6}));
  s.execute_line("group \"sides\" add curve in surface 1 vertex 1");
  EXPECT_EQ(members(s, "sides", EntityType::Curve).size(), 4u);
  EXPECT_EQ(members(s, "sides", EntityType::Vertex), (std::vector<int>{1}));
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups.begin()->first, 1);
  s.execute_line("group 1 name \"walls\"");
  EXPECT_EQ(group(s, "walls").id, 1);
  s.execute_line("group \"top\" equals surface with z_coord > 4");
  EXPECT_EQ(members(s, "top", EntityType::Surface), (std::vector<int>{1}));
  EXPECT_DOUBLE_EQ(num(s, "Id(\"group\")"), 2);
  EXPECT_DOUBLE_EQ(num(s, "NumGroups()"), 2);
  // a geometry list through a group: the surfaces in it, and the curves of those surfaces
  s.execute_line("nodeset 1 surface in group walls");
  EXPECT_EQ(s.fe.node_sets.at(1).entities.size(), 3u);
  s.execute_line("delete group walls");
  EXPECT_EQ(s.groups.size(), 1u);
  s.execute_line("delete group all");
  EXPECT_TRUE(s.groups.empty());
}

TEST(Groups, GroupArithmeticAsPylithWritesIt) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("group \"a\" add surface 1 3 4");
  s.execute_line("group \"b\" add surface 3 4 6");
  s.execute_line("group \"both\" intersect a with b");
  EXPECT_EQ(members(s, "both", EntityType::Surface), (std::vector<int>{3, 4}));
  s.execute_line("group \"either\" unite group a with group b");
  EXPECT_EQ(members(s, "either", EntityType::Surface), (std::vector<int>{1, 3, 4, 6}));
  s.execute_line("group \"only_b\" subtract a from b");
  EXPECT_EQ(members(s, "only_b", EntityType::Surface), (std::vector<int>{6}));
}

TEST(Groups, FailuresAreClearAndLeaveNothingBehind) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  expect_error(s, "group \"g\" add surface 99", {"surface 99 does not exist"});
  EXPECT_TRUE(s.groups.empty()) << "a failed add must not leave a new group";
  expect_error(s, "group 7 add surface 1", {"group 7 does not exist"});
  expect_error(s, "group \"1bad\" add surface 1", {"not a valid group name"});
  expect_error(s, "group \"g\" add surface with is_merged", {"surface list is empty"});
  expect_error(s, "group \"g\" add surface with bogus > 1", {"unknown 'with' attribute 'bogus'", "is_merged"});
  expect_error(s, "group \"g\" add surface with x_coord >", {"needs a number"});
  expect_error(s, "group \"g\" add tri 1", {"tri 1 does not exist"});
  expect_error(s, "group \"g\" frobnicate surface 1", {"add, remove"});
  expect_error(s, "nodeset 1 group nosuch", {"'nosuch' is not a group id or name"});
  expect_error(s, "group \"g\" intersect x with y", {"no group is named 'x'"});
  EXPECT_TRUE(s.groups.empty());
  s.execute_line("group \"g\" add surface 1");
  expect_error(s, "group \"g\" add group g", {"cannot hold itself"});
  expect_error(s, "sideset 1 group g volume 1", {"sideset", "not volume 1"});
  EXPECT_TRUE(s.fe.side_sets.empty()) << "a failed sideset command must not create the side set";
}

TEST(Groups, CommandsOnAGroupsGeometry) {
  // CUBIT's `{Curve|Surface|Volume|Body|Group} <range> ...`: a group where a command takes an entity list
  Quiet q;
  Session s;
  s.execute_line("brick x 2");
  s.execute_line("brick x 2");
  s.execute_line("volume 2 move x 4");
  s.execute_line("group \"both\" add volume 1 2");
  s.execute_line("group both size 1");
  ASSERT_TRUE(s.specs.volumes.count(1) && s.specs.volumes.count(2));
  EXPECT_EQ(s.specs.volumes.at(2).size.value_or(0), 1);
  s.execute_line("group \"tops\" add surface with z_coord > 0.9");
  s.execute_line("group tops interval 3");
  EXPECT_EQ(s.specs.surfaces.at(1).intervals.value_or(0), 3);
  s.execute_line("mesh group both");
  EXPECT_TRUE(s.mesh.is_meshed(GeomRef::volume(1)));
  EXPECT_TRUE(s.mesh.is_meshed(GeomRef::volume(2)));
  s.execute_line("group \"mixed\" add volume 1 surface 1");
  expect_error(s, "mesh group mixed", {"volumes", "surfaces", "name one type"});
  s.execute_line("group \"n\" add node in volume 1");
  expect_error(s, "group n size 3", {"holds no geometry"});
}

// ---- with, not, parentheses, in (chained), at ----

TEST(EntityFilters, WithOnMergedBricks) {
  Quiet q;
  Session s;
  two_merged_bricks(s);
  s.execute_line("group \"m\" add surface with is_merged");
  auto m = members(s, "m", EntityType::Surface);
  ASSERT_EQ(m.size(), 1u);
  auto b = s.model.bbox(EntityType::Surface, m[0]);
  EXPECT_NEAR(0.5 * (b.lo.x + b.hi.x), 5, 1e-9) << "the merged surface is the shared face at x = 5";
  s.execute_line("group \"free\" add surface in volume all with not is_merged");
  EXPECT_EQ(members(s, "free", EntityType::Surface).size(), 10u);
  s.execute_line("group \"mid\" add surface with x_coord > 4.9 and x_coord<5.1");
  EXPECT_EQ(members(s, "mid", EntityType::Surface), m);
  s.execute_line("group \"tops\" add surface with (z_coord > 4 or z_coord < -4) and not x_coord > 6");
  EXPECT_EQ(members(s, "tops", EntityType::Surface), (std::vector<int>{1, 2}));
  s.execute_line("group \"mc\" add curve with is_merged");
  EXPECT_EQ(members(s, "mc", EntityType::Curve).size(), 4u) << "the 4 curves of the shared face";
  s.execute_line("group \"v2\" add volume with x_coord >= 10");
  EXPECT_EQ(members(s, "v2", EntityType::Volume), (std::vector<int>{2}));
  // chained and parenthesised `in`; `except with`
  s.execute_line("group \"c\" add curve with not is_merged in surface in volume 1");
  EXPECT_EQ(members(s, "c", EntityType::Curve).size(), 8u);
  s.execute_line("group \"p\" add vertex in (curve with is_merged)");
  EXPECT_EQ(members(s, "p", EntityType::Vertex).size(), 4u);
  s.execute_line("group \"e\" add volume all except with x_coord > 6");
  EXPECT_EQ(members(s, "e", EntityType::Volume), (std::vector<int>{1}));
  // `with` keeps working as a command word where no filter follows
  s.execute_line("surface 1 name 'top1'");
  s.execute_line("group \"n\" add surface with name \"TOP*\"");
  EXPECT_EQ(members(s, "n", EntityType::Surface), (std::vector<int>{1}));
  s.execute_line("group \"l\" add curve with length > 9.99 and length < 10.01");
  EXPECT_EQ(members(s, "l", EntityType::Curve).size(), static_cast<std::size_t>(s.model.count(EntityType::Curve)));
}

TEST(EntityFilters, EveryCommandGetsTheForms) {
  // the resolution is in parse_ids: interval, scheme, mesh, move, ... all take in/with/at/group
  Quiet q;
  Session s;
  two_merged_bricks(s);
  s.execute_line("curve with is_merged interval 3");
  int merged_curves = 0;
  for (int id : s.model.ids(EntityType::Curve))
    if (s.specs.curves.count(id) && s.specs.curves.at(id).intervals.value_or(0) == 3) ++merged_curves;
  EXPECT_EQ(merged_curves, 4);
  s.execute_line("group \"vol2\" add volume 2");
  s.execute_line("volume in group vol2 size 5");
  ASSERT_TRUE(s.specs.volumes.count(2));
  EXPECT_FALSE(s.specs.volumes.count(1));
  s.execute_line("mesh volume (at 10 0 0 ordinal 1 ordered)");
  EXPECT_TRUE(s.mesh.is_meshed(GeomRef::volume(2)));
  EXPECT_FALSE(s.mesh.is_meshed(GeomRef::volume(1)));
  s.execute_line("mesh volume all except with is_meshed");
  EXPECT_TRUE(s.mesh.is_meshed(GeomRef::volume(1)));
  // `imprint ... with volume`, `unite ... with` still read `with` as their keyword
  Session t;
  t.execute_line("brick x 2");
  t.execute_line("brick x 2");
  t.execute_line("volume 2 move x 2");
  t.execute_line("imprint volume 1 with volume 2");
}

TEST(EntityFilters, IdlessAtReferences) {
  Quiet q;
  Session s;
  two_merged_bricks(s);
  s.execute_line("group \"a\" add volume (at 12 1 1 ordinal 1 ordered)");
  EXPECT_EQ(members(s, "a", EntityType::Volume), (std::vector<int>{2}));
  // a point on the shared face is in both volumes: the ordinal picks by id
  s.execute_line("group \"b\" add volume ( at 5 0 0 ordinal 2 ordered )");
  EXPECT_EQ(members(s, "b", EntityType::Volume), (std::vector<int>{2}));
  s.execute_line("group \"c\" add surface (at 0 0 5 ordinal 1) surface at -5 0 0");
  EXPECT_EQ(members(s, "c", EntityType::Surface), (std::vector<int>{1, 4}));
  s.execute_line("volume ( at 0 0 0 ordinal 1 ordered ) move x 0 y 0 z -5");
  EXPECT_NEAR(s.model.bbox(EntityType::Volume, 1).hi.z, 0, 1e-9);
  expect_error(s, "group \"d\" add volume (at 100 0 0 ordinal 1)", {"no volume at (100, 0, 0)"});
  expect_error(s, "group \"d\" add volume (at 5 0 0 ordinal 3)", {"ordinal 3", "only 2"});
  expect_error(s, "group \"d\" add node (at 0 0 0)", {"names geometry"});
  expect_error(s, "group \"d\" add surface in (volume 1", {"')'"});
}

// ---- mesh entities ----

TEST(MeshEntities, ListsOfNodesFacesHexesOnAMappedBrick) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  ASSERT_EQ(s.mesh.volume_hexes.at(1).size(), 8u);
  s.execute_line("group \"n6\" add node in surface 6");
  const Group& n6 = group(s, "n6");
  ASSERT_EQ(n6.members.nodes.size(), 9u);
  for (NodeId n : n6.members.nodes) EXPECT_NEAR(s.mesh.position(n).x, 5, 1e-12);
  s.execute_line("group \"f3\" add face in surface 3");
  ASSERT_EQ(group(s, "f3").members.faces.size(), 4u);
  for (const Quad& f : group(s, "f3").members.faces)
    for (NodeId n : f) EXPECT_NEAR(s.mesh.position(n).y, -5, 1e-12);
  s.execute_line("group \"h\" add hex all in volume 1");
  EXPECT_EQ(group(s, "h").members.hexes.size(), 8u);
  s.execute_line("group \"ht\" add hex in surface 1");
  EXPECT_EQ(group(s, "ht").members.hexes.size(), 4u);
  for (const Hex& h : group(s, "ht").members.hexes) {
    double zmax = -1e9;
    for (NodeId n : h) zmax = std::max(zmax, s.mesh.position(n).z);
    EXPECT_NEAR(zmax, 5, 1e-12);
  }
  // chained through mesh entities: the surface faces of the top hexes (4 on top, 2 on each side surface)
  s.execute_line("group \"ft\" add face in hex in surface 1");
  EXPECT_EQ(group(s, "ft").members.faces.size(), 12u);
  s.execute_line("group \"nh\" add node in hex 1");
  EXPECT_EQ(group(s, "nh").members.nodes.size(), 8u);
  s.execute_line("group \"nx\" add node with x_coord > 4.99");
  EXPECT_EQ(group(s, "nx").members.nodes.size(), 9u);
  s.execute_line("group \"nc\" add node in curve in surface 1");
  EXPECT_EQ(group(s, "nc").members.nodes.size(), 8u);
  s.execute_line("group \"ids\" add node 1 to 3 face 1 hex 2 edge all in curve 1");
  EXPECT_EQ(group(s, "ids").members.nodes.size(), 3u);
  EXPECT_EQ(group(s, "ids").members.faces.size(), 1u);
  EXPECT_EQ(group(s, "ids").members.hexes.size(), 1u);
  EXPECT_EQ(group(s, "ids").members.edges.size(), 2u);
  s.execute_line("group \"vf\" add surface in face in surface 3");
  EXPECT_EQ(members(s, "vf", EntityType::Surface), (std::vector<int>{3}));
  EXPECT_DOUBLE_EQ(num(s, "Id(\"hex\")"), 8);
  EXPECT_DOUBLE_EQ(num(s, "Id(\"node\")"), 27);
  expect_error(s, "group \"x\" add hex 9", {"hex 9 does not exist"});
  expect_error(s, "group \"x\" add node with is_merged", {"is_merged applies to geometry"});
}

TEST(MeshEntities, GroupMembersThatWereRemeshedAreAnError) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  s.execute_line("group \"h\" add hex all in volume 1");
  s.execute_line("delete mesh volume 1 propagate");
  s.execute_line("volume 1 interval 3");
  s.execute_line("mesh volume 1");
  expect_error(s, "group \"k\" add hex in group h", {"no longer in the mesh"});
}

// ---- blocks, node sets and side sets of mesh entities and groups, exported ----

TEST_F(TempDir, SetsOfMeshEntitiesExportAsGiven) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  s.execute_line("block 1 add hex all in volume 1");
  s.execute_line("block 2 add face in (surface with not is_merged)");
  s.execute_line("group \"xpos\" add node in surface 6");
  s.execute_line("nodeset 20 group xpos");
  s.execute_line("nodeset 21 node with z_coord < -4.99 and x_coord < -4.99");
  s.execute_line("sideset 3 face in surface 3");
  s.execute_line("sideset 4 surface 1");  // a geometry side set next to a block of hexes given one by one
  s.execute_line("group \"ymax\" add face in surface 5");
  s.execute_line("sideset 5 add group ymax");
  fs::path f = dir_ / "m.e";
  s.execute_line("export mesh '" + f.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.elems = 8 + 24;
  want.nodes = 27;
  want.blocks = 2;
  want.node_sets = 2;
  want.side_sets = 3;
  want.min_sj = 0.999999;
  want.volume = 1000;
  const io::ExodusModel m = hexloom::test::expect_valid_exodus(f, want).model;
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].elem_type, "HEX8");
  EXPECT_EQ(m.blocks[0].conn.size(), 8u * 8u);
  EXPECT_EQ(m.blocks[1].conn.size(), 24u * 4u);
  ASSERT_EQ(m.node_sets.size(), 2u);
  EXPECT_EQ(m.node_sets[0].id, 20);
  ASSERT_EQ(m.node_sets[0].nodes.size(), 9u);
  for (auto n : m.node_sets[0].nodes) EXPECT_NEAR(m.coords[n - 1].x, 5, 1e-12);
  ASSERT_EQ(m.node_sets[1].nodes.size(), 3u) << "the nodes of the edge at x = -5, z = -5";
  ASSERT_EQ(m.side_sets.size(), 3u);
  const double want_axis[3][2] = {{1, -5}, {2, 5}, {1, 5}};  // side sets 3, 4, 5: y = -5, z = 5, y = 5
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& ss = m.side_sets[k];
    ASSERT_EQ(ss.elems.size(), 4u) << "sideset " << ss.id;
    for (std::size_t i = 0; i < ss.elems.size(); ++i) {
      const auto el = ss.elems[i] - 1, side = ss.sides[i] - 1;
      ASSERT_LT(el, 8) << "side set entries are hexes";
      Vec3 p[4];
      for (int j = 0; j < 4; ++j) p[j] = m.coords[m.blocks[0].conn[el * 8 + hexdesc::face_nodes[side][j]] - 1];
      int axis = static_cast<int>(want_axis[k][0]);
      for (auto& x : p) EXPECT_NEAR(axis == 1 ? x.y : x.z, want_axis[k][1], 1e-12);
      Vec3 n = cross(p[1] - p[0], p[3] - p[0]);
      EXPECT_GT((axis == 1 ? n.y : n.z) * want_axis[k][1], 0) << "side faces point out of the brick";
    }
  }
  HEXLOOM_SKIP_WITHOUT_OUTSIDE_CHECKERS();
  std::string out = hexloom::test::outside_check("exo_check.py", f.string() + " --min-sj 0.999999");
  EXPECT_NE(out.find("inward faces 0"), std::string::npos) << out;
}

// `sideset <id> add group <g>` (issue 14): a group's surfaces, curves, faces and edges (through nested groups) go in;
// a group holding what a side set cannot take (a volume, a body, a vertex, nodes, hexes) is an error naming the
// group, the entity and what to give instead, and changes nothing; so is a group of two kinds in a block. Node sets take every kind (a volume's nodes).
TEST_F(TempDir, SideSetOfAGroupTakesItsSidesAndRefusesVolumes) {
  Quiet q;
  Session s;
  for (const char* l : {"brick x 10", "volume 1 interval 2", "mesh volume 1", "group \"walls\" add surface 1 2",
                        "group \"mixed\" add group walls face in surface 3", "sideset 1 add group mixed",
                        "group \"solid\" add surface 6 volume 1", "group \"outer\" add group solid",
                        "group \"b\" add body 1", "group \"hx\" add hex in surface 4", "group \"n\" add node in surface 5",
                        "group \"v\" add vertex 1"})
    s.execute_line(l);
  expect_error(s, "sideset 2 add group solid",
               {"sideset 2: group 'solid' holds volume 1", "a side set takes surfaces, curves, faces and edges",
                "not volumes", "'sideset 2 add surface in volume 1'"});
  expect_error(s, "sideset 2 add group outer", {"sideset 2: group 'solid' holds volume 1"});  // found inside 'outer'
  expect_error(s, "sideset 2 group b", {"group 'b' holds body 1", "not bodies"});
  expect_error(s, "sideset 2 group hx", {"group 'hx' holds 4 hexes", "not hexes"});
  expect_error(s, "sideset 2 group n", {"group 'n' holds 9 nodes", "nodeset"});
  expect_error(s, "sideset 2 group v", {"group 'v' holds vertex 1", "not vertices"});
  expect_error(s, "sideset 1 add group solid", {"group 'solid' holds volume 1"});
  expect_error(s, "sideset 2 volume 1", {"sideset 2: a side set takes", "not volume 1"});
  // a block takes a group's vertices (SPHERE points) but one kind of entity only
  expect_error(s, "block 3 group solid", {"block 3: one block holds one kind of entity (it has surfaces/faces), not "
                                          "volumes"});
  EXPECT_EQ(s.fe.side_sets.size(), 1u) << "the failed commands made no side set";
  EXPECT_EQ(s.fe.side_sets.at(1).entities.size(), 2u) << "sideset 1 keeps surfaces 1 and 2";
  EXPECT_EQ(s.fe.side_sets.at(1).faces.size(), 4u) << "and the faces of surface 3";
  EXPECT_TRUE(s.fe.blocks.empty());
  s.execute_line("nodeset 7 group solid");  // the volume's nodes (all 27) and surface 6's
  const io::ExodusModel m = export_brick_2x2x2(s, "g.e", 1, 1, 1);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].elems.size(), 12u) << "4 faces on each of surfaces 1, 2 and 3";
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 27u);
}

TEST_F(TempDir, PartialBlocksOfHexesByFilter) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  s.execute_line("block 1 add hex with x_coord > 0");
  s.execute_line("block 2 add hex with x_coord < 0");
  expect_error(s, "block 2 add face in surface 1", {"one block holds one kind"});
  expect_error(s, "sideset 9 hex 1", {"a side set takes surfaces, curves, faces and edges, not hexes"});
  expect_error(s, "block 2 add node 1", {"block 2: one block holds one kind of entity (it has volumes/hexes), not nodes"});
  expect_error(s, "block 3 edge 1", {"1 of the 2 mesh edges of curve", "whole curves"});
  EXPECT_EQ(s.fe.side_sets.count(9), 0u);
  EXPECT_EQ(s.fe.blocks.count(3), 0u);
  s.execute_line("sideset 1 surface 6");
  s.execute_line("block 2 remove hex 1 to 8");
  EXPECT_TRUE(s.fe.blocks.at(2).hexes.empty());
  s.execute_line("block 2 add hex with x_coord < 0");
  const io::ExodusModel m = export_brick_2x2x2(s, "p.e", 2, 0, 1);
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].conn.size(), 4u * 8u);
  EXPECT_EQ(m.blocks[1].conn.size(), 4u * 8u);
  for (std::size_t i = 0; i < m.blocks[0].conn.size(); ++i) EXPECT_GE(m.coords[m.blocks[0].conn[i] - 1].x, -1e-12);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].elems.size(), 4u);
  for (auto e : m.side_sets[0].elems) EXPECT_LE(e, 4) << "the +x sides belong to block 1's hexes";
  // a block holding hexes that no longer exist is refused at export
  s.execute_line("delete mesh volume 1 propagate");
  s.execute_line("volume 1 interval 1");
  s.execute_line("mesh volume 1");
  expect_error(s, "export mesh '" + (dir_ / "q.e").string() + "'", {"block 1", "no longer in the mesh"});
  EXPECT_FALSE(fs::exists(dir_ / "q.e"));
}

TEST_F(TempDir, EdgesOfWholeCurvesMakeCurveBlocks) {
  // ksugahar hex20.jou: `block 3 edge all in (curve with not is_merged in surface 1 2)`
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  s.execute_line("block 1 volume 1");
  s.execute_line("block 3 edge all in (curve with not is_merged in surface 1)");
  ASSERT_EQ(s.fe.blocks.at(3).entities.size(), 4u);
  for (const GeomRef& g : s.fe.blocks.at(3).entities) EXPECT_EQ(g.dim, 1);
  fs::path f = dir_ / "e.e";
  s.execute_line("export mesh '" + f.string() + "'");
  const io::ExodusModel m = io::read_exodus(f.string());
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[1].nodes_per_elem, 2);
  EXPECT_EQ(m.blocks[1].conn.size(), 8u * 2u) << "the 8 mesh edges of the top surface's 4 curves";
  for (auto n : m.blocks[1].conn) EXPECT_NEAR(m.coords[n - 1].z, 5, 1e-12);
}

// ---- APREPRO units ----

TEST(ApreproUnits, SystemsDefineTheUnitVariables) {
  Quiet q;
  Session s;
  expect_error(s, "brick x {12.0*km}", {"undefined variable 'km'", "Units('si')"});
  expect_error(s, "#{HOLE_RADIUS=0.125~in}", {"undefined variable 'in'"});
  s.execute_line("${Units('si')}");
  EXPECT_DOUBLE_EQ(num(s, "12.0*km"), 12000);
  EXPECT_DOUBLE_EQ(num(s, "1*in"), 0.0254);
  EXPECT_DOUBLE_EQ(num(s, "ft"), 0.3048);
  EXPECT_DOUBLE_EQ(num(s, "mm"), 1e-3);
  EXPECT_DOUBLE_EQ(num(s, "kg"), 1);
  EXPECT_NEAR(num(s, "psi"), 6894.757293168361, 1e-9);
  EXPECT_NEAR(num(s, "lbf"), 4.4482216152605, 1e-12);
  EXPECT_DOUBLE_EQ(num(s, "0.125~in"), 0.125 * 0.0254);
  EXPECT_DOUBLE_EQ(num(s, "1/8~in"), 0.125 * 0.0254) << "'~' is a product at the level of '*'";
  s.execute_line("#{Units(\"cgs\")}");
  EXPECT_DOUBLE_EQ(num(s, "12.0*km"), 1.2e6);
  EXPECT_DOUBLE_EQ(num(s, "in"), 2.54);
  EXPECT_DOUBLE_EQ(num(s, "kg"), 1000);
  EXPECT_DOUBLE_EQ(num(s, "N"), 1e5);
  EXPECT_DOUBLE_EQ(num(s, "Pa"), 10);
  s.execute_line("#{Units(\"shock\")}");
  EXPECT_DOUBLE_EQ(num(s, "s"), 1e6);
  EXPECT_DOUBLE_EQ(num(s, "us"), 1);
  EXPECT_NEAR(num(s, "GPa"), 0.01, 1e-15) << "shock pressure is in Mbar";
  s.execute_line("{Units('in-lbf')}");
  EXPECT_DOUBLE_EQ(num(s, "ft"), 12);
  EXPECT_NEAR(num(s, "lbf"), 1, 1e-15);
  EXPECT_NEAR(num(s, "psi"), 1, 1e-12);
  s.execute_line("{Units('ft-lbf-s')}");
  EXPECT_NEAR(num(s, "slug"), 1, 1e-12);
  EXPECT_NEAR(num(s, "mi"), 5280, 1e-9);
  s.execute_line("{Units('ft-lbm-s')}");
  EXPECT_NEAR(num(s, "lbm"), 1, 1e-15);
  s.execute_line("{Units('cgs-ev')}");
  EXPECT_NEAR(num(s, "degK"), 8.617333e-5, 1e-10);
  expect_error(s, "{Units('furlong')}", {"unknown unit system", "'si'", "'shock'"});
  expect_error(s, "{Units(1)}", {"one string"});
  expect_error(s, "{undefined_thing*2}", {"undefined variable 'undefined_thing'"});
  // a journal variable named like a unit is the journal's
  s.execute_line("#{dx = 20*ft}");
  EXPECT_NEAR(num(s, "dx"), 20 * 30.48, 1e-9);
}

// ---- user-style journals in tests/journal/user, run unchanged ----

namespace {
struct UserJournal {
  const char* file;
  const char* exodus;
  hexloom::test::ExodusExpect expect;
  std::function<void(const io::ExodusModel&)> more;  ///< the journal's own known answers
};
std::size_t set_size(const io::ExodusModel& m, int id) {  // node set
  for (auto& n : m.node_sets)
    if (n.id == id) return n.nodes.size();
  ADD_FAILURE() << "no node set " << id;
  return 0;
}
std::size_t sides(const io::ExodusModel& m, int id) {  // side set
  for (auto& n : m.side_sets)
    if (n.id == id) return n.elems.size();
  ADD_FAILURE() << "no side set " << id;
  return 0;
}
}  // namespace

class UserJournals : public TempDir {};

TEST_F(UserJournals, RunUnchangedAndTheirExodusFilesPassTheChecks) {
  const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "user";
  std::vector<UserJournal> cases;
  {
    hexloom::test::ExodusExpect e;  // PyLith box: 12 x 12 x 9 km, 3 km hexes
    e.elems = 4 * 4 * 3;
    e.blocks = 1;
    e.node_sets = 7;
    e.min_sj = 0.999999;
    e.volume = 12000.0 * 12000 * 9000;
    cases.push_back({"pylith_box_units.jou", "box.exo", e, [](const io::ExodusModel& m) {
                       EXPECT_EQ(set_size(m, 20), 5u * 4u) << "x = +6 km: 5 x 4 nodes";
                       EXPECT_EQ(set_size(m, 21), 5u * 4u);
                       EXPECT_EQ(set_size(m, 24), 5u * 5u) << "z = -9 km";
                       EXPECT_EQ(set_size(m, 25), 5u * 5u) << "the ground surface z = 0";
                       EXPECT_EQ(set_size(m, 26), 6u) << "the ground's x edges without their end points";
                       for (auto& n : m.node_sets) {
                         if (n.id != 20) continue;
                         for (auto i : n.nodes) EXPECT_NEAR(m.coords[i - 1].x, 6000, 1e-6);
                       }
                     }});
  }
  {
    hexloom::test::ExodusExpect e;  // two merged 2 x 1 x 1 inch bricks of 4 x 2 x 2 hexes, and their 72 outer faces
    e.elems = 32 + 72;
    e.nodes = 81;
    e.blocks = 3;
    e.node_sets = 2;
    e.side_sets = 2;
    e.min_sj = 0.999999;
    e.volume = 2 * 2 * 1 * 1 * 2.54 * 2.54 * 2.54;
    cases.push_back({"merged_bricks_groups_cgs.jou", "bricks.g", e, [](const io::ExodusModel& m) {
                       EXPECT_EQ(sides(m, 1), 4u) << "sideset 1: the -x surface, 2 x 2 faces";
                       EXPECT_EQ(sides(m, 2), 4u);
                       for (auto& n : m.node_sets) {
                         EXPECT_EQ(n.nodes.size(), n.id == 1 ? 9u : 3u) << "nodeset " << n.id;
                         for (auto i : n.nodes) EXPECT_NEAR(m.coords[i - 1].x, 2.54, 1e-9);
                       }
                     }});
  }
  {
    hexloom::test::ExodusExpect e;
    e.blocks = 2;
    e.node_sets = 1;
    e.side_sets = 1;
    e.min_sj = 0.2;
    cases.push_back({"plate_in_with_filters.jou", "plate.e", e, [](const io::ExodusModel& m) {
                       ASSERT_EQ(m.side_sets.size(), 1u);
                       EXPECT_GT(m.side_sets[0].elems.size(), 0u);
                       // every side of the hole's side set lies on the hole (radius 0.5)
                       const auto& blocks = m.blocks;
                       std::vector<std::int64_t> first{1};
                       for (auto& b : blocks) first.push_back(first.back() + static_cast<std::int64_t>(b.conn.size() / 8));
                       for (std::size_t i = 0; i < m.side_sets[0].elems.size(); ++i) {
                         auto el = m.side_sets[0].elems[i];
                         std::size_t b = 0;
                         while (el >= first[b + 1]) ++b;
                         auto local = static_cast<std::size_t>(el - first[b]);
                         for (int k : hexdesc::face_nodes[m.side_sets[0].sides[i] - 1]) {
                           const Vec3& p = m.coords[blocks[b].conn[local * 8 + k] - 1];
                           EXPECT_NEAR(std::hypot(p.x, p.y), 0.5, 1e-6);
                         }
                       }
                       for (auto i : m.node_sets.at(0).nodes) EXPECT_NEAR(m.coords[i - 1].x, -2, 1e-9);
                     }});
  }
  {
    hexloom::test::ExodusExpect e;  // two 60 x 60 x 10 km layers of 6 x 6 x 1 hexes
    e.elems = 72;
    e.nodes = 7 * 7 * 3;
    e.blocks = 2;
    e.node_sets = 1;
    e.side_sets = 3;
    e.min_sj = 0.999999;
    cases.push_back({"specfem_layers_groups.jou", "layers.e", e, [](const io::ExodusModel& m) {
                       EXPECT_EQ(set_size(m, 1), 7u * 7u * 2u - 7u * 2u) << "the upper layer's nodes but x = 30 km";
                       EXPECT_EQ(sides(m, 2), 12u) << "the x = -30 km faces of both layers";
                       EXPECT_EQ(sides(m, 3), 36u);
                       EXPECT_EQ(sides(m, 4), 36u);
                       for (auto i : m.node_sets.at(0).nodes) EXPECT_LT(m.coords[i - 1].x, 29999);
                     }});
  }
  for (const UserJournal& c : cases) {
    SCOPED_TRACE(c.file);
    fs::copy_file(src / c.file, dir_ / c.file, fs::copy_options::overwrite_existing);
    Session s;
    Quiet q;
    int failures = 0;
    try {
      failures = s.run_file((dir_ / c.file).string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(failures, 0);
    const io::ExodusModel m = hexloom::test::expect_valid_exodus(dir_ / c.exodus, c.expect).model;
    if (c.more) c.more(m);
    if (hexloom::test::have_outside_checkers()) {
      hexloom::test::outside_check("exo_check.py", (dir_ / c.exodus).string());
      hexloom::test::outside_check_readers((dir_ / c.exodus).string());
    }
  }
  HEXLOOM_SKIP_WITHOUT_OUTSIDE_CHECKERS();
}

// ---- skin and tris (issue 15 item 5) ----

// A 2x2x2 mapped brick next to a tet-meshed brick sharing its face: the skin of volume 1 is its 24 boundary quads;
// the skin of both volumes leaves out the shared face; the skin of the tet volume is tris, whose nodes make a node
// set (`nodeset 1 add node in tri in group 5`) and whose group makes a side set of whole surfaces.
TEST_F(TempDir, SkinOfHexAndTetVolumesAsGroups) {
  Quiet q;
  Session s;
  s.execute_line("brick x 10");
  s.execute_line("brick x 10");
  s.execute_line("volume 2 move x 10");
  s.execute_line("merge all");
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  s.execute_line("skin volume 1 make group 5");
  const Group& g5 = s.groups.at(5);
  EXPECT_EQ(g5.members.faces.size(), 24u);
  EXPECT_TRUE(g5.members.tris.empty());
  s.execute_line("volume 2 scheme tetmesh");
  s.execute_line("volume 2 size 5");
  s.execute_line("mesh volume 2");
  ASSERT_TRUE(s.mesh.volume_tets.count(2));
  s.execute_line("skin volume 2 make group 'tskin'");
  const Group& ts = group(s, "tskin");
  // the shared face x = 5 keeps the hexes' 4 quads (the tets split each in two): they are the skin's faces there
  ASSERT_EQ(ts.members.faces.size(), 4u);
  for (const Quad& f : ts.members.faces)
    for (NodeId n : f) EXPECT_NEAR(s.mesh.position(n).x, 5, 1e-9);
  ASSERT_FALSE(ts.members.tris.empty());
  // every other face of the tet volume's skin is a tri on its boundary (x = 15, |y| = 5 or |z| = 5)
  for (const Tri& t : ts.members.tris) {
    Vec3 c = (s.mesh.position(t[0]) + s.mesh.position(t[1]) + s.mesh.position(t[2])) / 3.0;
    bool on = std::abs(c.x - 15) < 1e-9 || std::abs(std::abs(c.y) - 5) < 1e-9 || std::abs(std::abs(c.z) - 5) < 1e-9;
    EXPECT_TRUE(on) << c.x << " " << c.y << " " << c.z;
  }
  // both volumes: the shared face x = 5 is inside and left out
  s.execute_line("skin volume 1 2 make group 50");
  EXPECT_EQ(group(s, "tskin").members.tris.size(), ts.members.tris.size()) << "group 50 is a new group";
  for (const Quad& f : s.groups.at(50).members.faces) {
    double xs = 0;
    for (NodeId n : f) xs += s.mesh.position(n).x;
    EXPECT_GT(std::abs(xs / 4 - 5), 1e-9) << "a face of the shared surface is in the skin of both volumes";
  }
  EXPECT_EQ(s.groups.at(50).members.faces.size(), 20u);
  EXPECT_EQ(s.groups.at(50).members.tris.size(), ts.members.tris.size());
  // tris in lists: in a surface, in a group; their nodes in a node set
  s.execute_line("group 'tx' add tri in surface with x_coord > 14.9");
  ASSERT_FALSE(group(s, "tx").members.tris.empty());
  for (const Tri& t : group(s, "tx").members.tris)
    for (NodeId n : t) EXPECT_NEAR(s.mesh.position(n).x, 15, 1e-9);
  s.execute_line("nodeset 1 add node in tri in group tskin");
  s.execute_line("nodeset 1 add node in face in group tskin");
  s.execute_line("sideset 2 add tri in group tx");
  fs::path f = dir_ / "skin.e";
  s.execute_line("export mesh '" + f.string() + "' overwrite");
  const io::ExodusModel m = io::read_exodus(f.string());
  ASSERT_EQ(m.node_sets.size(), 1u);
  std::set<std::uint32_t> skin_nodes;
  for (const Tri& t : ts.members.tris)
    for (NodeId n : t) skin_nodes.insert(n.v);
  for (const Quad& f : ts.members.faces)
    for (NodeId n : f) skin_nodes.insert(n.v);
  EXPECT_EQ(m.node_sets[0].nodes.size(), skin_nodes.size());
  for (auto n : m.node_sets[0].nodes) {
    const Vec3& p = m.coords[n - 1];
    bool on = std::abs(p.x - 5) < 1e-9 || std::abs(p.x - 15) < 1e-9 || std::abs(std::abs(p.y) - 5) < 1e-9 ||
              std::abs(std::abs(p.z) - 5) < 1e-9;
    EXPECT_TRUE(on);
  }
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].elems.size(), group(s, "tx").members.tris.size());
  // failures: an unmeshed volume, a part of a surface as a side set, a bad group name
  s.execute_line("brick x 1");
  expect_error(s, "skin volume 3 make group 70", {"volume 3 is not meshed"});
  EXPECT_FALSE(s.groups.count(70));
  s.execute_line("group 'one' add tri 1");
  expect_error(s, "sideset 9 add tri in group one", {"sideset 9", "of the", "tris of surface", "whole surfaces"});
  expect_error(s, "skin volume 1 make group '9bad'", {"not a valid group name"});
  expect_error(s, "skin surface 1", {"volume or body"});
}
