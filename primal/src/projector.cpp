// Boundary-node projection onto the owning curve or surface (smoothing-notes.md §3, "project after each step").
#include "hexloom/primal/projector.hpp"

namespace hexloom::primal {

namespace {
std::optional<Vec3> project_on_owner(const geom::Model& model, GeomRef g, const Vec3& p) {
  if (g.dim == 1) return model.project_to_curve(g.id, p).point;
  if (g.dim == 2) return model.project_to_surface(g.id, p).point;
  return std::nullopt;
}
}  // namespace

Projector geom_projector(const geom::Model& model, const HexMesh& mesh) {
  return [&model, &mesh](NodeId n, const Vec3& p) { return project_on_owner(model, mesh.node_owner(n), p); };
}

Projector geom_projector(const geom::Model& model, const QuadMesh& surface) {
  return [&model, &surface](NodeId n, const Vec3& p) -> std::optional<Vec3> {
    if (n.idx() >= surface.num_nodes()) return std::nullopt;
    return project_on_owner(model, surface.node_owner(n), p);
  };
}

}  // namespace hexloom::primal
