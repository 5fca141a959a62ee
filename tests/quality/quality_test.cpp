#include <gtest/gtest.h>

#include "hexloom/quality/metrics.hpp"

using namespace hexloom;
using namespace hexloom::quality;

namespace {
HexCoords cube(double sx = 1, double sy = 1, double sz = 1) {
  return {Vec3{0, 0, 0}, {sx, 0, 0}, {sx, sy, 0}, {0, sy, 0}, {0, 0, sz}, {sx, 0, sz}, {sx, sy, sz}, {0, sy, sz}};
}
}  // namespace

TEST(HexMetrics, UnitCubeIsPerfect) {
  auto c = cube();
  EXPECT_NEAR(hex_scaled_jacobian(c), 1.0, 1e-12);
  EXPECT_NEAR(hex_shape(c), 1.0, 1e-12);
  EXPECT_NEAR(hex_condition(c), 1.0, 1e-12);
  EXPECT_NEAR(hex_skew(c), 0.0, 1e-12);
  EXPECT_NEAR(hex_aspect_ratio(c), 1.0, 1e-12);
  EXPECT_NEAR(hex_jacobian(c), 1.0, 1e-12);
}

TEST(HexMetrics, StretchedBoxKeepsScaledJacobianButNotShape) {
  auto c = cube(4, 1, 1);
  EXPECT_NEAR(hex_scaled_jacobian(c), 1.0, 1e-12);
  EXPECT_NEAR(hex_aspect_ratio(c), 4.0, 1e-12);
  EXPECT_LT(hex_shape(c), 0.9);
  EXPECT_GT(hex_condition(c), 1.2);
  EXPECT_NEAR(hex_jacobian(c), 4.0, 1e-12);
}

TEST(HexMetrics, InvertedHexIsNegative) {
  auto c = cube();
  std::swap(c[0], c[4]);
  std::swap(c[1], c[5]);
  std::swap(c[2], c[6]);
  std::swap(c[3], c[7]);
  EXPECT_LT(hex_scaled_jacobian(c), 0);
  EXPECT_EQ(hex_shape(c), 0.0);
}

TEST(HexMetrics, ShearedHexScaledJacobianIsCosine) {
  // shear the top face by 1 in x: corner frames have angle 45 degrees -> sin(45)
  auto c = cube();
  for (int k = 4; k < 8; ++k) c[k].x += 1.0;
  EXPECT_NEAR(hex_scaled_jacobian(c), std::sqrt(0.5), 1e-12);
}

TEST(HexMetrics, CollapsedCornerIsZero) {
  auto c = cube();
  c[6] = c[2];  // degenerate edge
  EXPECT_LE(hex_scaled_jacobian(c), 1e-12);
}

TEST(QuadMetrics, SquareRhombusAndBowtie) {
  QuadCoords sq{Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(quad_scaled_jacobian(sq), 1.0, 1e-12);
  EXPECT_NEAR(quad_shape(sq), 1.0, 1e-12);
  QuadCoords rh{Vec3{0, 0, 0}, {1, 0, 0}, {1.5, std::sqrt(0.75), 0}, {0.5, std::sqrt(0.75), 0}};
  EXPECT_NEAR(quad_scaled_jacobian(rh), std::sin(M_PI / 3), 1e-12);
  QuadCoords bow{Vec3{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_LT(quad_scaled_jacobian(bow), 0.0 + 1e-12);
}

TEST(Metrics, ParseNamesAndSummary) {
  EXPECT_EQ(parse_metric("Scaled Jacobian"), Metric::ScaledJacobian);
  EXPECT_EQ(parse_metric("condition number"), Metric::ConditionNumber);
  EXPECT_FALSE(parse_metric("bogus").has_value());
  Summary s = summarize(Metric::Shape, {0.5, 1.0, 0.75}, 0);
  EXPECT_DOUBLE_EQ(s.min, 0.5);
  EXPECT_EQ(s.min_index, 0u);
  EXPECT_EQ(s.max_index, 1u);
  EXPECT_DOUBLE_EQ(s.average, 0.75);
}
