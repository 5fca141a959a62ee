// CUBIT-compatible entity ids (issue 14 item 1): the worked examples and rules of
// ../shared/reference/cubit-ids.md run through the journal, every id they name checked by geometry (volumes by
// centroid, surfaces by centroid and outward normal, curves by midpoint, vertices by position). Ids marked [J]
// are the ones real journals use; the others follow hexloom's documented order for what the note leaves open
// (docs/ids.md).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hexloom/core/log.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;

namespace {

void run(Session& s, const std::string& text) { s.run_text(text, "ids.jou"); }

bool near(const Vec3& a, const Vec3& b, double tol = 1e-7) { return norm(a - b) <= tol; }
std::string str(const Vec3& p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")"; }

Vec3 surface_centroid(const geom::Model& m, int s) {
  // the centroid as `list surface` prints it
  const std::string line = m.summary(EntityType::Surface, s);
  const auto a = line.find("centroid (") + 10;
  Vec3 c;
  std::sscanf(line.c_str() + a, "%lf, %lf, %lf", &c.x, &c.y, &c.z);
  return c;
}

Vec3 surface_normal(const geom::Model& m, int s) {
  auto ip = m.surface_interior_point(s);
  return m.surface_normal(s, ip.u, ip.v);
}

/// The surface with this centroid and outward normal (0 if none), among a volume's surfaces if `volume`. The
/// centroid as `list surface` prints it: 7 significant digits.
int surface_at(const geom::Model& m, const Vec3& c, const Vec3& n, int volume = 0) {
  for (int s : volume ? m.volume_surfaces(volume) : m.ids(EntityType::Surface))
    if (near(surface_centroid(m, s), c, 1e-6 * (1 + norm(c))) && near(surface_normal(m, s), n, 1e-6)) return s;
  return 0;
}

Vec3 curve_mid(const geom::Model& m, int c) { return m.curve_point_at_length(c, m.curve_length(c) / 2); }

int curve_at(const geom::Model& m, const Vec3& p) {
  for (int c : m.ids(EntityType::Curve))
    if (near(curve_mid(m, c), p)) return c;
  return 0;
}

int vertex_at(const geom::Model& m, const Vec3& p) {
  for (int v : m.ids(EntityType::Vertex))
    if (near(m.vertex_position(v), p)) return v;
  return 0;
}

Vec3 volume_centroid(const geom::Model& m, int v) {
  const std::string line = m.summary(EntityType::Volume, v);
  const auto a = line.find("centroid (") + 10;
  Vec3 c;
  std::sscanf(line.c_str() + a, "%lf, %lf, %lf", &c.x, &c.y, &c.z);
  return c;
}

std::vector<int> range(int a, int b) {
  std::vector<int> v;
  for (int i = a; i <= b; ++i) v.push_back(i);
  return v;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}
std::vector<int> join(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return sorted(a);
}

void expect_valid(const Session& s) {
  auto problems = geom::check_valid(s.model);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

}  // namespace

// ---- A and R4: the brick ----------------------------------------------------------------------------------
TEST(CubitIds, A_BrickSurfacesCurvesVertices) {
  Quiet q;
  Session s;
  run(s, "brick x 2 y 3 z 4\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  EXPECT_EQ(m.ids(EntityType::Surface), range(1, 6));
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 12));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 8));
  // [J] surfaces 1 +z, 2 -z, 3 -y, 4 -x, 5 +y, 6 +x
  EXPECT_EQ(surface_at(m, {0, 0, 2}, Z), 1);
  EXPECT_EQ(surface_at(m, {0, 0, -2}, -Z), 2);
  EXPECT_EQ(surface_at(m, {0, -1.5, 0}, -Y), 3);
  EXPECT_EQ(surface_at(m, {-1, 0, 0}, -X), 4);
  EXPECT_EQ(surface_at(m, {0, 1.5, 0}, Y), 5);
  EXPECT_EQ(surface_at(m, {1, 0, 0}, X), 6);
  // [J] curve 1 on surface 1 at x = +w/2, curve 3 at x = -w/2; the rest by the walk of docs/ids.md (each loop
  // counter-clockwise about the outward normal from the curve of largest midpoint x, then y, z)
  const Vec3 mids[12] = {{1, 0, 2},   {0, 1.5, 2},   {-1, 0, 2},   {0, -1.5, 2},  {1, 0, -2},  {0, -1.5, -2},
                         {-1, 0, -2}, {0, 1.5, -2},  {1, -1.5, 0}, {-1, -1.5, 0}, {-1, 1.5, 0}, {1, 1.5, 0}};
  for (int c = 1; c <= 12; ++c) EXPECT_EQ(curve_at(m, mids[c - 1]), c) << "curve " << c << " at " << str(mids[c - 1]);
  const Vec3 pos[8] = {{1, -1.5, 2},  {1, 1.5, 2},  {-1, 1.5, 2},  {-1, -1.5, 2},
                       {1, 1.5, -2}, {1, -1.5, -2}, {-1, -1.5, -2}, {-1, 1.5, -2}};
  for (int v = 1; v <= 8; ++v) EXPECT_EQ(vertex_at(m, pos[v - 1]), v) << "vertex " << v;
  // the worked example itself: brick x 1
  Session c;
  run(c, "reset\nbrick x 1\n");
  EXPECT_EQ(c.model.ids(EntityType::Surface), range(1, 6));
  EXPECT_EQ(surface_at(c.model, {0, 0, 0.5}, Z), 1);
  EXPECT_EQ(surface_at(c.model, {0.5, 0, 0}, X), 6);
  EXPECT_EQ(curve_at(c.model, {0.5, 0, 0.5}), 1);
  EXPECT_EQ(curve_at(c.model, {-0.5, 0, 0.5}), 3);
  expect_valid(s);
}

TEST(CubitIds, ListSurfaceAllPrintsIdTypeCentroidNormalOwner) {
  std::vector<std::string> lines;
  auto old = log::set_sink([&](log::Level, std::string_view, std::string_view msg) { lines.emplace_back(msg); });
  Session s;
  run(s, "brick x 2 y 3 z 4\nbrick x 1\nmove volume 2 x 5\nlist surface all\nlist curve all\nlist vertex all\n"
         "list volume all\nlist surface 6\n");
  log::set_sink(old);
  std::string all;
  for (auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("12 surfaces"), std::string::npos) << all;
  EXPECT_NE(all.find("16 vertices"), std::string::npos) << all;
  EXPECT_NE(all.find("surface 12  plane  centroid (5.5, 0, 0)  normal (1, 0, 0)  area 1  volumes 2"), std::string::npos) << all;
  EXPECT_NE(all.find("surface 1  plane  centroid (0, 0, 2)  normal (0, 0, 1)  area 6  volumes 1"), std::string::npos) << all;
  EXPECT_NE(all.find("surface 4  plane  centroid (-1, 0, 0)  normal (-1, 0, 0)  area 12  volumes 1"), std::string::npos) << all;
  EXPECT_NE(all.find("curve 1  line  midpoint (1, 0, 2)  length 3  vertices"), std::string::npos) << all;
  EXPECT_NE(all.find("vertex 1  position (1, -1.5, 2)  volumes 1"), std::string::npos) << all;
  EXPECT_NE(all.find("volume 1  body 1  centroid (0, 0, 0)  volume 24  surfaces 1 2 3 4 5 6"), std::string::npos) << all;
  // one id: the full description, with the centroid and normal
  EXPECT_NE(all.find("centroid: (1, 0, 0)  normal: (1, 0, 0)"), std::string::npos) << all;
  EXPECT_NE(all.find("volumes: 1\n  curves: 1 5 9 12"), std::string::npos) << all;
  // a missing id is an error naming it
  EXPECT_NE(error_of(s, "list surface 99").find("surface 99"), std::string::npos);
}

// ---- R1, R3, G: counters, compress ----------------------------------------------------------------------
TEST(CubitIds, R1_IdsAreNeverReusedAfterDelete) {
  Quiet q;
  Session s;
  run(s, "brick x 1\ndelete volume 1\nbrick x 1\n");
  EXPECT_EQ(s.model.ids(EntityType::Volume), std::vector<int>{2});
  EXPECT_EQ(s.model.ids(EntityType::Surface), range(7, 12));
  EXPECT_EQ(s.model.ids(EntityType::Curve), range(13, 24));
  EXPECT_EQ(s.model.ids(EntityType::Vertex), range(9, 16));
  EXPECT_EQ(surface_at(s.model, {0, 0, 0.5}, Z), 7);  // the new brick in the order of R4
  EXPECT_EQ(surface_at(s.model, {0.5, 0, 0}, X), 12);
  expect_valid(s);
}

TEST(CubitIds, G_CompressAfterDeletesKeepsTheOrderAndNextIsNPlusOne) {
  Quiet q;
  Session s;
  run(s,
      "brick x 1\n"
      "brick x 1\nmove volume 2 x 3\n"
      "brick x 1\nmove volume 3 x 6\n"
      "delete volume 2\n"
      "compress ids\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.ids(EntityType::Body), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.ids(EntityType::Surface), range(1, 12));
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 24));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 16));
  // old volume 3 (at x = 6) is volume 2 with surfaces 7..12 in the same order (old 13..18)
  EXPECT_TRUE(near(volume_centroid(m, 2), {6, 0, 0}));
  EXPECT_EQ(surface_at(m, {6, 0, 0.5}, Z), 7);
  EXPECT_EQ(surface_at(m, {6.5, 0, 0}, X), 12);
  EXPECT_EQ(curve_at(m, {6.5, 0, 0.5}), 13);
  run(s, "brick x 1\n");
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(m.volume_surfaces(3), range(13, 18));
  EXPECT_EQ(m.volume_curves(3), range(25, 36));
  expect_valid(s);
}

// R3: compress renumbers the groups too (first), and what the journal gave by id before it (groups' members,
// blocks, side and node sets, interval and size settings, schemes) follows its entities, as in CUBIT, where these
// hold the entities themselves. Until the fourth session of 25 Dec the group ids and their members, the blocks and
// the sets kept the old ids (a side set given before compress then named another face), and the mesh settings
// were dropped.
TEST(CubitIds, R3_CompressRenumbersGroupsAndWhatRefersToIdsFollows) {
  Quiet q;
  Session s;
  run(s,
      "brick x 1\n"
      "brick x 1\nmove volume 2 x 3\n"
      "brick x 2\nmove volume 3 x 6\n"  // volume 3: surfaces 13-18, curves 25-36, vertices 17-24
      "group \"scratch\" add volume 1\n"                  // group 1
      "group \"ends\" add surface 18 13 volume 3 volume 2\n"  // group 2
      "group \"outer\" add group ends\n"                  // group 3, holding group 2
      "block 4 volume 3 2\nsideset 5 surface 18 7\nnodeset 6 surface 13\n"
      "volume 3 size 0.5\ncurve 25 interval 7\nvolume 3 scheme map\n"
      "delete group scratch\ndelete volume 1 2\ncompress ids\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  EXPECT_EQ(m.ids(EntityType::Surface), range(1, 6));
  EXPECT_EQ(surface_at(m, {7, 0, 0}, X), 6);   // old 18
  EXPECT_EQ(surface_at(m, {6, 0, 1}, Z), 1);   // old 13
  EXPECT_EQ(curve_at(m, {7, 0, 1}), 1);        // old 25
  // groups 2, 3 -> 1, 2; their members renumbered, the deleted volume 2 gone from "ends"
  ASSERT_EQ(s.groups.size(), 2u);
  const Group& ends = s.groups.at(1);
  EXPECT_EQ(ends.name, "ends");
  EXPECT_EQ(ends.id, 1);
  using P = std::pair<EntityType, int>;
  EXPECT_EQ(ends.members.geometry, (std::vector<P>{{EntityType::Surface, 6}, {EntityType::Surface, 1}, {EntityType::Volume, 1}}));
  EXPECT_EQ(s.groups.at(2).name, "outer");
  EXPECT_EQ(s.groups.at(2).members.groups, std::vector<int>{1});
  run(s, "group \"new\" add surface 2\n");
  EXPECT_TRUE(s.groups.count(3));  // the next group id is n + 1
  // the block, the sets and the settings follow their entities
  EXPECT_EQ(s.fe.blocks.at(4).entities, std::vector<GeomRef>{GeomRef::volume(1)});
  EXPECT_EQ(s.fe.side_sets.at(5).entities, std::vector<GeomRef>{GeomRef::surface(6)});
  EXPECT_EQ(s.fe.node_sets.at(6).entities, std::vector<GeomRef>{GeomRef::surface(1)});
  run(s, "mesh volume 1\n");
  ASSERT_TRUE(s.mesh.curve_nodes.count(1));
  EXPECT_EQ(s.mesh.curve_nodes.at(1).size(), 8u);  // curve 25's 7 intervals
  ASSERT_TRUE(s.mesh.curve_nodes.count(9));
  EXPECT_EQ(s.mesh.curve_nodes.at(9).size(), 5u);  // volume 3's size 0.5 on a vertical curve of length 2
  expect_valid(s);
}

// ---- R14: copy and delete -------------------------------------------------------------------------------
TEST(CubitIds, R14_CopyBuildsAFullNewBody) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nvolume 1 copy move x 2\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.volume_body(2), 2);
  EXPECT_EQ(m.volume_surfaces(1), range(1, 6));  // the source keeps everything
  EXPECT_EQ(m.volume_surfaces(2), range(7, 12));
  EXPECT_EQ(m.volume_curves(2), range(13, 24));
  EXPECT_EQ(m.volume_vertices(2), range(9, 16));
  // in the order of R4, as a brick at x = 2
  EXPECT_EQ(surface_at(m, {2, 0, 0.5}, Z), 7);
  EXPECT_EQ(surface_at(m, {2, -0.5, 0}, -Y), 9);
  EXPECT_EQ(surface_at(m, {2.5, 0, 0}, X), 12);
  EXPECT_EQ(curve_at(m, {2.5, 0, 0.5}), 13);
  EXPECT_EQ(curve_at(m, {1.5, 0, 0.5}), 15);
  run(s, "delete volume 1\nbrick x 1\n");  // delete only removes ids
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{2, 3}));
  EXPECT_EQ(m.volume_surfaces(3), range(13, 18));
  expect_valid(s);
}

// ---- B, C, R8, R10: webcuts of a brick ------------------------------------------------------------------
TEST(CubitIds, B_BrickWebcutByXplane) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nwebcut volume 1 with plane xplane offset 0.2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  EXPECT_TRUE(near(volume_centroid(m, 1), {0.35, 0, 0}));  // [J] volume 1 is x > d
  EXPECT_TRUE(near(volume_centroid(m, 2), {-0.15, 0, 0}));
  EXPECT_EQ(m.volume_body(1), 1);
  EXPECT_EQ(m.volume_body(2), 2);
  // [J] 1, 2, 3, 5 split: gone; 6 stays in volume 1, 4 in volume 2; 7-11 and 12-16 new
  for (int gone : {1, 2, 3, 5}) EXPECT_FALSE(m.exists(EntityType::Surface, gone)) << gone;
  EXPECT_EQ(m.volume_surfaces(1), join({6}, range(7, 11)));
  EXPECT_EQ(m.volume_surfaces(2), join({4}, range(12, 16)));
  // the cut face first [J]; then -y, +y, +z, -z (docs/ids.md); the +z piece of volume 2 is 15 [J]
  EXPECT_EQ(surface_at(m, {0.2, 0, 0}, -X), 7);
  EXPECT_EQ(surface_at(m, {0.35, -0.5, 0}, -Y), 8);
  EXPECT_EQ(surface_at(m, {0.35, 0.5, 0}, Y), 9);
  EXPECT_EQ(surface_at(m, {0.35, 0, 0.5}, Z), 10);
  EXPECT_EQ(surface_at(m, {0.35, 0, -0.5}, -Z), 11);
  EXPECT_EQ(surface_at(m, {0.2, 0, 0}, X), 12);
  EXPECT_EQ(surface_at(m, {-0.15, -0.5, 0}, -Y), 13);
  EXPECT_EQ(surface_at(m, {-0.15, 0.5, 0}, Y), 14);
  EXPECT_EQ(surface_at(m, {-0.15, 0, 0.5}, Z), 15);
  EXPECT_EQ(surface_at(m, {-0.15, 0, -0.5}, -Z), 16);
  EXPECT_EQ(surface_at(m, {0.5, 0, 0}, X), 6);
  EXPECT_EQ(surface_at(m, {-0.5, 0, 0}, -X), 4);
  // [J] curves: the four x-parallel curves (2, 4, 6, 8) are split and vanish; the other eight stay; volume 1
  // gets 13-20, volume 2 21-28
  for (int gone : {2, 4, 6, 8}) EXPECT_FALSE(m.exists(EntityType::Curve, gone)) << gone;
  EXPECT_EQ(m.volume_curves(1), join({1, 5, 9, 12}, range(13, 20)));
  EXPECT_EQ(m.volume_curves(2), join({3, 7, 10, 11}, range(21, 28)));
  // the walk of docs/ids.md: the cut face from its +y edge, then the -y and +y pieces
  const Vec3 c1[8] = {{0.2, 0.5, 0},     {0.2, 0, -0.5},    {0.2, -0.5, 0},   {0.2, 0, 0.5},
                      {0.35, -0.5, 0.5}, {0.35, -0.5, -0.5}, {0.35, 0.5, -0.5}, {0.35, 0.5, 0.5}};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(curve_at(m, c1[k]), 13 + k) << "curve " << 13 + k;
  // [I] vertices 9-12 in volume 1, 13-16 in volume 2
  EXPECT_EQ(m.volume_vertices(1), join({1, 2, 5, 6}, range(9, 12)));
  EXPECT_EQ(m.volume_vertices(2), join({3, 4, 7, 8}, range(13, 16)));
  EXPECT_EQ(vertex_at(m, {0.2, 0.5, 0.5}), 9);
  expect_valid(s);
}

TEST(CubitIds, C_SecondWebcutOfBodyAllCutsOnlyBody1) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nwebcut volume 1 with plane xplane offset 0.2\nwebcut body all plane xplane offset 0.35\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(near(volume_centroid(m, 1), {0.425, 0, 0}));  // [J] x > d2
  EXPECT_TRUE(near(volume_centroid(m, 3), {0.275, 0, 0}));  // [J] d < x < d2
  EXPECT_TRUE(near(volume_centroid(m, 2), {-0.15, 0, 0}));  // missed: not rebuilt
  EXPECT_EQ(m.volume_surfaces(2), join({4}, range(12, 16)));
  EXPECT_EQ(m.volume_curves(2), join({3, 7, 10, 11}, range(21, 28)));
  // [J] volume 1: 6 + 17-21, volume 3: the first cut face 7 + 22-26; the +z piece of volume 1 is 20
  EXPECT_EQ(m.volume_surfaces(1), join({6}, range(17, 21)));
  EXPECT_EQ(m.volume_surfaces(3), join({7}, range(22, 26)));
  EXPECT_EQ(surface_at(m, {0.2, 0, 0}, -X), 7);
  EXPECT_EQ(surface_at(m, {0.35, 0, 0}, -X), 17);
  EXPECT_EQ(surface_at(m, {0.425, 0, 0.5}, Z), 20);
  EXPECT_EQ(surface_at(m, {0.35, 0, 0}, X), 22);
  EXPECT_EQ(surface_at(m, {0.275, 0, 0.5}, Z), 25);
  // [J] curves 29-36 for volume 1, 37-44 for volume 3 (which keeps the four curves of surface 7)
  EXPECT_EQ(m.volume_curves(1), join({1, 5, 9, 12}, range(29, 36)));
  EXPECT_EQ(m.volume_curves(3), join(m.surface_curves(7), range(37, 44)));
  EXPECT_EQ(m.surface_curves(7), (std::vector<int>{13, 14, 15, 16}));
  expect_valid(s);
}

TEST(CubitIds, R10_YAndZPlanesKeepThePositiveSide) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nwebcut volume 1 with plane yplane offset 0.1\nbrick x 1\nwebcut volume 3 with plane zplane\n");
  const auto& m = s.model;
  EXPECT_GT(volume_centroid(m, 1).y, 0.1);
  EXPECT_LT(volume_centroid(m, 2).y, 0.1);
  EXPECT_GT(volume_centroid(m, 3).z, 0);
  EXPECT_LT(volume_centroid(m, 4).z, 0);
  // the cut face first in each piece
  EXPECT_EQ(surface_at(m, {0, 0.1, 0}, -Y), 7);
  EXPECT_EQ(surface_at(m, {0, 0.1, 0}, Y), 12);
  expect_valid(s);
}

TEST(CubitIds, R10_SeveralBodiesAreRebuiltInAscendingOrder) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nbrick x 1\nmove volume 2 x 2\nwebcut volume all with plane yplane\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3, 4}));
  // [b1.r1, b1.r2, b2.r1, b2.r2]: volume 3 is brick 1's y < 0 piece, volume 4 brick 2's
  EXPECT_TRUE(near(volume_centroid(m, 1), {0, 0.25, 0}));
  EXPECT_TRUE(near(volume_centroid(m, 3), {0, -0.25, 0}));
  EXPECT_TRUE(near(volume_centroid(m, 2), {2, 0.25, 0}));
  EXPECT_TRUE(near(volume_centroid(m, 4), {2, -0.25, 0}));
  EXPECT_EQ(m.volume_surfaces(1), join({5}, range(13, 17)));
  EXPECT_EQ(m.volume_surfaces(3), join({3}, range(18, 22)));
  EXPECT_EQ(m.volume_surfaces(2), join({11}, range(23, 27)));
  EXPECT_EQ(m.volume_surfaces(4), join({9}, range(28, 32)));
  EXPECT_EQ(surface_at(m, {2, 0, 0}, Y), 28);  // brick 2's lower piece: its cut face first
  expect_valid(s);
}

TEST(CubitIds, R10_CylinderToolNewVolumeIsInside) {
  Quiet q;
  Session s;
  run(s, "brick x 10\nwebcut volume 1 with cylinder radius 2 axis z\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
  EXPECT_NEAR(m.volume_measure(2), M_PI * 4 * 10, 1e-6);  // the inside is the new volume
  // volume 1 keeps the four sides; its new faces: the cut (cylinder) first, then the +z and -z pieces
  EXPECT_EQ(m.volume_surfaces(1), (std::vector<int>{3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(m.surface_kind(7), geom::SurfaceKind::Cylinder);
  EXPECT_TRUE(near(surface_normal(m, 8), Z));
  EXPECT_TRUE(near(surface_normal(m, 9), -Z));
  EXPECT_EQ(m.volume_surfaces(2), (std::vector<int>{10, 11, 12}));
  EXPECT_EQ(m.surface_kind(10), geom::SurfaceKind::Cylinder);
  EXPECT_NEAR(m.surface_area(11), M_PI * 4, 1e-9);  // the disks (the annuli 8, 9 have the same centroids)
  EXPECT_TRUE(near(surface_centroid(m, 11), {0, 0, 5}));
  EXPECT_TRUE(near(surface_normal(m, 11), Z));
  EXPECT_TRUE(near(surface_centroid(m, 12), {0, 0, -5}));
  EXPECT_TRUE(near(surface_normal(m, 12), -Z));
  EXPECT_NEAR(m.surface_area(8), 100 - M_PI * 4, 1e-9);
  expect_valid(s);
}

TEST(CubitIds, R10_ToolWebcutKeepsBodyMinusTool) {
  Quiet q;
  Session s;
  // a brick x in [-1, 1] cut by a tool brick x in [0, 1] (its +x face on the brick's +x face)
  run(s, "brick x 2\nbrick x 1\nmove volume 2 x 0.5\nwebcut volume 1 tool volume 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(m.volume_measure(1), 7, 1e-9);  // result 1 = body - tool keeps the id
  EXPECT_NEAR(m.volume_measure(3), 1, 1e-9);  // result 2 = body ^ tool is new
  EXPECT_EQ(m.volume_surfaces(2), range(7, 12));  // the tool is untouched
  // volume 1: the five faces the tool misses keep their ids; the +x face (6) is split: gone
  EXPECT_EQ(m.volume_surfaces(1), join(range(1, 5), range(13, 18)));
  EXPECT_FALSE(m.exists(EntityType::Surface, 6));
  // volume 3 entirely new; the faces from the tool first (by normal axis x, y, z), then the +x piece of 6
  EXPECT_EQ(m.volume_surfaces(3), range(19, 24));
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X, 3), 19);
  EXPECT_EQ(surface_at(m, {0.5, -0.5, 0}, -Y, 3), 20);
  EXPECT_EQ(surface_at(m, {0.5, 0, 0.5}, Z, 3), 23);
  EXPECT_EQ(surface_at(m, {1, 0, 0}, X, 3), 24);
  expect_valid(s);
}

// R10 for the other webcut forms, which go through the same numbering: result 1 = body - tool keeps the body's
// ids and its untouched faces, split faces lose theirs, the piece inside the tool is new.
TEST(CubitIds, R10_SweepSphereAndSheetWebcutsKeepBodyMinusTool) {
  Quiet q;
  {
    Session s;  // a column swept down from the bottom face (8) of a block resting on the brick's top
    run(s, "brick x 2\nbrick x 1\nmove volume 2 z 1.5\nwebcut volume 1 sweep surface 8 vector 0 0 -1 through_all\n");
    const auto& m = s.model;
    ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
    EXPECT_NEAR(m.volume_measure(1), 6, 1e-9);
    EXPECT_NEAR(m.volume_measure(3), 2, 1e-9);
    EXPECT_EQ(m.volume_surfaces(2), range(7, 12));  // the swept face's block is untouched
    for (int f : {3, 4, 5, 6}) EXPECT_EQ(m.surface_volumes(f), (std::vector<int>{1})) << "surface " << f;
    EXPECT_FALSE(m.exists(EntityType::Surface, 1)) << "the top is split by the column: its id is gone";
    EXPECT_FALSE(m.exists(EntityType::Surface, 2));
    for (int f : m.volume_surfaces(3)) EXPECT_GT(f, 12) << "the column is new";
    expect_valid(s);
  }
  {
    Session s;  // a ball inside the brick: every brick face untouched, the ball new
    run(s, "brick x 2\nwebcut volume 1 with sphere radius 0.5\n");
    const auto& m = s.model;
    ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2}));
    EXPECT_NEAR(m.volume_measure(2), 4.0 / 3 * M_PI * 0.125, 1e-6);
    for (int f = 1; f <= 6; ++f) EXPECT_EQ(m.surface_volumes(f), (std::vector<int>{1})) << "surface " << f;
    for (int f : m.volume_surfaces(2)) EXPECT_GT(f, 6);
    expect_valid(s);
  }
  {
    Session s;  // a sheet at z = 0 (surface 7 of sheet body 2): volume 1 keeps the +z side (the sheet's normal)
    run(s, "brick x 2\ncreate surface rectangle width 4 zplane\nwebcut volume 1 with sheet surface 7\n");
    const auto& m = s.model;
    ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(surface_at(m, {0, 0, 1}, Z, 1), 1) << "the top keeps its id in volume 1";
    EXPECT_EQ(surface_at(m, {0, 0, -1}, -Z, 3), 2) << "the bottom keeps its id in volume 3";
    for (int f = 3; f <= 6; ++f) EXPECT_FALSE(m.exists(EntityType::Surface, f)) << "side " << f << " is split";
    EXPECT_TRUE(m.exists(EntityType::Surface, 7)) << "the sheet stays";
    expect_valid(s);
  }
}

TEST(CubitIds, R11_IntersectKeepsTheFirstIdAndUntouchedFaces) {
  Quiet q;
  Session s;
  // two cubes x in [-1, 1] and [0, 2]: the common part x in [0, 1]
  run(s, "brick x 2\nbrick x 2\nmove volume 2 x 1\nintersect volume 1 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});  // the first id (hexloom's choice, docs/ids.md)
  EXPECT_NEAR(m.volume_measure(1), 4, 1e-9);
  // cube 1's +x face (6) and cube 2's -x face (10) are untouched: they keep their ids; the four others are
  // trimmed: new
  EXPECT_EQ(m.volume_surfaces(1), join({6, 10}, range(13, 16)));
  EXPECT_EQ(surface_at(m, {1, 0, 0}, X), 6);
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X), 10);
  expect_valid(s);
}

// ---- R9, R11: booleans ----------------------------------------------------------------------------------
TEST(CubitIds, R9_KeepMakesEverythingNew) {
  Quiet q;
  Session s;
  run(s, "brick x 2\nbrick x 1\nmove volume 2 x 1\nsubtract volume 2 from volume 1 keep\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(m.volume_body(3), 3);
  EXPECT_EQ(m.volume_surfaces(1), range(1, 6));  // the inputs keep everything
  EXPECT_EQ(m.volume_surfaces(2), range(7, 12));
  EXPECT_EQ(m.volume_curves(1), range(1, 12));
  for (int id : m.volume_surfaces(3)) EXPECT_GT(id, 12) << id;  // the result is entirely new
  for (int id : m.volume_curves(3)) EXPECT_GT(id, 24) << id;
  for (int id : m.volume_vertices(3)) EXPECT_GT(id, 16) << id;
  for (int id : m.volume_surfaces(3)) EXPECT_EQ(m.surface_volumes(id), std::vector<int>{3});
  run(s, "intersect volume 1 2 keep\nunite volume 1 2 keep\n");
  for (int v : {4, 5})
    for (int id : m.volume_surfaces(v)) EXPECT_EQ(m.surface_volumes(id), std::vector<int>{v});
  expect_valid(s);
}

TEST(CubitIds, R11_SubtractKeepsTheBlankAndUntouchedFaces) {
  Quiet q;
  Session s;
  run(s, "brick x 10\ncylinder height 20 radius 2\nsubtract volume 2 from volume 1\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  EXPECT_EQ(m.volume_body(1), 1);
  // untouched sides 3-6 keep their ids; the caps are trimmed (new), the hole comes from the tool (new)
  EXPECT_EQ(m.volume_surfaces(1), (std::vector<int>{3, 4, 5, 6, 10, 11, 12}));
  EXPECT_EQ(m.surface_kind(10), geom::SurfaceKind::Cylinder);
  EXPECT_EQ(surface_at(m, {0, 0, 5}, Z), 11);
  EXPECT_EQ(surface_at(m, {0, 0, -5}, -Z), 12);
  EXPECT_EQ(surface_at(m, {5, 0, 0}, X), 6);
  // the vertical curves and every vertex are untouched: they keep their ids
  for (int c : {9, 10, 11, 12}) EXPECT_TRUE(m.exists(EntityType::Curve, c)) << c;
  for (int v = 1; v <= 8; ++v) EXPECT_TRUE(m.exists(EntityType::Vertex, v)) << v;
  expect_valid(s);
}

TEST(CubitIds, R11_UniteKeepsUntouchedEntitiesOfEveryInput) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nbrick x 1 y 2 z 2\nmove volume 2 x 1\nunite volume 1 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume).size(), 1u);
  const int u = m.ids(EntityType::Volume)[0];
  // brick 1's +x face (6) is inside brick 2's -x face (10), which becomes a frame: both go, the frame is new
  auto faces = m.volume_surfaces(u);
  for (int kept : {1, 2, 3, 4, 5, 7, 8, 9, 11, 12})
    EXPECT_TRUE(std::count(faces.begin(), faces.end(), kept)) << "surface " << kept;
  EXPECT_FALSE(m.exists(EntityType::Surface, 6));
  EXPECT_FALSE(m.exists(EntityType::Surface, 10));
  EXPECT_EQ(surface_at(m, {0.5, 0, 0}, -X), 13);  // the frame
  EXPECT_EQ(faces.size(), 11u);
  expect_valid(s);
}

// ---- R12, R13: imprint and merge ------------------------------------------------------------------------
TEST(CubitIds, R12_R13_ImprintSplitsMergeKeepsTheLowestId) {
  Quiet q;
  Session s;
  run(s, "brick x 1\nbrick x 1 y 2 z 2\nmove volume 2 x 1\nimprint volume 1 2\n");
  const auto& m = s.model;
  // brick 1 is unchanged: not rebuilt, all its ids stay
  EXPECT_EQ(m.volume_surfaces(1), range(1, 6));
  EXPECT_EQ(m.volume_curves(1), range(1, 12));
  // brick 2's -x face (10) is split: both pieces new (same centroid: the larger first, 13 the frame, 14 the
  // inner square)
  EXPECT_FALSE(m.exists(EntityType::Surface, 10));
  EXPECT_EQ(m.volume_surfaces(2), (std::vector<int>{7, 8, 9, 11, 12, 13, 14}));
  EXPECT_NEAR(m.surface_area(13), 3, 1e-9);
  const int square = 14;
  EXPECT_NEAR(m.surface_area(square), 1, 1e-9);
  // its four curves are unchanged (kept); the imprinted square's four curves are new: 25-28
  EXPECT_EQ(m.volume_curves(2), range(13, 28));
  run(s, "merge volume 1 2\n");
  // R13: the lowest id survives: surface 6 and brick 1's curves and vertices
  EXPECT_EQ(m.surface_volumes(6), (std::vector<int>{1, 2}));
  EXPECT_FALSE(m.exists(EntityType::Surface, square));
  for (int c : m.surface_curves(6)) EXPECT_LE(c, 12);
  for (int c = 25; c <= 28; ++c) EXPECT_FALSE(m.exists(EntityType::Curve, c)) << c;
  run(s, "brick x 1\n");  // the merged-away ids are not reused
  EXPECT_EQ(m.volume_surfaces(3), range(15, 20));
  EXPECT_EQ(m.volume_curves(3), range(29, 40));
  expect_valid(s);
}

// ---- D: a cylinder cut through its seam --------------------------------------------------
TEST(CubitIds, D_CylinderCutByXplaneThenYplane) {
  Quiet q;
  Session s;
  run(s, "cylinder height 2 radius 1\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Surface), range(1, 3));
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 2));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 2));
  run(s, "webcut volume 1 with plane xplane\n");
  // [J] volume 1 (x > 0) gets surfaces 4-7, volume 2 8-11; curves 3-8 and 9-14; vertices 3-6 and 7-10: the
  // opened lateral face is one face without a seam, its arcs one curve each
  EXPECT_GT(volume_centroid(m, 1).x, 0);
  EXPECT_EQ(m.volume_surfaces(1), range(4, 7));
  EXPECT_EQ(m.volume_surfaces(2), range(8, 11));
  EXPECT_EQ(m.volume_curves(1), range(3, 8));
  EXPECT_EQ(m.volume_curves(2), range(9, 14));
  EXPECT_EQ(m.volume_vertices(1), range(3, 6));
  EXPECT_EQ(m.volume_vertices(2), range(7, 10));
  for (int v : {1, 2})
    for (int f : m.volume_surfaces(v)) EXPECT_TRUE(m.surface_seams(f).empty()) << "surface " << f;
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X), 4);  // the cut face first
  EXPECT_EQ(curve_at(m, {0, -1, 0}), 5);       // [J] (kept by volume 3 below)
  run(s, "webcut volume all with plane yplane\n");
  // [J] rebuilt in the order 1a, 3, 2a, 4: surfaces 12-16, 17-21 (volume 3), 22-26, 27-31
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 4));
  EXPECT_TRUE(near(volume_centroid(m, 3), {4 / (3 * M_PI), -4 / (3 * M_PI), 0}, 1e-6));
  EXPECT_EQ(m.volume_surfaces(1), range(12, 16));
  EXPECT_EQ(m.volume_surfaces(3), range(17, 21));
  EXPECT_EQ(m.volume_surfaces(2), range(22, 26));
  EXPECT_EQ(m.volume_surfaces(4), range(27, 31));
  // [J] curves 15-22 (volume 1) and 23-30 (volume 3), volume 3 keeping curve 5 (and volume 1 curve 3, the other
  // vertical line of the first cut)
  EXPECT_EQ(m.volume_curves(1), join({3}, range(15, 22)));
  EXPECT_EQ(m.volume_curves(3), join({5}, range(23, 30)));
  EXPECT_EQ(curve_at(m, {0, -1, 0}), 5);
  // [J] volume 3's vertices 15-18 (and the two it keeps from the first cut)
  auto v3 = m.volume_vertices(3);
  for (int v = 15; v <= 18; ++v) EXPECT_TRUE(std::count(v3.begin(), v3.end(), v)) << "vertex " << v;
  EXPECT_EQ(v3.size(), 6u);
  expect_valid(s);
}

// ---- E: a sphere cut by the three coordinate planes --------------------------------------------------------
namespace {
/// The spherical surface among a volume's surfaces (0 if none or several).
int sphere_of(const geom::Model& m, int volume) {
  int found = 0;
  for (int f : m.volume_surfaces(volume))
    if (m.surface_kind(f) == geom::SurfaceKind::Sphere) {
      if (found) return 0;
      found = f;
    }
  return found;
}
}  // namespace

TEST(CubitIds, E_SphereCutByXYAndZPlanes) {
  Quiet q;
  Session s;
  const double r = 2, c = 4 * r / (3 * M_PI);  // centroid offset of a quarter disk
  run(s, "sphere radius 2\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Surface), std::vector<int>{1});
  run(s, "webcut volume all with plane xplane\n");
  // [J] 2 + 2 new faces: each half is one cut face and ONE spherical face (OCCT splits the x > 0 half at the
  // sphere's seam; hexloom joins the two faces back, docs/ids.md)
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 2));
  EXPECT_GT(volume_centroid(m, 1).x, 0);
  EXPECT_EQ(m.ids(EntityType::Surface), range(2, 5));
  EXPECT_EQ(m.volume_surfaces(1), range(2, 3));
  EXPECT_EQ(m.volume_surfaces(2), range(4, 5));
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X, 1), 2);  // the cut face first
  EXPECT_EQ(surface_at(m, {0, 0, 0}, X, 2), 4);
  EXPECT_EQ(sphere_of(m, 1), 3);
  EXPECT_EQ(sphere_of(m, 2), 5);
  EXPECT_TRUE(near(surface_centroid(m, 3), {r / 2, 0, 0}, 1e-6));
  EXPECT_TRUE(near(surface_centroid(m, 5), {-r / 2, 0, 0}, 1e-6));
  EXPECT_NEAR(m.surface_area(3), 2 * M_PI * r * r, 1e-9);
  // ACIS's circle (docs/ids.md, "Circles of a cut sphere"): each half has ONE curve, the closed cut circle, and ONE
  // vertex on it (R4: curve 1 / vertex 1 in volume 1, curve 2 / vertex 2 in volume 2). OCCT's poles lay on this
  // circle and made it two arcs and two vertices per half (curves 1-4, vertices 1-4 until the fifth session of 25
  // Dec); the hemisphere is rebuilt with its pole at its middle and a hidden seam from the pole to the vertex.
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 2));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 2));
  for (int k : {1, 2}) {
    EXPECT_NEAR(m.curve_length(k), 2 * M_PI * r, 1e-9) << "curve " << k;
    EXPECT_EQ(m.owner_volumes(EntityType::Curve, k), std::vector<int>{k});
    EXPECT_EQ(m.owner_volumes(EntityType::Vertex, k), std::vector<int>{k});
    EXPECT_EQ(m.curve_vertices(k), (std::array<int, 2>{k, k})) << "curve " << k << " is closed at vertex " << k;
    // where the vertex sits is not pinned down (closed_circle_vertex in geom/src/ids_sphere.cpp): the point of the circle with the largest
    // (x, y, z), here the old pole (0, 0, r)
    EXPECT_TRUE(near(m.vertex_position(k), {0, 0, r}, 1e-9)) << str(m.vertex_position(k));
  }
  for (int f : {3, 5}) {
    EXPECT_EQ(m.surface_seams(f).size(), 1u) << "surface " << f << ": a hidden seam from its pole to vertex";
    for (int c : m.surface_seams(f)) EXPECT_LT(c, 0);
  }
  expect_valid(s);
  run(s, "webcut volume all with plane yplane\n");
  // ACIS's counts after the second cut: 4 quarters of 3 curves (two half circles and the z axis) and 2 vertices
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 12u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 8u);
  // R7: the circle's vertex (0, 0, r) lies on the second cut: its first image in each half keeps its id
  EXPECT_EQ(vertex_at(m, {0, 0, r}), 1);
  // [J] 4 x 3 new faces 6-17, in the order 1a, 3, 2a, 4
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 4));
  EXPECT_EQ(m.ids(EntityType::Surface), range(6, 17));
  EXPECT_EQ(m.volume_surfaces(1), range(6, 8));
  EXPECT_EQ(m.volume_surfaces(3), range(9, 11));
  EXPECT_EQ(m.volume_surfaces(2), range(12, 14));
  EXPECT_EQ(m.volume_surfaces(4), range(15, 17));
  EXPECT_TRUE(near(volume_centroid(m, 3), {3 * r / 8, -3 * r / 8, 0}, 1e-6));
  run(s, "webcut volume all with plane zplane\n");
  // [J] 8 x 4 new faces 18-49, built in the order of volumes 1, 5, 2, 6, 3, 7, 4, 8
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 8));
  EXPECT_EQ(m.ids(EntityType::Surface), range(18, 49));
  const int order[8] = {1, 5, 2, 6, 3, 7, 4, 8};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(m.volume_surfaces(order[k]), range(18 + 4 * k, 21 + 4 * k)) << "volume " << order[k];
  // [J] volume 3 (x > 0, y < 0, z > 0): 34-37 = z cut, x cut, y cut, sphere
  EXPECT_TRUE(near(volume_centroid(m, 3), {3 * r / 8, -3 * r / 8, 3 * r / 8}, 1e-6));
  EXPECT_EQ(surface_at(m, {c, -c, 0}, -Z, 3), 34);
  EXPECT_EQ(surface_at(m, {0, -c, c}, -X, 3), 35);
  EXPECT_EQ(surface_at(m, {c, 0, c}, Y, 3), 36);
  EXPECT_EQ(sphere_of(m, 3), 37);
  EXPECT_TRUE(near(surface_centroid(m, 37), {r / 2, -r / 2, r / 2}, 1e-6));
  // ACIS's topology after the three cuts: 8 octants of 6 curves and 4 vertices, none merged: 48 curves, 32 vertices.
  // Every curve is split by the third cut (R8: the half circles of the x and y cuts at z = 0, the z axis at the
  // centre), so all 48 are new: 15-62 after the 14 of the first two cuts (2 + 12). Vertices 1-32: the first cut's
  // vertex (0, 0, r) and the second cut's stay corners of the octants and keep their ids (R7).
  EXPECT_EQ(m.ids(EntityType::Curve), range(15, 62));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 32));
  for (int v = 1; v <= 8; ++v) EXPECT_EQ(m.volume_curves(v).size(), 6u) << "volume " << v;
  const Vec3 n37 = surface_normal(m, 37);
  EXPECT_GT(n37.x, 0);  // outward on the octant
  EXPECT_LT(n37.y, 0);
  EXPECT_GT(n37.z, 0);
  expect_valid(s);
  // the joined hemisphere (a face with two poles and no seam) is meshed like any sphere face
  Session h;
  run(h, "sphere radius 2\nwebcut volume all with plane xplane\nsurface 3 size 0.6\nmesh surface 3\n");
  EXPECT_GT(h.mesh.surface_quads[3].size(), 20u);
  expect_valid(h);
}

// A cut off the centre opens the sphere's seam without reaching its poles: the cap around the seam is one face
// too (OCCT's UnifySameDomain makes it invalid; hexloom joins it), and the next surface id follows.
TEST(CubitIds, E_SphereCapAroundTheSeamIsOneFace) {
  Quiet q;
  Session s;
  run(s, "sphere radius 1\nwebcut volume all with plane xplane offset 0.5\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 2));
  EXPECT_EQ(m.volume_surfaces(1), range(2, 3));
  EXPECT_EQ(m.volume_surfaces(2), range(4, 5));
  EXPECT_EQ(surface_at(m, {0.5, 0, 0}, -X, 1), 2);
  EXPECT_EQ(m.surface_kind(3), geom::SurfaceKind::Sphere);
  EXPECT_NEAR(m.surface_area(3), M_PI, 1e-7);  // 2 pi r h with h = 0.5
  EXPECT_TRUE(near(surface_centroid(m, 3), {0.75, 0, 0}, 1e-6));
  // ACIS's circle: one closed curve and one vertex per piece, not the two arcs between OCCT's two seam crossings
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 2));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 2));
  for (int k : {1, 2}) {
    EXPECT_NEAR(m.curve_length(k), 2 * M_PI * std::sqrt(0.75), 1e-9) << "curve " << k;
    EXPECT_EQ(m.curve_vertices(k), (std::array<int, 2>{k, k}));
  }
  EXPECT_NEAR(m.surface_area(5), 3 * M_PI, 1e-7);  // the rest, rebuilt with its pole at (-1, 0, 0)
  expect_valid(s);
  run(s, "surface 3 size 0.2\nmesh surface 3\nbrick x 1\n");
  EXPECT_GT(s.mesh.surface_quads[3].size(), 10u);
  EXPECT_EQ(m.volume_surfaces(3), range(6, 11));
}

// A sphere cut once off its centre is cut again: each piece is split. (OCCT's UnifySameDomain, tried first on the
// cap around the old seam and rejected, had raised the tolerance of a vertex the cap shares with the other piece
// to the cap's diameter, in place: the splitter then returned both pieces whole, with no warning.)
TEST(CubitIds, SphereCutOffCentreCanBeCutAgain) {
  Quiet q;
  Session s;
  const double V = 4.0 / 3.0 * M_PI, cap = M_PI * 0.25 * (3 - 0.5) / 3;  // cap of height h = 0.5: pi h^2 (3r - h) / 3
  run(s, "sphere radius 1\nwebcut volume all with plane xplane offset 0.5\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 2));
  EXPECT_NEAR(m.volume_measure(1), cap, 1e-6);
  run(s, "webcut volume all with plane zplane\n");
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 4));
  // the result order [1.r1, 1.r2, 2.r1, 2.r2]: volumes 1 and 3 are the cap's halves, 2 and 4 the rest's
  for (int v : {1, 3}) EXPECT_NEAR(m.volume_measure(v), cap / 2, 1e-6) << "volume " << v;
  for (int v : {2, 4}) EXPECT_NEAR(m.volume_measure(v), (V - cap) / 2, 1e-6) << "volume " << v;
  EXPECT_GT(volume_centroid(m, 1).z, 0);
  EXPECT_LT(volume_centroid(m, 3).z, 0);
  EXPECT_GT(volume_centroid(m, 2).z, 0);
  EXPECT_LT(volume_centroid(m, 4).z, 0);
  // ACIS's topology: each half cap 3 curves (half circle, arc of the z = 0 circle, the chord) and 2 vertices, each
  // half of the rest the same: 12 curves, 8 vertices. (OCCT had the cap circle's vertex inside one half circle and
  // the rebuilt sphere's pole (-1, 0, 0) inside the z = 0 arcs of the rest: 15 / 11.)
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 12u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 8u);
  for (int v = 1; v <= 4; ++v) EXPECT_EQ(m.volume_curves(v).size(), 3u) << "volume " << v;
  expect_valid(s);
  // a plane that crosses neither the first cut nor the seam, on the larger piece's half, and a second off-centre
  // cut of the cap's half
  run(s, "webcut volume 2 with plane xplane offset -0.5\nwebcut volume 1 with plane xplane offset 0.75\n");
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 6));
  EXPECT_NEAR(m.volume_measure(2) + m.volume_measure(5), (V - cap) / 2, 1e-6);
  EXPECT_NEAR(m.volume_measure(5), cap / 2, 1e-6);  // x < -0.5: a cap's half, the mirror image of volume 1's
  const double cap75 = M_PI * 0.0625 * (3 - 0.25) / 3;
  EXPECT_NEAR(m.volume_measure(1), cap75 / 2, 1e-6);
  EXPECT_NEAR(m.volume_measure(6), (cap - cap75) / 2, 1e-6);
  // ACIS's counts: volumes 5 and 1 are half caps (3 curves), 2 and 6 half bands between two circles (4 faces, 6
  // curves: two half circles, two arcs of z = 0, two chords, 4 vertices)
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 24u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 16u);
  for (int v : {1, 5}) EXPECT_EQ(m.volume_curves(v).size(), 3u) << "volume " << v;
  for (int v : {2, 6}) EXPECT_EQ(m.volume_curves(v).size(), 6u) << "volume " << v;
  expect_valid(s);
}

// A box with a spherical cavity (a sphere subtracted), cut by the three coordinate planes: the cavity's cut circles
// run through OCCT's poles of the inner sphere, and CUBIT counts them as ACIS has them: one closed circle with one
// vertex per half, then half circles between the quarters' corners.
TEST(CubitIds, BoxWithASphericalCavityCutByThreePlanesHasAcisCounts) {
  Quiet q;
  Session s;
  run(s, "brick x 4\nsphere radius 1\nsubtract volume 2 from volume 1\nwebcut volume all with plane xplane\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3}));
  // each half: 7 surfaces (5 of the box, the cut face with its hole, the cavity's hemisphere), 13 curves (12 of the
  // half box and the circle), 9 vertices
  EXPECT_EQ(m.ids(EntityType::Surface).size(), 14u);
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 26u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 18u);
  for (int v : {1, 3}) EXPECT_EQ(m.volume_curves(v).size(), 13u) << "volume " << v;
  expect_valid(s);
  run(s, "webcut volume all with plane yplane\n");
  // each quarter: 7 surfaces, 15 curves (the z edge at the cavity split in two, two half circles), 10 vertices
  EXPECT_EQ(m.ids(EntityType::Surface).size(), 28u);
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 60u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 40u);
  run(s, "webcut volume all with plane zplane\n");
  // each octant: 7 surfaces, 15 curves (12 of the box less the corner at the centre, 3 arcs), 10 vertices
  ASSERT_EQ(m.ids(EntityType::Volume).size(), 8u);
  EXPECT_EQ(m.ids(EntityType::Surface).size(), 56u);
  EXPECT_EQ(m.ids(EntityType::Curve).size(), 120u);
  EXPECT_EQ(m.ids(EntityType::Vertex).size(), 80u);
  for (int v : m.ids(EntityType::Volume)) EXPECT_EQ(m.volume_curves(v).size(), 15u) << "volume " << v;
  expect_valid(s);
}

// R11 with a sphere tool: a dimple in a face. The rim (the sphere's circle through OCCT's poles) is ONE closed curve
// with one vertex, as in ACIS: curves 1-12 of the brick and 13, vertices 1-8 and 9 (two arcs and two vertices until
// the fifth session of 25 Dec).
TEST(CubitIds, R11_SubtractASphereLeavesADimpleWithOneRimCurve) {
  Quiet q;
  Session s;
  run(s, "brick x 2\nsphere radius 0.5\nmove volume 2 x 1\nsubtract volume 2 from volume 1\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  // surfaces 1-5 untouched; the dimple (from the tool) first, then the trimmed +x face
  EXPECT_EQ(m.ids(EntityType::Surface), (std::vector<int>{1, 2, 3, 4, 5, 8, 9}));
  EXPECT_EQ(m.surface_kind(8), geom::SurfaceKind::Sphere);
  EXPECT_NEAR(m.surface_area(8), 2 * M_PI * 0.25, 1e-9);
  EXPECT_EQ(surface_at(m, {1, 0, 0}, X), 9);  // the +x face, trimmed (R11: a new id)
  EXPECT_NEAR(m.surface_area(9), 4 - M_PI * 0.25, 1e-9);
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 13));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 9));
  EXPECT_NEAR(m.curve_length(13), M_PI, 1e-9);
  EXPECT_EQ(m.curve_vertices(13), (std::array<int, 2>{9, 9}));
  EXPECT_NEAR(m.volume_measure(1), 8 - 2.0 / 3.0 * M_PI * 0.125, 1e-6);
  expect_valid(s);
}

// intersect of a sphere and a box that holds half of it: ACIS's hemisphere, one face on the sphere (OCCT split it at
// its old seam, +x, into two quarter spheres with the seam between them as a visible curve), one closed circle with
// one vertex (OCCT: two arcs between the poles): 2 surfaces, 1 curve, 1 vertex, all new (R8).
TEST(CubitIds, R11_IntersectOfASphereAndABoxIsAHemisphereWithOneCircle) {
  Quiet q;
  Session s;
  run(s, "sphere radius 1\nbrick x 4\nmove volume 2 x 2\nintersect volume 1 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  EXPECT_EQ(m.ids(EntityType::Surface), (std::vector<int>{8, 9}));
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X), 8);  // the brick's -x face, trimmed to the disk
  EXPECT_EQ(sphere_of(m, 1), 9);
  EXPECT_NEAR(m.surface_area(9), 2 * M_PI, 1e-9);
  EXPECT_EQ(m.ids(EntityType::Curve), std::vector<int>{13});
  EXPECT_EQ(m.ids(EntityType::Vertex), std::vector<int>{9});
  EXPECT_NEAR(m.curve_length(13), 2 * M_PI, 1e-9);
  EXPECT_NEAR(m.volume_measure(1), 2.0 / 3.0 * M_PI, 1e-6);
  expect_valid(s);
}

// ---- F: a hollow sphere octant -----------------------------------------------------------------------------
namespace {
/// The sphere face of `volume` (a piece of a hollow sphere centred at the origin) on the outer (`outer`) or inner
/// sphere, checked to face out of the material: away from the centre on the outer sphere, towards it on the inner.
int hollow_sphere_face(const geom::Model& m, int volume, bool outer, double r_mid) {
  int found = 0;
  for (int f : m.volume_surfaces(volume)) {
    if (m.surface_kind(f) != geom::SurfaceKind::Sphere) continue;
    const auto ip = m.surface_interior_point(f);
    const Vec3 p = m.surface_point(f, ip.u, ip.v), n = m.surface_normal(f, ip.u, ip.v);
    if ((norm(p) > r_mid) != outer) continue;
    EXPECT_EQ(found, 0) << "two " << (outer ? "outer" : "inner") << " sphere faces in volume " << volume;
    EXPECT_EQ(dot(n, p) > 0, outer) << "surface " << f << " faces the wrong way";
    found = f;
  }
  return found;
}
}  // namespace

// A hollow sphere cut through its poles: each piece has ONE face on each sphere. OCCT splits the x > 0 half of
// both spheres at their seam (+x); the outer one was joined back, but the inner one (a face used REVERSED in the
// solid) stayed two quarter spheres, and every later id was shifted (example F's ids before compress: volume 3 had
// surfaces 5-8 where CUBIT has 5-7).
TEST(CubitIds, HollowSphereCutThroughItsPolesHasOneFacePerSphere) {
  Quiet q;
  Session s;
  run(s, "sphere radius 10 inner radius 5\nwebcut volume 1 with plane xplane\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 2));
  EXPECT_GT(volume_centroid(m, 1).x, 0);
  EXPECT_EQ(m.ids(EntityType::Surface), range(3, 8));
  EXPECT_EQ(m.volume_surfaces(1), range(3, 5));
  EXPECT_EQ(m.volume_surfaces(2), range(6, 8));
  // cut face, then the curved faces by their old id: outer (1), inner (2)
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X, 1), 3);
  EXPECT_EQ(hollow_sphere_face(m, 1, true, 7.5), 4);
  EXPECT_EQ(hollow_sphere_face(m, 1, false, 7.5), 5);
  EXPECT_EQ(surface_at(m, {0, 0, 0}, X, 2), 6);
  EXPECT_EQ(hollow_sphere_face(m, 2, true, 7.5), 7);
  EXPECT_EQ(hollow_sphere_face(m, 2, false, 7.5), 8);
  for (int f : {4, 7}) {
    EXPECT_NEAR(m.surface_area(f), 2 * M_PI * 100, 1e-7) << f;
    EXPECT_TRUE(near(surface_centroid(m, f), {f == 4 ? 5.0 : -5.0, 0, 0}, 1e-6)) << f;
  }
  for (int f : {5, 8}) {
    EXPECT_NEAR(m.surface_area(f), 2 * M_PI * 25, 1e-7) << f;
    EXPECT_TRUE(near(surface_centroid(m, f), {f == 5 ? 2.5 : -2.5, 0, 0}, 1e-6)) << f;
  }
  // one closed curve per circle, one vertex each: outer then inner circle of volume 1 (curves 1, 2), then volume 2's
  EXPECT_EQ(m.ids(EntityType::Curve), range(1, 4));
  EXPECT_EQ(m.ids(EntityType::Vertex), range(1, 4));
  for (int k = 1; k <= 4; ++k) {
    EXPECT_NEAR(m.curve_length(k), 2 * M_PI * (k % 2 ? 10 : 5), 1e-7) << "curve " << k;
    EXPECT_EQ(m.owner_volumes(EntityType::Curve, k), std::vector<int>{k <= 2 ? 1 : 2});
  }
  expect_valid(s);
  // the octants: 5 faces each (CUBIT's count), and the joined inner hemisphere is split by the next cut
  run(s, "webcut volume all with plane yplane\nwebcut volume all with plane zplane\n");
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 8));
  for (int v = 1; v <= 8; ++v) EXPECT_EQ(m.volume_surfaces(v).size(), 5u) << "volume " << v;
  EXPECT_EQ(m.ids(EntityType::Surface).size(), 40u);
  expect_valid(s);
}

// Example F. compress keeps the order of the surviving ids (R3), so the ids after compress are the order in which
// the last cut built the octant's five (all new: every face is split by each cut) surfaces; the ids before compress
// are checked at every step.
TEST(CubitIds, F_HollowSphereOctant) {
  Quiet q;
  Session s;
  run(s, "sphere radius 10\nsphere radius 5\nsubtract volume 2 from volume 1 keep\n");
  const auto& m = s.model;
  // R9: volume 3 with new surfaces 3 and 4; the inputs keep theirs
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 3));
  EXPECT_EQ(m.volume_surfaces(1), std::vector<int>{1});
  EXPECT_EQ(m.volume_surfaces(2), std::vector<int>{2});
  EXPECT_EQ(m.volume_surfaces(3), range(3, 4));
  run(s, "delete volume 1 2\nwebcut volume 3 with plane xplane\n");
  // R8, R4: both sphere faces split, each piece one cut face and one face on each sphere: 5-7 and 8-10
  ASSERT_EQ(m.ids(EntityType::Volume), range(3, 4));
  EXPECT_EQ(m.volume_surfaces(3), range(5, 7));
  EXPECT_EQ(m.volume_surfaces(4), range(8, 10));
  EXPECT_EQ(surface_at(m, {0, 0, 0}, -X, 3), 5);
  EXPECT_EQ(hollow_sphere_face(m, 3, true, 7.5), 6);
  EXPECT_EQ(hollow_sphere_face(m, 3, false, 7.5), 7);
  run(s, "delete volume 4\nwebcut volume 3 with plane yplane\n");
  // every face of the half is split again: 11-14 (volume 3, y > 0) and 15-18 (volume 5)
  const double a = 4 * (1000.0 - 125.0) / (3 * M_PI * (100.0 - 25.0));  // centroid offset of a half annulus
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{3, 5}));
  EXPECT_EQ(m.volume_surfaces(3), range(11, 14));
  EXPECT_EQ(m.volume_surfaces(5), range(15, 18));
  EXPECT_EQ(surface_at(m, {a, 0, 0}, -Y, 3), 11);
  EXPECT_EQ(surface_at(m, {0, a, 0}, -X, 3), 12);
  EXPECT_EQ(hollow_sphere_face(m, 3, true, 7.5), 13);
  EXPECT_EQ(hollow_sphere_face(m, 3, false, 7.5), 14);
  run(s, "delete volume 5\nwebcut volume 3 with plane zplane\n");
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{3, 6}));
  EXPECT_EQ(m.volume_surfaces(3), range(19, 23));
  EXPECT_EQ(m.volume_surfaces(6), range(24, 28));
  const double c = a;  // the quarter annuli of the octant have the same centroid offset in each of their axes
  // before compress: hexloom's order of the octant's faces (z cut, x = 0, y = 0, outer, inner)
  EXPECT_EQ(surface_at(m, {c, c, 0}, -Z, 3), 19);
  EXPECT_EQ(surface_at(m, {0, c, c}, -X, 3), 20);
  EXPECT_EQ(surface_at(m, {c, 0, c}, -Y, 3), 21);
  EXPECT_EQ(hollow_sphere_face(m, 3, true, 7.5), 22);
  EXPECT_EQ(hollow_sphere_face(m, 3, false, 7.5), 23);
  run(s, "delete volume 6\ncompress\n");
  // [J] the last volume is volume 1 with surfaces 1-5; surface 1 is the z cut (the cut face of the last cut)
  ASSERT_EQ(m.ids(EntityType::Volume), std::vector<int>{1});
  EXPECT_NEAR(m.volume_measure(1), (1000.0 - 125.0) * 4 / 3 * M_PI / 8, 1e-6);
  EXPECT_EQ(m.ids(EntityType::Surface), range(1, 5));
  EXPECT_EQ(m.volume_surfaces(1), range(1, 5));
  EXPECT_EQ(surface_at(m, {c, c, 0}, -Z), 1);
  // compress keeps the relative order: 19-23 become 1-5. The note's [J] order of 2-5 is outer sphere, y = 0,
  // x = 0, inner sphere; hexloom's documented order (the one example E needs: planar faces by axis x, y, z, then
  // the curved ones by old id) gives x = 0, y = 0, outer, inner: the inner sphere last agrees, 2-4 do not. No
  // geometric order fits both E and F (docs/ids.md, "Known gaps"); these are hexloom's ids.
  EXPECT_EQ(surface_at(m, {0, c, c}, -X), 2);
  EXPECT_EQ(surface_at(m, {c, 0, c}, -Y), 3);
  EXPECT_EQ(hollow_sphere_face(m, 1, true, 7.5), 4);
  EXPECT_EQ(hollow_sphere_face(m, 1, false, 7.5), 5);
  EXPECT_TRUE(near(surface_centroid(m, 4), {5, 5, 5}, 1e-6));
  EXPECT_TRUE(near(surface_centroid(m, 5), {2.5, 2.5, 2.5}, 1e-6));
  expect_valid(s);
}

// ---- R5: the body of a split-off lump ---------------------------------------------------------------------
TEST(CubitIds, R5_SplitOffLumpTakesItsVolumeIdAsBodyIdWhenFree) {
  Quiet q;
  Session s;
  // two disjoint bricks united: one body (1) of two volumes (1, 3); the volume counter is then ahead of the
  // body counter (next volume 4, next body 3)
  run(s, "brick x 4 y 1 z 1\nbrick x 1\nmove volume 2 x 10\nunite volume 1 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3}));
  EXPECT_EQ(m.volume_body(1), 1);
  EXPECT_EQ(m.volume_body(3), 1);
  // a brick through the middle of the bar: subtracting it leaves the blank (volume 1) in two lumps; the second
  // is volume 5 and is split off into body 5 (its volume's id, free), not body 4 (the next body id)
  run(s, "brick x 1 y 2 z 2\nsubtract volume 4 from volume 1\n");
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3, 5}));
  // (which lump keeps the blank's id is OCCT's lump order: not pinned down)
  EXPECT_NEAR(std::abs(volume_centroid(m, 5).x), 1.25, 1e-9);
  EXPECT_NEAR(volume_centroid(m, 1).x, -volume_centroid(m, 5).x, 1e-9);
  EXPECT_EQ(m.volume_body(1), 1);
  EXPECT_EQ(m.volume_body(5), 5);
  EXPECT_EQ(m.ids(EntityType::Body), (std::vector<int>{1, 5}));
  // ids are never reused: the next body is 6 (past the one taken)
  run(s, "brick x 1\n");
  EXPECT_EQ(m.volume_body(6), 6);
  expect_valid(s);
}

TEST(CubitIds, R11_UniteKeepsTheFirstBodysIds) {
  Quiet q;
  Session s;
  // [V] the result is a copy of the first body with the others united into it: body 1 / volume 1 survive
  run(s, "brick x 2\nbrick x 2\nmove volume 2 x 1\nbrick x 1\nmove volume 3 y 5\nunite volume 1 2\n");
  const auto& m = s.model;
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3}));
  EXPECT_EQ(m.volume_body(1), 1);
  EXPECT_NEAR(m.volume_measure(1), 12, 1e-9);
  EXPECT_EQ(m.ids(EntityType::Body), (std::vector<int>{1, 3}));
  // brick 1's -x face (4) and brick 2's +x face (12) are untouched: they keep their ids
  EXPECT_EQ(surface_at(m, {-1, 0, 0}, -X), 4);
  EXPECT_EQ(surface_at(m, {2, 0, 0}, X), 12);
  run(s, "brick x 1\n");  // no id was used by the unite
  EXPECT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(m.volume_body(4), 4);
  expect_valid(s);
}

// ---- primitives whose side order the note does not give: prism and pyramid ----------------------------------
TEST(CubitIds, PrismAndPyramidSidesByAngleFromPlusX) {
  Quiet q;
  Session s;
  // hexloom's documented order (CUBIT's is unknown): top, bottom, then side k (between corners k and k + 1,
  // corner 0 on +x) counter-clockwise
  run(s, "create prism height 2 sides 6 radius 1\ncreate pyramid height 2 sides 4 radius 1 top 0.5\n"
         "move volume 2 x 5\ncreate pyramid height 2 sides 3 radius 1 top 0\nmove volume 3 x 10\n");
  const auto& m = s.model;
  ASSERT_EQ(m.volume_surfaces(1), range(1, 8));
  EXPECT_TRUE(near(surface_normal(m, 1), Z));
  EXPECT_TRUE(near(surface_normal(m, 2), -Z));
  for (int k = 0; k < 6; ++k) {
    const double a = M_PI * (2 * k + 1) / 6;
    EXPECT_EQ(surface_at(m, {std::cos(a) * std::cos(M_PI / 6), std::sin(a) * std::cos(M_PI / 6), 0},
                         {std::cos(a), std::sin(a), 0}, 1), 3 + k) << "prism side " << k;
  }
  ASSERT_EQ(m.volume_surfaces(2), range(9, 14));
  EXPECT_TRUE(near(surface_normal(m, 9), Z));
  EXPECT_TRUE(near(surface_normal(m, 10), -Z));
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI * (2 * k + 1) / 4;
    const Vec3 n = surface_normal(m, 11 + k);
    EXPECT_NEAR(std::atan2(n.y, n.x) < 0 ? std::atan2(n.y, n.x) + 2 * M_PI : std::atan2(n.y, n.x), a, 1e-9)
        << "pyramid side " << k;
  }
  ASSERT_EQ(m.volume_surfaces(3), range(15, 18));  // the pointed pyramid: bottom, then the three sides
  EXPECT_TRUE(near(surface_normal(m, 15), -Z));
  for (int k = 0; k < 3; ++k) {
    const Vec3 n = surface_normal(m, 16 + k);
    double a = std::atan2(n.y, n.x);
    if (a < 0) a += 2 * M_PI;
    EXPECT_NEAR(a, M_PI * (2 * k + 1) / 3, 1e-9) << "pointed pyramid side " << k;
  }
  expect_valid(s);
}

TEST(CubitIds, R5_WebcutLumpsAreSplitOffAfterBothResults) {
  Quiet q;
  Session s;
  // a U (a notch taken out of the top of a brick), cut across both legs by z = 0: result 1 (z > 0) is the two
  // leg tips, result 2 (z < 0) the base. Built in the result order: the tips are volumes 1 and 3, the base 4;
  // result 1 keeps body 1, result 2 is the new body 3; then the second tip is split off: body 3 is taken, so it
  // gets the next body id, 4
  run(s, "brick x 3 y 1 z 3\nbrick x 1 y 2 z 2\nmove volume 2 z 0.5\nsubtract volume 2 from volume 1\n"
         "webcut volume 1 with plane zplane\n");
  const auto& m = s.model;
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3, 4}));
  EXPECT_GT(volume_centroid(m, 1).z, 0);
  EXPECT_GT(volume_centroid(m, 3).z, 0);
  EXPECT_LT(volume_centroid(m, 4).z, 0);
  EXPECT_EQ(m.volume_body(1), 1);
  EXPECT_EQ(m.volume_body(4), 3);
  EXPECT_EQ(m.volume_body(3), 4);
  run(s, "brick x 1\n");
  EXPECT_EQ(m.volume_body(5), 5);
  expect_valid(s);
}

// R5 and R10 in the webcuts that are not by a plane: result 1 (body - tool: outside a cylinder, sphere, tool or
// sweep; the side a sheet's normal points to) keeps the body, result 2 (the rest) is a new body, and the other
// lumps of both are split off after both are built, taking their volume's id as body id when it is free.
TEST(CubitIds, R5_LumpsOfCylinderToolAndSheetWebcuts) {
  Quiet q;
  {
    // a bar cut by a cylinder across its middle: result 1 is the two ends (volumes 1 and 2), result 2 the middle
    // (volume 3, new body 2); the second end is split off after it: body 2 is taken, so body 3
    Session s;
    run(s, "brick x 6 y 1 z 1\nwebcut volume 1 with cylinder radius 1 axis z\n");
    const auto& m = s.model;
    ASSERT_EQ(m.ids(EntityType::Volume), range(1, 3));
    EXPECT_LT(volume_centroid(m, 1).x, -1);
    EXPECT_GT(volume_centroid(m, 2).x, 1);
    EXPECT_TRUE(near(volume_centroid(m, 3), {0, 0, 0}, 1e-6));
    EXPECT_EQ(m.volume_body(1), 1);
    EXPECT_EQ(m.volume_body(3), 2) << "result 2 (inside the cylinder) is the new body";
    EXPECT_EQ(m.volume_body(2), 3) << "the second lump of result 1 is split off after result 2";
    expect_valid(s);
  }
  {
    // the same with a tool brick: the ends are volumes 1 and 3 (volume 2 is the tool), the middle 4 (body 3); the
    // second end's volume id 3 is taken as a body id, so it gets body 4
    Session s;
    run(s, "brick x 6 y 1 z 1\nbrick x 1 y 2 z 2\nwebcut volume 1 tool volume 2\n");
    const auto& m = s.model;
    ASSERT_EQ(m.ids(EntityType::Volume), range(1, 4));
    EXPECT_NEAR(m.volume_measure(4), 1, 1e-9);
    EXPECT_NEAR(std::abs(volume_centroid(m, 3).x), 1.75, 1e-9);
    EXPECT_EQ(m.volume_body(1), 1);
    EXPECT_EQ(m.volume_body(2), 2) << "the tool is untouched";
    EXPECT_EQ(m.volume_body(4), 3);
    EXPECT_EQ(m.volume_body(3), 4);
    expect_valid(s);
  }
  {
    // a U cut across both legs by a sheet at z = 0 (normal +z): result 1 is the two tips (volumes 1 and 4; the
    // sheet is volume 3), result 2 the base (volume 5, new body 4); the second tip gets body 5 (4 is taken)
    Session s;
    run(s, "brick x 3 y 1 z 3\nbrick x 1 y 2 z 2\nmove volume 2 z 0.5\nsubtract volume 2 from volume 1\n"
           "create surface rectangle width 6 zplane\n");
    const auto& m = s.model;
    const int sheet = m.ids(EntityType::Surface).back();
    run(s, "webcut volume 1 with sheet surface " + std::to_string(sheet) + "\n");
    ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 3, 4, 5}));
    EXPECT_GT(volume_centroid(m, 1).z, 0);
    EXPECT_GT(volume_centroid(m, 4).z, 0);
    EXPECT_LT(volume_centroid(m, 5).z, 0);
    EXPECT_EQ(m.volume_body(1), 1);
    EXPECT_EQ(m.volume_body(5), 4);
    EXPECT_EQ(m.volume_body(4), 5);
    expect_valid(s);
  }
}

// `webcut ... plane normal to curve <id> {fraction|distance} [from vertex] | position | close_to vertex`: the plane
// through that point of the curve, normal to its tangent; like every plane webcut, the positive side (here the
// curve's direction from its start vertex) keeps the volume id (R10)
TEST(CubitIds, R10_PlaneNormalToCurve) {
  Quiet q;
  Session s;
  // curve 1 of the brick runs along +y at x = z = +1, from vertex 1 (+, -, +) to vertex 2 (+, +, +)
  run(s, "brick x 2\n");
  const auto& m = s.model;
  ASSERT_EQ(m.curve_vertices(1), (std::array<int, 2>{1, 2}));
  run(s, "webcut volume 1 with plane normal to curve 1 fraction 0.25 from vertex 1\n");  // y = -0.5
  ASSERT_EQ(m.ids(EntityType::Volume), range(1, 2));
  EXPECT_NEAR(m.volume_measure(1), 6, 1e-9);
  EXPECT_TRUE(near(volume_centroid(m, 1), {0, 0.25, 0}, 1e-6));
  EXPECT_EQ(surface_at(m, {0, 1, 0}, Y, 1), 5) << "the +y face stays in volume 1";
  EXPECT_EQ(surface_at(m, {0, -1, 0}, -Y, 2), 3) << "the -y face stays in volume 2";
  // from the other end: curve 8 runs along +x (vertex 8 to vertex 5) at y = +1, z = -1; 0.5 from vertex 5 is
  // x = 0.5, and the +x side keeps the id. A position is projected onto the curve (y = 0.5 on curve 1).
  ASSERT_EQ(m.curve_vertices(8), (std::array<int, 2>{8, 5}));
  run(s, "webcut volume 1 with plane normal to curve 8 distance 0.5 from vertex 5\n");
  EXPECT_EQ(m.ids(EntityType::Volume), range(1, 3));
  EXPECT_NEAR(m.volume_measure(1), 0.5 * 1.5 * 2, 1e-9);
  EXPECT_NEAR(m.volume_measure(3), 1.5 * 1.5 * 2, 1e-9);
  EXPECT_GT(volume_centroid(m, 1).x, 0.5);
  Session t;
  run(t, "brick x 2\nwebcut volume 1 with plane normal to curve 1 position 5 0.5 7\n");
  EXPECT_NEAR(t.model.volume_measure(1), 2, 1e-9);
  EXPECT_NEAR(t.model.volume_measure(2), 6, 1e-9);
  expect_valid(s);
  expect_valid(t);
  // failures name the command, the curve and what is wrong
  Session u;
  run(u, "brick x 2\n");
  EXPECT_THROW(run(u, "webcut volume 1 with plane normal to curve 1 fraction 1.5\n"), JournalError);
  EXPECT_THROW(run(u, "webcut volume 1 with plane normal to curve 99 fraction 0.5\n"), JournalError);
  EXPECT_EQ(u.model.ids(EntityType::Volume), range(1, 1));
  try {
    run(u, "webcut volume 1 with plane normal to curve 1 fraction 0.5 from vertex 7\n");
    ADD_FAILURE() << "vertex 7 is not an end of curve 1";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 7 is not an end of curve 1"), std::string::npos) << e.what();
  }
}

// `webcut ... sweep surface <ids> along curve <id>`: the tool is the solid the surface sweeps along the curve; the
// piece outside keeps the id, the piece inside is new (R10), the untouched faces keep theirs
TEST(CubitIds, R10_SweepAlongCurveWebcut) {
  Quiet q;
  Session s;
  // a block resting 0.5 above the brick's top; its bottom face (8) swept down a straight curve through the brick
  run(s, "brick x 2\nbrick x 1\nmove volume 2 z 1.5\ncreate vertex 0 0 1\ncreate vertex 0 0 -3\n");
  const auto& m = s.model;
  const auto vs = m.ids(EntityType::Vertex);
  run(s, "create curve vertex " + std::to_string(vs[vs.size() - 2]) + " " + std::to_string(vs.back()) + "\n");
  const int path = m.ids(EntityType::Curve).back();
  run(s, "webcut volume 1 sweep surface 8 along curve " + std::to_string(path) + "\n");
  ASSERT_EQ(m.ids(EntityType::Volume), (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(m.volume_measure(1), 6, 1e-9);  // the brick with a square hole
  EXPECT_NEAR(m.volume_measure(3), 2, 1e-9);  // the column inside
  EXPECT_EQ(m.volume_surfaces(2), range(7, 12));
  for (int f : {3, 4, 5, 6}) EXPECT_EQ(m.surface_volumes(f), (std::vector<int>{1})) << "surface " << f;
  EXPECT_FALSE(m.exists(EntityType::Surface, 1)) << "the top is split by the column: its id is gone";
  EXPECT_TRUE(m.exists(EntityType::Curve, path)) << "the path stays";
  expect_valid(s);
  EXPECT_THROW(run(s, "webcut volume 1 sweep surface 8 along curve 999\n"), JournalError);
}
