#include "detail/surface_domain.hpp"

#include "hexloom/surfmesh/surface_mesher.hpp"

#include <algorithm>
#include <numbers>

#include "hexloom/core/log.hpp"
#include "hexloom/geom/composite.hpp"

namespace hexloom::surfmesh {

bool bounded_by_seams_only(const geom::Model& model, int surface) {
  for (const auto& loop : model.surface_loops(surface))
    for (const auto& cu : loop)
      if (!model.curve_is_seam(cu.curve)) return false;
  return true;
}

}  // namespace hexloom::surfmesh

namespace hexloom::surfmesh::detail {

SurfaceDomain::SurfaceDomain(const geom::Model& model, int surface) : model_(&model), surface_(surface) {
  if (geom::is_composite(model, geom::EntityType::Surface, surface) && !geom::composite_planar(model, surface)) {
    init_projected();
    return;
  }
  const geom::UVBox b = model.surface_uv_bounds(surface);
  const double uc = 0.5 * (b.u0 + b.u1), vc = 0.5 * (b.v0 + b.v1);
  const double du = 1e-4 * std::max(1e-9, b.u1 - b.u0), dv = 1e-4 * std::max(1e-9, b.v1 - b.v0);
  Vec3 su = (model.surface_point(surface, uc + du, vc) - model.surface_point(surface, uc - du, vc)) / (2 * du);
  Vec3 sv = (model.surface_point(surface, uc, vc + dv) - model.surface_point(surface, uc, vc - dv)) / (2 * dv);
  n_ = model.surface_normal(surface, uc, vc);
  planar_ = model.surface_kind(surface) == geom::SurfaceKind::Plane;
  if (planar_) {
    origin_ = model.surface_point(surface, uc, vc);
    e1_ = normalized(su);
    e2_ = cross(n_, e1_);
    return;
  }
  if (model.surface_kind(surface) == geom::SurfaceKind::Sphere) {
    // centre and radius from two points and normals: p - R n is the centre for both
    Vec3 p1 = model.surface_point(surface, uc, vc), n1 = n_;
    Vec3 p2 = model.surface_point(surface, b.u0 + 0.3 * (b.u1 - b.u0), b.v0 + 0.35 * (b.v1 - b.v0));
    Vec3 n2 = model.surface_normal(surface, b.u0 + 0.3 * (b.u1 - b.u0), b.v0 + 0.35 * (b.v1 - b.v0));
    Vec3 dn = n1 - n2;
    double R = hexloom::dot(p1 - p2, dn) / std::max(1e-300, hexloom::dot(dn, dn));
    origin_ = p1 - n1 * R;
    radius_ = std::abs(R);
    sense_ = R > 0 ? 1 : -1;
    // mean direction of the face (area-weighted samples inside the trimmed face)
    Vec3 mean;
    std::vector<Vec3> dirs;
    const int K = 24;
    double sum_w = 0;
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) {
        double u = b.u0 + (b.u1 - b.u0) * (i + 0.5) / K, v = b.v0 + (b.v1 - b.v0) * (j + 0.5) / K;
        if (model.classify_uv(surface, u, v) == geom::PointClass::Out) continue;
        auto d = model.surface_derivatives(surface, u, v);
        double w = norm(cross(d[0], d[1]));
        const Vec3 dir = normalized(model.surface_point(surface, u, v) - origin_);
        mean += dir * w;
        sum_w += w;
        dirs.push_back(dir);
      }
    sphere_ = true;
    // a whole sphere: no boundary but seams (a zone symmetric about its equator also has a mean of about 0)
    closed_sphere_ = bounded_by_seams_only(model, surface);
    // the projection axis: the mean direction, unless a coordinate axis keeps the face closer to it (the
    // projection is singular at the antipode of the axis, which must stay off the face: an equatorial zone's
    // mean is about 0 and any axis in its equator plane has its antipode on the face)
    auto spread = [&](const Vec3& a) {
      double c = 1;
      for (const Vec3& d : dirs) c = std::min(c, hexloom::dot(d, a));
      return c;  // cosine of the largest angle from a
    };
    Vec3 axis = norm(mean) > 1e-9 * std::max(1e-300, sum_w) ? normalized(mean) : Vec3{0, 0, 1};
    if (!closed_sphere_ && norm(mean) < 0.5 * sum_w) {
      double best = spread(axis);
      for (Vec3 c : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}})
        if (double sc = spread(c); sc > best + 1e-6) best = sc, axis = c;
    }
    n_ = axis * static_cast<double>(sense_);
    Vec3 t = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    e1_ = normalized(cross(t, axis));
    e2_ = cross(axis, e1_) * static_cast<double>(sense_);
    return;
  }
  u_period_ = model.surface_u_period(surface);
  v_period_ = model.surface_v_period(surface);
  if (model.surface_kind(surface) != geom::SurfaceKind::Cone && model.surface_kind(surface) != geom::SurfaceKind::Torus &&
      (u_period_ > 0 || v_period_ > 0) && model.surface_singularities(surface).size() == 2) {
    // no curve but seams, and two poles: the face is a sphere's topology closed on itself (an ellipsoid's B-spline
    // face: a hidden seam, two poles; a torus has no pole)
    const bool curveless = bounded_by_seams_only(model, surface);
    const BBox box = model.bbox(geom::EntityType::Surface, surface);
    const Vec3 half = box.size() * 0.5;
    if (curveless && half.x > 0 && half.y > 0 && half.z > 0) {
      // the cubed sphere's nodes are rays from the box centre projected onto the face and its quads are oriented
      // away from the centre: only for a face star-shaped about it, checked on a grid of its normals (a kidney
      // shape is not; it keeps the domain of other faces and its error)
      const Vec3 c = box.center();
      int sense = 0;
      bool star = true;
      constexpr int K = 12;
      for (int i = 0; i < K && star; ++i)
        for (int j = 0; j < K && star; ++j) {
          const double u = b.u0 + (b.u1 - b.u0) * (i + 0.5) / K, v = b.v0 + (b.v1 - b.v0) * (j + 0.5) / K;
          const double d = hexloom::dot(model.surface_normal(surface, u, v), model.surface_point(surface, u, v) - c);
          const int sg = d > 1e-9 * half.x ? 1 : d < -1e-9 * half.x ? -1 : 0;
          if (sg == 0 || (sense != 0 && sg != sense)) star = false;
          sense = sg;
        }
      if (star) {
        closed_ovoid_ = true;
        origin_ = c;
        axes_ = half;
        radius_ = (half.x + half.y + half.z) / 3;
        sense_ = sense;
      }
    }
  }
  su_ = std::max(1e-12, norm(su));
  sv_ = std::max(1e-12, norm(sv));
  if (dot(cross(su, sv), n_) < 0) sv_ = -sv_;
  const geom::SurfaceKind kind = model.surface_kind(surface);
  if (kind == geom::SurfaceKind::BSpline || kind == geom::SurfaceKind::Other) init_metric_axes(b);
  if (kind == geom::SurfaceKind::Cone ||
      ((kind == geom::SurfaceKind::BSpline || kind == geom::SurfaceKind::Other) && v_period_ == 0)) {
    // a face reaching an apex: a degenerate u-line at v = v_apex (cones; on elliptic and other B-spline
    // cones the development is only approximately isometric)
    for (const geom::SurfaceSingularity& sg : model.surface_singularities(surface)) {
      if (std::abs(sg.v1 - sg.v0) > 1e-9 * std::max(1.0, std::abs(sg.v0))) continue;
      const Vec3 pc = model.surface_point(surface, uc, vc);
      const double rho = norm(pc - sg.point);
      if (rho <= 0 || norm(sv) <= 0) break;
      cone_ = true;
      apex_ = sg.point;
      apex_vertex_ = sg.vertex;
      v_apex_ = sg.v0;
      dv_ = norm(sv);
      k_ = std::min(1.0, norm(su) / rho);  // sin of the half angle: the developed sector spans 2 pi k
      u_mid_ = uc;
      vsign_ = vc > v_apex_ ? 1.0 : -1.0;
      const double tau = dot(cross(su, sv), n_) < 0 ? -1.0 : 1.0;
      sigma_ = -tau * vsign_;
      u_period_ = v_period_ = 0;  // the seam is a pair of straight boundary sides of the sector
      au_.on = av_.on = false;
      break;
    }
  }
}

SurfaceDomain SurfaceDomain::sphere_cap(const Vec3& pole, bool stereographic) const {
  SurfaceDomain d = *this;
  d.closed_sphere_ = false;
  d.stereographic_ = stereographic;
  const Vec3 axis = normalized(pole);
  d.n_ = axis * static_cast<double>(sense_);
  const Vec3 t = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  d.e1_ = normalized(cross(t, axis));
  d.e2_ = cross(axis, d.e1_) * static_cast<double>(sense_);
  return d;
}

std::array<double, 2> SurfaceDomain::cone_uv(Vec2 q) const {
  const double rho = std::sqrt(q.x * q.x + q.y * q.y);
  const double a = std::atan2(sigma_ * q.y, q.x);
  return {u_mid_ + a / k_, v_apex_ + vsign_ * rho / dv_};
}

Vec2 SurfaceDomain::to2d(const Vec3& p) const {
  if (sphere_) {
    Vec3 d = normalized(p - origin_);
    Vec3 axis = n_ * static_cast<double>(sense_);
    double c = std::clamp(hexloom::dot(d, axis), -1.0, 1.0);
    double rho = stereographic_ ? 2 * radius_ * std::tan(0.5 * std::acos(c)) : radius_ * std::acos(c);
    double x = hexloom::dot(d, e1_), y = hexloom::dot(d, e2_);
    double l = std::sqrt(x * x + y * y);
    if (l < 1e-15) return {0, 0};
    return {rho * x / l, rho * y / l};
  }
  if (planar_ || projected_) {
    Vec3 d = p - origin_;
    return {hexloom::dot(d, e1_), hexloom::dot(d, e2_)};
  }
  if (cone_) {
    auto uv = model_->surface_uv(surface_, p);
    return uv_to2d(uv[0], uv[1]);
  }
  auto uv = model_->surface_uv(surface_, p);
  return from_uv(uv[0], uv[1]);
}

Vec2 SurfaceDomain::to2d_near(const Vec3& p, Vec2 near) const {
  Vec2 q = to2d(p);
  auto shift = [](double& x, double ref, double period) {
    if (period <= 0) return;
    x += period * std::round((ref - x) / period);
  };
  shift(q.x, near.x, u_period_2d());
  shift(q.y, near.y, v_period_2d());
  return q;
}

Vec2 SurfaceDomain::uv_to2d(double u, double v) const {
  if (planar_ || sphere_ || projected_) return to2d(model_->surface_point(surface_, u, v));
  if (cone_) {
    const double twopi = 2 * std::numbers::pi;
    // parameters wrapped by a period (projections); the seam sides u_mid -+ pi stay where they are
    while (u - u_mid_ > std::numbers::pi + 1e-9) u -= twopi;
    while (u_mid_ - u > std::numbers::pi + 1e-9) u += twopi;
    const double rho = std::abs(v - v_apex_) * dv_, a = k_ * (u - u_mid_);
    return {rho * std::cos(a), sigma_ * rho * std::sin(a)};
  }
  return from_uv(u, v);
}

Vec3 SurfaceDomain::to3d(Vec2 q) const {
  if (sphere_) {
    double rho = std::sqrt(q.x * q.x + q.y * q.y);
    Vec3 axis = n_ * static_cast<double>(sense_);
    if (rho < 1e-15) return origin_ + axis * radius_;
    double th = stereographic_ ? 2 * std::atan(rho / (2 * radius_)) : rho / radius_;
    Vec3 dir = (e1_ * (q.x / rho) + e2_ * (q.y / rho)) * std::sin(th) + axis * std::cos(th);
    return origin_ + dir * radius_;
  }
  if (planar_) return origin_ + e1_ * q.x + e2_ * q.y;
  if (projected_) return projected_to3d(q);
  if (cone_) {
    if (q.x * q.x + q.y * q.y == 0) return apex_;
    auto uv = cone_uv(q);
    return model_->surface_point(surface_, uv[0], uv[1]);
  }
  const auto uv = to_uv(q);
  return model_->surface_point(surface_, uv[0], uv[1]);
}

Vec3 SurfaceDomain::normal_on(const Vec3& p) const {
  if (planar_) return n_;
  if (projected_) {  // as normal(): the closest member's normal, or the mean one where that member stands edge-on
    const Vec3 m = geom::composite_normal_at(*model_, surface_, p);
    return hexloom::dot(m, n_) < std::cos(80.0 * std::numbers::pi / 180.0) ? n_ : m;
  }
  return normal(to2d(p));
}

Vec3 SurfaceDomain::normal(Vec2 q) const {
  if (planar_) return n_;
  if (projected_) {  // the closest member's normal, or the mean one where that member stands edge-on
    const Vec3 m = geom::composite_normal_at(*model_, surface_, to3d(q));
    return hexloom::dot(m, n_) < std::cos(80.0 * std::numbers::pi / 180.0) ? n_ : m;
  }
  if (sphere_) return normalized(to3d(q) - origin_) * static_cast<double>(sense_);
  if (cone_) {
    // the normal is undefined at the apex: take it a little way down the generator
    const double rho = std::sqrt(q.x * q.x + q.y * q.y), eps = 1e-6 / k_;
    if (rho < eps) q = rho > 0 ? q * (eps / rho) : Vec2{eps, 0};
    auto uv = cone_uv(q);
    return model_->surface_normal(surface_, uv[0], uv[1]);
  }
  const auto uv = to_uv(q);
  return model_->surface_normal(surface_, uv[0], uv[1]);
}

Vec3 SurfaceDomain::project(const Vec3& p) const {
  if (planar_) return to3d(to2d(p));
  if (sphere_) return origin_ + normalized(p - origin_) * radius_;
  return model_->project_to_surface(surface_, p).point;
}

double SurfaceDomain::MetricAxis::map(double x) const {
  double k = 0;
  if (period > 0) {
    k = std::floor((x - t0) / period);
    x -= k * period;
  }
  const double y = x - t0;
  double out;
  if (y <= 0) out = s[1] / (t[1] - t[0]) * y;
  else if (x >= t.back()) out = s.back() + (s.back() - s[s.size() - 2]) / (t.back() - t[t.size() - 2]) * (x - t.back());
  else {
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
    out = s[i] + (s[i + 1] - s[i]) * (x - t[i]) / (t[i + 1] - t[i]);
  }
  return out + k * s_period;
}

double SurfaceDomain::MetricAxis::inverse(double y) const {
  double k = 0;
  if (period > 0) {
    k = std::floor(y / s_period);
    y -= k * s_period;
  }
  double out;
  if (y <= 0) out = t0 + y * (t[1] - t[0]) / s[1];
  else if (y >= s.back()) out = t.back() + (y - s.back()) * (t.back() - t[t.size() - 2]) / (s.back() - s[s.size() - 2]);
  else {
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), y) - s.begin()) - 1;
    out = t[i] + (t[i + 1] - t[i]) * (y - s[i]) / (s[i + 1] - s[i]);
  }
  return out + k * period;
}

void SurfaceDomain::init_metric_axes(const geom::UVBox& b) {
  // the mean parameter speed |dP/du| across the face (7 lines of constant v), tabulated along u; the same for v. A
  // periodic axis is tabulated over one whole period from its bound. A coarse probe first: most faces are uniform.
  auto build = [&](bool along_u, int n, int across) {
    MetricAxis a;
    const double period = along_u ? u_period_ : v_period_;
    const double lo = along_u ? b.u0 : b.v0, hi = period > 0 ? lo + period : (along_u ? b.u1 : b.v1);
    const double olo = along_u ? b.v0 : b.u0, ohi = along_u ? b.v1 : b.u1;
    if (!(hi > lo)) return a;
    a.t0 = lo;
    a.period = period;
    std::vector<double> speed(n + 1);
    for (int i = 0; i <= n; ++i) {
      const double t = lo + (hi - lo) * i / n;
      double sum = 0;
      for (int j = 0; j < across; ++j) {
        const double o = olo + (ohi - olo) * (j + 0.5) / across;
        const auto d = along_u ? model_->surface_derivatives(surface_, t, o) : model_->surface_derivatives(surface_, o, t);
        sum += norm(along_u ? d[0] : d[1]);
      }
      speed[i] = sum / across;
      a.t.push_back(t);
    }
    const auto [mn, mx] = std::minmax_element(speed.begin(), speed.end());
    if (!(*mn > 1e-12 * std::max(1.0, *mx)) || *mx < MetricAxis::kNonUniform * *mn) return a;
    a.s.assign(n + 1, 0.0);
    for (int i = 1; i <= n; ++i) a.s[i] = a.s[i - 1] + 0.5 * (speed[i - 1] + speed[i]) * (a.t[i] - a.t[i - 1]);
    a.s_period = period > 0 ? a.s.back() : 0;
    a.on = true;
    if (n > 16)
      log::debug("surfmesh", "surface {}: the 2-D domain follows the arc length along {} (parameter speed {:.3g} to {:.3g})",
                 surface_, along_u ? "u" : "v", *mn, *mx);
    return a;
  };
  for (bool along_u : {true, false}) {
    MetricAxis& a = along_u ? au_ : av_;
    if (!build(along_u, 16, 5).on) continue;  // uniform enough: the centre scale
    a = build(along_u, 48, 7);
  }
}

Vec2 SurfaceDomain::from_uv(double u, double v) const {
  return {au_.on ? au_.map(u) : u * su_, av_.on ? (sv_ < 0 ? -1.0 : 1.0) * av_.map(v) : v * sv_};
}

std::array<double, 2> SurfaceDomain::to_uv(Vec2 q) const {
  return {au_.on ? au_.inverse(q.x) : q.x / su_, av_.on ? av_.inverse(sv_ < 0 ? -q.y : q.y) : q.y / sv_};
}

}  // namespace hexloom::surfmesh::detail
