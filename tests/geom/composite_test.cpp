// Virtual topology in geom (hexloom/geom/composite.hpp): the composite curve's arc-length parametrisation and its
// queries, the composite surface's loops, which composites survive geometry operations, compress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hexloom/geom/composite.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/geom/sheets.hpp"

using namespace hexloom;
using namespace hexloom::geom;

namespace {
int curve_at(const Model& m, const Vec3& p) {
  for (int c : m.ids(EntityType::Curve))
    if (norm(m.curve_point_at_length(c, m.curve_length(c) / 2) - p) < 1e-9) return c;
  return 0;
}
}  // namespace

TEST(GeomComposite, CurveIsParametrisedByArcLengthOverItsChain) {
  Model m;
  m.brick(1, 1, 1);
  const int c = curve_at(m, {0.5, 0, 0.5});
  ASSERT_GT(c, 0);
  const auto ends = m.curve_vertices(c);
  const Vec3 a = m.vertex_position(ends[0]), b = m.vertex_position(ends[1]);
  auto pieces = split_curve(m, c, a + (b - a) * 0.3);
  ASSERT_EQ(pieces.size(), 2u);
  const int k = composite_curves(m, {pieces[1], pieces[0]});
  EXPECT_EQ(m.curve_length(k), 1.0);
  EXPECT_EQ(m.curve_parameter_range(k)[0], 0.0);
  EXPECT_NEAR(m.curve_parameter_range(k)[1], 1.0, 1e-12);
  // it runs like its lowest member
  const int low = std::min(pieces[0], pieces[1]);
  const Vec3 tl = m.curve_tangent(low, m.curve_parameter_range(low)[0]);
  const Vec3 dir = m.vertex_position(m.curve_vertices(k)[1]) - m.vertex_position(m.curve_vertices(k)[0]);
  EXPECT_GT(dot(tl, dir), 0.99);
  for (double s : {0.0, 0.1, 0.3, 0.55, 0.999, 1.0}) {
    const Vec3 p = m.curve_point_at_length(k, s);
    EXPECT_NEAR(distance(p, m.vertex_position(m.curve_vertices(k)[0])), s, 1e-9);
    EXPECT_NEAR(distance(m.curve_point(k, s), p), 0, 1e-12);
    EXPECT_NEAR(m.curve_length_at_point(k, p), s, 1e-9);
    EXPECT_NEAR(m.project_to_curve(k, p + Vec3{0.2, 0, 0}).u, s, 1e-9);
    EXPECT_GT(dot(m.curve_tangent(k, s), normalized(dir)), 1 - 1e-9);
    // the pcurve on each surface gives the same point
    for (int f : m.curve_surfaces(k)) {
      auto uv = m.curve_uv_on_surface(k, f, s);
      EXPECT_NEAR(distance(m.surface_point(f, uv[0], uv[1]), p), 0, 1e-9);
    }
  }
  EXPECT_NEAR(m.curve_length_between(k, 0.2, 0.7), 0.5, 1e-12);
  EXPECT_FALSE(m.curve_is_closed(k));
  EXPECT_FALSE(m.curve_is_seam(k));
  // the loops of both faces use the composite once, in the direction of the face
  for (int f : m.curve_surfaces(k)) {
    int uses = 0;
    for (const auto& loop : m.surface_loops(f))
      for (const CurveUse& u : loop) {
        uses += u.curve == k;
        EXPECT_NE(u.curve, pieces[0]);
      }
    EXPECT_EQ(uses, 1);
  }
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(GeomComposite, SurviveOperationsThatLeaveTheirMembersAndGoWithCompress) {
  Model m;
  m.brick(1, 1, 1);
  const int c = curve_at(m, {0.5, 0, 0.5});
  auto pieces = split_curve(m, c, {0.5, 0.2, 0.5});
  const int k = composite_curves(m, pieces);
  const int far = m.brick(1, 1, 1);
  m.move({far}, {5, 0, 0});
  EXPECT_TRUE(is_composite(m, EntityType::Curve, k));  // another volume changed: the composite stays
  m.move({1}, {0, 0, 1});                               // a move keeps every id and length
  EXPECT_TRUE(is_composite(m, EntityType::Curve, k));
  EXPECT_TRUE(check_valid(m).empty());
  // a cut through the members: they are gone, so is the composite, and the model is whole
  m.webcut({1}, Plane{{0, 0, 0}, {0, 1, 0}});
  EXPECT_FALSE(is_composite(m, EntityType::Curve, k));
  EXPECT_TRUE(composite_ids(m, EntityType::Curve).empty());
  EXPECT_TRUE(check_valid(m).empty());
  Model n;
  n.brick(1, 1, 1);
  auto p2 = split_curve(n, curve_at(n, {0.5, 0, 0.5}), {0.5, 0.2, 0.5});
  composite_curves(n, p2);
  n.compress_ids();
  EXPECT_TRUE(composite_ids(n, EntityType::Curve).empty());
  EXPECT_EQ(n.count(EntityType::Curve), 13);
  EXPECT_TRUE(check_valid(n).empty());
}

TEST(GeomComposite, SurfaceWithAHoleAcrossTheSplitKeepsItsOuterLoopFirst) {
  // a plate with a hole, its top split through the hole: two faces whose union is the holed top
  Model m;
  const int plate = m.brick(4, 4, 1);
  const int cyl = m.cylinder(2, 0.5);
  m.subtract({cyl}, {plate});
  int top = 0;
  for (int f : m.ids(EntityType::Surface))
    if (m.surface_kind(f) == SurfaceKind::Plane && std::abs(m.bbox(EntityType::Surface, f).lo.z - 0.5) < 1e-9 &&
        std::abs(m.bbox(EntityType::Surface, f).hi.z - 0.5) < 1e-9)
      top = f;
  ASSERT_GT(top, 0);
  ASSERT_EQ(m.surface_loops(top).size(), 2u);
  const double area = m.surface_area(top);
  auto halves = split_surface(m, top, {-2, 1, 0.5}, {2, 1, 0.5});  // off the hole: two faces, one holed
  ASSERT_EQ(halves.size(), 2u);
  const int k = composite_surfaces(m, halves);
  EXPECT_TRUE(composite_planar(m, k));
  EXPECT_NEAR(m.surface_area(k), area, 1e-9);
  const auto loops = m.surface_loops(k);
  ASSERT_EQ(loops.size(), 2u);
  // the outer loop is the square's (longer), counter-clockwise about +z
  auto loop_length = [&](const std::vector<CurveUse>& l) {
    double s = 0;
    for (const CurveUse& u : l) s += m.curve_length(u.curve);
    return s;
  };
  EXPECT_GT(loop_length(loops[0]), loop_length(loops[1]));
  EXPECT_NEAR(loop_length(loops[0]), 16, 1e-9);
  EXPECT_TRUE(check_valid(m).empty());
}

// Projection onto a composite surface searches a member's trimmed face (BRepExtrema, slow on B-spline faces) only
// when that member's untrimmed foot is outside its trim and nearer than the best foot inside a member: the answer is
// still the nearest of the members' own projections, for points on, near and far from the patch.
TEST(GeomComposite, ProjectionOntoACompositeIsTheNearestMemberProjection) {
  Model m;
  const int v = m.brick(4, 3, 2);
  const std::vector<int> top = m.volume_surfaces(v);
  int up = 0, side = 0;  // the +z face and the +y face, joined along their common curve
  for (int s : top) {
    const Vec3 c = m.surface_interior_point(s).point;
    if (std::abs(c.z - 1) < 1e-9) up = s;
    if (std::abs(c.y - 1.5) < 1e-9) side = s;
  }
  ASSERT_GT(up, 0);
  ASSERT_GT(side, 0);
  const int cs = composite_surfaces(m, {up, side});
  int checked = 0, outside_both = 0;
  for (double x : {-3.0, -1.0, 0.5, 2.5})
    for (double y : {-2.0, 0.0, 1.2, 1.5, 2.5})
      for (double z : {-1.5, 0.0, 0.9, 1.0, 2.0}) {
        const Vec3 p{x, y, z};
        const Projection a = m.project_to_surface(up, p), b = m.project_to_surface(side, p);
        const Projection c = m.project_to_surface(cs, p);
        EXPECT_NEAR(c.distance, std::min(a.distance, b.distance), 1e-9) << p.x << " " << p.y << " " << p.z;
        EXPECT_NEAR(norm(c.point - (a.distance <= b.distance ? a.point : b.point)), 0, 1e-7);
        ++checked;
        outside_both += std::abs(x) > 2 || y > 1.5 || z > 1;
      }
  EXPECT_EQ(checked, 100);
  EXPECT_GT(outside_both, 20) << "points whose feet leave the trims";
  // from the foot of a point nearby (project_to_surface_near, the smoother's projections): the same answer, within a
  // member (the Newton step on it), across into the other member and off the patch (the global search again)
  const Projection start = m.project_to_surface(cs, {0.5, 0, 1.2});
  EXPECT_EQ(start.member, up);
  for (const Vec3& p : {Vec3{0.7, 0.2, 1.1}, Vec3{0.7, 1.49, 1.1}, Vec3{0.7, 1.7, 0.5}, Vec3{3, 0, 1.1}}) {
    const Projection near = m.project_to_surface_near(cs, p, start), global = m.project_to_surface(cs, p);
    EXPECT_NEAR(norm(near.point - global.point), 0, 1e-7) << p.x << " " << p.y << " " << p.z;
    EXPECT_EQ(near.member, global.member) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(norm(m.surface_point(up, near.u, near.v) - m.surface_point(up, global.u, global.v)), 0, 1e-7);
  }
  // the surface areas (cached per face, kept across composite changes) are still right after the composite goes
  EXPECT_NEAR(m.surface_area(cs), 4 * 3 + 4 * 2, 1e-9);
  delete_composite(m, EntityType::Surface, cs);
  EXPECT_NEAR(m.surface_area(up), 12, 1e-9);
  m.scale({v}, 2);
  double total = 0;
  for (int s : m.volume_surfaces(v)) total += m.surface_area(s);
  EXPECT_NEAR(total, 2 * (8 * 6 + 8 * 4 + 6 * 4), 1e-8) << "a change of the model drops the cached areas";
}

// composite_normal_at (the surface mesher's quality measure and its normals on composite faces): the normal of the
// nearest member at the foot of p, found as project_to_surface finds it (boxes, untrimmed feet first), for points on
// either member, off both and beyond both trims; an L of two faces at right angles, so each member's normal is known.
TEST(GeomComposite, NormalAtIsTheNormalOfTheNearestMember) {
  Model m;
  const int v = m.brick(4, 3, 2);
  int up = 0, side = 0;  // the +z face (normal +z) and the +y face (normal +y)
  for (int s : m.volume_surfaces(v)) {
    const Vec3 c = m.surface_interior_point(s).point;
    if (std::abs(c.z - 1) < 1e-9) up = s;
    if (std::abs(c.y - 1.5) < 1e-9) side = s;
  }
  ASSERT_GT(up, 0);
  ASSERT_GT(side, 0);
  const int cs = composite_surfaces(m, {up, side});
  int on_up = 0, on_side = 0;
  for (double x : {-3.0, 0.5, 2.5})
    for (double y : {-2.0, 0.0, 1.0, 2.5})
      for (double z : {-1.5, 0.0, 0.5, 2.0}) {
        const Vec3 p{x, y, z};
        const double a = m.project_to_surface(up, p).distance, b = m.project_to_surface(side, p).distance;
        if (std::abs(a - b) < 1e-9) continue;  // equidistant: either member
        const Vec3 n = normalized(composite_normal_at(m, cs, p));
        const Vec3 want = a < b ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
        EXPECT_NEAR(std::abs(dot(n, want)), 1, 1e-9) << p.x << " " << p.y << " " << p.z;
        (a < b ? on_up : on_side)++;
      }
  EXPECT_GT(on_up, 5);
  EXPECT_GT(on_side, 5);
  EXPECT_THROW((void)composite_normal_at(m, up, {0, 0, 1}), GeometryError) << "not a composite";
}
