// The journal's fillets and chamfers: `tweak curve <ids> fillet|chamfer radius <r>`, `modify curve <ids> blend
// radius <r>`: what they make (faces found by geometry), their errors with the journal line, and an all-hex mesh
// of a filleted brick with `scheme auto` that passes the in-project Exodus checks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "fixtures/exodus_checks.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using geom::EntityType;
using hexloom::journal::test::error_of;
using hexloom::journal::test::Quiet;

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

/// Id of the curve whose midpoint is p (0 if none).
int curve_at(const geom::Model& m, const Vec3& p) {
  for (int c : m.ids(EntityType::Curve))
    if (norm(m.curve_point_at_length(c, m.curve_length(c) / 2) - p) < 1e-9) return c;
  return 0;
}

int count_kind(const geom::Model& m, geom::SurfaceKind k) {
  int n = 0;
  for (int s : m.ids(EntityType::Surface)) n += m.surface_kind(s) == k;
  return n;
}

}  // namespace

TEST(TweakCommands, FilletChamferAndBlend) {
  Quiet q;
  Session s;
  s.execute_line("brick x 4 y 3 z 2");
  const int c = curve_at(s.model, {2, 1.5, 0});
  ASSERT_GT(c, 0);
  s.execute_line("tweak curve " + std::to_string(c) + " fillet radius 0.5");
  EXPECT_NEAR(s.model.volume_measure(1), 24 - 0.25 * (1 - kPi / 4) * 2, 24e-6);
  EXPECT_EQ(s.model.count(EntityType::Surface), 7);
  EXPECT_EQ(count_kind(s.model, geom::SurfaceKind::Cylinder), 1);
  EXPECT_TRUE(check_valid(s.model).empty());

  const int d = curve_at(s.model, {-2, -1.5, 0});  // the opposite vertical edge, chamfered (abbreviated words)
  ASSERT_GT(d, 0);
  s.execute_line("tweak curve " + std::to_string(d) + " cham rad 0.5");
  EXPECT_NEAR(s.model.volume_measure(1), 24 - 0.25 * (1 - kPi / 4) * 2 - 0.125 * 2, 24e-6);
  EXPECT_EQ(s.model.count(EntityType::Surface), 8);

  Session b;  // modify curve ... blend is CUBIT's other spelling of a fillet; two edges in an id list
  b.execute_line("brick x 4 y 3 z 2");
  const int e1 = curve_at(b.model, {2, 1.5, 0}), e2 = curve_at(b.model, {-2, 1.5, 0});
  b.execute_line("modify curve " + std::to_string(e1) + " " + std::to_string(e2) + " blend radius 0.5");
  EXPECT_NEAR(b.model.volume_measure(1), 24 - 2 * 0.25 * (1 - kPi / 4) * 2, 24e-6);
  EXPECT_EQ(count_kind(b.model, geom::SurfaceKind::Cylinder), 2);
  EXPECT_TRUE(check_valid(b.model).empty());
}

TEST(TweakCommands, ErrorsNameTheLineAndTheCurves) {
  Quiet q;
  Session s;
  s.execute_line("brick x 4 y 3 z 2");
  const int c = curve_at(s.model, {2, 1.5, 0});
  const std::string id = std::to_string(c);
  try {
    s.run_text("# a fillet larger than the 3 x 2 faces next to the edge\ntweak curve " + id + " fillet radius 5\n",
               "bad.jou");
    FAIL() << "should fail";
  } catch (const ReportedError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("bad.jou:2: error: tweak curve " + id + " fillet radius 5:", 0), 0u) << m;
    EXPECT_NE(m.find("fillet of curve " + id + " of volume 1 with radius 5"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_EQ(s.model.count(EntityType::Surface), 6);  // unchanged
  EXPECT_NE(error_of(s, "tweak curve " + id + " round radius 1").find("fillet or chamfer"), std::string::npos);
  EXPECT_NE(error_of(s, "tweak curve " + id + " fillet 1").find("radius"), std::string::npos);
  EXPECT_NE(error_of(s, "tweak curve " + id + " fillet radius -1").find("must be positive"), std::string::npos);
  EXPECT_NE(error_of(s, "tweak curve 99 fillet radius 1").find("curve 99"), std::string::npos);
  s.execute_line("volume 1 interval 2");
  s.execute_line("mesh volume 1");
  EXPECT_NE(error_of(s, "tweak curve " + id + " fillet radius 0.5").find("is meshed"), std::string::npos);
  EXPECT_TRUE(check_valid(s.model).empty());
}

// A brick with a filleted edge meshed by `scheme auto` (the sweep along the fillet's axis): a valid all-hex mesh
// whose volume is the CAD volume within 1 %, read back from the Exodus file.
TEST(TweakCommands, FilletedBrickMeshesAllHexWithSchemeAuto) {
  Quiet q;
  Session s;
  const fs::path dir = fs::temp_directory_path() / ("hexloom_tweak_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path exo = dir / "fillet.e";
  s.execute_line("brick x 4 y 3 z 2");
  const int c = curve_at(s.model, {2, 1.5, 0});
  s.execute_line("tweak curve " + std::to_string(c) + " fillet radius 0.75");
  s.execute_line("volume 1 scheme auto");
  s.execute_line("volume 1 size 0.25");
  s.execute_line("mesh volume 1");
  ASSERT_FALSE(s.mesh.volume_hexes.at(1).empty());
  s.execute_line("block 1 volume 1");
  s.execute_line("export mesh '" + exo.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.min_sj = 0.2;
  want.volume = 24 - 0.75 * 0.75 * (1 - kPi / 4) * 2;
  want.rel_tol = 0.01;
  hexloom::test::expect_valid_exodus(exo, want);
  if (!HasFailure()) fs::remove_all(dir);
}
