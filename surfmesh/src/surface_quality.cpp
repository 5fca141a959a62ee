/// Surface mesh quality (P. M. Knupp, "Achieving finite element mesh quality via optimization of the
/// Jacobian matrix norm and associated quantities", IJNME 48, 2000; Verdict definitions).
#include "hexloom/surfmesh/surface_quality.hpp"

#include <algorithm>
#include <cmath>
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
  // the surface normal at a node (nodes lie on the surface: their projection is well posed), once per node; zero where
  // the surface has none (a cone's apex: the normal OCCT gives there is that of one generator)
  std::map<std::uint32_t, Vec3> node_normal;
  // on a face of no special domain (not planar, spherical, composite or a cone) the normal and the distance to the face
  // come from one projection of the node (each was one before: half the measure's time on B-spline faces)
  const bool generic = !dom.planar() && !dom.sphere() && !dom.projected() && !dom.cone_apex();
  std::map<std::uint32_t, double> node_distance;
  const GeomRef apex = dom.cone_apex() ? GeomRef::vertex(dom.apex_vertex()) : GeomRef{};
  auto normal_at = [&](NodeId id, const Vec3& p) {
    auto [it, fresh] = node_normal.try_emplace(id.v);
    if (fresh && dom.cone_apex() && mesh.node_owner(id) == apex) it->second = Vec3{};
    else if (fresh) {
      Vec3 n;
      if (generic) {
        const geom::Projection pr = model.project_to_surface(surface, p);
        n = model.surface_normal(surface, pr.u, pr.v);
        node_distance[id.v] = pr.distance;
      } else {
        n = dom.normal_on(p);
      }
      const double l = norm(n);
      it->second = std::isfinite(l) && l > 0 ? n * (1 / l) : Vec3{};
    }
    return it->second;
  };
  for (const Quad& quad : it->second) {
    std::array<Vec3, 4> p;
    Vec3 c;
    for (int k = 0; k < 4; ++k) {
      p[k] = mesh.position(quad[k]);
      c += p[k] * 0.25;
      ++valence[quad[k].v];
    }
    // spheres: the radial direction (a 2-D round trip is ill-conditioned near the antipode of the domain's axis);
    // other curved faces: the mean of the normals at the quad's corners. The normal at the projection of the quad's
    // centroid was used before, but a centroid can lie off the face by more than the face is wide (Gmsh's pipe demo:
    // quads 0.69 long on a fillet strip 0.03 wide of radius 0.02 bent along the pipe, their centroids 0.04 off it),
    // and its projection then lands round the fillet's cylinder, 70 degrees from the quad's own normal: min SJ 0.27
    // for quads whose corner angles are all above 54 degrees (the independent quadcheck.py: 0.81). The corners lie on
    // the surface, so their normals are well posed
    Vec3 n;
    if (dom.planar()) n = dom.normal({});
    else if (dom.sphere()) n = normalized(c - dom.sphere_center()) * static_cast<double>(dom.sphere_sense());
    else {
      for (int k = 0; k < 4; ++k) n += normal_at(quad[k], p[k]);
      if (norm(n) > 1e-6) n = normalized(n);
      else n = dom.normal(dom.to2d(c));
    }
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
    const auto known = node_distance.find(n);
    const double d = known != node_distance.end() ? known->second : distance(dom.project(mesh.position(id)), mesh.position(id));
    q.max_distance_to_surface = std::max(q.max_distance_to_surface, d);
  }
  return q;
}

}  // namespace hexloom::surfmesh
