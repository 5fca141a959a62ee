#pragma once
// Internal: what the geometry operations share to take sheet bodies (volumes whose shape is a face or a shell) like
// solids, and the splitter behind every webcut (webcut.cpp, cuts.cpp).
#include <TopTools_MapOfShape.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>

#include <functional>
#include <vector>

#include "model_impl.hpp"

namespace hexloom::geom::detail {

/// The bodies of an operation's result: its solids when the input was a solid; for a sheet input, its faces grouped
/// into connected pieces (a FACE alone, or a SHELL of faces sharing edges). Edges in `cuts` do not connect (the new
/// edges of a split, so that the two halves of a cut face are two pieces).
std::vector<TopoDS_Shape> pieces_of(const TopoDS_Shape& result, bool sheet, const TopTools_MapOfShape& cuts = {});

/// The one body of a transform's result, of the kind of the input (a solid, a face or a shell).
TopoDS_Shape one_piece(const TopoDS_Shape& result, bool sheet, const std::string& cmd);

/// The measure of a body: its volume (solids), else its area (sheets).
double body_measure(const TopoDS_Shape& s);

/// Fraction of a piece (volume, or area for sheets) inside a solid.
double inside_fraction(const TopoDS_Shape& piece, const TopoDS_Shape& solid);

/// Split volumes (solids or sheets) with one tool shape per volume; `score` orders the pieces of a volume (the
/// highest keeps the volume id, the others get new volumes in new bodies). `in_result2(score)` tells the pieces
/// of result 2 (body ^ tool, R10: the other side of a plane or sheet, the inside of a cylinder, sphere, tool or
/// sweep); the pieces of result 1 come first, each result in score order. Each result's first piece is its body (result 1 the volume's, result 2 a new one), the others are split off
/// after both (R5: their volume's id as body id when free). Volumes the tool misses are unchanged.
/// Then imprint and merge as the options say. @return every resulting volume id (sorted).
std::vector<int> split_volumes(Model& model, Model::Impl& m, const std::vector<int>& volumes, const char* cmd,
                               const std::function<TopoDS_Shape(int volume)>& tool_for,
                               const std::function<double(const TopoDS_Shape& piece)>& score,
                               const WebcutOptions& options, const std::function<bool(double score)>& in_result2);

/// in_result2 of the cuts whose score is signed: a plane's other side, the inside of a cylinder or a sheet's back.
inline bool negative_side(double score) { return score < 0; }

}  // namespace hexloom::geom::detail
