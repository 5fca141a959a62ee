#pragma once
/// @file tri_tet.hpp
/// Triangles and tets next to the hexes: `surface <ids> scheme trimesh` (TRI3 by splitting the surface's quad mesh
/// along the shorter diagonal of every quad, so that a triangulated surface shares its curve meshes with quad-meshed
/// neighbours) and the quality of tets (volume `scheme tetmesh` lives in mesh_volumes, scheme Tetmesh).
#include <array>
#include <vector>

#include "hexloom/core/vec3.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"

namespace hexloom::volmesh {

/// One line per surface triangulated.
struct TrimeshReport {
  int surface = 0;
  std::size_t tris = 0;
  std::size_t quads_split = 0;
};

/// Mesh the surfaces that are not meshed yet with triangles: their quad mesh (surfmesh, their own scheme and the
/// curves' intervals) with every quad split along its shorter diagonal into two TRI3, kept in
/// ModelMesh::surface_tris (the quads are not kept). Surfaces already meshed are skipped.
/// @throw MeshError / GeometryError as surfmesh::mesh_surfaces.
std::vector<TrimeshReport> trimesh_surfaces(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs,
                                            const std::vector<int>& surfaces);

/// The two triangles of a quad along its shorter diagonal (same orientation as the quad).
std::array<Tri, 2> split_quad(const ModelMesh& mesh, const Quad& q);

/// Mean-ratio shape of a tet (1 for the regular tet, 0 degenerate, negative inverted):
/// 12 (3 V)^(2/3) / (sum of the squared edge lengths), signed by V.
double tet_shape(const std::array<Vec3, 4>& x);

}  // namespace hexloom::volmesh
