#pragma once
/// @file picture.hpp
/// Headless picture of a hex mesh drawn with cairo (PNG, SVG or PDF by the file extension): shaded
/// boundary faces with their edges, coloured by the scaled Jacobian of their hex (CUBIT's colours: red
/// lowest .. blue highest), orthographic view from an azimuth/elevation, optionally cut away by a plane
/// (hexes whose centroid is on the positive side are dropped, showing the interior) or exploded (each hex
/// moved away from the mesh centre). What `hardcopy "<f>.png"` draws.
#include <optional>
#include <string>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/hex_mesh.hpp"

namespace hexloom::primal {

/// Hexes with dot(centroid - point, normal) > 0 are not drawn.
struct CutPlane {
  Vec3 point;
  Vec3 normal{1, 0, 0};
};

struct PictureOptions {
  int width = 1000, height = 800;      ///< pixels (PNG) or points (SVG/PDF)
  double azimuth_deg = 35;             ///< camera direction around +z, from +x
  double elevation_deg = 25;           ///< camera height above the xy plane
  std::optional<CutPlane> cut;         ///< cut-away view
  double explode = 0;                  ///< > 0: exploded view: hex centroids pushed out by this factor, hexes shrunk to 85%
  bool colour_by_quality = true;       ///< colour by scaled Jacobian (grey otherwise)
  bool edges = true;                   ///< draw face edges
  bool legend = true;                  ///< colour bar and caption
  std::string title;                   ///< caption text (default: counts and min scaled Jacobian)
};

/// The cut plane through the bounding-box centre of `m`, normal to the given axis (0 x, 1 y, 2 z).
CutPlane centre_cut(const HexMesh& m, int axis);

/// Draw `m` into `path` (.png, .svg or .pdf). Throws ExportError-like hexloom::Error naming the file on failure.
void write_picture(const HexMesh& m, const std::string& path, const PictureOptions& opt = {});

/// Colour of a scaled-Jacobian value (r, g, b in [0,1]): red at <= 0 .. blue at 1.
struct Rgb {
  double r = 0, g = 0, b = 0;
};
Rgb quality_colour(double scaled_jacobian);

}  // namespace hexloom::primal
