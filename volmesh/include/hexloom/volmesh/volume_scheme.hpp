#pragma once
/// @file volume_scheme.hpp
/// The volume meshing schemes (`volume <ids> scheme map|weave|sweep|auto`), apart so that the journal's session
/// can name them without the whole strategy header.

namespace hexloom::volmesh {

/// Auto = sweep for an extrusion or revolution of a non-mapped surface, map for logical boxes, weave otherwise (and
/// the fill where the weave stalls). Fill = the guaranteed fill by tet dicing without weaving (docs/fill.md).
enum class VolumeScheme { Auto, Map, Weave, Sweep, Fill };

}  // namespace hexloom::volmesh
