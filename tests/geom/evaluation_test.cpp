// The meshers' interface on planar, cylindrical, conical, spherical, toroidal and B-spline faces, with REVERSED
// faces (P6), seams (P7), degenerate edges (P8), trimmed projection and point classification.
#include <gtest/gtest.h>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

namespace {
/// A model with one volume of each kind of face: holed brick (reversed hole face), cylinder, cone, sphere, torus,
/// non-uniformly scaled sphere (B-spline face).
struct Zoo {
  Model m;
  int holed, cyl, cone, sph, tor, bsp;
  int top = 0;  ///< the holed brick's +z face (a new id after the subtract: docs/ids.md)
  Zoo() {
    holed = m.brick(10, 10, 10);
    int c = m.cylinder(10, 2);
    m.subtract({c}, {holed});
    for (int s : m.volume_surfaces(holed))
      if (m.surface_kind(s) == SurfaceKind::Plane && std::abs(m.bbox(EntityType::Surface, s).center().z - 5) < 1e-9) top = s;
    cyl = m.cylinder(10, 2);
    m.move({cyl}, {20, 0, 0});
    cone = m.frustum(4, 2, 0);
    m.move({cone}, {40, 0, 0});
    sph = m.sphere(3);
    m.move({sph}, {0, 20, 0});
    tor = m.torus(5, 1);
    m.move({tor}, {0, 40, 0});
    bsp = m.sphere(1);
    m.scale({bsp}, Vec3{2, 1, 1.5}, Vec3{});
    m.move({bsp}, {0, -20, 0});
  }
};

int surface_of_kind(const Model& m, int v, SurfaceKind k) {
  for (int s : m.volume_surfaces(v))
    if (m.surface_kind(s) == k) return s;
  return 0;
}

/// Signed UV area of a loop, from samples of each curve use's pcurve.
double loop_uv_area(const Model& m, int s, const std::vector<CurveUse>& loop) {
  std::vector<std::array<double, 2>> pts;
  for (const CurveUse& u : loop) {
    auto r = m.curve_parameter_range(u.curve);
    for (int i = 0; i < 32; ++i) {
      double f = u.forward ? i / 32.0 : 1 - i / 32.0;
      pts.push_back(m.curve_uv_on_surface(u.curve, s, r[0] + f * (r[1] - r[0]), u.forward));
    }
  }
  double a = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    auto p = pts[i], q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}
}  // namespace

TEST(GeomEvaluation, FaceKindsArePresent) {
  Zoo z;
  EXPECT_NE(surface_of_kind(z.m, z.holed, SurfaceKind::Plane), 0);
  EXPECT_NE(surface_of_kind(z.m, z.holed, SurfaceKind::Cylinder), 0);
  EXPECT_NE(surface_of_kind(z.m, z.cone, SurfaceKind::Cone), 0);
  EXPECT_NE(surface_of_kind(z.m, z.sph, SurfaceKind::Sphere), 0);
  EXPECT_NE(surface_of_kind(z.m, z.tor, SurfaceKind::Torus), 0);
  EXPECT_NE(surface_of_kind(z.m, z.bsp, SurfaceKind::BSpline), 0);
  expect_valid(z.m);
}

TEST(GeomEvaluation, NormalsPointOutOfTheVolumeOnEveryFaceIncludingReversed) {
  Zoo z;
  for (int v : z.m.ids(EntityType::Volume))
    for (int s : z.m.volume_surfaces(v)) {
      Projection ip = z.m.surface_interior_point(s);
      Vec3 n = z.m.surface_normal(s, ip.u, ip.v);
      EXPECT_NEAR(norm(n), 1, 1e-9);
      EXPECT_EQ(z.m.surface_sense(s, v), 1);
      EXPECT_EQ(z.m.classify_point(v, ip.point + n * 1e-3), PointClass::Out) << "volume " << v << " surface " << s;
      EXPECT_EQ(z.m.classify_point(v, ip.point - n * 1e-3), PointClass::In) << "volume " << v << " surface " << s;
      EXPECT_EQ(z.m.classify_point(v, ip.point), PointClass::On);
    }
  // the hole face normal points towards the axis (into the hole)
  int hole = surface_of_kind(z.m, z.holed, SurfaceKind::Cylinder);
  Projection ip = z.m.surface_interior_point(hole);
  Vec3 n = z.m.surface_normal(hole, ip.u, ip.v);
  EXPECT_LT(dot(n, Vec3{ip.point.x, ip.point.y, 0}), 0);
}

TEST(GeomEvaluation, LoopsAreClosedAndCounterClockwiseAboutTheNormal) {
  Zoo z;
  for (int v : z.m.ids(EntityType::Volume))
    for (int s : z.m.volume_surfaces(v)) {
      auto loops = z.m.surface_loops(s);
      if (loops.empty()) continue;  // sphere/torus: seam-only loops are checked below
      for (size_t l = 0; l < loops.size(); ++l) {
        const auto& loop = loops[l];
        for (size_t i = 0; i < loop.size(); ++i) {
          auto a = z.m.curve_vertices(loop[i].curve), b = z.m.curve_vertices(loop[(i + 1) % loop.size()].curve);
          int end = loop[i].forward ? a[1] : a[0], start = loop[(i + 1) % loop.size()].forward ? b[0] : b[1];
          EXPECT_EQ(end, start) << "surface " << s << " loop " << l << " use " << i;
        }
        // orientation: outer loop CCW about the normal in UV (sign of Su x Sv . n), holes CW
        Projection ip = z.m.surface_interior_point(s);
        auto d = z.m.surface_derivatives(s, ip.u, ip.v);
        double sign = dot(cross(d[0], d[1]), z.m.surface_normal(s, ip.u, ip.v)) > 0 ? 1 : -1;
        double area = loop_uv_area(z.m, s, loop) * sign;
        if (z.m.surface_singularities(s).empty() && z.m.surface_seams(s).empty()) {
          if (l == 0) EXPECT_GT(area, 0) << "surface " << s;
          else EXPECT_LT(area, 0) << "surface " << s;
        }
      }
    }
  // the holed brick's top face: outer square + the hole circle
  const int top = z.top;
  EXPECT_EQ(top, 11);  // the hole face is 10, the caps 11 and 12 (docs/ids.md)
  ASSERT_EQ(z.m.surface_loops(top).size(), 2u);
  EXPECT_EQ(z.m.surface_loops(top)[0].size(), 4u);
  EXPECT_EQ(z.m.surface_loops(top)[1].size(), 1u);
}

TEST(GeomEvaluation, SeamIsUsedTwiceWithBothPcurves) {
  Zoo z;
  int lat = surface_of_kind(z.m, z.cyl, SurfaceKind::Cylinder);
  auto seams = z.m.surface_seams(lat);
  ASSERT_EQ(seams.size(), 1u);
  int seam = seams[0];
  auto loops = z.m.surface_loops(lat);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  int uses = 0, fwd = 0;
  for (auto& u : loops[0]) {
    uses += u.curve == seam;
    fwd += u.curve == seam && u.forward;
  }
  EXPECT_EQ(uses, 2);
  EXPECT_EQ(fwd, 1);
  UVBox b = z.m.surface_uv_bounds(lat);
  EXPECT_NEAR(b.u1 - b.u0, 2 * M_PI, 1e-9);
  EXPECT_NEAR(b.v1 - b.v0, 10, 1e-9);
  EXPECT_TRUE(z.m.surface_u_periodic(lat));
  EXPECT_FALSE(z.m.surface_v_periodic(lat));
  EXPECT_NEAR(z.m.surface_u_period(lat), 2 * M_PI, 1e-12);
  auto r = z.m.curve_parameter_range(seam);
  double t = 0.5 * (r[0] + r[1]);
  auto a = z.m.curve_uv_on_surface(seam, lat, t, true), c = z.m.curve_uv_on_surface(seam, lat, t, false);
  EXPECT_NEAR(std::abs(a[0] - c[0]), 2 * M_PI, 1e-9);  // the two sides of the seam
  EXPECT_NEAR(a[1], c[1], 1e-9);
  EXPECT_NEAR(distance(z.m.surface_point(lat, a[0], a[1]), z.m.curve_point(seam, t)), 0, 1e-9);
  // the torus: 2 seams, one vertex (hidden), u and v periodic
  int tf = z.m.volume_surfaces(z.tor)[0];
  EXPECT_EQ(z.m.surface_seams(tf).size(), 2u);
  EXPECT_TRUE(z.m.surface_u_periodic(tf));
  EXPECT_TRUE(z.m.surface_v_periodic(tf));
  EXPECT_EQ(z.m.surface_loops(tf)[0].size(), 4u);
  for (int sm : z.m.surface_seams(tf)) EXPECT_TRUE(z.m.curve_is_closed(sm));
}

TEST(GeomEvaluation, DegenerateEdgesAtPolesAndApex) {
  Zoo z;
  int sf = z.m.volume_surfaces(z.sph)[0];
  auto sing = z.m.surface_singularities(sf);
  ASSERT_EQ(sing.size(), 2u);
  for (auto& g : sing) {
    EXPECT_NEAR(std::abs(g.point.z), 3, 1e-9);
    EXPECT_NEAR(std::abs(g.v0), M_PI / 2, 1e-9);  // a whole UV segment v = +-pi/2 maps to the pole
    EXPECT_NEAR(g.v0, g.v1, 1e-12);
    EXPECT_GT(std::abs(g.u1 - g.u0), 1);
    EXPECT_LT(g.vertex, 0);  // hidden vertex
    auto d = z.m.surface_derivatives(sf, 0.5 * (g.u0 + g.u1), g.v0);
    EXPECT_LT(norm(d[0]), 1e-9);  // dS/du vanishes there
  }
  // seam-only loop on the sphere (degenerate edges left out)
  auto loops = z.m.surface_loops(sf);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 2u);
  int lat = surface_of_kind(z.m, z.cone, SurfaceKind::Cone);
  auto apex = z.m.surface_singularities(lat);
  ASSERT_EQ(apex.size(), 1u);
  EXPECT_NEAR(distance(apex[0].point, {40, 0, 2}), 0, 1e-9);
  EXPECT_TRUE(z.m.surface_singularities(z.top).empty());
}

TEST(GeomEvaluation, ProjectionFromANearbyFootIsTheGlobalProjection) {
  // project_to_surface_near starts from the foot of a point nearby (a node before a smoothing step) instead of the
  // global search: on every kind of face, for points offset from the surface and steps along it, the same foot
  Zoo z;
  for (int v : {z.cyl, z.cone, z.sph, z.tor, z.bsp}) {
    for (int s : z.m.volume_surfaces(v)) {
      const Projection ip = z.m.surface_interior_point(s);
      const auto d = z.m.surface_derivatives(s, ip.u, ip.v);
      const Vec3 n = z.m.surface_normal(s, ip.u, ip.v);
      const double h = 0.05 * z.m.bbox(EntityType::Surface, s).diagonal();
      for (const Vec3& step : {normalized(d[0]) * h, normalized(d[1]) * h, (normalized(d[0]) - normalized(d[1])) * h}) {
        const Vec3 p = ip.point + step + n * (0.1 * h);
        const Projection global = z.m.project_to_surface(s, p);
        const Projection near = z.m.project_to_surface_near(s, p, ip);
        EXPECT_NEAR(distance(near.point, global.point), 0, 1e-6 * h) << "volume " << v << " surface " << s;
        EXPECT_NEAR(near.distance, global.distance, 1e-6 * h) << "volume " << v << " surface " << s;
        EXPECT_NEAR(distance(z.m.surface_point(s, near.u, near.v), near.point), 0, 1e-7 * h);
      }
    }
  }
  // the trim holds as for project_to_surface: a point over the holed brick's hole lands on the hole's rim
  const Projection in = z.m.project_to_surface(z.top, {3, 0, 6});
  const Projection rim = z.m.project_to_surface_near(z.top, {0.5, 0, 7}, in);
  EXPECT_NEAR(distance(rim.point, {2, 0, 5}), 0, 1e-7);
}

TEST(GeomEvaluation, ProjectionRespectsTheTrim) {
  Zoo z;
  // plane: the top face of the holed brick is z = 5, |x|,|y| <= 5, minus the hole r = 2
  Projection far = z.m.project_to_surface(z.top, {20, 0, 8});
  EXPECT_NEAR(distance(far.point, {5, 0, 5}), 0, 1e-7);
  EXPECT_NEAR(far.distance, std::hypot(15, 3), 1e-7);
  Projection hole = z.m.project_to_surface(z.top, {0.5, 0, 7});
  EXPECT_NEAR(distance(hole.point, {2, 0, 5}), 0, 1e-7);
  EXPECT_NEAR(distance(z.m.surface_point(z.top, hole.u, hole.v), hole.point), 0, 1e-7);
  Projection in = z.m.project_to_surface(z.top, {3, 3, 9});
  EXPECT_NEAR(distance(in.point, {3, 3, 5}), 0, 1e-9);
  EXPECT_EQ(z.m.classify_uv(z.top, in.u, in.v), PointClass::In);
  // cylinder, periodic: a point just below the seam gets u inside the face's range
  int lat = surface_of_kind(z.m, z.cyl, SurfaceKind::Cylinder);
  UVBox b = z.m.surface_uv_bounds(lat);
  Vec3 p{20 + 3 * std::cos(-0.1), 3 * std::sin(-0.1), 1};
  Projection pc = z.m.project_to_surface(lat, p);
  EXPECT_NEAR(pc.distance, 1, 1e-9);
  EXPECT_GE(pc.u, b.u0 - 1e-9);
  EXPECT_LE(pc.u, b.u1 + 1e-9);
  EXPECT_NEAR(pc.u, 2 * M_PI - 0.1, 1e-9);
  // sphere, torus, B-spline: projection of offset points lands at distance = offset
  for (int v : {z.sph, z.tor, z.bsp}) {
    int s = z.m.volume_surfaces(v)[0];
    Projection ip = z.m.surface_interior_point(s);
    Vec3 n = z.m.surface_normal(s, ip.u, ip.v);
    Projection q = z.m.project_to_surface(s, ip.point + n * 0.01);
    EXPECT_NEAR(q.distance, 0.01, 1e-6) << "volume " << v;
    EXPECT_NEAR(distance(q.point, ip.point), 0, 1e-5) << "volume " << v;
    auto uv = z.m.surface_uv(s, ip.point);
    EXPECT_NEAR(distance(z.m.surface_point(s, uv[0], uv[1]), ip.point), 0, 1e-7) << "volume " << v;
  }
}

TEST(GeomEvaluation, CurveArcLengthQueries) {
  Zoo z;
  // a circle of the holed brick (r = 2) and a brick edge (line, length 10)
  int circle = 0, line = 0;
  for (int c : z.m.volume_curves(z.holed)) {
    if (z.m.curve_kind(c) == CurveKind::Circle && !circle) circle = c;
    if (z.m.curve_kind(c) == CurveKind::Line && !line) line = c;
  }
  ASSERT_TRUE(circle && line);
  EXPECT_NEAR(z.m.curve_length(circle), 4 * M_PI, 1e-9);
  EXPECT_NEAR(z.m.curve_length(line), 10, 1e-12);
  for (int c : {circle, line}) {
    double L = z.m.curve_length(c);
    for (double f : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      if (f == 1.0 && z.m.curve_is_closed(c)) continue;  // the end point of a closed curve is its start (length 0)
      Vec3 p = z.m.curve_point_at_length(c, f * L);
      EXPECT_NEAR(z.m.curve_length_at_point(c, p), f * L, 1e-7) << "curve " << c << " f " << f;
      EXPECT_NEAR(z.m.project_to_curve(c, p).distance, 0, 1e-9);
    }
    auto r = z.m.curve_parameter_range(c);
    EXPECT_NEAR(z.m.curve_length_between(c, r[0], r[1]), L, 1e-9);
  }
  EXPECT_TRUE(z.m.curve_is_closed(circle));
  // projection of an off-curve point onto the circle
  Vec3 q = z.m.curve_point_at_length(circle, 1.0);
  Vec3 out{q.x * 2, q.y * 2, q.z};
  EXPECT_NEAR(z.m.project_to_curve(circle, out).distance, 2, 1e-9);
  // B-spline curves (the scaled sphere has none left visible, use an elliptic frustum edge)
  Model m;
  int e = m.frustum(4, 3, 2, 1.5);
  for (int c : m.volume_curves(e)) {
    double L = m.curve_length(c);
    EXPECT_NEAR(m.curve_length_at_point(c, m.curve_point_at_length(c, 0.3 * L)), 0.3 * L, 1e-6);
  }
  // points at equal arc length are equally spaced along the seam of the cylinder (a line)
  int seam = z.m.surface_seams(surface_of_kind(z.m, z.cyl, SurfaceKind::Cylinder))[0];
  EXPECT_NEAR(distance(z.m.curve_point_at_length(seam, 2.5), z.m.curve_point_at_length(seam, 5)), 2.5, 1e-9);
}

TEST(GeomEvaluation, VertexAnglesForCornerPicking) {
  Model m;
  m.brick(2, 2, 2);
  for (int v : m.surface_vertices(1)) EXPECT_NEAR(m.vertex_angle(1, v), M_PI / 2, 1e-9);
  int p = m.prism(1, 5, 1);
  int top = m.volume_surfaces(p)[0];
  for (int v : m.surface_vertices(top)) EXPECT_NEAR(m.vertex_angle(top, v), 3 * M_PI / 5, 1e-9);
  int c = m.cylinder(2, 1);
  int lat = m.volume_surfaces(c)[2];
  for (int v : m.surface_vertices(lat)) EXPECT_NEAR(m.vertex_angle(lat, v), M_PI / 2, 1e-9);
  int q = m.pyramid(1, 4, 1, 0);  // apex: side triangles
  for (int s : m.volume_surfaces(q)) {
    double sum = 0;
    for (int v : m.surface_vertices(s)) sum += m.vertex_angle(s, v);
    EXPECT_NEAR(sum, m.surface_vertices(s).size() == 3 ? M_PI : 2 * M_PI, 1e-9) << "surface " << s;
  }
  EXPECT_THROW((void)m.vertex_angle(1, 9999), GeometryError);
}

TEST(GeomEvaluation, ClassifyPointAgainstAHoledVolume) {
  Zoo z;
  EXPECT_EQ(z.m.classify_point(z.holed, {0, 0, 0}), PointClass::Out);  // in the hole
  EXPECT_EQ(z.m.classify_point(z.holed, {4, 4, 0}), PointClass::In);
  EXPECT_EQ(z.m.classify_point(z.holed, {2, 0, 0}), PointClass::On);   // hole wall
  EXPECT_EQ(z.m.classify_point(z.holed, {5, 0, 0}), PointClass::On);
  EXPECT_EQ(z.m.classify_point(z.holed, {6, 0, 0}), PointClass::Out);
  int in = 0;
  for (int i = 0; i < 100; ++i) in += z.m.classify_point(z.holed, {-4.95 + 0.1 * i, 0.01, 0}) == PointClass::In;
  EXPECT_EQ(in, 60);  // x in (-5,-2) and (2,5)
}

TEST(GeomEvaluation, MergedSurfaceEvaluatesForBothVolumes) {
  Model m;
  m.brick(10, 10, 10);
  m.webcut({1}, Plane::axis_plane(Axis::Z, 0), {.imprint = false, .merge = true});
  int s = 0;
  for (int id : m.ids(EntityType::Surface))
    if (m.surface_volumes(id).size() == 2) s = id;
  ASSERT_NE(s, 0);
  for (int v : m.surface_volumes(s)) {
    Projection ip = m.surface_interior_point(s);
    Vec3 n = m.surface_normal_out_of(s, v, ip.u, ip.v);
    EXPECT_EQ(m.classify_point(v, ip.point + n * 1e-3), PointClass::Out);
    EXPECT_EQ(m.classify_point(v, ip.point - n * 1e-3), PointClass::In);
  }
  // the merged curves: each shared curve lists surfaces of both volumes
  for (int c : m.surface_curves(s)) EXPECT_EQ(m.curve_surfaces(c).size(), 3u);
  // a curve of the merged face evaluates through its UV on the face from either side
  int c = m.surface_curves(s)[0];
  auto r = m.curve_parameter_range(c);
  auto uv = m.curve_uv_on_surface(c, s, 0.5 * (r[0] + r[1]));
  EXPECT_NEAR(distance(m.surface_point(s, uv[0], uv[1]), m.curve_point(c, 0.5 * (r[0] + r[1]))), 0, 1e-9);
  expect_valid(m);
}

TEST(GeomEvaluation, CachedClassifiersFollowModelChanges) {
  Model m;
  int v = m.brick(2, 2, 2);
  EXPECT_EQ(m.classify_point(v, {0, 0, 0}), PointClass::In);
  Projection ip = m.surface_interior_point(6);
  EXPECT_EQ(m.classify_uv(6, ip.u, ip.v), PointClass::In);
  auto uv0 = m.surface_uv(6, {1, 0.5, 0.5});
  m.move({v}, {10, 0, 0});
  EXPECT_EQ(m.classify_point(v, {0, 0, 0}), PointClass::Out);
  EXPECT_EQ(m.classify_point(v, {10, 0, 0}), PointClass::In);
  auto uv1 = m.surface_uv(6, {11, 0.5, 0.5});
  EXPECT_NEAR(distance(m.surface_point(6, uv1[0], uv1[1]), {11, 0.5, 0.5}), 0, 1e-9);
  (void)uv0;
  m.webcut({v}, Plane::axis_plane(Axis::X, 10));
  EXPECT_EQ(m.classify_point(v, {9.5, 0, 0}), PointClass::Out);  // now in the other piece
  EXPECT_EQ(m.classify_point(2, {9.5, 0, 0}), PointClass::In);
  m.compress_ids();
  EXPECT_EQ(m.classify_point(2, {9.5, 0, 0}), PointClass::In);
  expect_valid(m);
}

TEST(GeomEvaluation, PcurvesOfMergedCurvesOnEveryFaceOfBothVolumes) {
  Model m;
  m.cylinder(10, 3);
  m.webcut({1}, Plane::axis_plane(Axis::Z, 1), {.imprint = false, .merge = true});
  m.webcut({1, 2}, Plane::axis_plane(Axis::X, 0.5), {.imprint = true, .merge = true});
  ASSERT_EQ(m.count(EntityType::Volume), 4);
  int checked = 0;
  for (int v : m.ids(EntityType::Volume))
    for (int s : m.volume_surfaces(v))
      for (const auto& loop : m.surface_loops(s))
        for (const CurveUse& u : loop) {
          auto r = m.curve_parameter_range(u.curve);
          for (double f : {0.1, 0.5, 0.9}) {
            double t = r[0] + f * (r[1] - r[0]);
            auto uv = m.curve_uv_on_surface(u.curve, s, t, u.forward);
            EXPECT_NEAR(distance(m.surface_point(s, uv[0], uv[1]), m.curve_point(u.curve, t)), 0, 1e-7)
                << "surface " << s << " curve " << u.curve;
            ++checked;
          }
        }
  EXPECT_GT(checked, 100);
  expect_valid(m);
}
