// Boundary-node projection onto the owning curve or surface (smoothing-notes.md §3, "project after each step").
#include "hexloom/primal/projector.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace hexloom::primal {

namespace {
/// The last foot (u, v) of each surface node on its surface: the next projection of that node starts from it
/// (Model::project_to_surface_near, a Newton step instead of a global search: B-spline faces of real parts cost a
/// scan of their sample grid per global search, and a smoothing sweep projects every sliding node many times). Shared
/// by the copies of one projector; the lock makes it safe to call from several threads.
struct FootCache {
  std::mutex lock;
  std::unordered_map<std::uint32_t, std::pair<int, geom::Projection>> foot;  // node -> (surface id, its last foot)
};

std::optional<Vec3> project_on_owner(const geom::Model& model, GeomRef g, NodeId n, const Vec3& p, FootCache& cache) {
  if (g.dim == 1) return model.project_to_curve(g.id, p).point;
  if (g.dim != 2) return std::nullopt;
  std::optional<geom::Projection> hint;
  {
    std::lock_guard<std::mutex> l(cache.lock);
    if (auto it = cache.foot.find(n.v); it != cache.foot.end() && it->second.first == g.id) hint = it->second.second;
  }
  const geom::Projection pr = hint ? model.project_to_surface_near(g.id, p, *hint) : model.project_to_surface(g.id, p);
  std::lock_guard<std::mutex> l(cache.lock);
  cache.foot[n.v] = {g.id, pr};
  return pr.point;
}
}  // namespace

Projector geom_projector(const geom::Model& model, const HexMesh& mesh) {
  auto cache = std::make_shared<FootCache>();
  return [&model, &mesh, cache](NodeId n, const Vec3& p) {
    return project_on_owner(model, mesh.node_owner(n), n, p, *cache);
  };
}

Projector geom_projector(const geom::Model& model, const QuadMesh& surface) {
  auto cache = std::make_shared<FootCache>();
  return [&model, &surface, cache](NodeId n, const Vec3& p) -> std::optional<Vec3> {
    if (n.idx() >= surface.num_nodes()) return std::nullopt;
    return project_on_owner(model, surface.node_owner(n), n, p, *cache);
  };
}

}  // namespace hexloom::primal
