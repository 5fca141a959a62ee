// `mesh volume`: the session's schemes and settings go to volmesh::mesh_volumes in one call; its report is printed.
#include "volume_mesh.hpp"

#include "hexloom/core/log.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "registry.hpp"

namespace hexloom::journal::detail {

void mesh_volumes(Session& s, const std::vector<int>& volumes) {
  {
    std::vector<int> surfaces;
    for (int v : volumes)
      for (int f : s.model.volume_surfaces(v))
        if (!s.trimesh_surfaces.count(f)) surfaces.push_back(f);
    composite_before_meshing(s, surfaces);
  }
  std::vector<volmesh::VolumeRequest> requests;
  for (int v : volumes) {
    volmesh::VolumeRequest& rq = requests.emplace_back();
    rq.volume = v;
    if (auto it = s.volume_schemes.find(v); it != s.volume_schemes.end()) rq.scheme = it->second;
    if (auto it = s.scheme_options.find(v); it != s.scheme_options.end()) rq.scheme_options = it->second;
    if (auto it = s.sweep_surfaces.find(v); it != s.sweep_surfaces.end()) {
      rq.sweep_source = it->second[0];
      rq.sweep_target = it->second[1];
    }
  }
  volmesh::Options opts;
  opts.keep_invalid_mesh = s.keep_invalid_mesh;
  opts.fill.after_stall = s.fill_after_stall;
  opts.budgets.weave = s.budget_weave;
  opts.budgets.closure = s.budget_closure;
  opts.budgets.untangle = s.budget_untangle;
  opts.fill.keep_size = s.fill_keep_size;
  opts.fill.options.retry_below = s.fill_quality;
  opts.return_meshes = false;  // the hexes are in s.mesh
  // the report's messages are printed as they are made, between the surface mesher's lines
  opts.on_message = [](const volmesh::Message& m) { log::write(m.level, m.channel, m.text); };
  const volmesh::Result r = volmesh::mesh_volumes(s.model, s.mesh, s.specs, requests, opts);
  for (const volmesh::VolumeResult& vr : r.volumes)
    if (vr.weave) s.weaves[vr.report.volume] = vr.weave;
  r.rethrow_if_failed();
}

}  // namespace hexloom::journal::detail
