#pragma once
/// @file specs.hpp
/// Mesh-density and scheme requests for curves, surfaces and volumes (CUBIT's interval, size and
/// scheme commands), and the per-surface report of a meshing run.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace hexloom::surfmesh {

/// Surface meshing schemes. Auto picks Map, Submap or Pave from the surface's corners (CUBIT rules);
/// Circle (an O-grid for faces bounded by one closed loop: disks, caps) and Hole (a polar mapped mesh of
/// spokes and rings for faces bounded by two loops: plates with a hole, annuli) are only used when asked for.
enum class Scheme { Auto, Map, Submap, Pave, Circle, Hole };
std::string_view to_string(Scheme s);
/// Parse "auto", "map", "submap", "pave", "circle", "hole" (case-insensitive). @return nullopt for anything else.
std::optional<Scheme> parse_scheme(std::string_view word);

/// CUBIT vertex types used by corner picking (`surface <s> vertex <v> type end|side|corner|reversal`).
enum class VertexType { End, Side, Corner, Reversal };
std::string_view to_string(VertexType t);

/// Request on one curve (`curve <c> interval <n>`, `curve <c> size <s>`, `curve <c> scheme bias ...`).
struct CurveSpec {
  std::optional<int> intervals;  ///< `curve c interval n`
  bool hard = false;             ///< true for `curve c interval n` (hard), false for soft counts
  std::optional<double> size;    ///< `curve c size s`
  /// `curve c scheme bias factor f [start vertex v]`: each interval is f times the previous one,
  /// starting at `bias_start_vertex` (the curve's start vertex if unset). Unset = `scheme equal`.
  std::optional<double> bias_factor;
  std::optional<int> bias_start_vertex;
  /// `curve c scheme dualbias factor f`: intervals grow by f from both ends towards the middle
  /// (fine at both vertices); uses `bias_factor`.
  bool dual_bias = false;
};

/// Request on a surface or a volume (`surface s scheme pave`, `volume v size 2`, `surface s interval 4`).
/// Interval counts and sizes reach the owned curves as *soft* requests.
struct SurfaceSpec {
  Scheme scheme = Scheme::Auto;
  std::optional<int> intervals;
  std::optional<double> size;
  /// `{volume|surface} ... size auto factor f` (1 fine .. 10 coarse).
  std::optional<double> auto_factor;
  /// Overrides of the vertex types used by corner picking (vertex id -> type). Surfaces only.
  std::map<int, VertexType> vertex_types;
};

/// Everything the journal has set. Keys are geometry ids.
struct MeshSpecs {
  std::map<int, CurveSpec> curves;
  std::map<int, SurfaceSpec> surfaces;
  std::map<int, SurfaceSpec> volumes;
  /// Size for curves nothing else sizes (`set auto size default`); if unset, the automatic size at
  /// factor 5 (see auto_size()).
  std::optional<double> default_size;
  /// Curvature sizing of the automatic sizes (`size auto`, or no size at all): a curve gets at least this many
  /// intervals per quarter turn of its tangent (a fillet or a small hole gets enough intervals; a full circle
  /// 4 x this); 0 turns it off. Explicit sizes and counts are left as they are.
  int arc_intervals = 2;
  /// Chord sizing of the automatic sizes (`set auto size volume tolerance <f>`): a curved curve gets intervals enough
  /// that faceting the curved faces of each of its volumes at its chord error (sagitta) would cut off or add at most
  /// this fraction of the volume: sagitta <= 1.5 f V / A (V the volume, A the area of its non-planar faces; a chord
  /// of sagitta s cuts off 2/3 s of area per unit length), so large curved faces get fine and small fillets and holes
  /// keep the arc_intervals rule. 0 turns it off.
  double volume_tolerance = 0.01;
  /// Thin-section sizing of the automatic sizes: a curve closer to another loop of one of its faces than the size
  /// (a bolt hole near a rim) gets the gap as its size when the gap is at least size / thin_section_refine (a
  /// narrower gap is a sliver or a thin ring, left to virtual topology and the hole scheme); 1 (or less) turns it
  /// off.
  double thin_section_refine = 4;
  /// Scales the advancing front's CPU budget on a face (0.5 s plus 3 ms per expected quad; `set budget pave <f>`):
  /// past it a warning names the surface and the budget, and the indirect method meshes the face.
  double pave_budget = 1;
};

/// One line of `mesh surface` output.
struct SurfaceMeshReport {
  int surface = 0;
  Scheme scheme_used = Scheme::Auto;
  /// For paved surfaces, how: "advancing front" or "indirect fallback"; for circle surfaces the
  /// layout, "centre 4x4, 2 rings"; for hole surfaces "24 spokes, 3 rings" (empty otherwise).
  std::string method;
  int circle_a = 0, circle_b = 0;  ///< circle: the centre patch is circle_a x circle_b quads
  int circle_rings = 0;            ///< circle: rings of (boundary intervals) quads around the patch
  int hole_spokes = 0;             ///< hole: spokes (the intervals of each loop) = quads per ring
  int hole_rings = 0;              ///< hole: rings of quads between the two loops
  std::size_t quads = 0;
  double min_scaled_jacobian = 0;   ///< measured against the surface normal (negative = inverted)
  double mean_scaled_jacobian = 0;
  double min_shape = 0;
  std::size_t irregular_nodes = 0;  ///< interior nodes of valence != 4
  double seconds = 0;
};
/// "surface 3: map, 40 quads, min scaled jacobian 1.000, 0.001 s"
std::string to_string(const SurfaceMeshReport& r);

}  // namespace hexloom::surfmesh
