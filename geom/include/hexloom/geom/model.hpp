#pragma once
/// @file model.hpp
/// The geometry model: OpenCASCADE solids behind CUBIT-style integer ids. No OCCT type appears in
/// this header; the rest of hexloom sees ids and plain queries (the meshers' interface).
///
/// Ids: each entity type (body, volume, surface, curve, vertex) has its own id space starting at 1.
/// A body holds one or more volumes; primitives create one body with one volume of the same id.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/core/vec3.hpp"

namespace hexloom::geom {

enum class EntityType { Body = 4, Volume = 3, Surface = 2, Curve = 1, Vertex = 0 };
std::string to_string(EntityType t);

/// Surface kinds as far as meshers care.
enum class SurfaceKind { Plane, Cylinder, Cone, Sphere, Torus, BSpline, Other };
enum class CurveKind { Line, Circle, Ellipse, BSpline, Other };

/// A curve used by a surface loop, in the loop's direction.
struct CurveUse {
  int curve = 0;
  bool forward = true;  ///< true when the loop runs from the curve's start vertex to its end vertex
};

struct UVBox { double u0 = 0, u1 = 0, v0 = 0, v1 = 0; };

/// Closest-point projection onto a surface or curve.
struct Projection {
  Vec3 point;
  double u = 0, v = 0;  ///< surface (u,v), or curve parameter in u
  double distance = 0;
};

class Model {
 public:
  Model();
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// Remove everything; ids restart at 1.
  void reset();

  // ---- creation (each returns the new volume id) ----
  /// Brick centred at the origin. Surface ids 1 +z, 2 -z, 3 -y, 4 -x, 5 +y, 6 +x.
  int brick(double x, double y, double z);

  // ---- topology ----
  [[nodiscard]] std::vector<int> ids(EntityType t) const;
  [[nodiscard]] bool exists(EntityType t, int id) const;
  /// Surfaces bounding a volume, in id order.
  [[nodiscard]] std::vector<int> volume_surfaces(int volume) const;
  /// Curves of a volume / surface, vertices of a volume / surface / curve (sorted ids).
  [[nodiscard]] std::vector<int> volume_curves(int volume) const;
  [[nodiscard]] std::vector<int> surface_curves(int surface) const;
  [[nodiscard]] std::vector<int> volume_vertices(int volume) const;
  [[nodiscard]] std::vector<int> surface_vertices(int surface) const;
  /// Start and end vertex of a curve (equal for a closed curve).
  [[nodiscard]] std::array<int, 2> curve_vertices(int curve) const;
  /// Volumes a surface bounds (two after a merge), surfaces a curve bounds, curves at a vertex.
  [[nodiscard]] std::vector<int> surface_volumes(int surface) const;
  [[nodiscard]] std::vector<int> curve_surfaces(int curve) const;
  [[nodiscard]] std::vector<int> vertex_curves(int vertex) const;
  /// Loops of a surface, outer loop first; each loop counter-clockwise about the surface normal.
  /// Seam curves of periodic faces appear twice (once each way); degenerate curves are left out.
  [[nodiscard]] std::vector<std::vector<CurveUse>> surface_loops(int surface) const;
  /// +1 when the surface's normal (as returned by surface_normal) points out of the volume, -1 if into it.
  [[nodiscard]] int surface_sense(int surface, int volume) const;
  /// The body that holds a volume.
  [[nodiscard]] int volume_body(int volume) const;

  // ---- measures ----
  [[nodiscard]] double volume_measure(int volume) const;
  [[nodiscard]] double surface_area(int surface) const;
  [[nodiscard]] double curve_length(int curve) const;
  [[nodiscard]] BBox bbox(EntityType t, int id) const;
  [[nodiscard]] BBox model_bbox() const;

  // ---- evaluation (the meshers' interface) ----
  [[nodiscard]] Vec3 vertex_position(int vertex) const;
  [[nodiscard]] CurveKind curve_kind(int curve) const;
  /// Point at arc length s from the curve's start vertex (0 <= s <= length).
  [[nodiscard]] Vec3 curve_point_at_length(int curve, double s) const;
  /// Arc length from the start vertex to the closest point of the curve to p.
  [[nodiscard]] double curve_length_at_point(int curve, const Vec3& p) const;
  [[nodiscard]] Projection project_to_curve(int curve, const Vec3& p) const;
  [[nodiscard]] SurfaceKind surface_kind(int surface) const;
  [[nodiscard]] UVBox surface_uv_bounds(int surface) const;
  [[nodiscard]] Vec3 surface_point(int surface, double u, double v) const;
  /// Unit normal at (u,v), oriented as the face is used in its first volume (outward there).
  [[nodiscard]] Vec3 surface_normal(int surface, double u, double v) const;
  /// Closest point on the (trimmed) surface; u is normalised into the face's UV range on periodic faces.
  [[nodiscard]] Projection project_to_surface(int surface, const Vec3& p) const;
  /// UV of a point on the surface (fast inverse; handles periodic and singular surfaces).
  [[nodiscard]] std::array<double, 2> surface_uv(int surface, const Vec3& p) const;
  [[nodiscard]] bool surface_u_periodic(int surface) const;
  [[nodiscard]] bool surface_v_periodic(int surface) const;
  /// Interior angle (radians) of a surface loop at a vertex, measured on the surface.
  [[nodiscard]] double vertex_angle(int surface, int vertex) const;

  /// Opaque access for geom-internal code (the OCCT shapes). Not usable outside geom/.
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexloom::geom
