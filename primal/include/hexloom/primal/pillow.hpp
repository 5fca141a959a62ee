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

/// Which hexes auto_pillow shrinks.
enum class PillowScope {
  Local,  ///< the hexes that need it (doublets), grown ring by ring until their boundary is a manifold
  Whole,  ///< every hex of the mesh (CUBIT's `pillow volume`)
};

struct PillowOptions {
  double depth = 0.4;        ///< copies move inward by depth * mean edge length of dS at the node
  bool smooth = true;        ///< shape-smooth (untangling first if needed) all non-boundary nodes afterwards
  SmoothOptions smoothing;   ///< used when smooth (mesh boundary fixed unless set to slide)
  /// CUBIT's `through`: S's mesh-boundary faces on these surfaces (a face is on surface s when one of its
  /// nodes is owned by surface s) are left out of dS, so the pillow layer passes through the surface; the
  /// copies of nodes there move in the surface (tangentially; exact for planar surfaces) and own it.
  std::vector<int> through_surfaces;
  /// auto_pillow only: shrink set. Local = the doublet hexes plus `local_rings` rings of hexes sharing a node
  /// with them; when that set's boundary is not a manifold it grows by one more ring (at most
  /// `max_extra_rings` times) before falling back to the whole mesh. Whole is the default: where a local
  /// pillow layer ends on the boundary, the rim hexes split a flat boundary angle between two hexes, and on
  /// the curved test shapes the whole-boundary pillow gives the higher minimum and mean scaled Jacobian
  /// (bench/primal/curved_pipeline.cpp; figures in docs/primal.md).
  PillowScope scope = PillowScope::Whole;
  int local_rings = 0;
  int max_extra_rings = 3;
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
/// `faces`: the face matching of `m` when the caller has it (else it is computed).
DoubletReport find_doublets(const HexMesh& m, const DoubletOptions& opt = {}, const FaceMatching* faces = nullptr);

/// Pillow where find_doublets reports something: the whole mesh (PillowScope::Whole, the default, as
/// CUBIT's weave workflow did) or only around the doublet hexes (PillowScope::Local).
/// @return status Ok with new_hexes = 0 when nothing was needed.
/// `faces`: the face matching of `m` when the caller has it (its doublet search then matches no faces).
PillowResult auto_pillow(HexMesh& m, const PillowOptions& opt = {}, const DoubletOptions& dopt = {},
                         const FaceMatching* faces = nullptr);

/// The hexes of `seeds` plus `rings` rings of hexes sharing a node with them (sorted, unique).
std::vector<HexId> grow_hex_set(const HexMesh& m, std::span<const HexId> seeds, int rings);

}  // namespace hexloom::primal
