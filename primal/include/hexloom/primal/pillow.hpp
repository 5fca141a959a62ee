#pragma once
/// @file pillow.hpp
/// Pillowing (Mitchell & Tautges, "Pillowing doublets: refining a mesh to ensure that faces share at
/// most one edge", IMR 1995): insert one layer of hexes between a shrink set S and its boundary dS
/// (the faces between S and the rest of the mesh, plus S's faces on the mesh boundary). Every node of
/// dS is duplicated, the copies go to S's hexes and move inward, and each face of dS gets a new hex
/// joining it to its copy. Also: detection of the doublets pillowing removes.
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/smooth_options.hpp"

namespace hexloom::primal {

struct PillowOptions {
  double depth = 0.4;        ///< copies move inward by depth * mean edge length of dS at the node
  bool smooth = true;        ///< shape-smooth (untangling first if needed) all non-boundary nodes afterwards
  SmoothOptions smoothing;   ///< used when smooth (mesh boundary fixed unless set to slide)
  /// CUBIT's `through`: S's mesh-boundary faces on these surfaces (a face is on surface s when one of its
  /// nodes is owned by surface s) are left out of dS, so the pillow layer passes through the surface; the
  /// copies of nodes there move in the surface (tangentially; exact for planar surfaces) and own it.
  std::vector<int> through_surfaces;
};

struct PillowResult {
  Status status;                ///< Failed (mesh unchanged) when dS is non-manifold or S is empty
  std::size_t new_hexes = 0;    ///< = number of faces of dS
  std::size_t new_nodes = 0;    ///< = number of nodes of dS
  SmoothResult smoothing;
};

/// Pillow the shrink set `shrink` (hex ids; duplicates ignored). Node ids 0..n-1 and hex ids are kept;
/// new nodes and hexes are appended. Transactional: on failure the mesh is left unchanged.
PillowResult pillow(HexMesh& m, std::span<const HexId> shrink, const PillowOptions& opt = {});

/// Options of doublet detection.
struct DoubletOptions {
  /// Two boundary faces of one hex sharing an edge are "on one flat patch" when their normals differ by
  /// less than this angle (degrees), or when they lie on the same surface (node owners) and the shared
  /// edge is not on a curve.
  double flat_angle_deg = 30.0;
};

/// Where a mesh needs pillowing.
struct DoubletReport {
  std::vector<HexId> flat_boundary_hexes;           ///< hexes with two faces on one flat boundary patch
  std::vector<std::pair<HexId, HexId>> face_pairs;  ///< hex pairs sharing two or more faces
  [[nodiscard]] bool empty() const { return flat_boundary_hexes.empty() && face_pairs.empty(); }
  [[nodiscard]] std::string to_string() const;
};
DoubletReport find_doublets(const HexMesh& m, const DoubletOptions& opt = {});

/// Pillow the whole mesh (shrink set = all hexes, as CUBIT's weave workflow did) when find_doublets
/// reports something. @return status Ok with new_hexes = 0 when nothing was needed.
PillowResult auto_pillow(HexMesh& m, const PillowOptions& opt = {}, const DoubletOptions& dopt = {});

}  // namespace hexloom::primal
