// The 2-D domain of a composite surface whose members are not in one plane (SurfaceDomain::projected()): the
// members are projected to the patch's mean plane (geom refuses patches that fold there, composite.hpp), and a 2-D
// point goes back to the point of the members that projects onto it.
#include <cmath>

#include "detail/surface_domain.hpp"
#include "hexloom/geom/composite.hpp"

namespace hexloom::surfmesh::detail {

void SurfaceDomain::init_projected() {
  projected_ = true;
  n_ = geom::composite_normal(*model_, surface_);
  origin_ = model_->surface_interior_point(geom::composite_members(*model_, geom::EntityType::Surface, surface_).front()).point;
  const Vec3 t = std::abs(n_.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1_ = normalized(cross(t, n_));
  e2_ = cross(n_, e1_);
}

Vec3 SurfaceDomain::projected_to3d(Vec2 q) const {
  // closest point of the members to the plane point, then move along the plane until the projection is q
  Vec3 s = model_->project_to_surface(surface_, origin_ + e1_ * q.x + e2_ * q.y).point;
  const double scale = 1e-12 * (1 + std::abs(q.x) + std::abs(q.y));
  for (int it = 0; it < 20; ++it) {
    const Vec2 d = q - to2d(s);
    if (norm(d) <= scale) break;
    s = model_->project_to_surface(surface_, s + e1_ * d.x + e2_ * d.y).point;
  }
  return s;
}

}  // namespace hexloom::surfmesh::detail
