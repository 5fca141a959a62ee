#pragma once
/// @file diagram.hpp
/// Sheet diagrams (seed paper, section 2): each sheet drawn as its loop polygon with face ids outside,
/// other-sheet ids inside, STC vertices labelled with hex ids. Drawn with cairo into SVG files.
#include <string>
#include <vector>

#include "hexloom/weave/stc.hpp"

namespace hexloom::weave {

/// 2D layout of one sheet diagram: loop points on a circle (outer loop) or inner circles (further loops),
/// STC vertices placed by a barycentric (Tutte) embedding.
struct SheetLayout {
  struct Point { double x = 0, y = 0; };
  std::vector<Point> loop_points;               ///< one per loop step of the sheet's loops, in loop order
  std::vector<std::uint32_t> loop_point_step;   ///< loop step index (within its loop) of each loop point
  std::vector<LoopId> loop_point_loop;
  std::vector<Point> vertex_points;             ///< one per Sheet::vertices entry
  struct Segment { int a, b; std::uint32_t edge; };  ///< a, b: loop point (-1-i) or vertex index (i); edge: STC edge
  std::vector<Segment> segments;
};

/// Layout of sheet `s` of `stc`.
SheetLayout sheet_layout(const Stc& stc, SheetId s);

/// File format of sheet diagrams (all drawn by cairo).
enum class DiagramFormat { Svg, Png, Pdf };

/// Write one file per sheet, named "<prefix><sheet id>.svg" (or .png/.pdf). @return the file names written.
/// Throws hexloom::Error naming the sheet and the file when it cannot be written.
std::vector<std::string> write_sheet_diagrams(const Stc& stc, const std::string& prefix,
                                              DiagramFormat format = DiagramFormat::Svg);

/// Human-readable dump of the STC: loops, sheets, chords with their sequences, vertices, whiskers.
std::string dump_stc(const Stc& stc);

}  // namespace hexloom::weave
