/// Node classification of the advancing-front paver: the row status of a front node from its angle,
/// whether it is fixed and how many edges it has (the thresholds of FASTQ's ndstat.f; Blacker &
/// Stephenson 1991). Each table leans towards the status that leaves the node 4-valent: a row adds
/// 0, 1, 2 or 3 edges to an end, side, corner or reversal node.
#include <numbers>

#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {

RowStatus row_status(const PaveMesh& m, int n, double angle) {
  const double deg = angle * 180.0 / std::numbers::pi;
  const int e = m.edge_count(n);
  double end, side, corner;  // upper bounds of end / side / corner
  if (m.fixed[n]) {
    if (e < 4) end = 135, side = 225, corner = 290;
    else end = 110, side = 225, corner = 1e9;
  } else if (e <= 2) {
    end = 135, side = 210, corner = 320;
  } else if (e == 3) {
    end = 110, side = 240, corner = 320;
  } else {
    end = 145, side = 225, corner = 1e9;
  }
  if (deg < end) return RowStatus::End;
  if (deg < side) return RowStatus::Side;
  if (deg < corner) return RowStatus::Corner;
  return RowStatus::Reversal;
}

}  // namespace hexloom::surfmesh::detail
