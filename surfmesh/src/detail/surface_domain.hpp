#pragma once
/// @file surface_domain.hpp
/// Internal: the 2-D domain a surface is meshed in. Planes use an orthonormal frame (exact, isometric);
/// other surfaces use (u,v) scaled by the metric at the face centre and flipped if needed so that the
/// 2-D orientation (counter-clockwise) agrees with the surface normal of geom::Model::surface_normal.
/// Sphere faces use an azimuthal equidistant projection about the face's mean direction instead, so
/// poles and seams are not boundaries (seams are then not meshed); a face covering the whole sphere
/// is `closed_sphere()` and is meshed as a cubed sphere, or with scheme pave as two paved domes
/// (detail/sphere_pave.hpp). Paved sphere faces within about a hemisphere use the conformal
/// stereographic domain of sphere_cap() instead.
/// Cone faces that reach their apex (a degenerate edge, `frustum ... top 0`) are developed (unrolled)
/// isometrically into a circular sector: the apex is the origin, the seam its two straight sides.
#include <array>
#include <cmath>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"

namespace hexloom::surfmesh::detail {

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
};
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
/// Signed area of a closed polygon (shoelace formula), positive when counter-clockwise.
inline double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}
/// Length of a closed polygon.
inline double closed_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (std::size_t i = 0; i < p.size(); ++i) l += norm(p[(i + 1) % p.size()] - p[i]);
  return l;
}

class SurfaceDomain {
 public:
  SurfaceDomain(const geom::Model& model, int surface);
  [[nodiscard]] int surface() const { return surface_; }
  [[nodiscard]] bool planar() const { return planar_; }
  /// Composite surface whose members are not in one plane (geom/composite.hpp): meshed projected to its mean
  /// plane; 2-D = the projection, 3-D = the point of the members that projects there (surfmesh/src/composite_domain.cpp).
  [[nodiscard]] bool projected() const { return projected_; }
  /// Sphere mode: 2-D coordinates come from 3-D points (no pcurves), seams are not boundaries.
  [[nodiscard]] bool sphere() const { return sphere_; }
  [[nodiscard]] bool closed_sphere() const { return closed_sphere_; }
  /// A closed face without curves that is not a sphere (an ellipsoid: a sphere scaled unevenly is a B-spline face
  /// with a hidden seam and two poles; any egg-like free-form face): meshed as a cubed sphere on the ellipsoid of its
  /// box, each node projected onto the face (cubed_sphere). sphere_center() is the box centre, ovoid_axes() the
  /// box's half sizes, sphere_sense() +1 when the normal points away from the centre.
  [[nodiscard]] bool closed_ovoid() const { return closed_ovoid_; }
  [[nodiscard]] const Vec3& ovoid_axes() const { return axes_; }
  [[nodiscard]] const Vec3& sphere_center() const { return origin_; }
  [[nodiscard]] double sphere_radius() const { return radius_; }
  /// +1 when the surface normal points away from the sphere centre.
  [[nodiscard]] int sphere_sense() const { return sense_; }
  /// The domain of the cap of this sphere about `pole` (a direction from the centre): the same surface,
  /// not closed, projected about `pole` (used to pave a whole sphere as two domes), azimuthal
  /// equidistant (2-D radius R theta) or, with `stereographic`, the conformal stereographic projection
  /// from the opposite pole (2-D radius 2 R tan(theta / 2); angles are kept, lengths scaled by
  /// 1 / cos^2(theta / 2) = 1 + (r / 2R)^2). Only for sphere() domains.
  [[nodiscard]] SurfaceDomain sphere_cap(const Vec3& pole, bool stereographic = false) const;
  [[nodiscard]] bool stereographic() const { return stereographic_; }
  /// Direction from the centre about which a sphere face is projected (the centre of its 2-D domain).
  [[nodiscard]] Vec3 sphere_axis() const { return n_ * static_cast<double>(sense_); }
  /// Developed cone mode: the face is a cone reaching its apex (the origin of the 2-D domain).
  [[nodiscard]] bool cone_apex() const { return cone_; }
  /// Geom vertex at the apex (a hidden, negative id), 0 if not a cone with apex.
  [[nodiscard]] int apex_vertex() const { return apex_vertex_; }
  [[nodiscard]] const Vec3& apex() const { return apex_; }
  [[nodiscard]] bool u_periodic() const { return u_period_ > 0; }
  [[nodiscard]] bool v_periodic() const { return v_period_ > 0; }
  /// Periods in 2-D units.
  [[nodiscard]] double u_period_2d() const { return au_.on ? au_.s_period : u_period_ * su_; }
  [[nodiscard]] double v_period_2d() const { return av_.on ? av_.s_period : v_period_ * std::abs(sv_); }
  /// The face's (u, v) are mapped to 2-D through the arc length along each parameter (averaged across the face)
  /// instead of one scale at the centre: a B-spline or other free-form face whose parameter speed varies by more
  /// than MetricAxis::kNonUniform along u (resp. v). @return whether that axis is on.
  [[nodiscard]] bool u_metric() const { return au_.on; }
  [[nodiscard]] bool v_metric() const { return av_.on; }

  /// 2-D coordinate along one parameter: its arc length from the start, as a table of (parameter, length) pairs,
  /// periodic or extended linearly past its ends.
  struct MetricAxis {
    static constexpr double kNonUniform = 1.3;  ///< max / min of the mean parameter speed that turns an axis on
    bool on = false;
    double t0 = 0, period = 0, s_period = 0;  ///< table start; parameter period and its length (periodic axes)
    std::vector<double> t, s;                 ///< increasing, s[0] = 0
    [[nodiscard]] double map(double x) const;
    [[nodiscard]] double inverse(double y) const;
  };
  /// 2-D coordinates of a point on (or near) the surface; periodic coordinates are shifted by whole
  /// periods to lie closest to `near` when given.
  [[nodiscard]] Vec2 to2d(const Vec3& p) const;
  [[nodiscard]] Vec2 to2d_near(const Vec3& p, Vec2 near) const;
  /// 2-D coordinates of surface parameters (u,v) (planes: through the 3-D point).
  [[nodiscard]] Vec2 uv_to2d(double u, double v) const;
  /// Point of the surface at 2-D coordinates.
  [[nodiscard]] Vec3 to3d(Vec2 q) const;
  /// Surface normal (geom orientation) at 2-D coordinates.
  [[nodiscard]] Vec3 normal(Vec2 q) const;
  /// Surface normal at a point of the surface (a mesh node): normal(to2d(p)), without the composite domain's lift.
  [[nodiscard]] Vec3 normal_on(const Vec3& p) const;
  /// Closest point of the surface.
  [[nodiscard]] Vec3 project(const Vec3& p) const;

 private:
  const geom::Model* model_;
  int surface_;
  bool planar_ = false, sphere_ = false, closed_sphere_ = false, stereographic_ = false, projected_ = false;
  bool closed_ovoid_ = false;
  Vec3 axes_;
  void init_projected();
  [[nodiscard]] Vec3 projected_to3d(Vec2 q) const;
  double radius_ = 0;
  int sense_ = 1;
  Vec3 origin_, e1_, e2_, n_;
  double su_ = 1, sv_ = 1, u_period_ = 0, v_period_ = 0;
  MetricAxis au_, av_;  // when on: 2-D x = au_.map(u), y = sign(sv_) av_.map(v)
  void init_metric_axes(const geom::UVBox& b);
  [[nodiscard]] Vec2 from_uv(double u, double v) const;
  [[nodiscard]] std::array<double, 2> to_uv(Vec2 q) const;
  // developed cone: 2-D = rho (cos a, sigma sin a), rho = |v - v_apex| dv_, a = k (u - u_mid)
  bool cone_ = false;
  int apex_vertex_ = 0;
  Vec3 apex_;
  double v_apex_ = 0, dv_ = 1, k_ = 1, u_mid_ = 0, vsign_ = 1, sigma_ = 1;
  [[nodiscard]] std::array<double, 2> cone_uv(Vec2 q) const;
};

}  // namespace hexloom::surfmesh::detail
