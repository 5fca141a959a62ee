#pragma once
/// @file volume_scheme.hpp
/// The volume meshing schemes (`volume <ids> scheme map|weave|sweep|auto|...`), apart so that the journal's session
/// can name them without the whole strategy header.

namespace hexloom::volmesh {

/// Auto = sweep for an extrusion or revolution of a non-mapped surface, map for logical boxes, weave otherwise (and
/// the fill where the weave stalls). Fill = the guaranteed fill by tet dicing without weaving (docs/fill.md).
/// The schemes users name (volmesh/src/named_schemes.hpp): Tetprimitive = CUBIT's primitive of a volume bounded by
/// four three-sided surfaces (four structured corner blocks); Sphere = a cubed-sphere core and radial layers (or
/// layers only for a hollow sphere); Submap = an axis-aligned rectilinear volume cut into boxes on one grid;
/// Polyhedron = CUBIT's polyhedron primitive (refused with a clear error); Tetmesh = TET4 elements (Netgen) inside
/// the volume's triangulated surface mesh.
enum class VolumeScheme { Auto, Map, Weave, Sweep, Fill, Tetprimitive, Sphere, Submap, Polyhedron, Tetmesh };

/// Options of the named schemes: `scheme sphere [graded_interval <n>] [az_interval <m>] [bias <b>] [fraction <f>]`.
struct SchemeOptions {
  int graded_interval = 0;  ///< sphere: radial layers between the core (or the inner sphere) and the sphere (0: by size)
  int az_interval = 0;      ///< sphere: intervals on each edge of a cube face (quads per 90 degrees; 0: by size)
  double bias = 1.0;        ///< sphere: ratio of each radial layer's thickness to the one inside it
  double fraction = 0.5;    ///< sphere: the core cube's corners lie at this fraction of the radius
};

}  // namespace hexloom::volmesh
