// Boundary-node projection onto the owning curve or surface (smoothing-notes.md §3, "project after each step").
#include "hexloom/primal/projector.hpp"

namespace hexloom::primal {

Projector geom_projector(const geom::Model& model, const HexMesh& mesh) {
  return [&model, &mesh](NodeId n, const Vec3& p) -> std::optional<Vec3> {
    GeomRef g = mesh.node_owner(n);
    if (g.dim == 1) return model.project_to_curve(g.id, p).point;
    if (g.dim == 2) return model.project_to_surface(g.id, p).point;
    return std::nullopt;
  };
}

}  // namespace hexloom::primal
