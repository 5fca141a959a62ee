#pragma once
/// @file validity.hpp
/// Certified validity of trilinear hexes: det J of the HEX8 map is triquadratic, so its 27 Bernstein
/// coefficients bound it. All > 0 proves det J > 0 everywhere; a corner value <= 0 proves the hex invalid;
/// otherwise the parameter box is subdivided (Johnen, Weill & Remacle, "Robust and efficient validation of
/// the linear hexahedral element", arXiv 1706.01613; smoothing-notes.md §1). Positive corner Jacobians
/// (what the scaled Jacobian measures) are necessary but not sufficient.
#include <cstddef>
#include <vector>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/quality/metrics.hpp"

namespace hexloom::primal {

enum class HexValidity { Valid, Invalid, Undetermined };

struct JacobianCheck {
  HexValidity validity = HexValidity::Undetermined;
  double min_coefficient = 0;  ///< smallest Bernstein coefficient on the whole element (depth 0), >= min det J
  double min_sample = 0;       ///< smallest det J value sampled (corners of all sub-boxes visited), >= min det J
};

/// Check one hex; `max_depth` bounds the subdivision (8^depth sub-boxes at most).
JacobianCheck hex_jacobian_check(const quality::HexCoords& p, int max_depth = 6);

struct ValidityReport {
  std::size_t valid = 0, invalid = 0, undetermined = 0;
  std::vector<HexId> invalid_hexes, undetermined_hexes;
};
/// Check every hex of `m`.
ValidityReport check_jacobians(const HexMesh& m, int max_depth = 6);

}  // namespace hexloom::primal
