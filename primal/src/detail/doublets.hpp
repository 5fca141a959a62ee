#pragma once
// The per-hex test of find_doublets (internal; map_volume applies it to the edge hexes of its grid).
#include <span>

#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/primal/pillow.hpp"

namespace hexloom::primal::detail {

/// Whether two of hex h's boundary faces `bf` (local face ids, ascending) that share an edge lie on one flat patch
/// (DoubletOptions). The test find_doublets applies to every hex.
bool boundary_doublet(const HexMesh& m, HexId h, std::span<const int> bf, const DoubletOptions& opt);

}  // namespace hexloom::primal::detail
