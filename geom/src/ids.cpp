// The CUBIT build order of new ids (docs/ids.md): which new face, curve and vertex comes first. The registry
// (registry.cpp) decides which entities keep an old id; this file decides the order of the new ones.
#include "ids.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <array>
#include <cmath>

namespace hexloom::geom::ids {

namespace {

using Key3 = std::array<double, 3>;

/// Lexicographic comparison of points with a tolerance: a < b when the first coordinate that differs by
/// more than tol is smaller.
bool less3(const Key3& a, const Key3& b, double tol) {
  for (int k = 0; k < 3; ++k) {
    if (a[k] < b[k] - tol) return true;
    if (a[k] > b[k] + tol) return false;
  }
  return false;
}

Key3 centroid(const TopoDS_Shape& s) {
  GProp_GProps g;
  if (s.ShapeType() == TopAbs_FACE) BRepGProp::SurfaceProperties(s, g);
  else BRepGProp::LinearProperties(s, g);
  gp_Pnt p = g.CentreOfMass();
  return {p.X(), p.Y(), p.Z()};
}

Key3 midpoint(const TopoDS_Edge& e) {
  BRepAdaptor_Curve c(e);
  gp_Pnt p = c.Value(0.5 * (c.FirstParameter() + c.LastParameter()));
  return {p.X(), p.Y(), p.Z()};
}

double size_of(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::Add(s, b, false);
  if (b.IsVoid()) return 1;
  return std::sqrt(b.SquareExtent());
}

/// Class of a face in the order of new faces (R6, not pinned down): planar faces by the axis their normal is
/// closest to (x 0, y 1, z 2), every other face 3. This puts the +z piece of a brick cut by an xplane 4th of the
/// five new faces (cut, -y, +y, +z, -z) and a sphere octant's faces in the order cut, x, y, sphere, as the
/// journals of the note show (examples B, C, E).
int axis_class(const TopoDS_Face& f) {
  BRepAdaptor_Surface as(f);
  if (as.GetType() != GeomAbs_Plane) return 3;
  gp_Dir n = as.Plane().Axis().Direction();
  const double a[3] = {std::abs(n.X()), std::abs(n.Y()), std::abs(n.Z())};
  return int(std::max_element(a, a + 3) - a);
}

/// The curve a loop walk starts at (not pinned down): the one whose midpoint has the largest x, then y, then z
/// (brick: curve 1 on surface 1 at x = +w/2, curve 3 at x = -w/2 [J]).
size_t loop_start(const std::vector<EdgeUse>& loop, double tol) {
  size_t best = 0;
  std::vector<Key3> mids;
  for (const EdgeUse& u : loop) mids.push_back(midpoint(u.edge));
  for (size_t i = 1; i < loop.size(); ++i)
    if (less3(mids[best], mids[i], tol)) best = i;
  return best;
}

}  // namespace

TopoDS_Vertex EdgeUse::start() const {
  return forward ? TopExp::FirstVertex(edge) : TopExp::LastVertex(edge);
}
TopoDS_Vertex EdgeUse::end() const { return forward ? TopExp::LastVertex(edge) : TopExp::FirstVertex(edge); }

std::vector<TopoDS_Face> face_build_order(const TopoDS_Shape& solid, const std::vector<TopoDS_Face>& preset,
                                          const std::function<int(const TopoDS_Face&)>& origin) {
  std::vector<TopoDS_Face> faces;
  for (const TopoDS_Face& f : preset)
    for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next())
      if (ex.Current().IsSame(f)) {
        faces.push_back(TopoDS::Face(ex.Current()));
        break;
      }
  struct Item {
    TopoDS_Face f;
    int group, cls, origin;
    Key3 c;
    double area;
  };
  std::vector<Item> rest;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
    bool have = false;
    for (const TopoDS_Face& f : faces) have = have || f.IsSame(ex.Current());
    for (const Item& it : rest) have = have || it.f.IsSame(ex.Current());
    if (have) continue;
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    const int o = origin ? origin(f) : 0;
    GProp_GProps g;
    BRepGProp::SurfaceProperties(f, g);
    rest.push_back({f, o == 0 ? 0 : 1, axis_class(f), o, centroid(f), g.Mass()});
  }
  const double tol = 1e-7 * (1 + size_of(solid));
  // R6: faces from no old surface (the cut face) first, then by axis class, old id, centroid, larger area first
  std::stable_sort(rest.begin(), rest.end(), [&](const Item& a, const Item& b) {
    if (a.group != b.group) return a.group < b.group;
    if (a.cls != b.cls) return a.cls < b.cls;
    if (a.origin != b.origin) return a.origin < b.origin;
    if (less3(a.c, b.c, tol)) return true;
    if (less3(b.c, a.c, tol)) return false;
    return a.area > b.area * (1 + 1e-9);
  });
  for (const Item& it : rest) faces.push_back(it.f);
  return faces;
}

std::vector<std::vector<EdgeUse>> walk_loops(const TopoDS_Face& f) {
  // walk the wires of the FORWARD face (counter-clockwise about the surface's natural normal), then reverse
  // the loops of a face used REVERSED, so that every loop runs counter-clockwise about the outward normal
  const TopoDS_Face ff = TopoDS::Face(f.Oriented(TopAbs_FORWARD));
  const bool reversed = f.Orientation() == TopAbs_REVERSED;
  const TopoDS_Wire outer = BRepTools::OuterWire(ff);
  const double tol = 1e-7 * (1 + size_of(f));
  std::vector<EdgeUse> outer_loop;
  std::vector<std::pair<Key3, std::vector<EdgeUse>>> inner;
  for (TopExp_Explorer wx(ff, TopAbs_WIRE); wx.More(); wx.Next()) {
    const TopoDS_Wire w = TopoDS::Wire(wx.Current());
    std::vector<EdgeUse> loop;
    for (BRepTools_WireExplorer ex(w, ff); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = ex.Current();
      if (BRep_Tool::Degenerated(e)) continue;
      loop.push_back({TopoDS::Edge(e.Oriented(TopAbs_FORWARD)), e.Orientation() == TopAbs_FORWARD});
    }
    if (loop.empty()) continue;
    if (reversed) {
      std::reverse(loop.begin(), loop.end());
      for (EdgeUse& u : loop) u.forward = !u.forward;
    }
    std::rotate(loop.begin(), loop.begin() + long(loop_start(loop, tol)), loop.end());
    if (w.IsSame(outer) && outer_loop.empty()) outer_loop = std::move(loop);
    else inner.push_back({midpoint(loop.front().edge), std::move(loop)});
  }
  // inner loops: by their start curve's midpoint, largest x (then y, z) first, like the start curves
  std::stable_sort(inner.begin(), inner.end(), [&](const auto& a, const auto& b) { return less3(b.first, a.first, tol); });
  std::vector<std::vector<EdgeUse>> loops;
  if (!outer_loop.empty()) loops.push_back(std::move(outer_loop));
  for (auto& [k, l] : inner) loops.push_back(std::move(l));
  return loops;
}

namespace {
int uses(const TopoDS_Edge& e, const TopoDS_Face& f) {
  int n = 0;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) n += ex.Current().IsSame(e);
  return n;
}
}  // namespace

TopoDS_Shape drop_dead_seams(const TopoDS_Shape& piece, const TopTools_MapOfShape& old_seams,
                             Handle(BRepTools_History)& history) {
  history.Nullify();
  if (old_seams.IsEmpty()) return piece;
  TopTools_IndexedDataMapOfShapeListOfShape ef;
  TopExp::MapShapesAndAncestors(piece, TopAbs_EDGE, TopAbs_FACE, ef);
  TopTools_MapOfShape dead;  // old seams that now separate two faces
  for (int i = 1; i <= ef.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(ef.FindKey(i));
    if (!old_seams.Contains(e)) continue;
    TopTools_IndexedMapOfShape faces;
    for (const TopoDS_Shape& f : ef(i)) faces.Add(f);
    if (faces.Extent() != 2) continue;
    const TopoDS_Face& f1 = TopoDS::Face(faces(1));
    const TopoDS_Face& f2 = TopoDS::Face(faces(2));
    if (uses(e, f1) > 1 || uses(e, f2) > 1) continue;  // still a seam of one face (IsClosed looks at pcurves only)
    if (BRep_Tool::Surface(f1) != BRep_Tool::Surface(f2)) continue;  // same underlying surface only
    dead.Add(e);
  }
  if (dead.IsEmpty()) return piece;
  ShapeUpgrade_UnifySameDomain usd(piece, Standard_True, Standard_True, Standard_False);
  TopTools_MapOfShape keep;
  TopTools_MapOfShape dead_vertices;
  for (TopTools_MapOfShape::Iterator it(dead); it.More(); it.Next())
    for (TopExp_Explorer vx(it.Value(), TopAbs_VERTEX); vx.More(); vx.Next()) dead_vertices.Add(vx.Current());
  for (TopExp_Explorer ex(piece, TopAbs_EDGE); ex.More(); ex.Next())
    if (!dead.Contains(ex.Current())) keep.Add(ex.Current());
  for (TopExp_Explorer ex(piece, TopAbs_VERTEX); ex.More(); ex.Next())
    if (!dead_vertices.Contains(ex.Current())) keep.Add(ex.Current());
  usd.KeepShapes(keep);
  usd.Build();
  const TopoDS_Shape out = usd.Shape();
  TopExp_Explorer sx(out, TopAbs_SOLID);
  if (!sx.More()) return piece;
  BRepCheck_Analyzer an(sx.Current());
  if (!an.IsValid()) return piece;  // keep OCCT's split rather than an invalid merge
  history = usd.History();
  return sx.Current();
}

void through(const Handle(BRepTools_History)& h, const TopoDS_Shape& s, TopTools_ListOfShape& out) {
  if (h.IsNull()) {
    out.Append(s);
    return;
  }
  const TopTools_ListOfShape& mod = h->Modified(s);
  if (!mod.IsEmpty()) {
    for (const TopoDS_Shape& x : mod) out.Append(x);
  } else if (!h->IsRemoved(s)) {
    out.Append(s);
  }
}

int webcut_kept_side() { return +1; }

// R11 read in CGM says the first body's ids; the CUBIT pages say the next id. hexloom keeps the next id (what
// the journals of issue 3 expected); BooleanOptions::unite_keeps_lowest_id asks for the first.
bool unite_keeps_first_id() { return false; }

}  // namespace hexloom::geom::ids
