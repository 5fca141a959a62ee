#pragma once
// Bench helper: the closed surface mesh of a journal's volume as `mesh volume` would make it, without meshing
// the volume. The journal's `mesh` and `export` lines are skipped.
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexloom/journal/session.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"

namespace hexloom::bench {

/// Run `path` (without its mesh/export lines), mesh the surfaces of `volume` and return their closed quad mesh.
/// @throw std::runtime_error when the journal cannot be read.
inline QuadMesh journal_volume_surface(const std::string& path, int volume) {
  journal::Session s;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("mesh", 0) == 0 || line.rfind("export", 0) == 0) continue;
    s.execute_line(line);
  }
  surfmesh::mesh_volume_surfaces(s.model, s.mesh, s.specs, {volume});
  std::vector<NodeId> l2g;
  return surfmesh::volume_boundary_quads(s.model, s.mesh, volume, l2g);
}

}  // namespace hexloom::bench
