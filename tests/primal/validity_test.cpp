#include "hexloom/primal/validity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures/structured.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
quality::HexCoords unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}
// det J by brute force on a grid of n^3 points (trilinear map, hexdesc order).
double sampled_min_det(const quality::HexCoords& p, int n) {
  static constexpr int bits[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double mn = 1e300;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c) {
        double u = double(a) / n, v = double(b) / n, w = double(c) / n;
        Vec3 d[3]{};
        for (int i = 0; i < 8; ++i) {
          double f[3] = {bits[i][0] ? u : 1 - u, bits[i][1] ? v : 1 - v, bits[i][2] ? w : 1 - w};
          for (int ax = 0; ax < 3; ++ax) {
            double g = bits[i][ax] ? 1 : -1;
            for (int o = 0; o < 3; ++o)
              if (o != ax) g *= f[o];
            d[ax] += p[i] * g;
          }
        }
        mn = std::min(mn, dot(d[0], cross(d[1], d[2])));
      }
  return mn;
}
}  // namespace

TEST(Validity, UnitCubeIsValidWithUnitCoefficients) {
  auto r = hex_jacobian_check(unit_cube());
  EXPECT_EQ(r.validity, HexValidity::Valid);
  EXPECT_NEAR(r.min_coefficient, 1.0, 1e-12);
}

TEST(Validity, TwistedHexIsValidBelow180Degrees) {
  // Twist the top face by t about the vertical axis through the centre: corner Jacobians stay 1, the
  // centre's is (1 + cos t) / 2 (smoothing-notes.md §1).
  for (double deg : {90.0, 150.0, 175.0}) {
    double t = deg * M_PI / 180;
    auto p = unit_cube();
    for (int i = 4; i < 8; ++i) {
      double x = p[i].x - 0.5, y = p[i].y - 0.5;
      p[i] = {0.5 + std::cos(t) * x - std::sin(t) * y, 0.5 + std::sin(t) * x + std::cos(t) * y, 1};
    }
    auto r = hex_jacobian_check(p, 8);
    const double sampled = sampled_min_det(p, 40);
    EXPECT_GT(sampled, 0) << deg;
    EXPECT_NE(r.validity, HexValidity::Invalid) << deg;
  }
}

TEST(Validity, CatchesHexesWithPositiveCornersButNegativeInterior) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  int sneaky = 0, caught = 0;
  for (int s = 0; s < 3000 && sneaky < 40; ++s) {
    auto p = unit_cube();
    for (auto& q : p) q += Vec3{u(rng), u(rng), u(rng)};
    if (quality::hex_jacobian(p) <= 0) continue;  // corners (and centre) must all be positive
    if (sampled_min_det(p, 16) >= 0) continue;
    ++sneaky;
    auto r = hex_jacobian_check(p);
    EXPECT_NE(r.validity, HexValidity::Valid) << "sample " << s;
    caught += r.validity == HexValidity::Invalid;
  }
  EXPECT_GT(sneaky, 5) << "the sampling must produce such hexes";
  EXPECT_EQ(caught, sneaky) << "subdivision finds a negative value in each";
}

TEST(Validity, NeverCertifiesAHexThatSamplingProvesInvalid) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int checked = 0, certified = 0, invalid = 0;
  for (int s = 0; s < 400; ++s) {
    auto p = unit_cube();
    for (auto& q : p) q += Vec3{u(rng), u(rng), u(rng)};
    auto r = hex_jacobian_check(p);
    const double sampled = sampled_min_det(p, 12);
    ++checked;
    if (r.validity == HexValidity::Valid) {
      ++certified;
      EXPECT_GT(sampled, 0.0) << "sample " << s;
      EXPECT_LE(r.min_coefficient, sampled + 1e-12) << "Bernstein coefficients bound det J from below";
    }
    if (r.validity == HexValidity::Invalid) ++invalid;
  }
  EXPECT_GT(certified, 50);
  EXPECT_GT(invalid, 50);
  EXPECT_EQ(checked, 400);
}

TEST(Validity, MeshReport) {
  HexMesh m = fixtures::structured_grid(3, 3, 3);
  auto r = check_jacobians(m);
  EXPECT_EQ(r.valid, 27u);
  m.set_position(NodeId(0), {0.3, 0.3, 0.3});  // fold the corner hex
  r = check_jacobians(m);
  EXPECT_EQ(r.invalid, 1u);
  ASSERT_EQ(r.invalid_hexes.size(), 1u);
  EXPECT_EQ(r.invalid_hexes[0], HexId(0));
  EXPECT_TRUE(check_valid(m).empty());
}
