#pragma once
/// @file curve_mesher.hpp
/// Curve sizing (CUBIT interval/size inheritance) and curve meshing by arc length on the true curve.
#include <map>
#include <optional>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"

namespace hexloom::surfmesh {

/// The interval count a curve asks for before matching.
struct CurveTarget {
  int curve = 0;
  double target = 1;   ///< real-valued wish (length / size, or a soft count)
  bool fixed = false;  ///< hard interval (or already meshed): matching may not change it
  int min = 1;         ///< lower bound for matching (e.g. the seam of a cone apex face needs 3)
  /// Lower bound from thin-section sizing (length / gap): it holds through the matching equalities (a chamfer ring
  /// next to the rim would otherwise vote the rim's count back down); the surface mesher drops it when it makes the
  /// matching infeasible.
  int thin_min = 0;
  /// Lower bound from chord sizing (chord_intervals() at sagitta_limit()): like thin_min, it holds through the matching
  /// equalities (a cylinder's circles opposite its seam's neighbours) and is dropped with it when the matching is
  /// infeasible.
  int chord_min = 0;
  /// The target comes from an automatic size (size auto, or no size): the grading of paved faces may raise it.
  bool automatic = false;
};

/// Automatic size at a CUBIT size factor (1 fine .. 10 coarse, default 5):
/// factor/5 * (sum of the lengths of all curves of the model / number of curves) / 4, so that at
/// factor 5 an average curve gets about 4 intervals.
/// @pre factor > 0
double auto_size(const geom::Model& model, double factor = 5.0);

/// Total turning of a curve's tangent in radians (0 for lines; 2 pi for a full circle), from 32 samples.
double curve_turning(const geom::Model& model, int curve);

/// The chord error (sagitta) allowed on the curves of volume v by `specs.volume_tolerance` f: 1.5 f V / A, V the
/// volume, A the area of its non-planar faces (faceting all of them at sagitta s cuts off about 2/3 s A); infinity
/// when f is 0, the volume has no non-planar face or no positive measure.
double sagitta_limit(const geom::Model& model, const MeshSpecs& specs, int volume);

/// A size asked for and whether it is automatic (`size auto`, or no size at all): only automatic sizes follow the
/// curvature rules (curvature_intervals(), curvature_spacing()).
struct SizeRequest {
  double size = 1;
  bool automatic = false;
};

/// CUBIT's size of some owners of an entity in one table (its surfaces, or its volumes): the mean of the sizes they set
/// (each owner: an explicit size, else a count as `extent` / count when extent > 0, else an automatic size at its
/// factor), automatic when any of them is automatic; nullopt when none sets one. Counts are ignored when extent is 0
/// (the callers that apply counts first).
std::optional<SizeRequest> owners_size(const geom::Model& model, const std::map<int, SurfaceSpec>& table,
                                       const std::vector<int>& owners, double extent = 0);

/// The size when no owner sets one: `specs.default_size` (explicit, so not refined by curvature), else the automatic
/// size at factor 5.
SizeRequest fallback_size(const geom::Model& model, const MeshSpecs& specs);

/// The chord error (sagitta) allowed at a radius of curvature r on the curves of `volumes`, or inside their faces when
/// `two_way` (faces that may curve both ways: the bilinear quads of a sphere lie below it by 4/3 of their edges'
/// sagitta on average, a cylinder's strips by 2/3, so half of it): the least sagitta_limit() of the volumes, but no
/// less than the sagitta a solid of revolution of radius r needs for the tolerance f, 0.75 f r (0.25 f r two-way). The
/// floor bounds thin walls: their V / A is half the wall, but the chords of a wall's two sides cancel (a tube faceted
/// with n chords a circle keeps the fraction n sin(2 pi / n) / 2 pi of its volume, as a solid cylinder does, whatever
/// the wall), so a tube of radius 10 and wall 0.1 gets the 26 intervals a circle of a solid cylinder, not 257.
/// Infinity when the tolerance is off, r is not finite and positive, or no volume bounds it.
double chord_sagitta(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes, double r,
                     bool two_way = false);

/// The interval counts the curvature rules ask of an automatic size on a curve (or a sweep path) of length `length`
/// turning `turn` radians on `volumes`: `specs.arc_intervals` per quarter turn (0 when off), and the chord count
/// chord_intervals() at chord_sagitta() of the mean radius length / turn (0 when the tolerance is off or nothing
/// bounds it).
struct CurvatureIntervals {
  int quarter_turn = 0;
  int chord = 0;
  int count() const { return quarter_turn > chord ? quarter_turn : chord; }
};
CurvatureIntervals curvature_intervals(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes,
                                       double length, double turn);

/// The spacing the same rules allow across a face of radius of curvature r (the schemes that set a face's interior
/// spacing themselves): a quarter circle over `specs.arc_intervals`, and the arc of one chord of chord_sagitta(r,
/// two_way); infinity when neither applies (r infinite, both rules off).
double curvature_spacing(const geom::Model& model, const MeshSpecs& specs, const std::vector<int>& volumes, double r,
                         bool two_way);

/// Intervals a curve of length `length` turning `turn` radians needs so that its chords deviate at most `sagitta`
/// from it: the mean radius r = length / turn, each interval turning at most 2 acos(1 - sagitta / r). 1 for a
/// straight curve or a sagitta of r or more. @pre sagitta > 0
int chord_intervals(double length, double turn, double sagitta);

/// The smallest distance (from 13 samples per curve) between a curve and the other loops of its faces (infinity when
/// its faces have one loop): the thin section the curve's size should not exceed. Rings between two loops of arcs
/// (circles, ellipses) do not count: scheme auto meshes a thin one with the hole scheme. @param[out] width if given
/// and the gap is finite: the mean width (2 area / perimeter) of the face where the gap is.
double curve_gap(const geom::Model& model, int curve, double* width = nullptr);

/// Requested intervals of a curve, by priority: a hard or soft curve count; a curve size; a count set
/// on a surface of the curve (max over them), then on a volume; the mean size of the surfaces that set
/// one, else of the volumes (CUBIT's averaging); `default_size`; the automatic size. A meshed curve is
/// fixed at its current count (owners_size(), fallback_size()). Automatic sizes (size auto, or no size) follow
/// curvature (curvature_intervals() of the curve's turn, curve_turning(); the chord count is also a lower bound for the
/// matching, chord_min), and thin sections (a size
/// of at most curve_gap() when that gap is at least 1 / `specs.thin_section_refine` of the size; a narrower gap in a
/// face at least twice as wide on average, a neck, gives that limit as the size).
CurveTarget curve_target(const geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs, int curve);

/// Arc-length positions (0..length, both ends included) of the n+1 nodes of a curve: equal spacing, or
/// geometric spacing with ratio `bias_factor` starting at the start vertex (or the end vertex when
/// `from_end`).
/// @pre n >= 1, length > 0
std::vector<double> curve_node_lengths(double length, int n, double bias_factor = 1.0, bool from_end = false);

/// Arc-length positions of the n+1 nodes of a dual-biased curve (`scheme dualbias factor f`): interval i
/// has length h0 * f^min(i, n-1-i), so the curve is symmetric, finest at both ends when f > 1.
/// @pre n >= 1, length > 0
std::vector<double> curve_node_lengths_dual(double length, int n, double bias_factor);

/// Mesh a curve with n intervals: vertex nodes are created if missing and reused otherwise; interior
/// nodes lie on the true curve at the arc lengths of curve_node_lengths(). No-op if already meshed
/// with n intervals. @throw MeshError if it is meshed with another count.
void mesh_curve(const geom::Model& model, ModelMesh& mesh, int curve, int n, const CurveSpec& spec = {});

/// Number of intervals of a meshed curve (nodes - 1), 0 if unmeshed.
int curve_intervals(const ModelMesh& mesh, int curve);

}  // namespace hexloom::surfmesh
