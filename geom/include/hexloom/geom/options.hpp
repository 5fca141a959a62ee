#pragma once
/// @file options.hpp
/// Plain value types and option structs of the geometry commands (no OCCT types). See docs/geometry.md for the
/// mapping from journal commands to geom::Model methods.
#include <cmath>
#include <string>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::geom {

/// A coordinate axis, as in `about x`, `xplane`, `reflect y`.
enum class Axis { X, Y, Z };

/// Unit vector of an axis.
inline Vec3 axis_vector(Axis a) {
  return a == Axis::X ? Vec3{1, 0, 0} : (a == Axis::Y ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
}

/// Portion of a sphere: each of x/y/z is +1 (`xpositive`), -1 (`xnegative`) or 0 (both halves).
struct SphereOptions {
  double inner_radius = 0;  ///< `inner radius r`: hollow sphere when > 0 (must be < radius)
  int x = 0, y = 0, z = 0;  ///< +1 keep the positive half-space only, -1 the negative, 0 keep both
  bool delete_portion = false;  ///< `delete`: remove the portion given by x/y/z instead of keeping it
};

/// Options shared by move / rotate / reflect / scale.
struct TransformOptions {
  bool copy = false;            ///< `copy`: transform a copy (new body, new ids); the originals stay
  bool include_merged = false;  ///< `include_merged`: also transform every volume merged (transitively) with the given ones
};

/// Options of subtract / unite / intersect.
struct BooleanOptions {
  bool keep = false;       ///< `keep`: keep every input; results get new ids
  bool keep_tool = false;  ///< `keep_tool` (subtract only): keep the tools, the blank is replaced
  bool imprint = false;    ///< `imprint` (subtract only): imprint the result with the kept tools
  /// unite only: the result takes the lowest input id instead of the next free id (the issue asks for the
  /// next free id, the default; set this for the older CUBIT behaviour "Updated volume 1").
  bool unite_keeps_lowest_id = false;
};

/// A plane: point + unit normal. Builders mirror the journal forms of `webcut ... plane`.
struct Plane {
  Vec3 point;
  Vec3 normal{0, 0, 1};
  /// `plane xplane|yplane|zplane offset d`: the plane axis = d, normal along +axis.
  static Plane axis_plane(Axis a, double offset = 0) {
    Vec3 n = axis_vector(a);
    return {n * offset, n};
  }
  /// `plane normal nx ny nz offset d`: points p with dot(n̂, p) = d.
  static Plane general(const Vec3& normal, double offset = 0) {
    Vec3 n = normalized(normal);
    return {n * offset, n};
  }
  /// `plane vertex v1 v2 v3`: the plane through three points, normal (b-a) x (c-a).
  static Plane from_points(const Vec3& a, const Vec3& b, const Vec3& c) {
    return {a, normalized(cross(b - a, c - a))};
  }
  /// A plane through a point with the given normal.
  static Plane through(const Vec3& point, const Vec3& normal) { return {point, normalized(normal)}; }
  /// `rotate <angle> about x|y|z [center cx cy cz]`: rotate the plane by angle_deg about an axis through center.
  [[nodiscard]] Plane rotated(double angle_deg, Axis about, const Vec3& center = {}) const {
    return rotated(angle_deg, axis_vector(about), center);
  }
  /// Rotate about an arbitrary axis direction through center (right-hand rule).
  [[nodiscard]] Plane rotated(double angle_deg, const Vec3& axis, const Vec3& center = {}) const {
    const double a = angle_deg * M_PI / 180.0;
    const Vec3 k = normalized(axis);
    auto rot = [&](const Vec3& v) {
      return v * std::cos(a) + cross(k, v) * std::sin(a) + k * (dot(k, v) * (1 - std::cos(a)));
    };
    return {center + rot(point - center), rot(normal)};
  }
};

/// Options of webcut.
struct WebcutOptions {
  bool imprint = false;  ///< `imprint`: imprint all resulting volumes (pieces and volumes the plane missed) together
  bool merge = false;    ///< `merge`: merge the coincident surfaces/curves/vertices of all resulting volumes
};

/// CAD file formats of import/export.
enum class CadFormat { Auto, Step, Iges, Brep };

struct ImportOptions {
  CadFormat format = CadFormat::Auto;  ///< Auto: from the extension (.step/.stp, .iges/.igs, .brep/.brp)
  bool heal = true;                    ///< `heal` (default) / `noheal`: ShapeFix solids, sew loose faces into solids
};

struct ImportResult {
  std::vector<int> volumes;  ///< new volume ids, in file order
  std::vector<int> bodies;   ///< new body ids
  std::string unit;          ///< length unit declared in the file ("MM", "INCH", "M", ...; "" for BREP)
  double unit_to_mm = 1;     ///< millimetres per file unit
  int unused_faces = 0;      ///< faces that could not be made part of a solid (sheet bodies are not supported)
};

struct ExportOptions {
  CadFormat format = CadFormat::Auto;
  bool overwrite = false;  ///< `overwrite`: replace an existing file; without it an existing file is an error
  /// Unit label written to STEP/IGES for the model's numbers (no conversion). "" = the model unit (MM if none).
  std::string unit;
  /// IGES only: write trimmed surfaces (type 144, what most CAD systems send) instead of B-rep solids (186).
  bool iges_surfaces = false;
};

/// Point against volume classification.
enum class PointClass { In, On, Out };

/// A degenerate edge of a face (sphere pole, cone apex): one 3D point, a segment in UV.
struct SurfaceSingularity {
  Vec3 point;
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;  ///< the UV segment that maps to `point`
  int vertex = 0;                         ///< vertex id at the point (may be a hidden, negative id)
};

}  // namespace hexloom::geom
