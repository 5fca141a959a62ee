#pragma once
/// @file quality_report.hpp
/// Quality reporting the way CUBIT prints it (journal-syntax.md §2.11): a summary table per metric
/// (average, std dev, minimum (id), maximum (id)), the count of negative-Jacobian elements, the
/// seven-colour range block of `draw`, element lists with high/low filters, and the one-line summary
/// that ends `mesh volume`.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::primal {

/// Metric value of each hex of `hexes` (all hexes when empty), in that order.
std::vector<double> hex_metric_values(const HexMesh& m, quality::Metric metric, std::span<const HexId> hexes = {});
/// Metric value of each quad of `quads` (all when empty), in that order.
std::vector<double> quad_metric_values(const QuadMesh& m, quality::Metric metric, std::span<const QuadId> quads = {});

/// Summary of a metric over hexes (all when `hexes` is empty).
/// @return Summary whose min_index / max_index are hex ids (0-based HexId::v, not positions in `hexes`),
///         and negative_jacobian = number of those hexes with a Jacobian <= 0 at a corner or the centre.
quality::Summary hex_quality(const HexMesh& m, quality::Metric metric, std::span<const HexId> hexes = {});
/// Same for quads of a QuadMesh (ids are quad ids; negative = quads with a corner Jacobian <= 0).
quality::Summary quad_quality(const QuadMesh& m, quality::Metric metric, std::span<const QuadId> quads = {});

/// Options of the CUBIT-like table.
struct QualityTableOptions {
  std::string element = "Hex";  ///< "Hex" or "Quad"
  std::string prefix;           ///< e.g. "Volume 1 " (CUBIT prints "Volume 1  Hex quality, ...")
  bool one_based_ids = true;    ///< print ids as Exodus/CUBIT element ids (id + 1)
};

/// The summary table, e.g.
/// ```
///  Hex quality, 1000 elements:
/// ------------------------------------
///    Function Name    Average      Std Dev      Minimum   (id)      Maximum   (id)
///  ---------------    ---------    ---------    ----------------    ---------------
///  Scaled Jacobian    1.000e+00    0.000e+00    1.000e+00 (1)       1.000e+00 (1)
/// ------------------------------------
///  Negative Jacobian elements: 0
/// ```
/// One row per summary (all summaries must cover the same elements). A line `ERROR: Malformed element.`
/// is added when any element has a negative Jacobian, as CUBIT does.
std::string format_quality_table(const std::vector<quality::Summary>& rows, const QualityTableOptions& opt = {});

/// The seven-colour range block printed by `quality ... draw` (Red lowest .. Blue highest, equal ranges
/// from min to max; colours reversed for metrics where lower is better).
std::string format_quality_ranges(const quality::Summary& s, const std::vector<double>& values,
                                  const QualityTableOptions& opt = {});

/// Filters of `quality ... list`: `low v` keeps values >= v, `high v` keeps values <= v.
struct QualityFilter {
  std::optional<double> low, high;
  [[nodiscard]] bool keeps(double v) const { return (!low || v >= *low) && (!high || v <= *high); }
};
/// One line per element that passes the filter: "  <id>  <value>" (ids one-based per options).
/// @param ids  element id of each value (HexId::v or QuadId::v), same length as `values`.
std::string format_quality_list(quality::Metric metric, const std::vector<std::uint32_t>& ids,
                                const std::vector<double>& values, const QualityFilter& filter = {},
                                const QualityTableOptions& opt = {});

/// Numbers of the one-line summary after meshing.
struct MeshSummary {
  std::size_t hexes = 0, nodes = 0;
  double min_sj = 0, avg_sj = 0;
  std::size_t negative = 0;  ///< hexes with scaled Jacobian <= 0
  double seconds = 0;
};
MeshSummary mesh_summary(const HexMesh& m, double seconds);
/// e.g. "Volume 1 meshed: 1000 hexes, 1331 nodes, scaled Jacobian min 1.000 avg 1.000, 0.12 s"
/// (`what` = "Volume 1"; a ", N negative" part is added when some hex is inverted).
std::string format_mesh_summary(const MeshSummary& s, std::string_view what = "Mesh");

}  // namespace hexloom::primal
