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
  // closest point of the members to the plane point, then move along the plane until the projection is q. A plain
  // step (move by the 2-D error, project back) shrinks the error only by sin^2 of the members' tilt to the plane per
  // step, and asking for 1e-12 when the projection is good to 1e-7 made every call take all 20 steps, each a projection
  // onto every member (Gmsh's pipe demo: 5-7 s per composite face of 24 quads). The steps are corrected by a 2 x 2
  // Broyden estimate of how the projection answers a move in the plane, and stop at 1e-9 of the patch's extent.
  Vec3 s = model_->project_to_surface(surface_, origin_ + e1_ * q.x + e2_ * q.y).point;
  const double tol = 1e-9 * (1 + std::abs(q.x) + std::abs(q.y) + norm(s - origin_));
  double J[2][2] = {{1, 0}, {0, 1}};
  Vec2 cur = to2d(s);
  for (int it = 0; it < 12; ++it) {
    const Vec2 d = q - cur;
    if (norm(d) <= tol) break;
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    Vec2 step = d;
    if (std::abs(det) > 1e-3) step = {(J[1][1] * d.x - J[0][1] * d.y) / det, (J[0][0] * d.y - J[1][0] * d.x) / det};
    const Vec3 next = model_->project_to_surface(surface_, s + e1_ * step.x + e2_ * step.y).point;
    const Vec2 got = to2d(next), r = got - cur;
    if (norm(q - got) > norm(d)) {  // no better: back to a plain step from here on
      J[0][0] = J[1][1] = 1;
      J[0][1] = J[1][0] = 0;
      if (step.x == d.x && step.y == d.y) break;
      continue;
    }
    const double ss = dot(step, step);
    if (ss > 0) {  // Broyden: J += (r - J step) step^T / |step|^2
      const Vec2 e{r.x - (J[0][0] * step.x + J[0][1] * step.y), r.y - (J[1][0] * step.x + J[1][1] * step.y)};
      J[0][0] += e.x * step.x / ss;
      J[0][1] += e.x * step.y / ss;
      J[1][0] += e.y * step.x / ss;
      J[1][1] += e.y * step.y / ss;
    }
    s = next;
    cur = got;
  }
  return s;
}

}  // namespace hexloom::surfmesh::detail
