#include "detail/surface_domain.hpp"

#include <numbers>

namespace hexloom::surfmesh::detail {

SurfaceDomain::SurfaceDomain(const geom::Model& model, int surface) : model_(&model), surface_(surface) {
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
  const auto kind = model.surface_kind(surface);
  const bool elementary = kind == geom::SurfaceKind::Cylinder || kind == geom::SurfaceKind::Cone ||
                          kind == geom::SurfaceKind::Sphere || kind == geom::SurfaceKind::Torus;
  (void)elementary;
  u_period_ = model.surface_u_period(surface);
  v_period_ = model.surface_v_period(surface);
  su_ = std::max(1e-12, norm(su));
  sv_ = std::max(1e-12, norm(sv));
  if (dot(cross(su, sv), n_) < 0) sv_ = -sv_;
}

Vec2 SurfaceDomain::to2d(const Vec3& p) const {
  if (planar_) {
    Vec3 d = p - origin_;
    return {hexloom::dot(d, e1_), hexloom::dot(d, e2_)};
  }
  auto uv = model_->surface_uv(surface_, p);
  return {uv[0] * su_, uv[1] * sv_};
}

Vec2 SurfaceDomain::to2d_near(const Vec3& p, Vec2 near) const {
  Vec2 q = to2d(p);
  auto shift = [](double& x, double ref, double period) {
    if (period <= 0) return;
    x += period * std::round((ref - x) / period);
  };
  shift(q.x, near.x, u_period_ * su_);
  shift(q.y, near.y, v_period_ * std::abs(sv_));
  return q;
}

Vec2 SurfaceDomain::uv_to2d(double u, double v) const {
  if (planar_) return to2d(model_->surface_point(surface_, u, v));
  return {u * su_, v * sv_};
}

Vec3 SurfaceDomain::to3d(Vec2 q) const {
  if (planar_) return origin_ + e1_ * q.x + e2_ * q.y;
  return model_->surface_point(surface_, q.x / su_, q.y / sv_);
}

Vec3 SurfaceDomain::normal(Vec2 q) const {
  if (planar_) return n_;
  return model_->surface_normal(surface_, q.x / su_, q.y / sv_);
}

Vec3 SurfaceDomain::project(const Vec3& p) const {
  if (planar_) return to3d(to2d(p));
  return model_->project_to_surface(surface_, p).point;
}

}  // namespace hexloom::surfmesh::detail
