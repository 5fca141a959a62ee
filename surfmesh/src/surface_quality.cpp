/// Surface mesh quality (P. M. Knupp, "Achieving finite element mesh quality via optimization of the
/// Jacobian matrix norm and associated quantities", IJNME 48, 2000; Verdict definitions).
#include "hexloom/surfmesh/surface_quality.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

#include "detail/surface_domain.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::surfmesh {

double quad_scaled_jacobian_about(const std::array<Vec3, 4>& p, const Vec3& n) {
  double m = 1.0;
  for (int c = 0; c < 4; ++c) {
    Vec3 a = p[(c + 1) % 4] - p[c], b = p[(c + 3) % 4] - p[c];
    double la = norm(a), lb = norm(b);
    if (la == 0 || lb == 0) return 0;
    m = std::min(m, dot(cross(a, b), n) / (la * lb));
  }
  return m;
}

SurfaceQuality surface_quality(const geom::Model& model, const ModelMesh& mesh, int surface) {
  auto it = mesh.surface_quads.find(surface);
  if (it == mesh.surface_quads.end()) throw MeshError(fmt::format("quality surface {}: surface is not meshed", surface));
  detail::SurfaceDomain dom(model, surface);
  SurfaceQuality q;
  q.surface = surface;
  q.quads = it->second.size();
  if (q.quads == 0) return q;
  q.min_scaled_jacobian = 1e300;
  q.min_shape = 1e300;
  std::map<std::uint32_t, int> valence;
  double sum_sj = 0, sum_shape = 0;
  for (const Quad& quad : it->second) {
    std::array<Vec3, 4> p;
    Vec3 c;
    for (int k = 0; k < 4; ++k) {
      p[k] = mesh.position(quad[k]);
      c += p[k] * 0.25;
      ++valence[quad[k].v];
    }
    // spheres: the radial direction (a 2-D round trip is ill-conditioned near the antipode of the domain's axis)
    Vec3 n = dom.planar()   ? dom.normal({})
             : dom.sphere() ? normalized(c - dom.sphere_center()) * static_cast<double>(dom.sphere_sense())
                            : dom.normal(dom.to2d(c));
    double sj = quad_scaled_jacobian_about(p, n);
    double sh = sj > 0 ? quality::quad_shape(p) : 0;
    if (sj <= 0) ++q.inverted;
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, sj);
    q.min_shape = std::min(q.min_shape, sh);
    sum_sj += sj;
    sum_shape += sh;
  }
  q.mean_scaled_jacobian = sum_sj / q.quads;
  q.mean_shape = sum_shape / q.quads;
  for (auto [n, val] : valence) {
    NodeId id(n);
    if (mesh.node_owner(id) == GeomRef::surface(surface)) {
      if (val != 4) ++q.irregular_nodes;
    }
    double d = distance(dom.project(mesh.position(id)), mesh.position(id));
    q.max_distance_to_surface = std::max(q.max_distance_to_surface, d);
  }
  return q;
}

}  // namespace hexloom::surfmesh
