#include "hexloom/primal/quality_report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fixtures/structured.hpp"

using namespace hexloom;
using namespace hexloom::primal;
using quality::Metric;

TEST(QualityReport, MappedGridHasUnitScaledJacobian) {
  HexMesh m = fixtures::structured_grid(4, 3, 2, {4, 3, 2});
  auto s = hex_quality(m, Metric::ScaledJacobian);
  EXPECT_EQ(s.count, 24u);
  EXPECT_NEAR(s.min, 1.0, 1e-12);
  EXPECT_NEAR(s.max, 1.0, 1e-12);
  EXPECT_NEAR(s.stddev, 0.0, 1e-9);
  EXPECT_EQ(s.negative_jacobian, 0u);
  std::string t = format_quality_table({s});
  EXPECT_NE(t.find(" Hex quality, 24 elements:"), std::string::npos) << t;
  EXPECT_NE(t.find(" Scaled Jacobian    1.000e+00    0.000e+00    1.000e+00 (1)"), std::string::npos) << t;
  EXPECT_NE(t.find("Negative Jacobian elements: 0"), std::string::npos);
  EXPECT_EQ(t.find("Malformed"), std::string::npos);
}

TEST(QualityReport, InvertedHexIsCountedAndNamedById) {
  HexMesh m = fixtures::structured_grid(3, 1, 1, {3, 1, 1});
  // Push the top of hex 2 (the last one) below its bottom at one corner: node (3,1,1).
  NodeId far;
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (distance(m.position(n), {3, 1, 1}) < 1e-12) far = n;
  m.set_position(far, {3, 1, -0.5});
  auto s = hex_quality(m, Metric::ScaledJacobian);
  EXPECT_EQ(s.negative_jacobian, 1u);
  EXPECT_EQ(s.min_index, 2u);
  EXPECT_LT(s.min, 0);
  std::string t = format_quality_table({s, hex_quality(m, Metric::Shape)});
  EXPECT_NE(t.find("(3)"), std::string::npos) << t;  // one-based id of hex 2
  EXPECT_NE(t.find("ERROR: Malformed element."), std::string::npos);
  EXPECT_NE(t.find("           Shape    "), std::string::npos) << t;
  // Subset: hexes 0 and 1 only.
  std::vector<HexId> sub{HexId(0), HexId(1)};
  auto s2 = hex_quality(m, Metric::ScaledJacobian, sub);
  EXPECT_EQ(s2.count, 2u);
  EXPECT_EQ(s2.negative_jacobian, 0u);
}

TEST(QualityReport, RangesAndListFilters) {
  HexMesh m = fixtures::structured_grid(2, 2, 2);
  fixtures::perturb_interior(m, 0.2 * 0.5, 7);
  auto v = hex_metric_values(m, Metric::ScaledJacobian);
  auto s = hex_quality(m, Metric::ScaledJacobian);
  std::string r = format_quality_ranges(s, v);
  EXPECT_NE(r.find("Red ranges from"), std::string::npos) << r;
  EXPECT_NE(r.find("Blue ranges from"), std::string::npos);
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < v.size(); ++i) ids.push_back(i);
  QualityFilter f;
  f.high = s.min;  // only the worst element(s)
  std::string l = format_quality_list(Metric::ScaledJacobian, ids, v, f);
  EXPECT_NE(l.find(fmt::format(" {:>6}    ", s.min_index + 1)), std::string::npos) << l;
}

TEST(QualityReport, QuadMeshTableAndMeshSummaryLine) {
  HexMesh m = fixtures::structured_grid(2, 2, 2);
  QuadMesh q = boundary_quads(m);
  auto s = quad_quality(q, Metric::ScaledJacobian);
  EXPECT_EQ(s.count, 24u);
  EXPECT_NEAR(s.min, 1.0, 1e-12);
  QualityTableOptions o;
  o.element = "Quad";
  EXPECT_NE(format_quality_table({s}, o).find(" Quad quality, 24 elements:"), std::string::npos);
  auto ms = mesh_summary(m, 0.25);
  EXPECT_EQ(format_mesh_summary(ms, "Volume 1"),
            "Volume 1 meshed: 8 hexes, 27 nodes, scaled Jacobian min 1.000 avg 1.000, 0.25 s");
}
