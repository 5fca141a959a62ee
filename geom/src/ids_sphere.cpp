// The circles of a cut sphere as ACIS has them (docs/ids.md, "Circles of a cut sphere"): one curve per circle of
// a plane cut, one vertex per closed circle, no vertex where OCCT's sphere has a pole or its seam on the cut.
//
// OCCT's sphere has poles and a seam; a cut circle through a pole or across the seam is split there into arcs that
// meet at a vertex no other visible curve uses (a "false vertex"). ACIS's sphere has neither, so CUBIT numbers one
// curve and (for a closed circle) one vertex, and every later id follows. After a webcut, each piece whose
// sphere faces have false vertices on their boundary is rebuilt: the arcs of one circle through false vertices
// are joined into one edge, and each sphere face along them is rebuilt on a sphere surface (same centre and radius)
// whose poles and seam lie where they cost no visible vertex:
//  * a face bounded by one closed circle (a cap, a hemisphere): the pole at its middle (the axis normal to the
//    circle's plane, towards the face), the seam from the pole to the circle's one vertex;
//  * a lune (two half great circles between two antipodal corners): the poles at the corners, the seam behind it;
//  * any other face inside an open hemisphere: the poles on that hemisphere's rim, the seam behind the face;
//  * any other face with one loop (half of a sphere without a cap): the pole at the direction of its centroid, the
//    seam from the pole to a corner.
// The pcurves are exact lines in the first two cases and projections (GeomProjLib, ~1e-7) in the last two.
// Planar faces along the joined arcs (the cut faces) are rebuilt on their own surface with the joined edges. Any
// other face along a false vertex leaves the piece as OCCT made it. The result is checked (BRepCheck, volume) and
// the piece is kept unchanged when it fails.
#include "ids.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <ElCLib.hxx>
#include <ElSLib.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_Circle.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Precision.hxx>
#include <GeomProjLib.hxx>
#include <gp.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_DataMapOfShapeShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Sphere.hxx>

#include <cmath>
#include <optional>
#include <vector>

#include "hexloom/core/log.hpp"

namespace hexloom::geom::ids {

namespace {

constexpr double kTwoPi = 2 * M_PI;

bool circle_of(const TopoDS_Edge& e, gp_Circ& out) {
  if (BRep_Tool::Degenerated(e)) return false;
  BRepAdaptor_Curve a(e);
  if (a.GetType() != GeomAbs_Circle) return false;
  out = a.Circle();
  return true;
}

bool same_circle(const gp_Circ& a, const gp_Circ& b, double tol) {
  return a.Location().Distance(b.Location()) <= tol && std::abs(a.Radius() - b.Radius()) <= tol &&
         a.Axis().Direction().IsParallel(b.Axis().Direction(), 1e-7);
}

TopoDS_Vertex other_end(const TopoDS_Edge& e, const TopoDS_Vertex& v) {
  const TopoDS_Vertex a = TopExp::FirstVertex(e), b = TopExp::LastVertex(e);
  return a.IsSame(v) ? b : a;
}

/// The pcurve of an edge on the sphere `ax`, R when the edge is a latitude or a meridian of it: a line of unit
/// speed in the parameter plane with the edge's own parameter, u inside [ulo, uhi]. Null when it is neither.
Handle(Geom2d_Line) line_pcurve(const TopoDS_Edge& e, const gp_Ax3& ax, double R, double ulo, double uhi, double tol) {
  double t0, t1;
  Handle(Geom_Curve) c = BRep_Tool::Curve(e, t0, t1);
  if (c.IsNull() || !(t1 > t0)) return {};
  auto uv = [&](double t, double& u, double& v) { ElSLib::SphereParameters(ax, R, c->Value(t), u, v); };
  const double tm = 0.5 * (t0 + t1), d = 1e-4 * (t1 - t0);
  double um, vm, ud, vd;
  uv(tm, um, vm);
  uv(tm + d, ud, vd);
  const double du = std::remainder(ud - um, kTwoPi), dv = vd - vm;
  gp_Dir2d dir;
  const double slack = 1e-3 * d;
  if (std::abs(dv) < slack && std::abs(std::abs(du) - d) < slack) dir = gp_Dir2d(du > 0 ? 1 : -1, 0);
  else if (std::abs(du) < slack && std::abs(std::abs(dv) - d) < slack) dir = gp_Dir2d(0, dv > 0 ? 1 : -1);
  else return {};
  // u of the whole edge inside [ulo, uhi]: shift by whole periods
  std::optional<double> shift;
  for (int k = -2; k <= 2 && !shift; ++k) {
    const double ua = um + k * kTwoPi + dir.X() * (t0 - tm), ub = um + k * kTwoPi + dir.X() * (t1 - tm);
    if (std::min(ua, ub) >= ulo - 1e-9 && std::max(ua, ub) <= uhi + 1e-9) shift = k * kTwoPi;
  }
  if (!shift) return {};
  const gp_Pnt2d at_m(um + *shift, vm);
  Handle(Geom2d_Line) line = new Geom2d_Line(gp_Pnt2d(at_m.X() - dir.X() * tm, at_m.Y() - dir.Y() * tm), dir);
  for (int i = 0; i <= 4; ++i) {
    const double t = t0 + (t1 - t0) * i / 4;
    const gp_Pnt2d p = line->Value(t);
    if (ElSLib::SphereValue(p.X(), p.Y(), ax, R).Distance(c->Value(t)) > tol) return {};
  }
  return line;
}

/// Outward (of the solid) normal of a face as used in it, at an inner point, dotted with the direction away from
/// `centre`: > 0 when the face looks away from the centre (an outer sphere), < 0 towards it (an inner sphere).
double facing(const TopoDS_Face& f, const gp_Pnt& centre) {
  BRepAdaptor_Surface s(f);
  const double u = 0.5 * (s.FirstUParameter() + s.LastUParameter()), v = 0.5 * (s.FirstVParameter() + s.LastVParameter());
  gp_Pnt p;
  gp_Vec du, dv;
  s.D1(u, v, p, du, dv);
  gp_Vec n = du.Crossed(dv);
  if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
  return n.Dot(gp_Vec(centre, p));
}

gp_Pnt face_centroid(const TopoDS_Face& f) {
  GProp_GProps g;
  BRepGProp::SurfaceProperties(f, g);
  return g.CentreOfMass();
}

double solid_volume(const TopoDS_Shape& s) {
  GProp_GProps g;
  BRepGProp::VolumeProperties(s, g);
  return g.Mass();
}

struct Chain {
  std::vector<std::pair<TopoDS_Edge, bool>> uses;  ///< FORWARD edges, walked forward (true) or backward
  bool closed = false;
  TopoDS_Vertex start, end;  ///< the real vertices at its ends (the kept vertex twice for a closed chain)
  TopoDS_Edge edge;          ///< the joined edge
  gp_Circ circ;              ///< the joined edge's circle (its parametrization)
};

/// A joined edge along the circle of the chain: starts at the chain's start vertex and runs in the chain's walk
/// direction.
bool build_chain_edge(Chain& ch) {
  gp_Circ c0;
  if (!circle_of(ch.uses.front().first, c0)) return false;
  gp_Dir n = c0.Axis().Direction();
  if (!ch.uses.front().second) n.Reverse();
  const gp_Pnt O = c0.Location(), A = BRep_Tool::Pnt(ch.start);
  const gp_Vec ax(O, A);
  if (ax.Magnitude() < Precision::Confusion()) return false;
  gp_Vec xv = ax - gp_Vec(n) * ax.Dot(gp_Vec(n));
  if (xv.Magnitude() < Precision::Confusion()) return false;
  ch.circ = gp_Circ(gp_Ax2(O, n, gp_Dir(xv)), c0.Radius());
  double t1 = kTwoPi;
  if (!ch.closed) {
    t1 = ElCLib::Parameter(ch.circ, BRep_Tool::Pnt(ch.end));
    if (t1 < 1e-9) t1 += kTwoPi;
  }
  double tol = Precision::Confusion();
  for (auto& [e, fw] : ch.uses) tol = std::max(tol, BRep_Tool::Tolerance(e));
  Handle(Geom_Circle) gc = new Geom_Circle(ch.circ);
  BRepBuilderAPI_MakeEdge mk(gc, ch.start, ch.closed ? ch.start : ch.end, 0, t1);
  if (!mk.IsDone()) return false;
  ch.edge = mk.Edge();
  BRep_Builder().UpdateEdge(ch.edge, tol);
  return true;
}

/// FORWARD or REVERSED: the orientation of the joined edge that runs like `old_use` (an edge as used in a wire).
TopAbs_Orientation like(const Chain& ch, const TopoDS_Edge& old_use) {
  BRepAdaptor_Curve a(TopoDS::Edge(old_use.Oriented(TopAbs_FORWARD)));
  const double t = 0.5 * (a.FirstParameter() + a.LastParameter());
  gp_Pnt p;
  gp_Vec d;
  a.D1(t, p, d);
  if (old_use.Orientation() == TopAbs_REVERSED) d.Reverse();
  gp_Pnt q;
  gp_Vec dn;
  ElCLib::D1(ElCLib::Parameter(ch.circ, p), ch.circ, q, dn);
  return d.Dot(dn) > 0 ? TopAbs_FORWARD : TopAbs_REVERSED;
}

/// Where the one vertex of a closed cut circle sits (not pinned down by the note: ACIS's choice is unknown): at the
/// false vertex (OCCT's pole or seam crossing) with the largest x, then y, then z. For `sphere` + `webcut xplane`
/// that is the old pole (0, 0, r), which a later y or z cut through the centre keeps as a corner (R7).
size_t closed_circle_vertex(const std::vector<gp_Pnt>& candidates, double tol) {
  size_t best = 0;
  for (size_t k = 1; k < candidates.size(); ++k) {
    const gp_Pnt& a = candidates[best];
    const gp_Pnt& b = candidates[k];
    const double da[3] = {a.X(), a.Y(), a.Z()}, db[3] = {b.X(), b.Y(), b.Z()};
    for (int j = 0; j < 3; ++j) {
      if (db[j] > da[j] + tol) {
        best = k;
        break;
      }
      if (db[j] < da[j] - tol) break;
    }
  }
  return best;
}

/// The distinct end vertices of a loop's items.
template <class Items>
std::vector<TopoDS_Vertex> corners_of(const Items& items) {
  std::vector<TopoDS_Vertex> corners;
  for (const auto& it : items)
    for (const TopoDS_Vertex& v : {TopExp::FirstVertex(it.e), TopExp::LastVertex(it.e)}) {
      bool have = false;
      for (const TopoDS_Vertex& w : corners) have = have || w.IsSame(v);
      if (!have) corners.push_back(v);
    }
  return corners;
}

}  // namespace

TopoDS_Shape join_sphere_circles(const TopoDS_Shape& piece, Handle(BRepTools_History)& history) {
  history.Nullify();
  if (piece.IsNull() || piece.ShapeType() != TopAbs_SOLID) return piece;
  bool sphere = false;
  for (TopExp_Explorer ex(piece, TopAbs_FACE); ex.More() && !sphere; ex.Next())
    sphere = BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() == GeomAbs_Sphere;
  if (!sphere) return piece;

  TopTools_IndexedDataMapOfShapeListOfShape ef, ve;
  TopExp::MapShapesAndUniqueAncestors(piece, TopAbs_EDGE, TopAbs_FACE, ef);
  TopExp::MapShapesAndUniqueAncestors(piece, TopAbs_VERTEX, TopAbs_EDGE, ve);
  auto visible = [&](const TopoDS_Edge& e) {
    if (BRep_Tool::Degenerated(e)) return false;
    const TopTools_ListOfShape* fs = ef.Seek(e);
    if (!fs) return true;
    for (const TopoDS_Shape& f : *fs)
      if (!BRep_Tool::IsClosed(e, TopoDS::Face(f))) return true;
    return false;  // a seam
  };
  auto faces_of = [&](const TopoDS_Edge& e) {
    std::vector<TopoDS_Face> out;
    if (const TopTools_ListOfShape* fs = ef.Seek(e))
      for (const TopoDS_Shape& f : *fs) out.push_back(TopoDS::Face(f));
    return out;
  };
  auto same_faces = [](const std::vector<TopoDS_Face>& a, const std::vector<TopoDS_Face>& b) {
    if (a.size() != b.size()) return false;
    for (const TopoDS_Face& f : a) {
      bool in = false;
      for (const TopoDS_Face& g : b) in = in || f.IsSame(g);
      if (!in) return false;
    }
    return true;
  };
  double tol = 1e-7;
  for (TopExp_Explorer ex(piece, TopAbs_VERTEX); ex.More(); ex.Next())
    tol = std::max(tol, 1e-7 * (1 + gp_Vec(BRep_Tool::Pnt(TopoDS::Vertex(ex.Current())).XYZ()).Magnitude()));

  // false vertices: exactly two visible curves, arcs of one circle, between the same two faces, one a sphere
  TopTools_DataMapOfShapeShape next_at;  // the false vertices (a set)
  std::vector<std::pair<TopoDS_Vertex, std::array<TopoDS_Edge, 2>>> fv;
  for (int i = 1; i <= ve.Extent(); ++i) {
    const TopoDS_Vertex& v = TopoDS::Vertex(ve.FindKey(i));
    std::vector<TopoDS_Edge> es;
    for (const TopoDS_Shape& e : ve(i)) {
      const TopoDS_Edge ed = TopoDS::Edge(e.Oriented(TopAbs_FORWARD));
      if (visible(ed)) es.push_back(ed);
    }
    if (es.size() != 2 || es[0].IsSame(es[1])) continue;
    gp_Circ c0, c1;
    if (!circle_of(es[0], c0) || !circle_of(es[1], c1) || !same_circle(c0, c1, tol)) continue;
    const auto f0 = faces_of(es[0]);
    if (f0.size() != 2 || !same_faces(f0, faces_of(es[1]))) continue;
    bool on_sphere = false;
    for (const TopoDS_Face& f : f0) on_sphere = on_sphere || BRepAdaptor_Surface(f).GetType() == GeomAbs_Sphere;
    if (!on_sphere) continue;
    fv.push_back({v, {es[0], es[1]}});
    next_at.Bind(v, v);
  }
  if (fv.empty()) return piece;
  auto other_edge = [&](const TopoDS_Vertex& v, const TopoDS_Edge& e) {
    for (const auto& [w, es] : fv)
      if (w.IsSame(v)) return es[0].IsSame(e) ? es[1] : es[0];
    return TopoDS_Edge();
  };

  // chains of arcs through false vertices
  std::vector<Chain> chains;
  TopTools_DataMapOfShapeInteger chain_of;  // member edge -> chain index
  for (const auto& [v0, es0] : fv) {
    if (chain_of.IsBound(es0[0])) continue;
    // walk backwards from es0[0] (leaving it through v0's other side) to a real vertex or all the way round
    TopoDS_Edge cur = es0[0];
    TopoDS_Vertex at = other_end(cur, v0);  // the end of cur away from v0
    bool closed = false;
    for (size_t guard = 0; guard <= fv.size(); ++guard) {
      if (!next_at.IsBound(at)) break;
      const TopoDS_Edge prev = other_edge(at, cur);
      if (prev.IsSame(es0[0])) {
        closed = true;
        break;
      }
      at = other_end(prev, at);
      cur = prev;
    }
    Chain ch;
    ch.closed = closed;
    if (closed) {
      // start at the false vertex with the largest (x, y, z): the one vertex the joined circle keeps
      TopoDS_Edge e = es0[0];
      TopoDS_Vertex s = v0;
      // go round once collecting (vertex, edge leaving it)
      std::vector<std::pair<TopoDS_Vertex, TopoDS_Edge>> ring;
      for (size_t guard = 0; guard <= fv.size(); ++guard) {
        ring.push_back({s, e});
        s = other_end(e, s);
        e = other_edge(s, e);
        if (s.IsSame(v0)) break;
      }
      std::vector<gp_Pnt> at_ring;
      for (const auto& r : ring) at_ring.push_back(BRep_Tool::Pnt(r.first));
      const size_t best = closed_circle_vertex(at_ring, tol);
      std::rotate(ring.begin(), ring.begin() + long(best), ring.end());
      ch.start = ch.end = ring.front().first;
      for (const auto& [vx, ed] : ring) ch.uses.push_back({ed, TopExp::FirstVertex(ed).IsSame(vx)});
    } else {
      ch.start = at;
      TopoDS_Vertex s = at;
      TopoDS_Edge e = cur;
      for (size_t guard = 0; guard <= fv.size() + 1; ++guard) {
        ch.uses.push_back({e, TopExp::FirstVertex(e).IsSame(s)});
        s = other_end(e, s);
        if (!next_at.IsBound(s)) break;
        e = other_edge(s, e);
      }
      ch.end = s;
    }
    if (!build_chain_edge(ch)) return piece;
    for (auto& [e, fw] : ch.uses) chain_of.Bind(e, int(chains.size()));
    chains.push_back(std::move(ch));
  }

  // the faces along the chains, and what each becomes
  TopTools_IndexedMapOfShape touched;
  for (const Chain& ch : chains)
    for (const TopoDS_Face& f : faces_of(ch.uses.front().first)) touched.Add(f);
  TopTools_DataMapOfShapeShape new_face;
  Handle(BRepTools_History) h = new BRepTools_History;
  BRep_Builder B;
  for (int i = 1; i <= touched.Extent(); ++i) {
    const TopoDS_Face& f_in_solid = TopoDS::Face(touched(i));
    // the orientation of the face in the solid
    TopoDS_Face fs = f_in_solid;
    for (TopExp_Explorer ex(piece, TopAbs_FACE); ex.More(); ex.Next())
      if (ex.Current().IsSame(f_in_solid)) fs = TopoDS::Face(ex.Current());
    const TopoDS_Face ff = TopoDS::Face(fs.Oriented(TopAbs_FORWARD));
    BRepAdaptor_Surface as(ff);
    if (as.GetType() == GeomAbs_Plane) {
      TopLoc_Location loc;
      Handle(Geom_Surface) S = BRep_Tool::Surface(ff, loc);
      TopoDS_Face F;
      B.MakeFace(F, S, loc, BRep_Tool::Tolerance(ff));
      std::vector<TopoDS_Edge> fresh;
      for (TopExp_Explorer wx(ff, TopAbs_WIRE); wx.More(); wx.Next()) {
        TopoDS_Wire W;
        B.MakeWire(W);
        std::vector<int> done;
        for (BRepTools_WireExplorer ex(TopoDS::Wire(wx.Current()), ff); ex.More(); ex.Next()) {
          const TopoDS_Edge& e = ex.Current();
          if (const int* k = chain_of.Seek(e)) {
            if (std::find(done.begin(), done.end(), *k) != done.end()) continue;
            done.push_back(*k);
            B.Add(W, chains[size_t(*k)].edge.Oriented(like(chains[size_t(*k)], e)));
            fresh.push_back(chains[size_t(*k)].edge);
          } else {
            B.Add(W, e);
          }
        }
        W.Closed(Standard_True);
        B.Add(F, W);
      }
      for (const TopoDS_Edge& e : fresh) BRepLib::BuildPCurveForEdgeOnPlane(e, F);
      new_face.Bind(fs, F.Oriented(fs.Orientation()));
      continue;
    }
    if (as.GetType() != GeomAbs_Sphere) return piece;
    const gp_Sphere sph = as.Sphere();
    const gp_Pnt C = sph.Location();
    const double R = sph.Radius();
    // the visible items of the face's loops: joined chains and single curves
    struct Item {
      TopoDS_Edge e;  // FORWARD
      int chain = -1;
    };
    std::vector<std::vector<Item>> loops;
    for (TopExp_Explorer wx(ff, TopAbs_WIRE); wx.More(); wx.Next()) {
      std::vector<Item> items;
      for (TopExp_Explorer ex(wx.Current(), TopAbs_EDGE); ex.More(); ex.Next()) {
        const TopoDS_Edge e = TopoDS::Edge(ex.Current().Oriented(TopAbs_FORWARD));
        if (BRep_Tool::Degenerated(e) || BRep_Tool::IsClosed(e, ff)) continue;
        const int* k = chain_of.Seek(e);
        Item it{k ? chains[size_t(*k)].edge : e, k ? *k : -1};
        bool have = false;
        for (const Item& x : items) have = have || x.e.IsSame(it.e);
        if (!have) items.push_back(it);
      }
      if (!items.empty()) loops.push_back(std::move(items));
    }
    if (loops.size() != 1) return piece;
    const std::vector<Item>& items = loops.front();
    auto is_lune = [&](const std::vector<Item>& its) {
      if (its.size() != 2) return false;
      const std::vector<TopoDS_Vertex> cs = corners_of(its);
      if (cs.size() != 2) return false;
      const gp_Pnt A = BRep_Tool::Pnt(cs[0]), Bp = BRep_Tool::Pnt(cs[1]);
      return gp_Vec(C, A).Added(gp_Vec(C, Bp)).Magnitude() <= 10 * tol && std::abs(C.Distance(A) - R) <= 10 * tol;
    };
    const double outward = facing(fs, C);
    const gp_Pnt cen = face_centroid(ff);
    TopoDS_Face F;
    if (items.size() == 1 && items[0].chain >= 0 && chains[size_t(items[0].chain)].closed) {
      // a cap: the pole at its middle, the seam from the pole to the circle's vertex
      const Chain& ch = chains[size_t(items[0].chain)];
      gp_Dir a = ch.circ.Axis().Direction();
      if (gp_Vec(ch.circ.Location(), cen).Dot(gp_Vec(a)) < 0) a.Reverse();
      const gp_Pnt V = BRep_Tool::Pnt(ch.start);
      gp_Vec xv(C, V);
      xv -= gp_Vec(a) * xv.Dot(gp_Vec(a));
      if (xv.Magnitude() < tol) return piece;
      const gp_Dir xd(xv);
      const gp_Ax3 ax(C, a, xd);
      Handle(Geom_SphericalSurface) S = new Geom_SphericalSurface(ax, R);
      const double v0 = std::asin(std::clamp(gp_Vec(C, ch.circ.Location()).Dot(gp_Vec(a)) / R, -1.0, 1.0));
      B.MakeFace(F, S, Precision::Confusion());
      Handle(Geom2d_Line) pc = line_pcurve(ch.edge, ax, R, 0, kTwoPi, tol);
      if (pc.IsNull() || std::abs(pc->Direction().Y()) > 0.5) return piece;
      const double etol = BRep_Tool::Tolerance(ch.edge);
      B.UpdateEdge(ch.edge, pc, F, etol);
      // the pole and the seam (a meridian at u = 0 from the circle's vertex to the pole)
      TopoDS_Vertex P;
      B.MakeVertex(P, ElSLib::SphereValue(0, M_PI / 2, ax, R), Precision::Confusion());
      // its parameter t = v - v0 from the vertex (a circle's parameters are taken into [0, 2 pi))
      const gp_Dir vx(gp_Vec(C, V)), vy(gp_Vec(a) - gp_Vec(vx) * gp_Vec(a).Dot(gp_Vec(vx)));
      Handle(Geom_Circle) mer = new Geom_Circle(gp_Ax2(C, vx.Crossed(vy), vx), R);
      BRepBuilderAPI_MakeEdge mk(mer, ch.start, P, 0, M_PI / 2 - v0);
      if (!mk.IsDone()) return piece;
      TopoDS_Edge Sm = mk.Edge();
      B.UpdateEdge(Sm, new Geom2d_Line(gp_Pnt2d(kTwoPi, v0), gp_Dir2d(0, 1)), new Geom2d_Line(gp_Pnt2d(0, v0), gp_Dir2d(0, 1)),
                   F, std::max(etol, Precision::Confusion()));
      TopoDS_Edge D;
      B.MakeEdge(D);
      B.UpdateEdge(D, new Geom2d_Line(gp_Pnt2d(kTwoPi, M_PI / 2), gp_Dir2d(-1, 0)), F, Precision::Confusion());
      B.Range(D, F, 0, kTwoPi);
      B.Degenerated(D, Standard_True);
      B.Add(D, P.Oriented(TopAbs_FORWARD));
      B.Add(D, P.Oriented(TopAbs_REVERSED));
      TopoDS_Wire W;
      B.MakeWire(W);
      B.Add(W, ch.edge.Oriented(pc->Direction().X() > 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
      B.Add(W, Sm.Oriented(TopAbs_FORWARD));
      B.Add(W, D);
      B.Add(W, Sm.Oriented(TopAbs_REVERSED));
      W.Closed(Standard_True);
      B.Add(F, W);
    } else if (is_lune(items)) {
      // a lune: its two corners antipodal, each side a half great circle between them
      const std::vector<TopoDS_Vertex> corners = corners_of(items);
      const gp_Pnt A = BRep_Tool::Pnt(corners[0]);
      const gp_Dir a(gp_Vec(C, A));
      gp_Vec mid(C, cen);
      mid -= gp_Vec(a) * mid.Dot(gp_Vec(a));
      if (mid.Magnitude() < 1e-3 * R) return piece;
      const gp_Ax3 ax(C, a, gp_Dir(mid.Reversed()));  // the seam behind the lune: u = pi at its middle
      Handle(Geom_SphericalSurface) S = new Geom_SphericalSurface(ax, R);
      B.MakeFace(F, S, Precision::Confusion());
      struct Side {
        TopoDS_Edge e;
        Handle(Geom2d_Line) pc;
        double u;
      };
      std::vector<Side> sides;
      for (const Item& it : items) {
        Handle(Geom2d_Line) pc = line_pcurve(it.e, ax, R, 0, kTwoPi, tol);
        if (pc.IsNull() || std::abs(pc->Direction().X()) > 0.5) return piece;  // not a meridian
        sides.push_back({it.e, pc, pc->Location().X()});
      }
      if (sides[0].u > sides[1].u) std::swap(sides[0], sides[1]);
      const double u1 = sides[0].u, u2 = sides[1].u;
      if (!(u2 - u1 > 1e-9)) return piece;
      for (const Side& sd : sides) B.UpdateEdge(sd.e, sd.pc, F, BRep_Tool::Tolerance(sd.e));
      auto degenerate = [&](const TopoDS_Vertex& v, const gp_Pnt2d& from, const gp_Dir2d& d) {
        TopoDS_Edge D;
        B.MakeEdge(D);
        B.UpdateEdge(D, new Geom2d_Line(from, d), F, Precision::Confusion());
        B.Range(D, F, 0, u2 - u1);
        B.Degenerated(D, Standard_True);
        B.Add(D, v.Oriented(TopAbs_FORWARD));
        B.Add(D, v.Oriented(TopAbs_REVERSED));
        return D;
      };
      TopoDS_Wire W;
      B.MakeWire(W);
      // counter-clockwise in (u, v): up the right side (u2), left along the top (pole A), down the left side (u1),
      // right along the bottom (pole B)
      B.Add(W, sides[1].e.Oriented(sides[1].pc->Direction().Y() > 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
      B.Add(W, degenerate(corners[0], gp_Pnt2d(u2, M_PI / 2), gp_Dir2d(-1, 0)));
      B.Add(W, sides[0].e.Oriented(sides[0].pc->Direction().Y() < 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
      B.Add(W, degenerate(corners[1], gp_Pnt2d(u1, -M_PI / 2), gp_Dir2d(1, 0)));
      W.Closed(Standard_True);
      B.Add(F, W);
    } else {
      // the loops as walked on the old face, with the joined edges in place of their arcs
      std::vector<std::vector<TopoDS_Edge>> walked;
      for (TopExp_Explorer wx(ff, TopAbs_WIRE); wx.More(); wx.Next()) {
        std::vector<TopoDS_Edge> uses;
        std::vector<int> done;
        for (BRepTools_WireExplorer ex(TopoDS::Wire(wx.Current()), ff); ex.More(); ex.Next()) {
          const TopoDS_Edge& e = ex.Current();
          if (BRep_Tool::Degenerated(e) || BRep_Tool::IsClosed(e, ff)) continue;
          TopoDS_Edge use = e;
          if (const int* k = chain_of.Seek(e)) {
            if (std::find(done.begin(), done.end(), *k) != done.end()) continue;
            done.push_back(*k);
            use = TopoDS::Edge(chains[size_t(*k)].edge.Oriented(like(chains[size_t(*k)], e)));
          }
          uses.push_back(use);
        }
        if (!uses.empty()) walked.push_back(std::move(uses));
      }
      // the pcurve of a use projected on S (to 1e-9), its ends in the walk's direction
      struct Proj {
        Handle(Geom2d_Curve) c;
        gp_Pnt2d start, end;
        double tol;
      };
      auto project = [&](const TopoDS_Edge& use, const Handle(Geom_Surface)& S) -> std::optional<Proj> {
        const TopoDS_Edge ef = TopoDS::Edge(use.Oriented(TopAbs_FORWARD));
        double t0, t1, ptol = 1e-9;
        Handle(Geom_Curve) c3 = BRep_Tool::Curve(ef, t0, t1);
        if (c3.IsNull()) return std::nullopt;
        Handle(Geom2d_Curve) c2 = GeomProjLib::Curve2d(c3, t0, t1, S, ptol);
        if (c2.IsNull()) return std::nullopt;
        const bool rev = use.Orientation() == TopAbs_REVERSED;
        return Proj{c2, c2->Value(rev ? t1 : t0), c2->Value(rev ? t0 : t1), ptol};
      };
      // the edge's tolerance covers the approximation (GeomProjLib reports ~1e-7 on a unit sphere, and BRepCheck
      // measures a little more between its samples)
      auto set_pcurve = [&](const TopoDS_Edge& use, const Proj& pr, const Handle(Geom2d_Curve)& c2) {
        const TopoDS_Edge ef = TopoDS::Edge(use.Oriented(TopAbs_FORWARD));
        B.UpdateEdge(ef, c2, F, std::max(BRep_Tool::Tolerance(ef), 5 * pr.tol));
      };
      gp_Vec m(C, cen);
      if (m.Magnitude() < 1e-3 * R) return piece;
      m.Normalize();
      bool open_hemisphere = true;
      for (const Item& it : items) {
        BRepAdaptor_Curve c(it.e);
        for (int k = 0; k <= 8; ++k)
          if (gp_Vec(C, c.Value(c.FirstParameter() + (c.LastParameter() - c.FirstParameter()) * k / 8)).Dot(m) < 1e-3 * R)
            open_hemisphere = false;
      }
      if (open_hemisphere) {
        // any other face inside an open hemisphere (about the direction of its centroid): the poles on the great
        // circle that bounds that hemisphere, the seam behind the face, the pcurves projected
        gp_Dir a = gp_Dir(m).Crossed(gp::DX());
        if (std::abs(gp_Dir(m).Dot(gp::DX())) > 0.9) a = gp_Dir(m).Crossed(gp::DY());
        const gp_Ax3 ax(C, a, gp_Dir(m.Reversed()));  // u = pi at the face's middle
        Handle(Geom_SphericalSurface) S = new Geom_SphericalSurface(ax, R);
        B.MakeFace(F, S, Precision::Confusion());
        for (const auto& uses : walked) {
          TopoDS_Wire W;
          B.MakeWire(W);
          for (const TopoDS_Edge& use : uses) {
            auto pr = project(use, S);
            if (!pr) return piece;
            // u = pi at the middle: every pcurve inside (0, 2 pi)
            const double mid = 0.5 * (pr->start.X() + pr->end.X());
            const double k = std::round((M_PI - mid) / kTwoPi);
            set_pcurve(use, *pr, k != 0 ? Handle(Geom2d_Curve)::DownCast(pr->c->Translated(gp_Vec2d(k * kTwoPi, 0))) : pr->c);
            B.Add(W, use);
          }
          W.Closed(Standard_True);
          B.Add(F, W);
        }
      } else {
        // a face around the direction of its centroid (one loop with corners, e.g. half of a sphere without a cap):
        // the pole there, the seam from the pole to a corner, the loop's pcurves projected and shifted by whole
        // periods so that the loop runs once round the pole from u = 0 to u = 2 pi
        if (walked.size() != 1) return piece;
        std::vector<TopoDS_Edge> uses = walked.front();
        std::vector<gp_Pnt> starts;
        for (const TopoDS_Edge& u : uses) starts.push_back(BRep_Tool::Pnt(TopExp::FirstVertex(u, Standard_True)));
        const size_t k0 = closed_circle_vertex(starts, tol);
        std::rotate(uses.begin(), uses.begin() + long(k0), uses.end());
        const TopoDS_Vertex K = TopExp::FirstVertex(uses.front(), Standard_True);
        const gp_Pnt Kp = BRep_Tool::Pnt(K);
        const gp_Dir a(m);
        gp_Vec xv(C, Kp);
        xv -= gp_Vec(a) * xv.Dot(gp_Vec(a));
        if (xv.Magnitude() < 1e-3 * R) return piece;
        const gp_Dir xd(xv);
        const gp_Ax3 ax(C, a, xd);
        Handle(Geom_SphericalSurface) S = new Geom_SphericalSurface(ax, R);
        double uK, vK;
        ElSLib::SphereParameters(ax, R, Kp, uK, vK);
        if (!(vK < M_PI / 2 - 1e-6)) return piece;
        B.MakeFace(F, S, Precision::Confusion());
        TopoDS_Wire W;
        B.MakeWire(W);
        gp_Pnt2d at(0, vK);
        for (size_t i = 0; i < uses.size(); ++i) {
          auto pr = project(uses[i], S);
          if (!pr) return piece;
          const double k = std::round((at.X() - pr->start.X()) / kTwoPi);
          Handle(Geom2d_Curve) c2 = pr->c;
          if (k != 0) c2 = Handle(Geom2d_Curve)::DownCast(c2->Translated(gp_Vec2d(k * kTwoPi, 0)));
          const gp_Pnt2d s0(pr->start.X() + k * kTwoPi, pr->start.Y()), e0(pr->end.X() + k * kTwoPi, pr->end.Y());
          if (s0.Distance(at) > 1e-6) return piece;
          set_pcurve(uses[i], *pr, c2);
          B.Add(W, uses[i]);
          at = e0;
        }
        if (at.Distance(gp_Pnt2d(kTwoPi, vK)) > 1e-6) return piece;  // once round the pole, counter-clockwise
        TopoDS_Vertex P;
        B.MakeVertex(P, ElSLib::SphereValue(0, M_PI / 2, ax, R), Precision::Confusion());
        const gp_Dir vx(gp_Vec(C, Kp)), vy(gp_Vec(a) - gp_Vec(vx) * gp_Vec(a).Dot(gp_Vec(vx)));
        Handle(Geom_Circle) mer = new Geom_Circle(gp_Ax2(C, vx.Crossed(vy), vx), R);
        BRepBuilderAPI_MakeEdge mk(mer, K, P, 0, M_PI / 2 - vK);
        if (!mk.IsDone()) return piece;
        TopoDS_Edge Sm = mk.Edge();
        B.UpdateEdge(Sm, new Geom2d_Line(gp_Pnt2d(kTwoPi, vK), gp_Dir2d(0, 1)), new Geom2d_Line(gp_Pnt2d(0, vK), gp_Dir2d(0, 1)),
                     F, std::max(BRep_Tool::Tolerance(K), Precision::Confusion()));
        TopoDS_Edge D;
        B.MakeEdge(D);
        B.UpdateEdge(D, new Geom2d_Line(gp_Pnt2d(kTwoPi, M_PI / 2), gp_Dir2d(-1, 0)), F, Precision::Confusion());
        B.Range(D, F, 0, kTwoPi);
        B.Degenerated(D, Standard_True);
        B.Add(D, P.Oriented(TopAbs_FORWARD));
        B.Add(D, P.Oriented(TopAbs_REVERSED));
        B.Add(W, Sm.Oriented(TopAbs_FORWARD));
        B.Add(W, D);
        B.Add(W, Sm.Oriented(TopAbs_REVERSED));
        W.Closed(Standard_True);
        B.Add(F, W);
      }
    }
    // the natural normal of the new surface points away from the centre
    new_face.Bind(fs, F.Oriented(outward > 0 ? TopAbs_FORWARD : TopAbs_REVERSED));
  }

  // the new solid: every shell with the rebuilt faces (the faces' orientations as the explorer gives them, in
  // FORWARD shells)
  for (TopoDS_Iterator it(piece); it.More(); it.Next())
    if (it.Value().Orientation() != TopAbs_FORWARD) return piece;
  TopoDS_Solid out;
  B.MakeSolid(out);
  for (TopExp_Explorer sx(piece, TopAbs_SHELL); sx.More(); sx.Next()) {
    TopoDS_Shell sh;
    B.MakeShell(sh);
    for (TopExp_Explorer fx(sx.Current(), TopAbs_FACE); fx.More(); fx.Next()) {
      const TopoDS_Shape* nf = new_face.Seek(fx.Current());
      B.Add(sh, nf ? *nf : fx.Current());
    }
    sh.Closed(Standard_True);
    B.Add(out, sh.Oriented(sx.Current().Orientation()));
  }
  const double v_old = solid_volume(piece), v_new = solid_volume(out);
  if (!BRepCheck_Analyzer(out).IsValid() || std::abs(v_new - v_old) > 1e-4 * std::abs(v_old)) {
    log::debug("geom", "webcut: a cut sphere's circles could not be joined (the result is invalid); OCCT's arcs are kept");
    return piece;
  }
  for (TopTools_DataMapOfShapeShape::Iterator it(new_face); it.More(); it.Next()) h->AddModified(it.Key(), it.Value());
  for (const Chain& ch : chains)
    for (const auto& [e, fw] : ch.uses) h->AddModified(e, ch.edge);
  TopTools_IndexedMapOfShape now;
  TopExp::MapShapes(out, now);
  for (TopAbs_ShapeEnum t : {TopAbs_VERTEX, TopAbs_EDGE})
    for (TopExp_Explorer ex(piece, t); ex.More(); ex.Next())
      if (!now.Contains(ex.Current()) && h->Modified(ex.Current()).IsEmpty() && !h->IsRemoved(ex.Current()))
        h->Remove(ex.Current());
  history = h;
  return out;
}

}  // namespace hexloom::geom::ids
