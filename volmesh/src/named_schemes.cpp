// The dispatch of the schemes users name (named_schemes.hpp) and what they share.
#include "named_schemes.hpp"

#include <fmt/format.h>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"

namespace hexloom::volmesh::detail {

bool is_named_scheme(VolumeScheme s) {
  switch (s) {
    case VolumeScheme::Tetprimitive:
    case VolumeScheme::Sphere:
    case VolumeScheme::Submap:
    case VolumeScheme::Polyhedron:
    case VolumeScheme::Tetmesh: return true;
    default: return false;
  }
}

double volume_mesh_size(const geom::Model& model, const surfmesh::MeshSpecs& specs, int v) {
  if (auto it = specs.volumes.find(v); it != specs.volumes.end()) {
    if (it->second.size) return *it->second.size;
    if (it->second.auto_factor) return surfmesh::auto_size(model, *it->second.auto_factor);
    if (it->second.intervals) {
      double len = 0;
      const auto curves = model.volume_curves(v);
      for (int c : curves) len += model.curve_length(c);
      if (!curves.empty()) return len / static_cast<double>(curves.size()) / *it->second.intervals;
      // no curves (a whole sphere): the interval count over a quarter of the great circle
      const BBox b = model.bbox(geom::EntityType::Volume, v);
      return 3.14159265358979 / 4 * b.size().x / *it->second.intervals;
    }
  }
  for (int f : model.volume_surfaces(v))
    if (auto it = specs.surfaces.find(f); it != specs.surfaces.end() && it->second.size) return *it->second.size;
  if (specs.default_size) return *specs.default_size;
  return surfmesh::auto_size(model);
}

NamedSchemeResult mesh_named_scheme(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v,
                                    VolumeScheme s, const SchemeOptions& options) {
  // a hex scheme cannot use a triangulated surface (CUBIT would need pyramids there)
  if (s != VolumeScheme::Tetmesh)
    for (int f : model.volume_surfaces(v))
      if (mesh.surface_tris.count(f))
        throw MeshError(fmt::format("volume {}: surface {} is meshed with triangles (trimesh or a tet-meshed neighbour); "
                                    "a hex scheme needs quads there (delete its mesh, or use scheme tetmesh)",
                                    v, f));
  switch (s) {
    case VolumeScheme::Tetprimitive: return tetprimitive_volume(model, mesh, specs, v);
    case VolumeScheme::Sphere: return sphere_volume(model, mesh, specs, v, options);
    case VolumeScheme::Submap: return submap_volume(model, mesh, specs, v);
    case VolumeScheme::Tetmesh: return tetmesh_volume(model, mesh, specs, v);
    case VolumeScheme::Polyhedron:
      throw MeshError(fmt::format("volume {}: scheme polyhedron (CUBIT's primitive for a volume whose vertices each join "
                                  "three surfaces) is not available in hexloom; use tetprimitive for four three-sided "
                                  "surfaces, map or submap for boxes, or auto (sweep, weave, fill)",
                                  v));
    default: break;
  }
  throw MeshError(fmt::format("volume {}: not a named scheme", v));
}

std::unordered_map<std::uint32_t, NodeId> start_from_boundary(const geom::Model& model, const ModelMesh& mesh, int v,
                                                              NamedSchemeResult& r) {
  r.boundary = surfmesh::volume_boundary_quads(model, mesh, v, r.l2g);
  std::unordered_map<std::uint32_t, NodeId> g2l;
  for (NodeId l : id_range<NodeId>(r.boundary.num_nodes())) {
    r.hexes.add_node(r.boundary.position(l), r.boundary.node_owner(l));
    g2l[r.l2g[l.idx()].v] = l;
  }
  return g2l;
}

}  // namespace hexloom::volmesh::detail
