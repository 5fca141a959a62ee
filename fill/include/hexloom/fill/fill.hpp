#pragma once
/// @file fill.hpp
/// The guaranteed fill of a closed quad surface by tet dicing (CUBIT's THex construction): every quad is split
/// into two triangles, the enclosed region is tetrahedralized keeping those triangles, and every tet is diced
/// into four hexes. The result is a valid all-hex mesh for any closed, non-self-intersecting surface of any
/// genus and any quad count (parity does not matter), but its boundary is not the input: every input quad is
/// replaced by the six quads of its two diced triangles (docs/fill.md).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "hexloom/fill/tets.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"

namespace hexloom::fill {

struct FillOptions {
  TetOptions tets;
  /// Shape smoothing of the interior nodes after dicing (boundary fixed; never inverts a valid hex).
  bool smooth = true;
  /// Sweeps of the condition-number smoother before the worst-element pass, at most; it stops after the first sweep
  /// that lowers the energy by less than smooth_rel_tolerance. Measured (bench/fill, docs/fill.md): on the plate with
  /// a hole the sweeps lower the energy by 8.5, 2.3, 0.85, 0.38, 0.19 % and after the worst-element pass 2 or 3 sweeps
  /// give the minimum and mean of 5 at half the smoothing time; on the cone (r1.5 h3 at 0.4) every sweep counts
  /// (energy 29,322 -> 12,895 in 5): 2 sweeps end at min SJ 0.229, 5 at 0.286.
  int smooth_sweeps = 5;
  double smooth_rel_tolerance = 0.01;
  /// Per input quad, the diagonal to split it along: 1 for (q0, q2), 0 for (q1, q3), -1 (or no entry) to choose
  /// (split_on_02). Two volumes that share a surface split its quads alike, so that their diced boundaries conform.
  std::vector<signed char> split;
  /// A fill of a model volume (volmesh::fill_whole_volume) whose minimum scaled Jacobian is below `retry_below` is
  /// made again with finer tets inside (TetOptions::size_factor times each of `retry_size_factors` in turn, while the
  /// minimum stays below), keeping the fill with the highest minimum; not when the first fill has more than
  /// `retry_max_tets` tets. Measured (docs/fill.md): a shaft with a keyway, whose worst hexes are corners of coarse
  /// tets at the keyway's concave edges, 0.156 -> 0.219 through the CLI (2,720 -> 6,528 hexes); most small shapes'
  /// tets do not change (Netgen keeps their interior at the surface's size). volmesh also compares, below this floor,
  /// a fill from surfaces meshed at twice the size with one from the surfaces at the size asked for (`set fill
  /// quality <sj>|off`; off is minus infinity: no fill is below it).
  double retry_below = 0.2;
  std::vector<double> retry_size_factors{0.6, 0.4};
  std::size_t retry_max_tets = 100000;
  /// No retry either when the first fill's minimum is at least this share of the boundary's bound
  /// (FillReport::boundary_bound): finer tets inside cannot lift a minimum that the surface quads set.
  double retry_bound_share = 0.8;
  /// Move each boundary triangle's centroid node to where its three diced quads have the best worst corner
  /// (place_face_nodes).
  bool place_face_nodes = true;
};

struct FillReport {
  std::string construction = "tet dicing";
  std::size_t surface_quads = 0, triangles = 0, tets = 0, hexes = 0, boundary_quads = 0;
  std::size_t sharp_points = 0;  ///< surface points whose tets were remade from their surface edges (open_sharp_vertices)
  double seconds_tets = 0, seconds_dice = 0, seconds_smooth = 0;
  double min_scaled_jacobian = 0, mean_scaled_jacobian = 0;
  /// Mean ratio of the tets (1 regular, 0 flat), minimum and mean: the dicing inherits their shape.
  double tet_min_quality = 0, tet_mean_quality = 0;
  std::size_t inverted = 0;  ///< hexes with a non-positive scaled Jacobian
  /// New boundary nodes kept short of their surface or curve because projecting them there inverted a hex (volmesh).
  std::size_t pulled_back = 0;
  std::size_t face_nodes_moved = 0;  ///< triangle centroids moved by place_face_nodes
  /// volmesh: no fill with finer tets was made because the boundary bounds the minimum (retry_bound_share)
  bool retry_skipped_by_bound = false;
  /// The smallest |sine| of a corner angle of the fill's boundary quads (boundary_corner_bound): no hex on the
  /// boundary, and so no fill of this boundary, has a scaled Jacobian above it.
  double boundary_bound = 1.0;
  /// FillOptions::retry_below: the fills made again with finer tets, the size factor of the one kept (1 when the first)
  /// and the first fill's minimum scaled Jacobian.
  int retries = 0;
  double tet_size_factor = 1.0;
  double first_min_scaled_jacobian = 0;
};

/// A node of the diced boundary that is not an input node: the midpoint of input edge (a, b) (a quad edge or
/// the diagonal that split `quad`), or the centroid of one of the two triangles of `quad`.
struct BoundaryNode {
  NodeId node;
  QuadId quad;              ///< input quad it lies in (for a quad edge: one of its two quads)
  NodeId a, b;              ///< for an edge midpoint: the edge's input nodes; invalid for a centroid
  std::array<NodeId, 3> tri{};  ///< for a centroid: its triangle's input nodes; invalid for an edge midpoint
  bool on_quad_edge = false;  ///< the edge is an edge of the input surface (not a diagonal)
};

struct FillResult {
  /// Nodes 0..n-1 are the input surface's nodes (same ids, same positions); the others follow.
  HexMesh hexes;
  /// The boundary of `hexes` (same node ids): six quads per input quad, in input order.
  QuadMesh boundary;
  std::vector<QuadId> boundary_source;  ///< input quad of each boundary quad
  std::vector<BoundaryNode> boundary_nodes;
  std::vector<bool> split02;  ///< per input quad: split along (q0, q2) (else (q1, q3))
  FillReport report;
};

/// The smallest |sine| of a corner angle over the quads of `boundary`: an upper bound of the scaled Jacobian of every
/// hex that has one of these quads as a face (a hex's corner on a face has two of its three edges in the face, so
/// its scaled Jacobian is at most the sine of the face's angle there). 1 for an empty mesh; 0 at a degenerate corner.
double boundary_corner_bound(const QuadMesh& boundary);

/// Each boundary triangle's node (its centroid after the dicing) moved, within the triangle's plane and at least 0.1
/// from every side in barycentric terms, to where the smallest corner sine of its three diced quads is largest (a grid
/// search): on a right triangle the centroid's worst corner has a sine of 3/5, nearer the right angle it has more. A
/// move is kept when the hexes using the node stay valid and their worst does not drop below min(0.3, its old value);
/// `r.boundary` follows. Returns the number of nodes moved.
std::size_t place_face_nodes(FillResult& r);

/// Whether a fill with finer tets inside may raise this fill's minimum (FillOptions::retry_below, retry_max_tets,
/// retry_bound_share): below the floor, not too big, and not already near the bound its boundary quads set.
bool finer_tets_may_help(const FillReport& rep, const FillOptions& opts);

/// Why a fill is or is not made again with finer tets (the clauses of finer_tets_may_help, in that order).
enum class Retry { MayHelp, AboveFloor, TooBig, BoundedBySurface };
Retry retry_verdict(const FillReport& rep, const FillOptions& opts);

/// Whether a fill with finer tets (`finer`) is kept instead of `kept`: its minimum reaches min(0.2,
/// FillOptions::retry_below), or closes at least half of the gap from `kept`'s minimum to it. Finer tets cost about (1 / size factor)^3 as many
/// hexes; a gain short of that (gmsh_simple4's volume 3: 0.005 -> 0.019 for 15 times the hexes) is not worth them.
bool finer_fill_is_kept(const FillReport& kept, const FillReport& finer, const FillOptions& opts);

/// Projecting the new boundary nodes onto curved surfaces can invert hexes where the surface curves against the
/// facets (a thin wedge between a cylinder and a plane cut through it: gmsh_simple4's volume 3), and the untangler
/// then degenerates them. The dicing before the projection is valid (the dicing of valid tets), so each new boundary
/// node of an inverted hex (`first` + i, `flat[i]` where the dicing put it, `movable[i]` unless a neighbour's fill
/// fixed it) is pulled back towards `flat`, halving its offset each round and all the way from the sixth, until no
/// hex is inverted or nearly so (below half its unprojected scaled Jacobian and 0.1). Such nodes stay off the surface by a fraction of the facets' sagitta; the sliding smoother moves
/// them back onto it where that inverts nothing. Returns the number of nodes pulled back.
std::size_t pull_back_inverting_projections(HexMesh& hm, std::size_t first, const std::vector<Vec3>& flat,
                                            const std::vector<bool>& movable);

/// Set the report's min / mean scaled Jacobian and inverted count from `hexes` (primal::mesh_summary).
void set_quality(FillReport& rep, const HexMesh& hexes);

/// Split of a quad into two triangles: true for the diagonal (q0, q2), false for (q1, q3); the one whose two
/// triangles are closer to equilateral and less folded.
bool split_on_02(const QuadMesh& s, QuadId q);

/// Fill the region enclosed by `surface` (closed, outward, no self-intersection; several components and any
/// genus allowed). Throws MeshError when the surface is open, non-manifold or inconsistently oriented (check_valid's
/// first finding, naming the edge) or the tet mesher refuses it (naming crossing quads, when it finds some).
FillResult fill_by_tet_dicing(const QuadMesh& surface, const FillOptions& opts = {});

}  // namespace hexloom::fill
