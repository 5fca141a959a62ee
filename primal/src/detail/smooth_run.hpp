#pragma once
// The setup and bookkeeping every smoother shares (internal): timer, quality before/after, CSR adjacency,
// node mobility (fixed / free / sliding) from the boundary options.
#include <cstdint>
#include <vector>

#include "hexloom/core/timer.hpp"
#include "hexloom/primal/adjacency.hpp"
#include "hexloom/primal/smooth.hpp"

namespace hexloom::primal::detail {

/// Node mobility codes of node_mobility().
inline constexpr std::uint8_t kFixed = 0, kFree = 1, kSliding = 2;

/// kFixed for boundary nodes (Fixed mode), nodes in b.fixed_nodes and orphans; kSliding for boundary nodes in
/// Slide mode; kFree otherwise. Throws Error when Slide has no projector.
std::vector<std::uint8_t> node_mobility(const HexMesh& m, const MeshAdjacency& adj, const BoundaryOptions& b);

/// One smoother call: records the inversion count and minimum scaled Jacobian on construction, builds the
/// adjacency and the mobility, and fills the result's "after" fields in finish().
class SmoothRun {
 public:
  SmoothRun(const HexMesh& m, const BoundaryOptions& b) : SmoothRun(m, b, count_inverted(m)) {}
  /// The same with the quality before already known (`before` = count_inverted(m)).
  SmoothRun(const HexMesh& m, const BoundaryOptions& b, const InversionCount& before)
      : adj(m), mob(node_mobility(m, adj, b)) {
    result.inverted_before = before.inverted;
    result.min_sj_before = before.min_sj;
  }
  /// Quality after, success = no inverted hex, elapsed time. @return the result.
  SmoothResult& finish(const HexMesh& m) {
    InversionCount c = count_inverted(m);
    result.inverted_after = c.inverted;
    result.min_sj_after = c.min_sj;
    result.success = c.inverted == 0;
    result.seconds = timer.seconds();
    return result;
  }
  /// Leave without changes: "after" = "before", success false.
  SmoothResult& abandon() {
    result.inverted_after = result.inverted_before;
    result.min_sj_after = result.min_sj_before;
    result.success = false;
    result.seconds = timer.seconds();
    return result;
  }

  Timer timer;
  SmoothResult result;
  MeshAdjacency adj;
  std::vector<std::uint8_t> mob;
};

}  // namespace hexloom::primal::detail
