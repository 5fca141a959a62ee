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
#include <BRepTools_ReShape.hxx>
#include <BRep_Builder.hxx>
#include <BRep_TEdge.hxx>
#include <BRep_TVertex.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_Surface.hxx>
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
#include <memory>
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

namespace {

/// One use of an edge in a face's loop, with its pcurve (translated into the joined face's parameter range).
struct PUse {
  TopoDS_Edge e;  ///< oriented as used in the loop
  Handle(Geom2d_Curve) c;
  double f = 0, l = 0;
  bool fresh = false;  ///< a new degenerate edge (its pcurve is already on the joined face)
};

/// The uses of the loop of `f` that contains `seam`, starting after the seam and leaving it out, their pcurves
/// translated by -shift; the other loops in `others`. Empty when the seam is in no loop.
std::vector<PUse> chain_after(const TopoDS_Face& f, const TopoDS_Edge& seam, const gp_Vec2d& shift,
                              std::vector<std::vector<PUse>>& others) {
  std::vector<PUse> found;
  for (TopExp_Explorer wx(f, TopAbs_WIRE); wx.More(); wx.Next()) {
    std::vector<PUse> loop;
    long at = -1;
    for (BRepTools_WireExplorer ex(TopoDS::Wire(wx.Current()), f); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = ex.Current();
      if (e.IsSame(seam)) {
        if (at >= 0) return {};  // used twice: still a seam of this face
        at = long(loop.size());
        continue;
      }
      double a, b;
      Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(e, f, a, b);
      if (c.IsNull()) return {};
      if (shift.SquareMagnitude() > 0) c = Handle(Geom2d_Curve)::DownCast(c->Translated(shift.Reversed()));
      loop.push_back({e, c, a, b});
    }
    if (at < 0) others.push_back(std::move(loop));
    else {
      std::rotate(loop.begin(), loop.begin() + at, loop.end());
      found = std::move(loop);
    }
  }
  return found;
}

/// Start and end of a use in the parameter plane (in the direction of the walk).
gp_Pnt2d use_start(const PUse& u) { return u.c->Value(u.e.Orientation() == TopAbs_REVERSED ? u.l : u.f); }
gp_Pnt2d use_end(const PUse& u) { return u.c->Value(u.e.Orientation() == TopAbs_REVERSED ? u.f : u.l); }

/// Join the two faces on both sides of `seam` (same surface, one period apart in the parameter plane) into one
/// face: the loop of the first face without the seam, then the loop of the second translated by one period.
/// Consecutive degenerate edges (at a pole) become one. ShapeUpgrade_UnifySameDomain of OCCT 7.6 does not do
/// this for faces with poles (a sphere). Fills `h` (f1, f2 -> the joined face; the seam and the old degenerate
/// edges removed or replaced) and returns the new solid, or a null shape when the faces do not fit.
TopoDS_Shape join_at_seam(const TopoDS_Shape& solid, const TopoDS_Edge& seam, const TopoDS_Face& f1_in_solid,
                          const TopoDS_Face& f2_in_solid, const Handle(BRepTools_History)& h) {
  if (f1_in_solid.Orientation() != f2_in_solid.Orientation()) return {};
  // the loops are walked and rebuilt on the FORWARD faces (counter-clockwise in the parameter plane); the joined
  // face takes the orientation the faces have in the solid at the end. (Walking a REVERSED face, e.g. the inner
  // sphere of a hollow sphere, gave a joined loop running clockwise, which BRepCheck refused: the hollow sphere's
  // inner hemisphere stayed split in two at its old seam.)
  const TopoDS_Face f1 = TopoDS::Face(f1_in_solid.Oriented(TopAbs_FORWARD));
  const TopoDS_Face f2 = TopoDS::Face(f2_in_solid.Oriented(TopAbs_FORWARD));
  auto seam_pcurve = [&](const TopoDS_Face& f, double& a, double& b) {
    for (TopExp_Explorer x(f, TopAbs_EDGE); x.More(); x.Next())
      if (x.Current().IsSame(seam)) return BRep_Tool::CurveOnSurface(TopoDS::Edge(x.Current()), f, a, b);
    return Handle(Geom2d_Curve)();
  };
  double a1, b1, a2, b2;
  Handle(Geom2d_Curve) c1 = seam_pcurve(f1, a1, b1), c2 = seam_pcurve(f2, a2, b2);
  if (c1.IsNull() || c2.IsNull()) return {};
  const double tm = 0.5 * (a1 + b1);
  const gp_Vec2d shift(c1->Value(tm), c2->Value(tm));  // f2's parameters minus f1's along the seam
  if (shift.Magnitude() < 1e-9) return {};
  std::vector<std::vector<PUse>> others1, others2;
  std::vector<PUse> ch1 = chain_after(f1, seam, gp_Vec2d(0, 0), others1);
  std::vector<PUse> ch2 = chain_after(f2, seam, shift, others2);
  if (ch1.empty() || ch2.empty()) return {};
  std::vector<PUse> loop = ch1;
  loop.insert(loop.end(), ch2.begin(), ch2.end());
  for (size_t i = 0; i < loop.size(); ++i)  // the joined loop must close in the parameter plane
    if (use_end(loop[i]).Distance(use_start(loop[(i + 1) % loop.size()])) > 1e-7) return {};
  // a copy of the surface: pcurves are stored per surface, and the edges keep their pcurves on the old one
  TopLoc_Location loc;
  Handle(Geom_Surface) S = BRep_Tool::Surface(f1, loc);
  Handle(Geom_Surface) S2 = Handle(Geom_Surface)::DownCast(S->Copy());
  BRep_Builder B;
  TopoDS_Face F;
  B.MakeFace(F, S2, loc, BRep_Tool::Tolerance(f1));
  auto join_degenerate = [&](const PUse& p, const PUse& u) {
    const gp_Pnt2d s0 = use_start(p), s1 = use_end(u);
    const double L = s0.Distance(s1);
    Handle(Geom2d_Line) ln = new Geom2d_Line(s0, gp_Dir2d(gp_Vec2d(s0, s1)));
    TopoDS_Edge E;
    B.MakeEdge(E);
    B.UpdateEdge(E, ln, F, std::max(BRep_Tool::Tolerance(p.e), BRep_Tool::Tolerance(u.e)));
    B.Range(E, S2, loc, 0, L);
    B.Degenerated(E, Standard_True);
    const TopoDS_Vertex v = TopExp::FirstVertex(p.e);
    B.Add(E, v.Oriented(TopAbs_FORWARD));
    B.Add(E, v.Oriented(TopAbs_REVERSED));
    h->AddModified(p.e, E);
    h->AddModified(u.e, E);
    return PUse{E, ln, 0, L, true};
  };
  std::vector<PUse> m;
  for (const PUse& u : loop) {
    if (!m.empty() && BRep_Tool::Degenerated(m.back().e) && BRep_Tool::Degenerated(u.e) &&
        gp_Vec2d(use_start(m.back()), use_end(u)).Magnitude() > 1e-9) {
      m.back() = join_degenerate(m.back(), u);
      continue;
    }
    m.push_back(u);
  }
  if (m.size() > 2 && BRep_Tool::Degenerated(m.back().e) && BRep_Tool::Degenerated(m.front().e) &&
      gp_Vec2d(use_start(m.back()), use_end(m.front())).Magnitude() > 1e-9) {
    m.front() = join_degenerate(m.back(), m.front());
    m.pop_back();
  }
  auto add_wire = [&](const std::vector<PUse>& uses) {
    TopoDS_Wire W;
    B.MakeWire(W);
    for (const PUse& u : uses) {
      if (!u.fresh) {
        const TopoDS_Edge ef = TopoDS::Edge(u.e.Oriented(TopAbs_FORWARD));
        B.UpdateEdge(ef, u.c, F, BRep_Tool::Tolerance(ef));
        B.Range(ef, S2, loc, u.f, u.l);
      }
      B.Add(W, u.e);
    }
    B.Add(F, W);
  };
  add_wire(m);
  for (const auto& w : others1) add_wire(w);
  for (const auto& w : others2) add_wire(w);
  BRepTools_ReShape rs;
  rs.Replace(f1, F);  // FORWARD for FORWARD: ReShape carries the orientation in the solid over to F
  rs.Remove(f2);
  const TopoDS_Shape out = rs.Apply(solid);
  h->AddModified(f1, F);
  h->AddModified(f2, F);
  h->Remove(seam);
  return out;
}

/// The tolerances of a shape's vertices and edges, to undo what a rejected ShapeUpgrade_UnifySameDomain did to
/// them. OCCT's UnifySameDomain raises tolerances of the shapes it is given in place (not of copies): on a
/// sphere's cap around its old seam it merges the cap's two arcs and gives the vertex it keeps a tolerance of the
/// cap's diameter. A piece shares its cut vertices and edges with the other pieces of the split, so the other
/// piece was changed too, and the next webcut of either piece found nothing to cut (the splitter saw the whole
/// volume inside one vertex's tolerance and returned it whole, without a warning).
class Tolerances {
 public:
  explicit Tolerances(const TopoDS_Shape& s) {
    for (TopExp_Explorer ex(s, TopAbs_VERTEX); ex.More(); ex.Next())
      if (v_.Add(ex.Current())) vt_.push_back(BRep_Tool::Tolerance(TopoDS::Vertex(ex.Current())));
    for (TopExp_Explorer ex(s, TopAbs_EDGE); ex.More(); ex.Next())
      if (e_.Add(ex.Current())) et_.push_back(BRep_Tool::Tolerance(TopoDS::Edge(ex.Current())));
  }
  /// Sets every tolerance back (exactly: BRep_Builder only raises them).
  void restore() const {
    for (int i = 1; i <= v_.Extent(); ++i)
      Handle(BRep_TVertex)::DownCast(v_(i).TShape())->Tolerance(vt_[size_t(i - 1)]);
    for (int i = 1; i <= e_.Extent(); ++i) Handle(BRep_TEdge)::DownCast(e_(i).TShape())->Tolerance(et_[size_t(i - 1)]);
  }

 private:
  TopTools_IndexedMapOfShape v_, e_;
  std::vector<double> vt_, et_;
};

/// Faces of `s` that contain a degenerate edge (a pole).
bool has_pole(const TopoDS_Face& f) {
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
    if (BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) return true;
  return false;
}

}  // namespace

TopoDS_Shape drop_dead_seams(const TopoDS_Shape& piece_in, const TopTools_MapOfShape& old_seams,
                             Handle(BRepTools_History)& history) {
  history.Nullify();
  if (old_seams.IsEmpty()) return piece_in;
  auto find_dead = [&](const TopoDS_Shape& piece, std::vector<std::array<TopoDS_Shape, 3>>& out) {
    TopTools_IndexedDataMapOfShapeListOfShape ef;
    TopExp::MapShapesAndAncestors(piece, TopAbs_EDGE, TopAbs_FACE, ef);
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
      out.push_back({e, f1, f2});
    }
  };
  auto valid_solid = [](const TopoDS_Shape& s) {
    TopExp_Explorer sx(s, TopAbs_SOLID);
    return s.IsNull() || !sx.More() || !BRepCheck_Analyzer(sx.Current()).IsValid() ? TopoDS_Shape() : sx.Current();
  };
  // the vertices of the dead seams that no pole (degenerate edge) uses: the curves across them are joined
  auto unify = [&](const TopoDS_Shape& piece, const TopTools_MapOfShape& dead_edges, bool faces) {
    TopTools_MapOfShape keep, dead_vertices, poles;
    for (TopExp_Explorer ex(piece, TopAbs_EDGE); ex.More(); ex.Next())
      if (BRep_Tool::Degenerated(TopoDS::Edge(ex.Current())))
        for (TopExp_Explorer vx(ex.Current(), TopAbs_VERTEX); vx.More(); vx.Next()) poles.Add(vx.Current());
    for (TopTools_MapOfShape::Iterator it(dead_edges); it.More(); it.Next())
      for (TopExp_Explorer vx(it.Value(), TopAbs_VERTEX); vx.More(); vx.Next())
        if (!poles.Contains(vx.Current())) dead_vertices.Add(vx.Current());
    for (TopExp_Explorer ex(piece, TopAbs_EDGE); ex.More(); ex.Next())
      if (!dead_edges.Contains(ex.Current())) keep.Add(ex.Current());
    for (TopExp_Explorer ex(piece, TopAbs_VERTEX); ex.More(); ex.Next())
      if (!dead_vertices.Contains(ex.Current())) keep.Add(ex.Current());
    auto usd = std::make_unique<ShapeUpgrade_UnifySameDomain>(piece, faces, Standard_True, Standard_False);
    usd->KeepShapes(keep);
    usd->Build();
    return usd;
  };
  std::vector<std::array<TopoDS_Shape, 3>> dead;
  find_dead(piece_in, dead);
  if (dead.empty()) return piece_in;
  TopTools_MapOfShape dead_edges;
  bool pole = false;
  for (const auto& d : dead) {
    dead_edges.Add(d[0]);
    pole = pole || has_pole(TopoDS::Face(d[1])) || has_pole(TopoDS::Face(d[2]));
  }
  // cylinders, tori: ShapeUpgrade_UnifySameDomain joins the faces and the curves across the seam's vertices
  const Tolerances before(piece_in);
  if (!pole) {
    auto usd = unify(piece_in, dead_edges, true);
    const TopoDS_Shape out = valid_solid(usd->Shape());
    std::vector<std::array<TopoDS_Shape, 3>> left;
    if (!out.IsNull()) find_dead(out, left);
    if (!out.IsNull() && left.empty()) {
      history = usd->History();
      return out;
    }
    before.restore();
  }
  // faces with a pole (a sphere cut through its poles) or that UnifySameDomain leaves split or invalid (a
  // sphere's cap around its seam): joined directly, one seam at a time, then the curves across the seams'
  // vertices
  TopoDS_Shape piece = piece_in;
  Handle(BRepTools_History) joined = new BRepTools_History;
  bool any = false;
  for (size_t guard = 0; guard < dead.size(); ++guard) {
    std::vector<std::array<TopoDS_Shape, 3>> now;
    find_dead(piece, now);
    bool done = false;
    for (const auto& d : now) {
      Handle(BRepTools_History) h = new BRepTools_History;
      const TopoDS_Shape out = valid_solid(join_at_seam(piece, TopoDS::Edge(d[0]), TopoDS::Face(d[1]), TopoDS::Face(d[2]), h));
      if (out.IsNull()) continue;
      piece = out;
      joined->Merge(h);
      any = done = true;
      break;
    }
    if (!done) break;
  }
  if (!any) {  // keep OCCT's split rather than an invalid join
    before.restore();
    return piece_in;
  }
  history = joined;
  auto usd = unify(piece, dead_edges, false);
  const TopoDS_Shape out = valid_solid(usd->Shape());
  if (out.IsNull()) {
    before.restore();
    return piece;
  }
  joined->Merge(usd->History());
  return out;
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

// R11 is read in CGM's source ([V]: the result is a copy of the first body with the others united into it); the
// "next id" of some CUBIT pages is unverified. The better-supported reading wins: the first body's ids.
bool unite_keeps_first_id() { return true; }

}  // namespace hexloom::geom::ids
