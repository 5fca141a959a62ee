#pragma once
// Internal (geom/src only): the CUBIT build order of new ids (docs/ids.md). Every choice the reference note
// (cubit-ids.md) leaves open is one function here, so that a later correction is one change.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>
#include <BRepTools_History.hxx>
#include <TopTools_MapOfShape.hxx>

#include <functional>
#include <vector>

namespace hexloom::geom::ids {

/// Order in which the faces of a new solid are built (R4/R6): the faces of `preset` first, in that order
/// (primitives, copies), then the others sorted by new_face_key(). `origin(f)` is the lowest old surface id the
/// face comes from (0 when it comes from no old surface: a webcut's cut face, a subtract's tool faces).
std::vector<TopoDS_Face> face_build_order(const TopoDS_Shape& solid, const std::vector<TopoDS_Face>& preset,
                                          const std::function<int(const TopoDS_Face&)>& origin);

/// One use of an edge in a loop walk.
struct EdgeUse {
  TopoDS_Edge edge;  ///< FORWARD
  bool forward = true;
  [[nodiscard]] TopoDS_Vertex start() const;
  [[nodiscard]] TopoDS_Vertex end() const;
};

/// The loops of a face as used in a solid (its orientation there), each walked counter-clockwise about the
/// face's outward normal and starting at loop_start(); the outer loop first, the inner loops after it sorted
/// geometrically. Degenerate edges are left out; a seam appears twice.
std::vector<std::vector<EdgeUse>> walk_loops(const TopoDS_Face& face_in_solid);

/// Seams after a split (not pinned down by the note; its examples D and E count as if ACIS had none): a periodic
/// face that a cut opens has no seam in CUBIT, while OCCT splits it at its old seam into two faces. In a piece,
/// merge the faces on both sides of an old seam edge (`old_seams`: the images of the old volume's seams) when they
/// lie on the same surface, and the curves across the old seam's vertices. @return the piece (unchanged when there
/// is nothing to merge) and, when changed, the history of the merge.
TopoDS_Shape drop_dead_seams(const TopoDS_Shape& piece, const TopTools_MapOfShape& old_seams,
                             Handle(BRepTools_History)& history);

/// The circles of a cut sphere as ACIS has them (ids_sphere.cpp, docs/ids.md): in a piece of a webcut, the arcs of
/// one circle that meet at a vertex only they use (OCCT's pole or seam crossing on the cut) become one curve (one
/// closed curve with one vertex for a whole circle), and each sphere face along them is rebuilt on a sphere whose
/// poles and seam cost no visible vertex (a cap or hemisphere: the pole at its middle; a lune: at its corners).
/// @return the piece (unchanged when there is nothing to join or when a face is of another kind) and, when
/// changed, the history.
TopoDS_Shape join_sphere_circles(const TopoDS_Shape& piece, Handle(BRepTools_History)& history);

/// Images through a drop_dead_seams history (the shape itself when unchanged or when there is no history).
void through(const Handle(BRepTools_History)& history, const TopoDS_Shape& s, TopTools_ListOfShape& out);

/// Which piece of a plane webcut keeps the volume id (R10): +1 for the positive side of the plane normal.
/// (xplane: x > d [J]; yplane/zplane the same convention [I].)
int webcut_kept_side();

/// unite without keep (R11): true when the result takes the first (lowest) input's body and volume ids, false
/// for the next free ids.
bool unite_keeps_first_id();

}  // namespace hexloom::geom::ids
