#pragma once
/// @file metrics.hpp
/// Element quality metrics with Verdict's definitions (Knupp 2000; Stimpson et al., "The Verdict
/// Geometric Quality Library", SAND2007-1751). Pure functions of the corner coordinates, node order
/// of hexloom::hexdesc (hex) and counter-clockwise (quad).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::quality {

enum class Metric { ScaledJacobian, Jacobian, Shape, ConditionNumber, Skew, AspectRatio };

/// All metrics with their CUBIT names ("Scaled Jacobian", ...).
struct MetricInfo {
  Metric metric;
  std::string_view name;
  bool higher_is_better;
};
const std::vector<MetricInfo>& all_metrics();
std::string_view to_string(Metric m);
/// Parse a metric from journal words ("scaled jacobian", "condition number", "shape", ...).
std::optional<Metric> parse_metric(std::string_view words);

using HexCoords = std::array<Vec3, 8>;
using QuadCoords = std::array<Vec3, 4>;

/// Minimum over the 8 corners and the centre of the normalized corner Jacobian; 1 for a cube, <= 0 inverted.
double hex_scaled_jacobian(const HexCoords& p);
/// Minimum of the 8 corner Jacobian determinants and the centre one.
double hex_jacobian(const HexCoords& p);
/// Minimum over corners of 3 det(A)^(2/3) / |A|_F^2 (1 for a cube, 0 if degenerate or inverted).
double hex_shape(const HexCoords& p);
/// Maximum over corners of |A|_F |A^-1|_F / 3 (1 for a cube, large when degenerate).
double hex_condition(const HexCoords& p);
/// Maximum |cos| between normalized principal axes (0 for a cube).
double hex_skew(const HexCoords& p);
/// Ratio of the longest to the shortest principal axis length (1 for a cube).
double hex_aspect_ratio(const HexCoords& p);
double hex_metric(Metric m, const HexCoords& p);

double quad_scaled_jacobian(const QuadCoords& p);
double quad_jacobian(const QuadCoords& p);
double quad_shape(const QuadCoords& p);
double quad_condition(const QuadCoords& p);
double quad_skew(const QuadCoords& p);
double quad_aspect_ratio(const QuadCoords& p);
double quad_metric(Metric m, const QuadCoords& p);

/// Summary statistics of a metric over a set of elements, as CUBIT prints them.
struct Summary {
  Metric metric = Metric::ScaledJacobian;
  std::size_t count = 0;
  double average = 0, stddev = 0, min = 0, max = 0;
  std::size_t min_index = 0, max_index = 0;  ///< position of the extreme elements in the input
  std::size_t negative_jacobian = 0;         ///< elements with a non-positive Jacobian anywhere
};
Summary summarize(Metric m, const std::vector<double>& values, std::size_t negative_jacobian);

}  // namespace hexloom::quality
