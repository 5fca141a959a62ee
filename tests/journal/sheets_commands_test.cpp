// 2-D models (issue 14 item 2): sheet primitives, transforms of sheets, booleans, webcuts, imprint and merge of sheet
// bodies, surface meshing and 2-D export; and the webcut forms of issue 15 item 3. Entities are found by their
// geometry (bounding-box centre, area), not by hard-coded ids, except where the id rule itself is tested.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "hexloom/geom/construct.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/journal/session.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
using geom::EntityType;
namespace fs = std::filesystem;

namespace {

void run(Session& s, std::initializer_list<const char*> lines) {
  for (const char* l : lines) s.execute_line(l);
}

void expect_error(Session& s, const std::string& line, std::initializer_list<const char*> words) {
  std::string e = error_of(s, line);
  ASSERT_FALSE(e.empty()) << "'" << line << "' should fail";
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  for (const char* w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << line << "' -> " << e;
}

::testing::AssertionResult rel(double got, double want, double tol = 1e-6) {
  if (std::abs(got - want) <= tol * std::abs(want)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got << ", want " << want;
}

Vec3 centre(const Session& s, EntityType t, int id) { return s.model.bbox(t, id).center(); }

/// The entity of a type whose bounding-box centre is at c (0 if none, -1 if several).
int at(const Session& s, EntityType t, const Vec3& c, double tol = 1e-5) {
  int found = 0;
  for (int id : s.model.ids(t))
    if (distance(centre(s, t, id), c) < tol) found = found ? -1 : id;
  return found;
}

/// The centroid as `list volume|surface` prints it (6 significant digits).
Vec3 centroid(const Session& s, EntityType t, int id) {
  const std::string line = s.model.summary(t, id);
  const auto a = line.find("centroid (");
  Vec3 c{1e300, 1e300, 1e300};
  if (a != std::string::npos) std::sscanf(line.c_str() + a + 10, "%lf, %lf, %lf", &c.x, &c.y, &c.z);
  return c;
}

void expect_valid(const Session& s) {
  auto p = check_valid(s.model);
  for (const auto& m : p) ADD_FAILURE() << m;
}

/// Ellipse perimeter by composite Simpson (4000 panels; ~1e-12 for this smooth periodic integrand).
double ellipse_perimeter(double a, double b) {
  const int n = 4000;
  auto f = [&](double t) { return std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t)); };
  double h = 2 * M_PI / n, sum = f(0) + f(2 * M_PI);
  for (int i = 1; i < n; ++i) sum += f(i * h) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

fs::path out_dir() {
  fs::path d = fs::temp_directory_path() / ("hexloom_sheets_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

// ---- sheet primitives ----

TEST(SheetPrimitives, RectangleCircleEllipseInEachPlane) {
  Quiet q;
  Session s;
  run(s, {"create surface rectangle width 2 height 1 zplane"});
  ASSERT_EQ(s.model.count(EntityType::Surface), 1);
  EXPECT_EQ(s.model.count(EntityType::Body), 1);
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);
  EXPECT_EQ(s.model.count(EntityType::Curve), 4);
  EXPECT_EQ(s.model.count(EntityType::Vertex), 4);
  const int r = s.model.ids(EntityType::Surface).front();
  EXPECT_TRUE(geom::is_sheet_volume(s.model, s.model.surface_volumes(r)[0]));
  EXPECT_TRUE(rel(s.model.surface_area(r), 2));
  BBox b = s.model.bbox(EntityType::Surface, r);
  EXPECT_NEAR(b.hi.x - b.lo.x, 2, 1e-9);
  EXPECT_NEAR(b.hi.y - b.lo.y, 1, 1e-9);
  EXPECT_NEAR(b.hi.z - b.lo.z, 0, 1e-9);
  auto ip = s.model.surface_interior_point(r);
  EXPECT_NEAR(s.model.surface_normal(r, ip.u, ip.v).z, 1, 1e-12);

  // a width alone is a square; xplane: width along y, height along z, normal +x
  run(s, {"create surface rectangle width 1", "create surface rectangle width 3 height 4 xplane"});
  double areas = 0;
  for (int f : s.model.ids(EntityType::Surface)) areas += s.model.surface_area(f);
  EXPECT_TRUE(rel(areas, 2 + 1 + 12));
  int xp = 0;
  for (int f : s.model.ids(EntityType::Surface))
    if (rel(s.model.surface_area(f), 12)) xp = f;
  ASSERT_GT(xp, 0);
  b = s.model.bbox(EntityType::Surface, xp);
  EXPECT_NEAR(b.hi.x - b.lo.x, 0, 1e-9);
  EXPECT_NEAR(b.hi.y - b.lo.y, 3, 1e-9);
  EXPECT_NEAR(b.hi.z - b.lo.z, 4, 1e-9);
  ip = s.model.surface_interior_point(xp);
  EXPECT_NEAR(s.model.surface_normal(xp, ip.u, ip.v).x, 1, 1e-12);

  Session c;
  run(c, {"create surface circle radius 1.5 yplane"});
  ASSERT_EQ(c.model.count(EntityType::Surface), 1);
  EXPECT_EQ(c.model.count(EntityType::Curve), 1);
  EXPECT_EQ(c.model.count(EntityType::Vertex), 1);
  const int d = c.model.ids(EntityType::Surface).front();
  EXPECT_TRUE(rel(c.model.surface_area(d), M_PI * 2.25));
  EXPECT_TRUE(rel(c.model.curve_length(c.model.ids(EntityType::Curve).front()), 3 * M_PI));
  ip = c.model.surface_interior_point(d);
  EXPECT_NEAR(c.model.surface_normal(d, ip.u, ip.v).y, 1, 1e-12);
  run(c, {"create surface ellipse major radius 2 minor radius 1"});
  int e = 0;
  for (int f : c.model.ids(EntityType::Surface))
    if (f != d) e = f;
  ASSERT_GT(e, 0);
  EXPECT_TRUE(rel(c.model.surface_area(e), 2 * M_PI));
  auto ec = c.model.surface_curves(e);
  ASSERT_EQ(ec.size(), 1u);
  EXPECT_TRUE(rel(c.model.curve_length(ec[0]), ellipse_perimeter(2, 1), 1e-9));
  // the point at half the length is the far end of the major axis (the curve starts at (2, 0, 0))
  EXPECT_NEAR(distance(c.model.curve_point_at_length(ec[0], c.model.curve_length(ec[0]) / 2), {-2, 0, 0}), 0, 1e-8);
  for (int k = 0; k <= 8; ++k) {  // points of the boundary on x^2/4 + y^2 = 1
    auto tr = c.model.curve_parameter_range(ec[0]);
    const Vec3 p = c.model.curve_point(ec[0], tr[0] + (tr[1] - tr[0]) * k / 8);
    EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y, 1, 1e-12);
    EXPECT_NEAR(p.z, 0, 1e-12);
  }
  b = c.model.bbox(EntityType::Surface, e);
  EXPECT_NEAR(b.hi.x - b.lo.x, 4, 1e-6);
  EXPECT_NEAR(b.hi.y - b.lo.y, 2, 1e-6);
  expect_valid(s);
  expect_valid(c);
}

TEST(SheetPrimitives, BadFormsAreOneLineErrors) {
  Quiet q;
  Session s;
  expect_error(s, "create surface rectangle height 2", {"create surface rectangle", "width"});
  expect_error(s, "create surface rectangle width -1", {"create surface rectangle", "width -1 must be positive"});
  expect_error(s, "create surface rectangle width 1 wplane", {"create surface rectangle", "wplane"});
  expect_error(s, "create surface circle zplane", {"create surface circle", "radius"});
  expect_error(s, "create surface circle radius 0", {"create surface circle", "radius 0 must be positive"});
  expect_error(s, "create surface ellipse major radius 1 minor radius 2", {"create surface ellipse", "minor radius 2",
                                                                          "larger than the major radius 1"});
  expect_error(s, "create surface ellipse major radius 1", {"create surface ellipse", "minor radius"});
  EXPECT_EQ(s.model.count(EntityType::Surface), 0);
  EXPECT_EQ(s.model.count(EntityType::Body), 0);
}

// ---- transforms of sheets ----

TEST(SheetTransforms, SurfaceAndBodyMoveCopyRotateReflectScale) {
  Quiet q;
  Session s;
  run(s, {"create surface rectangle width 2 height 1 zplane"});
  const int f = s.model.ids(EntityType::Surface).front();
  const int body = s.model.volume_body(s.model.surface_volumes(f)[0]);
  run(s, {"surface 1 move 0 -0.5"});  // positional dx dy (moose long-bottom-block.jou)
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {0, -0.5, 0}), 0, 1e-9);
  run(s, {"Surface 1 copy move y -1"});
  ASSERT_EQ(s.model.count(EntityType::Surface), 2);
  ASSERT_EQ(s.model.count(EntityType::Body), 2);
  const int copy = at(s, EntityType::Surface, {0, -1.5, 0});
  ASSERT_GT(copy, 0);
  EXPECT_NE(copy, f);
  EXPECT_TRUE(rel(s.model.surface_area(copy), 2));
  EXPECT_EQ(s.model.surface_curves(copy).size(), 4u);
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {0, -0.5, 0}), 0, 1e-9);  // the original stays

  // rotate the copy a quarter turn about z through its centre: 1 wide, 2 high
  const std::string rot = "surface " + std::to_string(copy) + " rotate 90 about z center 0 -1.5 0";
  s.execute_line(rot);
  BBox b = s.model.bbox(EntityType::Surface, copy);
  EXPECT_NEAR(b.hi.x - b.lo.x, 1, 1e-9);
  EXPECT_NEAR(b.hi.y - b.lo.y, 2, 1e-9);
  EXPECT_NEAR(distance(b.center(), {0, -1.5, 0}), 0, 1e-9);

  // the body form, and the reflect and scale of a sheet
  s.execute_line("body " + std::to_string(body) + " move x 3");
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {3, -0.5, 0}), 0, 1e-9);
  s.execute_line("body " + std::to_string(body) + " reflect x");
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {-3, -0.5, 0}), 0, 1e-9);
  auto ip = s.model.surface_interior_point(f);
  EXPECT_NEAR(std::abs(s.model.surface_normal(f, ip.u, ip.v).z), 1, 1e-12);
  s.execute_line("surface " + std::to_string(f) + " scale 2");
  EXPECT_TRUE(rel(s.model.surface_area(f), 8));
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {-6, -1, 0}), 0, 1e-9);
  s.execute_line("scale surface " + std::to_string(f) + " x 0.5 y 1 z 1");  // non-uniform
  EXPECT_TRUE(rel(s.model.surface_area(f), 4));
  s.execute_line("move surface " + std::to_string(f) + " location 0 0 5");
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {0, 0, 5}), 0, 1e-9);
  EXPECT_EQ(s.model.count(EntityType::Surface), 2);
  expect_valid(s);

  // a circle: copy rotate about x turns it into the y = 0 plane
  Session c;
  run(c, {"create surface circle radius 1", "surface 1 copy rotate 90 about x"});
  ASSERT_EQ(c.model.count(EntityType::Surface), 2);
  for (int g : c.model.ids(EntityType::Surface)) EXPECT_TRUE(rel(c.model.surface_area(g), M_PI));
  int tilted = 0;
  for (int g : c.model.ids(EntityType::Surface)) {
    BBox gb = c.model.bbox(EntityType::Surface, g);
    if (gb.hi.y - gb.lo.y < 1e-6) tilted = g;
  }
  EXPECT_GT(tilted, 0);
  expect_valid(c);
}

TEST(SheetTransforms, SurfacesOfSolidsAndMeshedSheetsAreRefused) {
  Quiet q;
  Session s;
  run(s, {"brick x 1"});
  expect_error(s, "surface 1 move x 1", {"move", "surface 1 belongs to the solid volume 1"});
  expect_error(s, "curve 1 move x 1", {"only volumes and bodies"});
  run(s, {"create surface rectangle width 1"});
  const int f = at(s, EntityType::Surface, {0, 0, 0});
  ASSERT_GT(f, 0);
  s.execute_line("surface " + std::to_string(f) + " interval 2");
  s.execute_line("mesh surface " + std::to_string(f));
  expect_error(s, "surface " + std::to_string(f) + " move x 1", {"move", "is meshed"});
  EXPECT_NEAR(distance(centre(s, EntityType::Surface, f), {0, 0, 0}), 0, 1e-9);
  expect_valid(s);
}

// ---- booleans of sheet bodies ----

namespace {
double quad_area(const Session& s, int f) {
  double a = 0;
  for (const Quad& q : s.mesh.surface_quads.at(f)) {
    Vec3 p[4];
    for (int i = 0; i < 4; ++i) p[i] = s.mesh.position(q[i]);
    a += 0.5 * norm(cross(p[2] - p[0], p[3] - p[1]));
  }
  return a;
}
}  // namespace

TEST(SheetBooleans, SubtractIntersectUniteOfSheets) {
  Quiet q;
  Session s;
  // a plate with a hole: 2 x 2 minus a disk of radius 0.5
  run(s, {"create surface rectangle width 2 height 2 zplane", "create surface circle radius 0.5 zplane",
          "subtract body 2 from body 1"});
  ASSERT_EQ(s.model.count(EntityType::Surface), 1);
  EXPECT_EQ(s.model.count(EntityType::Body), 1);
  const int plate = s.model.ids(EntityType::Surface).front();
  EXPECT_TRUE(rel(s.model.surface_area(plate), 4 - M_PI / 4));
  EXPECT_EQ(s.model.surface_loops(plate).size(), 2u);
  EXPECT_TRUE(geom::is_sheet_volume(s.model, s.model.surface_volumes(plate)[0]));
  expect_valid(s);

  // subtract ... keep_tool imprint: the hole and the inclusion, both sheets, sharing the circle after merge
  Session k;
  run(k, {"create surface rectangle width 2 height 2", "create surface circle radius 0.5",
          "subtract body 2 from body 1 keep_tool imprint", "merge all"});
  ASSERT_EQ(k.model.count(EntityType::Surface), 2);
  double total = 0;
  for (int f : k.model.ids(EntityType::Surface)) total += k.model.surface_area(f);
  EXPECT_TRUE(rel(total, 4));
  int shared = 0;
  for (int c : k.model.ids(EntityType::Curve))
    if (k.model.curve_surfaces(c).size() == 2) ++shared;
  EXPECT_EQ(shared, 1);  // the circle, merged
  expect_valid(k);

  // a strip cut out of the middle leaves two sheet bodies
  Session t;
  run(t, {"create surface rectangle width 3 height 1", "create surface rectangle width 1 height 2",
          "subtract body 2 from body 1"});
  EXPECT_EQ(t.model.count(EntityType::Body), 2);
  ASSERT_EQ(t.model.count(EntityType::Surface), 2);
  for (int f : t.model.ids(EntityType::Surface)) EXPECT_TRUE(rel(t.model.surface_area(f), 1));
  EXPECT_GT(at(t, EntityType::Surface, {-1, 0, 0}), 0);
  EXPECT_GT(at(t, EntityType::Surface, {1, 0, 0}), 0);
  expect_valid(t);

  // intersect body 1 3: the common part of two overlapping squares (body 2 is left alone)
  Session i;
  run(i, {"create surface rectangle width 2", "create surface circle radius 5 zplane", "create surface rectangle width 2",
          "body 3 move 1 1", "intersect body 1 3"});
  EXPECT_EQ(i.model.count(EntityType::Body), 2);
  const int common = at(i, EntityType::Surface, {0.5, 0.5, 0});
  ASSERT_GT(common, 0);
  EXPECT_TRUE(rel(i.model.surface_area(common), 1));
  expect_valid(i);

  // unite of two overlapping squares: an L-like union of area 4 + 4 - 1
  Session u;
  run(u, {"create surface rectangle width 2", "create surface rectangle width 2", "body 2 move 1 1", "unite body 1 2"});
  ASSERT_EQ(u.model.count(EntityType::Surface), 1);
  EXPECT_TRUE(rel(u.model.surface_area(u.model.ids(EntityType::Surface).front()), 7));
  expect_valid(u);
}

TEST(SheetBooleans, MixingSheetsAndSolidsIsRefused) {
  Quiet q;
  Session s;
  run(s, {"brick x 1", "create surface rectangle width 2"});
  expect_error(s, "subtract body 2 from body 1", {"subtract", "sheet body", "solid volume 1", "webcut"});
  expect_error(s, "unite body 1 2", {"unite", "volume 1 is a solid", "volume 2 is a sheet body"});
  EXPECT_EQ(s.model.count(EntityType::Body), 2);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 1));
  expect_valid(s);
}

// ---- webcut, imprint and merge of sheets ----

TEST(SheetCuts, WebcutImprintMergeOfSheets) {
  Quiet q;
  Session s;
  run(s, {"create surface rectangle width 2 height 1"});
  const int body = s.model.ids(EntityType::Body).front();
  s.execute_line("webcut body " + std::to_string(body) + " with plane xplane offset 0.5");
  ASSERT_EQ(s.model.count(EntityType::Body), 2);
  ASSERT_EQ(s.model.count(EntityType::Surface), 2);
  const int right = at(s, EntityType::Surface, {0.75, 0, 0}), left = at(s, EntityType::Surface, {-0.25, 0, 0});
  ASSERT_GT(right, 0);
  ASSERT_GT(left, 0);
  EXPECT_TRUE(rel(s.model.surface_area(right), 0.5));
  EXPECT_TRUE(rel(s.model.surface_area(left), 1.5));
  // the piece on the positive side keeps the body
  EXPECT_EQ(s.model.volume_body(s.model.surface_volumes(right)[0]), body);
  // the two pieces touch along x = 0.5: merge gives them one curve
  run(s, {"merge all"});
  int shared = 0;
  for (int c : s.model.ids(EntityType::Curve))
    if (s.model.curve_surfaces(c).size() == 2) ++shared;
  EXPECT_EQ(shared, 1);
  EXPECT_EQ(s.model.count(EntityType::Curve), 7);
  expect_valid(s);

  // imprint: a 1 x 1 square next to a 1 x 2 one splits the longer edge in three; merge shares the middle piece
  Session m;
  run(m, {"create surface rectangle width 1", "create surface rectangle width 1 height 2", "body 2 move x 1",
          "imprint all", "merge all"});
  EXPECT_EQ(m.model.count(EntityType::Curve), 4 + 6 - 1);
  int both = 0;
  for (int c : m.model.ids(EntityType::Curve))
    if (m.model.curve_surfaces(c).size() == 2) {
      ++both;
      EXPECT_TRUE(rel(m.model.curve_length(c), 1));
      EXPECT_NEAR(distance(centre(m, EntityType::Curve, c), {0.5, 0, 0}), 0, 1e-9);
    }
  EXPECT_EQ(both, 1);
  double a = 0;
  for (int f : m.model.ids(EntityType::Surface)) a += m.model.surface_area(f);
  EXPECT_TRUE(rel(a, 3));
  expect_valid(m);

  // webcut with imprint merge in one go, by the short form
  Session w;
  run(w, {"create surface rectangle width 2 height 2", "webcut body all xplane imprint merge"});
  EXPECT_EQ(w.model.count(EntityType::Surface), 2);
  EXPECT_EQ(w.model.count(EntityType::Curve), 7);
  expect_valid(w);
}

// ---- meshing a 2-D model and the 2-D export ----

TEST(SheetMeshing, MapSubmapPaveCircleAndDimension2Export) {
  Quiet q;
  Session s;
  // map: a 2 x 1 rectangle, size 0.25 -> 8 x 4 quads
  run(s, {"create surface rectangle width 2 height 1"});
  const int r = s.model.ids(EntityType::Surface).front();
  const std::string R = std::to_string(r);
  s.execute_line("surface " + R + " size 0.25");
  s.execute_line("surface " + R + " scheme map");
  s.execute_line("mesh surface " + R);
  ASSERT_EQ(s.mesh.surface_quads.at(r).size(), 32u);
  EXPECT_TRUE(rel(quad_area(s, r), 2, 1e-9));

  // submap: an L from a 2 x 2 square minus its 1 x 1 quadrant, size 0.5 -> 12 quads
  run(s, {"create surface rectangle width 2 height 2", "create surface rectangle width 1 height 1"});
  int big = 0, small = 0;
  for (int f : s.model.ids(EntityType::Surface)) {
    if (rel(s.model.surface_area(f), 4)) big = f;
    if (rel(s.model.surface_area(f), 1)) small = f;
  }
  ASSERT_GT(big, 0);
  ASSERT_GT(small, 0);
  const int bb = s.model.volume_body(s.model.surface_volumes(big)[0]),
            sb = s.model.volume_body(s.model.surface_volumes(small)[0]);
  s.execute_line("body " + std::to_string(bb) + " move x 5");
  s.execute_line("body " + std::to_string(sb) + " move x 5.5 y 0.5");
  s.execute_line("subtract body " + std::to_string(sb) + " from body " + std::to_string(bb));
  const int L = at(s, EntityType::Surface, {5, 0, 0});
  ASSERT_GT(L, 0);
  EXPECT_TRUE(rel(s.model.surface_area(L), 3));
  EXPECT_EQ(s.model.surface_curves(L).size(), 6u);
  s.execute_line("surface " + std::to_string(L) + " size 0.5");
  s.execute_line("surface " + std::to_string(L) + " scheme submap");
  s.execute_line("mesh surface " + std::to_string(L));
  EXPECT_EQ(s.mesh.surface_quads.at(L).size(), 12u);
  EXPECT_TRUE(rel(quad_area(s, L), 3, 1e-9));

  // circle: an O-grid of a disk; pave: an ellipse
  run(s, {"create surface circle radius 1"});
  int disk = 0;
  for (int f : s.model.ids(EntityType::Surface))
    if (rel(s.model.surface_area(f), M_PI)) disk = f;
  ASSERT_GT(disk, 0);
  s.execute_line("body " + std::to_string(s.model.volume_body(s.model.surface_volumes(disk)[0])) + " move y 5");
  s.execute_line("surface " + std::to_string(disk) + " interval 16");
  s.execute_line("surface " + std::to_string(disk) + " scheme circle");
  s.execute_line("mesh surface " + std::to_string(disk));
  const double da = quad_area(s, disk);
  EXPECT_GT(da, 0.97 * M_PI);  // the inscribed polygon of 16 sides has 0.974 pi
  EXPECT_LT(da, M_PI);
  run(s, {"create surface ellipse major radius 2 minor radius 1"});
  int ell = 0;
  for (int f : s.model.ids(EntityType::Surface))
    if (rel(s.model.surface_area(f), 2 * M_PI)) ell = f;
  ASSERT_GT(ell, 0);
  s.execute_line("body " + std::to_string(s.model.volume_body(s.model.surface_volumes(ell)[0])) + " move y -5");
  s.execute_line("surface " + std::to_string(ell) + " size 0.3");
  s.execute_line("surface " + std::to_string(ell) + " scheme pave");
  s.execute_line("mesh surface " + std::to_string(ell));
  ASSERT_GT(s.mesh.surface_quads.at(ell).size(), 20u);
  EXPECT_GT(quad_area(s, ell), 0.95 * 2 * M_PI);
  EXPECT_LT(quad_area(s, ell), 2 * M_PI);

  // the 2-D file: one QUAD4 block per meshed surface, two coordinates, every element counter-clockwise
  const fs::path f = out_dir() / "sheets2d.e";
  s.execute_line("export mesh '" + f.string() + "' dimension 2 overwrite");
  io::ExodusModel m = io::read_exodus(f.string());
  EXPECT_EQ(m.dimension, 2);
  ASSERT_EQ(m.blocks.size(), 4u);
  std::size_t elems = 0;
  double area = 0;
  for (const auto& b : m.blocks) {
    EXPECT_EQ(b.elem_type, "QUAD4");
    elems += b.num_elems();
    for (std::size_t k = 0; k < b.num_elems(); ++k) {
      double ak = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec3 p = m.coords[b.conn[k * 4 + i] - 1], n = m.coords[b.conn[k * 4 + (i + 1) % 4] - 1];
        ak += (p.x * n.y - n.x * p.y) / 2;
      }
      EXPECT_GT(ak, 0) << "block " << b.id << " element " << k + 1;
      area += ak;
    }
  }
  std::size_t quads = 0;
  double want = 0;
  for (auto& [id, qs] : s.mesh.surface_quads) {
    quads += qs.size();
    want += quad_area(s, id);
  }
  EXPECT_EQ(elems, quads);
  EXPECT_TRUE(rel(area, want, 1e-9));
  expect_valid(s);
}

// ---- webcut forms (issue 15 item 3) ----

TEST(WebcutForms, ShortFormPlaneSurfaceAndPlaneVertex) {
  Quiet q;
  Session s;
  run(s, {"brick x 2 y 2 z 2", "webcut body all xplane"});
  ASSERT_EQ(s.model.count(EntityType::Volume), 2);
  for (int v : s.model.ids(EntityType::Volume)) EXPECT_TRUE(rel(s.model.volume_measure(v), 4));
  EXPECT_EQ(at(s, EntityType::Volume, {0.5, 0, 0}), 1);  // the x > 0 side keeps volume 1 (cubit-ids.md R10)
  run(s, {"webcut body all yplane offset 0.5"});
  ASSERT_EQ(s.model.count(EntityType::Volume), 4);
  EXPECT_TRUE(rel(s.model.volume_measure(at(s, EntityType::Volume, {0.5, 0.75, 0})), 1));
  EXPECT_TRUE(rel(s.model.volume_measure(at(s, EntityType::Volume, {-0.5, -0.25, 0})), 3));
  expect_valid(s);

  // with plane surface <id>: the plane of the +z face of a second brick, z = 0.25
  Session p;
  run(p, {"brick x 2 y 2 z 2", "brick x 1 y 1 z 0.5", "volume 2 move x 5"});
  int top = 0;
  for (int f : p.model.volume_surfaces(2))
    if (std::abs(centre(p, EntityType::Surface, f).z - 0.25) < 1e-9) top = f;
  ASSERT_GT(top, 0);
  p.execute_line("webcut volume 1 with plane surface " + std::to_string(top));
  ASSERT_EQ(p.model.count(EntityType::Volume), 3);
  EXPECT_TRUE(rel(p.model.volume_measure(1), 4 * 0.75));  // the +z side (the surface's normal) keeps the id
  EXPECT_TRUE(rel(p.model.volume_measure(at(p, EntityType::Volume, {0, 0, -0.375})), 4 * 1.25));
  expect_valid(p);

  // with plane vertex a b c: three free vertices on the plane x + y = 1 ... normal (b-a)x(c-a)
  Session v;
  run(v, {"brick x 2 y 2 z 2", "create vertex 1 0 0", "create vertex 0 1 0", "create vertex 1 0 1"});
  std::vector<int> fv;
  for (int id : v.model.ids(EntityType::Vertex))
    if (geom::is_free(v.model, EntityType::Vertex, id)) fv.push_back(id);
  ASSERT_EQ(fv.size(), 3u);
  v.execute_line("webcut volume 1 with plane vertex " + std::to_string(fv[0]) + " vertex " + std::to_string(fv[1]) +
                 " vertex " + std::to_string(fv[2]));
  ASSERT_EQ(v.model.count(EntityType::Volume), 2);
  // the corner x + y > 1 is a prism of triangle area 1/2 and height 2
  double small = 1e9, large = 0;
  for (int id : v.model.ids(EntityType::Volume)) {
    small = std::min(small, v.model.volume_measure(id));
    large = std::max(large, v.model.volume_measure(id));
  }
  EXPECT_TRUE(rel(small, 1));
  EXPECT_TRUE(rel(large, 7));
  expect_valid(v);
}

TEST(WebcutForms, CylinderSphereAndTool) {
  Quiet q;
  Session s;
  run(s, {"brick x 2 y 2 z 2", "webcut volume 1 with cylinder radius 0.5 axis z"});
  ASSERT_EQ(s.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 8 - M_PI * 0.25 * 2));  // the outside keeps the id
  EXPECT_TRUE(rel(s.model.volume_measure(2), M_PI * 0.25 * 2));
  expect_valid(s);

  Session c;  // an axis off the centre, along x
  run(c, {"brick x 4 y 2 z 2", "webcut body 1 cylinder radius 0.25 axis x center 0 0.5 0.5"});
  ASSERT_EQ(c.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(c.model.volume_measure(at(c, EntityType::Volume, {0, 0.5, 0.5})), M_PI * 0.0625 * 4));
  expect_valid(c);

  Session b;
  run(b, {"brick x 2 y 2 z 2", "webcut volume 1 with sphere radius 0.5 center 0.2 0 0"});
  ASSERT_EQ(b.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(b.model.volume_measure(1), 8 - 4.0 / 3 * M_PI * 0.125));
  EXPECT_TRUE(rel(b.model.volume_measure(2), 4.0 / 3 * M_PI * 0.125));
  EXPECT_NEAR(distance(centre(b, EntityType::Volume, 2), {0.2, 0, 0}), 0, 1e-6);
  expect_valid(b);

  Session t;  // a tool body: a cylinder through the brick; the tool stays
  run(t, {"brick x 2 y 2 z 2", "cylinder height 4 radius 0.5", "webcut volume all with tool body 2"});
  ASSERT_EQ(t.model.count(EntityType::Volume), 3);
  EXPECT_TRUE(rel(t.model.volume_measure(1), 8 - M_PI * 0.25 * 2));
  EXPECT_TRUE(rel(t.model.volume_measure(2), M_PI * 0.25 * 4));  // the tool, untouched
  EXPECT_TRUE(rel(t.model.volume_measure(3), M_PI * 0.25 * 2));
  expect_valid(t);
}

// `webcut ... sweep surface <ids> vector <x> <y> <z> [distance <d>] [through_all]`: the bottom face of a small block
// above a slab, swept down, cuts a column out of the slab (through it, or over the distance); the swept face's block
// is untouched.
TEST(WebcutForms, SweepSurfaceThroughAllAndByDistance) {
  Quiet q;
  for (const char* tail : {" through_all", "", " distance 1.5"}) {
    Session s;
    run(s, {"brick x 4 y 4 z 2", "brick x 1", "volume 2 move z 2.5"});
    const int bottom = at(s, EntityType::Surface, {0, 0, 2});
    s.execute_line("webcut volume 1 sweep surface " + std::to_string(bottom) + " vector 0 0 -1" + tail);
    ASSERT_EQ(s.model.count(EntityType::Volume), 3) << tail;
    const double column = std::string(tail) == " distance 1.5" ? 0.5 : 2.0;  // from z = 2 down to 0.5, or through
    EXPECT_TRUE(rel(s.model.volume_measure(1), 32 - column)) << tail << ": the outside keeps the id";
    EXPECT_TRUE(rel(s.model.volume_measure(3), column)) << tail;
    EXPECT_TRUE(rel(s.model.volume_measure(2), 1)) << "the swept face's block is not cut";
    const BBox b = s.model.bbox(EntityType::Volume, 3);
    EXPECT_NEAR(b.lo.x, -0.5, 1e-6);
    EXPECT_NEAR(b.hi.y, 0.5, 1e-6);
    EXPECT_NEAR(b.hi.z, 1, 1e-6);
    expect_valid(s);
  }
}

// `webcut ... with general plane location ...` (issue 14): three locations (the normal (b-a)x(c-a), as `plane vertex`),
// a location and a direction (the normal), and the plane forms after `general plane`. The positive side keeps the id
// (R10), result 2 is volume 2 in body 2.
TEST(WebcutForms, GeneralPlaneByThreeLocationsAndByPointAndNormal) {
  Quiet q;
  Session s;  // the corner x + y + z > 1 of a 2-cube: a tetrahedron with legs 2, volume 4/3
  run(s, {"brick x 2", "webcut volume 1 with general plane location 1 0 0 location 0 1 0 location 0 0 1"});
  ASSERT_EQ(s.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 4.0 / 3));
  EXPECT_TRUE(rel(s.model.volume_measure(2), 8 - 4.0 / 3));
  EXPECT_NEAR(distance(centroid(s, EntityType::Volume, 1), {0.5, 0.5, 0.5}), 0, 1e-5);  // the tetrahedron's centroid
  EXPECT_EQ(s.model.volume_body(2), 2);
  expect_valid(s);

  Session v;  // the same plane through three vertices given as locations, reversed order: normal -(1,1,1)
  run(v, {"brick x 2", "create vertex 1 0 0", "create vertex 0 1 0", "create vertex 0 0 1"});
  std::vector<int> fv;
  for (int id : v.model.ids(EntityType::Vertex))
    if (geom::is_free(v.model, EntityType::Vertex, id)) fv.push_back(id);
  ASSERT_EQ(fv.size(), 3u);
  v.execute_line("webcut volume 1 general plane location vertex " + std::to_string(fv[0]) + " location vertex " +
                 std::to_string(fv[2]) + " location vertex " + std::to_string(fv[1]));
  ASSERT_EQ(v.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(v.model.volume_measure(1), 8 - 4.0 / 3));  // now the far side is positive
  expect_valid(v);

  // a point and a normal: x = 0.5 with normal -x keeps x < 0.5 (volume 6) as volume 1
  for (const char* form : {"general plane location 0.5 0 0 direction -x", "plane location position 0.5 0 0 normal -1 0 0",
                           "general plane direction -x location 0.5 0 0", "general plane normal -1 0 0 point 0.5 0 0",
                           "general plane xplane offset 0.5 rotate 180 about z center 0.5 0 0"}) {
    Session p;
    run(p, {"brick x 2"});
    p.execute_line(std::string("webcut volume 1 with ") + form);
    ASSERT_EQ(p.model.count(EntityType::Volume), 2) << form;
    EXPECT_TRUE(rel(p.model.volume_measure(1), 6)) << form;
    EXPECT_NEAR(p.model.bbox(EntityType::Volume, 1).hi.x, 0.5, 1e-9) << form;
    EXPECT_TRUE(rel(p.model.volume_measure(2), 2)) << form;
    expect_valid(p);
  }

  Session n;  // the normal of a planar surface: the +z face (surface 1) through z = 0.5 keeps the top as volume 1
  run(n, {"brick x 2", "webcut volume 1 with general plane location 0 0 0.5 direction normal of surface 1"});
  ASSERT_EQ(n.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(n.model.volume_measure(1), 2));
  EXPECT_NEAR(n.model.bbox(EntityType::Volume, 1).lo.z, 0.5, 1e-9);
  expect_valid(n);
}

// `webcut ... with brick|cone|torus` (issue 14): the tools are CUBIT's primitives moved to the centre; the outside
// keeps the volume (and the untouched surfaces), the inside is a new volume in a new body (R10), and the new surfaces
// come in the face build order (the cut faces first: docs/ids.md).
TEST(WebcutForms, BrickConeAndTorusTools) {
  Quiet q;
  Session b;  // a 4-cube centred on the corner (5, 5, 5) of a 10-cube cuts off the corner 2-cube
  run(b, {"brick x 10", "webcut volume 1 with brick center 5 5 5 width 4"});
  ASSERT_EQ(b.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(b.model.volume_measure(1), 1000 - 8));
  EXPECT_TRUE(rel(b.model.volume_measure(2), 8));
  EXPECT_NEAR(distance(centroid(b, EntityType::Volume, 2), {4, 4, 4}), 0, 1e-5);
  EXPECT_EQ(b.model.volume_body(2), 2);
  // the -z, -y, -x faces (2, 3, 4) are untouched; the +z, +y, +x faces are trimmed: new ids. Volume 1: the three cut
  // faces (x, y, z) then the trimmed faces (x, y, z): 7-12; volume 2: its cut faces 13-15, then its faces on the
  // +x, +y, +z sides 16-18.
  EXPECT_EQ(b.model.volume_surfaces(1), (std::vector<int>{2, 3, 4, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(b.model.volume_surfaces(2), (std::vector<int>{13, 14, 15, 16, 17, 18}));
  const Vec3 want[] = {{3, 4, 4}, {4, 3, 4}, {4, 4, 3}, {5, -1.0 / 6, -1.0 / 6}, {-1.0 / 6, 5, -1.0 / 6},
                       {-1.0 / 6, -1.0 / 6, 5}, {3, 4, 4}, {4, 3, 4}, {4, 4, 3}, {5, 4, 4}, {4, 5, 4}, {4, 4, 5}};
  for (int f = 7; f <= 18; ++f)
    EXPECT_NEAR(distance(centroid(b, EntityType::Surface, f), want[f - 7]), 0, 1e-5) << "surface " << f;
  expect_valid(b);

  Session c;  // a cone (CUBIT's frustum with top 0) of height 4, radius 2, centred at the origin: pi r^2 h / 3
  run(c, {"brick x 10", "webcut volume 1 with cone height 4 radius 2"});
  ASSERT_EQ(c.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(c.model.volume_measure(2), M_PI * 4 * 4 / 3));
  EXPECT_NEAR(distance(centroid(c, EntityType::Volume, 2), {0, 0, -1}), 0, 1e-5);  // a cone's centroid: h/4 above its base
  EXPECT_EQ(c.model.volume_surfaces(1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));  // the brick's faces untouched
  expect_valid(c);

  Session f;  // a frustum sticking out of the top: z from 3 to 7, radius 2 -> 1; inside the brick z <= 5
  run(f, {"brick x 10", "webcut volume 1 with cone center 0 0 5 axis z height 4 radius 2 top radius 1"});
  ASSERT_EQ(f.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(f.model.volume_measure(2), M_PI * 2 / 3 * (4 + 2 * 1.5 + 1.5 * 1.5)));
  expect_valid(f);

  Session t;  // a torus about x through (0, 0, 1): 2 pi^2 R r^2, one ring inside, the brick with a toroidal hole
  run(t, {"brick x 10", "webcut volume 1 with torus center 0 0 1 axis x major radius 3 minor radius 1"});
  ASSERT_EQ(t.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(t.model.volume_measure(2), 2 * M_PI * M_PI * 3));
  EXPECT_TRUE(rel(t.model.volume_measure(1), 1000 - 2 * M_PI * M_PI * 3));
  EXPECT_NEAR(distance(centroid(t, EntityType::Volume, 2), {0, 0, 1}), 0, 1e-5);
  EXPECT_EQ(t.model.volume_surfaces(1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(t.model.volume_surfaces(2), (std::vector<int>{8}));
  expect_valid(t);

  Session two;  // two bricks cut by one tool: rebuilt as [v1.r1, v1.r2, v2.r1, v2.r2] (R10): insides 3 and 4
  run(two, {"brick x 2", "brick x 2", "volume 2 move x 2", "webcut volume all with brick center 1 0 0 width 1"});
  ASSERT_EQ(two.model.count(EntityType::Volume), 4);
  EXPECT_NEAR(distance(centroid(two, EntityType::Volume, 3), {0.75, 0, 0}), 0, 1e-5);
  EXPECT_NEAR(distance(centroid(two, EntityType::Volume, 4), {1.25, 0, 0}), 0, 1e-5);
  EXPECT_EQ(two.model.volume_body(3), 3);
  EXPECT_EQ(two.model.volume_body(4), 4);
  for (int v : {3, 4}) EXPECT_TRUE(rel(two.model.volume_measure(v), 0.5));
  for (int v : {1, 2}) EXPECT_TRUE(rel(two.model.volume_measure(v), 7.5));
  expect_valid(two);
}

// `webcut ... sweep surface ... stop surface <id> | up_to_next` (issue 14). A 2 x 2 sheet on the top of a 10-cube
// with a 4-cube cavity in its middle, swept down: through_all cuts two columns (above and below the cavity, 2 x 2 x 3
// each), up_to_next only the one above it (the sweep ends at the cavity's top, z = 2), stop surface at a sheet at
// z = 0 a 2 x 2 x 5 column.
TEST(WebcutForms, SweepStopSurfaceAndUpToNext) {
  Quiet q;
  auto hollow = [](Session& s) {
    run(s, {"brick x 10", "brick x 4", "subtract volume 2 from volume 1", "create surface rectangle width 2"});
    const int sheet = s.model.last_id(EntityType::Surface);
    s.execute_line("surface " + std::to_string(sheet) + " move z 5");
    return sheet;
  };
  {
    Session s;
    const int sheet = hollow(s);
    s.execute_line("webcut volume 1 sweep surface " + std::to_string(sheet) + " vector 0 0 -1 through_all");
    EXPECT_EQ(s.model.count(EntityType::Volume), 4);  // the cut brick, two columns, the sheet
    EXPECT_TRUE(rel(s.model.volume_measure(1), 1000 - 64 - 24));
    expect_valid(s);
  }
  {
    Session s;
    const int sheet = hollow(s);
    s.execute_line("webcut volume 1 sweep surface " + std::to_string(sheet) + " vector 0 0 -1 up_to_next");
    ASSERT_EQ(s.model.count(EntityType::Volume), 3);
    EXPECT_TRUE(rel(s.model.volume_measure(1), 1000 - 64 - 12));
    const int column = s.model.ids(EntityType::Volume).back();
    EXPECT_EQ(column, 4);
    EXPECT_TRUE(rel(s.model.volume_measure(column), 12));
    const BBox b = s.model.bbox(EntityType::Volume, column);
    EXPECT_NEAR(b.lo.z, 2, 1e-6);
    EXPECT_NEAR(b.hi.z, 5, 1e-6);
    expect_valid(s);
  }
  {
    Session s;  // a sheet above the brick, up_to_next: the sweep ends where it meets the brick's top, nothing is cut
    run(s, {"brick x 10", "create surface rectangle width 2"});
    s.execute_line("surface " + std::to_string(s.model.last_id(EntityType::Surface)) + " move z 8");
    s.execute_line("webcut volume 1 sweep surface " + std::to_string(s.model.last_id(EntityType::Surface)) +
                   " vector 0 0 -1 up_to_next");
    EXPECT_EQ(s.model.count(EntityType::Volume), 2);
    EXPECT_TRUE(rel(s.model.volume_measure(1), 1000));
    expect_valid(s);
  }
  for (const char* path : {"vector 0 0 -1", "along curve PATH"}) {
    Session s;  // stop surface: a large sheet at z = 0 (it stays), the column from z = 5 down to 0
    run(s, {"brick x 10", "create surface rectangle width 2"});
    const int sheet = s.model.last_id(EntityType::Surface);
    run(s, {"create surface rectangle width 20", "create vertex 0 0 5", "create vertex 0 0 -5"});
    const int stop = s.model.last_id(EntityType::Surface);
    const int v0 = s.model.last_id(EntityType::Vertex);
    s.execute_line("create curve vertex " + std::to_string(v0 - 1) + " vertex " + std::to_string(v0));
    s.execute_line("surface " + std::to_string(sheet) + " move z 5");
    std::string p = path;
    if (p.find("PATH") != std::string::npos) p.replace(p.find("PATH"), 4, std::to_string(s.model.last_id(EntityType::Curve)));
    s.execute_line("webcut volume 1 sweep surface " + std::to_string(sheet) + " " + p + " stop surface " +
                   std::to_string(stop));
    ASSERT_EQ(s.model.count(EntityType::Volume), 4) << path;
    EXPECT_TRUE(rel(s.model.volume_measure(1), 1000 - 20)) << path;
    EXPECT_TRUE(rel(s.model.volume_measure(4), 20)) << path;
    EXPECT_NEAR(distance(centroid(s, EntityType::Volume, 4), {0, 0, 2.5}), 0, 1e-5) << path;
    EXPECT_EQ(s.model.volume_body(4), 4) << path;
    expect_valid(s);
  }
}

// The new forms' errors: one line each, naming the journal file and line, the command, the entity or size and what
// is wrong; nothing is changed.
TEST(WebcutForms, NewFormsFailWithTheJournalLine) {
  Quiet q;
  Session s;
  run(s, {"brick x 10", "create surface rectangle width 2", "surface 7 move z 5", "create surface rectangle width 20",
          "create vertex 0 0 0", "create vertex 1 0 0", "create vertex 2 0 0"});
  std::string collinear = "webcut volume 1 with general plane";
  for (int id = s.model.last_id(EntityType::Vertex) - 2; id <= s.model.last_id(EntityType::Vertex); ++id)
    collinear += " location vertex " + std::to_string(id);  // the three created on the x axis
  const std::pair<std::string, const char*> bad[] = {
      {"webcut volume 1 sweep surface 7 vector 0 0 1 stop surface 8", "does not reach stop surface 8"},
      {"webcut volume 1 sweep surface 7 vector 0 0 -1 stop surface 99", "stop surface 99 does not exist"},
      {"webcut volume 1 sweep surface 7 vector 0 0 -1 distance 2 stop surface 8", "not both"},
      {"webcut volume 1 sweep surface 7 vector 0 0 -1 stop surface 7", "both swept and the stop surface"},
      {"webcut volume 1 with torus major radius 1 minor radius 2", "major > minor > 0"},
      {"webcut volume 1 with torus major radius 3", "needs 'major radius <R>' and 'minor radius <r>'"},
      {"webcut volume 1 with brick center 0 0 0 depth 2", "missing 'width <w>'"},
      {"webcut volume 1 with brick width 2 radius 1", "center, width, depth or height"},
      {"webcut volume 1 with cone height 2 radius -1", "radius -1 and top radius 0"},
      {"webcut volume 1 with cone height 0 radius 1", "cone height 0 must be positive"},
      {collinear, "the three locations are collinear"},
      {"webcut volume 1 with general plane location 0 0 0 direction 0 0 0", "the direction is zero"},
      {"webcut volume 1 with general plane location 0 0 0", "after the first location"},
      {"webcut volume 1 with general xplane", "expected 'plane', got 'xplane'"},
  };
  for (const auto& [line, what] : bad) {
    try {
      s.run_text("# a webcut\n" + line + "\n", "cut.jou");
      ADD_FAILURE() << line << " should fail";
    } catch (const ReportedError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("cut.jou:2: error: webcut: ", 0), 0u) << m;
      EXPECT_NE(m.find(what), std::string::npos) << line << " -> " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  EXPECT_EQ(s.model.count(EntityType::Volume), 3);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 1000));
  expect_valid(s);
}

TEST(WebcutForms, SheetsExtendedSheetsAndOptions) {
  Quiet q;
  Session s;  // a sheet body: a planar surface at z = 0.5 covering the brick
  run(s, {"brick x 2 y 2 z 2", "create planar surface with plane zplane offset 0.5"});
  const int sheet = s.model.volume_body(at(s, EntityType::Volume, {0, 0, 0.5}, 1e-3));
  ASSERT_GT(sheet, 0);
  s.execute_line("webcut volume 1 with sheet body " + std::to_string(sheet) + " group_results");
  ASSERT_EQ(s.model.count(EntityType::Volume), 3);  // two pieces and the sheet
  EXPECT_TRUE(rel(s.model.volume_measure(1), 4 * 0.5));
  EXPECT_TRUE(rel(s.model.volume_measure(at(s, EntityType::Volume, {0, 0, -0.25})), 4 * 1.5));
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups.begin()->second.members.geometry.size(), 2u);
  expect_valid(s);

  Session f;  // `with sheet surface`: a disk sheet smaller than the brick's section does not cut it through
  run(f, {"brick x 2 y 2 z 2", "create surface circle radius 0.5"});
  auto area_is = [&](double a) {
    for (int g : f.model.ids(EntityType::Surface))
      if (rel(f.model.surface_area(g), a)) return std::to_string(g);
    return std::string("none");
  };
  f.execute_line("webcut volume 1 with sheet surface " + area_is(M_PI * 0.25));
  EXPECT_EQ(f.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(f.model.volume_measure(1), 8));
  run(f, {"create surface rectangle width 3 height 3 xplane"});
  f.execute_line("webcut volume 1 with sheet surface " + area_is(9) + " noimprint nomerge");
  EXPECT_EQ(f.model.count(EntityType::Volume), 4);
  EXPECT_TRUE(rel(f.model.volume_measure(1), 4));
  expect_valid(f);

  Session e;  // extended from a face of another brick: its plane; and from a cylinder's side: the whole cylinder
  run(e, {"brick x 2 y 2 z 2", "brick x 0.5 y 0.5 z 0.5", "volume 2 move x 3 z 0.25"});
  int plus_z = 0;
  for (int g : e.model.volume_surfaces(2))
    if (std::abs(centre(e, EntityType::Surface, g).z - 0.5) < 1e-9) plus_z = g;
  ASSERT_GT(plus_z, 0);
  e.execute_line("webcut volume 1 with sheet extended from surface " + std::to_string(plus_z) + " merge");
  ASSERT_EQ(e.model.count(EntityType::Volume), 3);
  EXPECT_TRUE(rel(e.model.volume_measure(1), 4 * 0.5));
  int merged = 0;
  for (int g : e.model.ids(EntityType::Surface))
    if (e.model.surface_volumes(g).size() == 2) ++merged;
  EXPECT_EQ(merged, 1);
  run(e, {"cylinder height 0.2 radius 0.4", "volume 4 move y 5"});
  int side = 0;
  for (int g : e.model.volume_surfaces(4))
    if (e.model.surface_kind(g) == geom::SurfaceKind::Cylinder) side = g;
  ASSERT_GT(side, 0);
  run(e, {"brick x 1 y 1 z 1", "volume 5 move y 5"});
  e.execute_line("webcut volume 5 with sheet extended from surface " + std::to_string(side));
  ASSERT_EQ(e.model.count(EntityType::Volume), 6);
  EXPECT_TRUE(rel(e.model.volume_measure(5), 1 - M_PI * 0.16));  // the outside keeps the id (normal out)
  expect_valid(e);
}

TEST(WebcutForms, BadFormsAreOneLineErrors) {
  Quiet q;
  Session s;
  run(s, {"brick x 2", "cylinder height 1 radius 0.2"});
  expect_error(s, "webcut volume 1 with cylinder axis z", {"webcut", "radius"});
  expect_error(s, "webcut volume 1 with sphere radius -1", {"webcut", "radius -1 must be positive"});
  expect_error(s, "webcut volume 1 with sheet body 2", {"webcut", "volume 2 is a solid", "tool"});
  expect_error(s, "webcut volume 1 with tool body 9", {"body 9"});
  int side = 0;
  for (int g : s.model.volume_surfaces(2))
    if (s.model.surface_kind(g) == geom::SurfaceKind::Cylinder) side = g;
  ASSERT_GT(side, 0);
  expect_error(s, "webcut volume 1 with plane surface " + std::to_string(side),
               {"webcut", ("surface " + std::to_string(side) + " is not planar").c_str()});
  run(s, {"create vertex 0 0 0", "create vertex 1 0 0", "create vertex 2 0 0"});
  std::string line = "webcut volume 1 with plane vertex";
  for (int id : s.model.ids(EntityType::Vertex))
    if (geom::is_free(s.model, EntityType::Vertex, id)) line += " " + std::to_string(id);
  expect_error(s, line, {"webcut", "collinear"});
  expect_error(s, "webcut volume 1 with sweep surface 1 along curve 999", {"webcut", "path curve 999 does not exist"});
  expect_error(s, "webcut volume 1 sweep surface 1 vector 0 0 0", {"webcut", "sweep vector is zero"});
  expect_error(s, "webcut volume 1 sweep surface 1 vector 0 0 -1 distance -2", {"webcut", "distance -2 must be positive"});
  expect_error(s, "webcut volume 1 sweep surface 99 vector 0 0 1", {"surface 99"});
  expect_error(s, "webcut volume 1 with general", {"webcut", "missing 'plane'"});
  expect_error(s, "webcut volume 1 with tool volume 1", {"webcut", "nothing to cut besides the tool"});
  expect_error(s, "webcut volume 1 with plane xplane frobnicate", {"webcut", "frobnicate"});
  EXPECT_EQ(s.model.count(EntityType::Volume), 2);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 8));
  expect_valid(s);
}

// ---- split and imprint forms (issue 15 item 4) ----

TEST(SplitForms, SplitSurfaceAcrossLocationsAndPairVertex) {
  Quiet q;
  Session s;  // a 2 x 1 sheet split across x = 0.5: two pieces of area 1.5 and 0.5, the top and bottom curves split
  run(s, {"create surface rectangle width 2 height 1"});
  const int f = s.model.ids(EntityType::Surface).front();
  const int v = s.model.surface_volumes(f)[0];
  s.execute_line("split surface " + std::to_string(f) +
                 " across location position 0.5 -0.5 0 location position 0.5 0.5 0");
  ASSERT_EQ(s.model.count(EntityType::Surface), 2);
  EXPECT_EQ(s.model.count(EntityType::Volume), 1);       // one sheet body with two surfaces
  EXPECT_EQ(s.model.volume_surfaces(v).size(), 2u);
  EXPECT_EQ(s.model.count(EntityType::Curve), 7);
  const int a = at(s, EntityType::Surface, {-0.25, 0, 0}), b = at(s, EntityType::Surface, {0.75, 0, 0});
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_TRUE(rel(s.model.surface_area(a), 1.5));
  EXPECT_TRUE(rel(s.model.surface_area(b), 0.5));
  expect_valid(s);

  // a brick's +z face across its diagonal, by a pair of vertices: two triangles; the brick stays one volume
  Session p;
  run(p, {"brick x 1"});
  int top = 0;
  for (int g : p.model.volume_surfaces(1))
    if (std::abs(centre(p, EntityType::Surface, g).z - 0.5) < 1e-9) top = g;
  ASSERT_GT(top, 0);
  auto vs = p.model.surface_vertices(top);
  ASSERT_EQ(vs.size(), 4u);
  // two opposite corners: the ones farthest apart
  int va = vs[0], vb = vs[1];
  for (int x : vs)
    if (distance(p.model.vertex_position(x), p.model.vertex_position(vs[0])) > distance(p.model.vertex_position(vb), p.model.vertex_position(vs[0])))
      vb = x;
  p.execute_line("split surface " + std::to_string(top) + " across pair vertex " + std::to_string(va) + " " +
                 std::to_string(vb));
  EXPECT_EQ(p.model.count(EntityType::Volume), 1);
  EXPECT_EQ(p.model.count(EntityType::Surface), 7);
  EXPECT_EQ(p.model.count(EntityType::Curve), 13);
  EXPECT_EQ(p.model.count(EntityType::Vertex), 8);
  EXPECT_TRUE(rel(p.model.volume_measure(1), 1));
  int halves = 0;
  for (int g : p.model.volume_surfaces(1))
    if (rel(p.model.surface_area(g), 0.5)) ++halves;
  EXPECT_EQ(halves, 2);
  expect_valid(p);

  // failures: a location off the boundary, a line outside the surface
  Session e;
  run(e, {"create surface rectangle width 2 height 1"});
  const std::string F = std::to_string(e.model.ids(EntityType::Surface).front());
  expect_error(e, "split surface " + F + " across location position 0 0 0 location position 0.5 0.5 0",
               {("split surface " + F).c_str(), "location (0, 0, 0) is not on the boundary"});
  expect_error(e, "split surface " + F + " across location position -1 0.5 0 location position -1 -0.5 0",
               {("split surface " + F).c_str(), "does not split surface"});
  expect_error(e, "split surface " + F + " across location 1 2", {"split surface", "location"});
  EXPECT_EQ(e.model.count(EntityType::Surface), 1);
  EXPECT_EQ(e.model.count(EntityType::Curve), 4);
  expect_valid(e);
}

TEST(SplitForms, SplitCurveAtPositionAndFraction) {
  Quiet q;
  Session s;
  run(s, {"brick x 2 y 1 z 1"});
  // the curve along x at y = -0.5, z = 0.5
  const int c = at(s, EntityType::Curve, {0, -0.5, 0.5});
  ASSERT_GT(c, 0);
  s.execute_line("split curve " + std::to_string(c) + " at position 0.5 -0.5 0.5");
  EXPECT_EQ(s.model.count(EntityType::Curve), 13);
  EXPECT_EQ(s.model.count(EntityType::Vertex), 9);
  const int r = at(s, EntityType::Curve, {0.75, -0.5, 0.5}), l = at(s, EntityType::Curve, {-0.25, -0.5, 0.5});
  ASSERT_GT(r, 0);
  ASSERT_GT(l, 0);
  EXPECT_TRUE(rel(s.model.curve_length(r), 0.5));
  EXPECT_TRUE(rel(s.model.curve_length(l), 1.5));
  EXPECT_TRUE(rel(s.model.volume_measure(1), 2));
  // fraction 0.25 of the 1.5 piece, from its start vertex
  const double len = s.model.curve_length(l);
  const Vec3 start = s.model.vertex_position(s.model.curve_vertices(l)[0]);
  s.execute_line("split curve " + std::to_string(l) + " fraction 0.25");
  EXPECT_EQ(s.model.count(EntityType::Curve), 14);
  bool found = false;
  for (int g : s.model.ids(EntityType::Curve)) {
    auto e = s.model.curve_vertices(g);
    for (int x : e)
      if (distance(s.model.vertex_position(x), start) < 1e-9 && rel(s.model.curve_length(g), 0.25 * len)) found = true;
  }
  EXPECT_TRUE(found);
  expect_valid(s);

  expect_error(s, "split curve " + std::to_string(r) + " fraction 1.5", {"split curve", "fraction 1.5", "between 0 and 1"});
  const int end = s.model.curve_vertices(r)[0];
  expect_error(s, "split curve " + std::to_string(r) + " at vertex " + std::to_string(end), {"split curve", "end vertex"});
  run(s, {"create vertex 5 0 0", "create vertex 6 0 0"});
  std::vector<int> fv;
  for (int id : s.model.ids(EntityType::Vertex))
    if (geom::is_free(s.model, EntityType::Vertex, id)) fv.push_back(id);
  ASSERT_EQ(fv.size(), 2u);
  s.execute_line("create curve vertex " + std::to_string(fv[0]) + " " + std::to_string(fv[1]));
  const int free_curve = at(s, EntityType::Curve, {5.5, 0, 0});
  expect_error(s, "split curve " + std::to_string(free_curve) + " fraction 0.5", {"split curve", "is free"});
  expect_valid(s);
}

TEST(SplitForms, ImprintWithCurveMergeOffAndTolerance) {
  Quiet q;
  Session s;  // a free line across the +z face of a brick splits it in two
  run(s, {"brick x 2 y 1 z 1", "create vertex 0 -0.5 0.5", "create vertex 0 0.5 0.5"});
  std::vector<int> fv;
  for (int id : s.model.ids(EntityType::Vertex))
    if (geom::is_free(s.model, EntityType::Vertex, id)) fv.push_back(id);
  ASSERT_EQ(fv.size(), 2u);
  s.execute_line("create curve vertex " + std::to_string(fv[0]) + " " + std::to_string(fv[1]));
  const int line = at(s, EntityType::Curve, {0, 0, 0.5});
  ASSERT_GT(line, 0);
  s.execute_line("imprint volume 1 with curve " + std::to_string(line));
  EXPECT_EQ(s.model.volume_surfaces(1).size(), 7u);
  EXPECT_TRUE(s.model.exists(EntityType::Curve, line));  // the tool curve stays
  int halves = 0;
  for (int g : s.model.volume_surfaces(1))
    if (rel(s.model.surface_area(g), 1) && std::abs(centre(s, EntityType::Surface, g).z - 0.5) < 1e-9) ++halves;
  EXPECT_EQ(halves, 2);
  EXPECT_TRUE(rel(s.model.volume_measure(1), 2));
  expect_error(s, "imprint volume 1 with curve 999", {"curve 999"});
  expect_valid(s);

  // merge off keeps two touching bricks apart (a fault); merge on admits them again
  Session m;
  run(m, {"brick x 1", "brick x 1", "volume 2 move x 1"});
  int face = 0;
  for (int g : m.model.volume_surfaces(2))
    if (std::abs(centre(m, EntityType::Surface, g).x - 0.5) < 1e-9) face = g;
  ASSERT_GT(face, 0);
  m.execute_line("surface " + std::to_string(face) + " merge off");
  run(m, {"merge all"});
  int shared = 0;
  for (int g : m.model.ids(EntityType::Surface))
    if (m.model.surface_volumes(g).size() == 2) ++shared;
  EXPECT_EQ(shared, 0);
  m.execute_line("surface " + std::to_string(face) + " merge on");
  run(m, {"merge all"});
  shared = 0;
  for (int g : m.model.ids(EntityType::Surface))
    if (m.model.surface_volumes(g).size() == 2) ++shared;
  EXPECT_EQ(shared, 1);
  expect_error(m, "surface 1 merge maybe", {"merge", "maybe"});
  expect_valid(m);

  // merge tolerance: bricks 1e-3 apart merge only with a tolerance above the gap
  Session t;
  run(t, {"brick x 1", "brick x 1", "volume 2 move x 1.001", "merge all"});
  for (int g : t.model.ids(EntityType::Surface)) EXPECT_EQ(t.model.surface_volumes(g).size(), 1u);
  run(t, {"unmerge all", "merge tolerance 2e-3", "merge all"});
  EXPECT_DOUBLE_EQ(t.model.merge_tolerance(), 2e-3);
  shared = 0;
  for (int g : t.model.ids(EntityType::Surface))
    if (t.model.surface_volumes(g).size() == 2) ++shared;
  EXPECT_EQ(shared, 1);
  expect_error(t, "merge tolerance -1", {"merge tolerance -1 must be positive"});
  expect_valid(t);
}

TEST(SheetCuts, WebcutOfSheetsByCylinderSphereToolAndSheet) {
  Quiet q;
  auto areas = [](const Session& s) {
    std::vector<double> a;
    for (int f : s.model.ids(EntityType::Surface))
      if (geom::is_sheet_volume(s.model, s.model.surface_volumes(f)[0])) a.push_back(s.model.surface_area(f));
    std::sort(a.begin(), a.end());
    return a;
  };
  Session c;  // a disk out of a 2 x 2 sheet: the outside keeps the body
  run(c, {"create surface rectangle width 2 height 2", "webcut body 1 with cylinder radius 0.5 axis z"});
  auto a = areas(c);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(rel(a[0], M_PI / 4));
  EXPECT_TRUE(rel(a[1], 4 - M_PI / 4));
  EXPECT_TRUE(rel(c.model.surface_area(c.model.volume_surfaces(c.model.body_volumes(1)[0])[0]), 4 - M_PI / 4));
  expect_valid(c);
  Session b;  // a sphere of radius 0.6 centred 0.3 off the sheet cuts a disk of radius sqrt(0.36 - 0.09)
  run(b, {"create surface rectangle width 2 height 2", "webcut body 1 with sphere radius 0.6 center 0 0 0.3"});
  a = areas(b);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(rel(a[0], M_PI * 0.27));
  expect_valid(b);
  Session t;  // a brick tool through the sheet cuts its 0.5 x 0.5 section out; the tool stays
  run(t, {"create surface rectangle width 2 height 2", "brick x 0.5 y 0.5 z 3", "webcut body 1 with tool body 2"});
  a = areas(t);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(rel(a[0], 0.25));
  EXPECT_TRUE(rel(a[1], 3.75));
  EXPECT_TRUE(rel(t.model.volume_measure(t.model.body_volumes(2)[0]), 0.75));
  expect_valid(t);
  Session h;  // a sheet across a sheet: two halves
  run(h, {"create surface rectangle width 2 height 2", "create surface rectangle width 3 height 3 xplane",
          "webcut body 1 with sheet body 2"});
  EXPECT_EQ(h.model.count(EntityType::Surface), 3);
  EXPECT_TRUE(rel(h.model.surface_area(at(h, EntityType::Surface, {0.5, 0, 0})), 2));
  EXPECT_TRUE(rel(h.model.surface_area(at(h, EntityType::Surface, {-0.5, 0, 0})), 2));
  expect_valid(h);
}
