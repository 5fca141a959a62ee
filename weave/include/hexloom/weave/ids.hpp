#pragma once
/// @file ids.hpp
/// Strong ids of the dual (Spatial Twist Continuum) entities: sheets, chords, loops.
#include "hexloom/core/ids.hpp"

namespace hexloom::weave {

struct SheetTag { static constexpr const char* prefix = "s"; };
struct ChordTag { static constexpr const char* prefix = "c"; };
struct LoopTag { static constexpr const char* prefix = "l"; };

using SheetId = Id<SheetTag>;  ///< a whisker sheet (dual surface, a layer of hexes)
using ChordId = Id<ChordTag>;  ///< a whisker chord (dual curve, a column of hexes)
using LoopId = Id<LoopTag>;    ///< a loop of surface quads (intersection of a sheet with the surface)

}  // namespace hexloom::weave
