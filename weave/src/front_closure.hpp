#pragma once
/// @file front_closure.hpp
/// Closing the cavities of a stalled weave constructively (fill_cavity on each connected part of the front).
#include <array>
#include <string>
#include <vector>

#include "front.hpp"
#include "hexloom/weave/weave.hpp"

namespace hexloom::weave::detail {

struct FrontClosure {
  std::vector<std::array<U, 8>> hexes;  ///< nodes: front node ids, or F.nodes.size() + i for new_pos[i]
  std::vector<Vec3> new_pos;
  std::size_t cavities = 0, closed = 0, sheets = 0, closed_faces = 0;
  std::size_t budget_exhausted = 0;  ///< cavities left open because a search ran out of surfaces or seconds
  bool out_of_time = false;          ///< cavities were not tried: the time budget had run out
  std::string report;  ///< one line per cavity
};

/// Fill every cavity bounded by the front of `F`. Cavities that cannot be filled are left open (and reported).
/// `max_seconds` (0: none) bounds the whole call; cavities not reached in time are left open.
FrontClosure close_front(const Front& F, const WeaveOptions& opts, double max_seconds = 0);

}  // namespace hexloom::weave::detail
