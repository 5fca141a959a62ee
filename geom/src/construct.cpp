// Bottom-up geometry: free vertices and curves, sheet surfaces from vertices, curves or a plane, volumes from
// surfaces, deletion of free entities (hexloom/geom/construct.hpp; docs/geometry.md, "Bottom-up geometry").
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepOffsetAPI_MakeFilling.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <ElCLib.hxx>
#include <ElSLib.hxx>
#include <gp_Ax3.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeCircle.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Curve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <ShapeFix_Face.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "construct_detail.hpp"
#include "hexloom/geom/construct.hpp"

namespace hexloom::geom {

namespace detail {

BBox model_extent(const Model::Impl& m, bool exact) {
  BBox b;
  auto add = [&](const TopoDS_Shape& s) {
    BBox x = shape_bbox(s, exact);
    b.add(x.lo);
    b.add(x.hi);
  };
  for (auto& [id, rec] : m.vols) add(rec.solid);
  for (auto& [key, s] : m.free) add(s);
  return b;
}

double model_scale(const Model::Impl& m) {
  BBox b = model_extent(m, false);
  return 1 + (b.lo.x <= b.hi.x ? b.diagonal() : 0);
}

void match_ids(const Model::Impl& m, const TopoDS_Shape& result, EntityType t, const std::vector<int>& ids,
               std::vector<std::pair<TopoDS_Shape, int>>& presets) {
  const TopAbs_ShapeEnum type = t == EntityType::Surface ? TopAbs_FACE : t == EntityType::Curve ? TopAbs_EDGE : TopAbs_VERTEX;
  TopTools_IndexedMapOfShape subs;
  TopExp::MapShapes(result, type, subs);
  const double tol = 1e-6 * model_scale(m);
  for (int id : ids) {
    const IdSpace& sp = m.space(t);
    auto it = sp.aliases.find(id);
    if (it == sp.aliases.end()) continue;
    const TopoDS_Shape& old = it->second.front().shape;
    for (int i = 1; i <= subs.Extent(); ++i) {
      if (type == TopAbs_EDGE && BRep_Tool::Degenerated(TopoDS::Edge(subs(i)))) continue;
      if (coincident(old, subs(i), tol)) {
        presets.push_back({subs(i), id});
        break;
      }
    }
  }
}

bool free_id(const Model::Impl& m, EntityType t, int id) {
  const IdSpace& sp = m.space(t);
  auto it = sp.aliases.find(id);
  if (it == sp.aliases.end()) return false;
  for (const Alias& a : it->second)
    if (a.volume > 0 && !m.is_sheet(a.volume)) return false;
  return true;
}

int consumable_owner(const Model::Impl& m, EntityType t, int id) {
  const IdSpace& sp = m.space(t);
  auto it = sp.aliases.find(id);
  if (it == sp.aliases.end() || it->second.size() != 1) return 0;
  const int key = it->second.front().volume;
  if (t == EntityType::Surface) {
    if (key < 0 || !m.is_sheet(key)) return 0;
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(m.solid(key), TopAbs_FACE, faces);
    return faces.Extent() == 1 ? key : 0;
  }
  if (key > 0) return 0;
  const TopAbs_ShapeEnum want = t == EntityType::Curve ? TopAbs_EDGE : TopAbs_VERTEX;
  return m.owner(key).ShapeType() == want ? key : 0;
}

int add_sheet(Model::Impl& m, const TopoDS_Shape& face, const std::vector<int>& removed,
              const std::vector<std::pair<TopoDS_Shape, int>>& presets) {
  std::vector<TopoDS_Face> order;
  for (TopExp_Explorer ex(face, TopAbs_FACE); ex.More(); ex.Next()) order.push_back(TopoDS::Face(ex.Current()));
  NewVolume nv{m.fresh_volume(), m.fresh_body(), face, order};
  const int id = nv.id;
  m.commit(removed, {nv}, {}, presets);
  return id;
}

const TopoDS_Face& surface_face(const Model::Impl& m, int s) { return m.face(s); }

}  // namespace detail

namespace {

using detail::consumable_owner;
using detail::guarded;
using detail::free_id;
using detail::match_ids;

[[noreturn]] void fail(const std::string& msg) { throw GeometryError(msg); }


gp_Pnt vertex_point(const Model& m, int v, const std::string& cmd) {
  if (!m.exists(EntityType::Vertex, v)) fail(fmt::format("{}: vertex {} does not exist", cmd, v));
  return to_pnt(m.vertex_position(v));
}

/// A unit vector perpendicular to n (the plane's first axis): the x axis projected onto the plane, or y when n
/// is close to x.
gp_Dir plane_x(const gp_Dir& n) {
  gp_Vec ref = std::abs(n.X()) > 0.9 ? gp_Vec(0, 1, 0) : gp_Vec(1, 0, 0);
  gp_Vec x = ref - gp_Vec(n) * ref.Dot(gp_Vec(n));
  return gp_Dir(x);
}

/// Inputs of a new free curve: the vertices it ends at (consumed when free) and the presets of their ids.
struct CurveBuild {
  Model::Impl& m;
  std::vector<int> removed;
  std::vector<std::pair<TopoDS_Shape, int>> presets;
  std::map<int, TopoDS_Vertex> made;  // vertex id -> new vertex (one per id)

  /// The vertex of the new curve at an existing vertex id: consumed (its id kept) when free, else a new vertex.
  TopoDS_Vertex at(int id) {
    auto it = made.find(id);
    if (it != made.end()) return it->second;
    const TopoDS_Vertex& rep = m.vertex(id);
    TopoDS_Vertex v = BRepBuilderAPI_MakeVertex(BRep_Tool::Pnt(rep)).Vertex();
    if (free_id(m, EntityType::Vertex, id)) {
      if (int key = consumable_owner(m, EntityType::Vertex, id)) removed.push_back(key);
      presets.push_back({v, id});
    }
    made[id] = v;
    return v;
  }
  TopoDS_Vertex at_point(const gp_Pnt& p) { return BRepBuilderAPI_MakeVertex(p).Vertex(); }

  int commit(const TopoDS_Edge& e) {
    NewVolume nv{m.fresh_free(), 0, e, {}};
    std::sort(removed.begin(), removed.end());
    removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
    m.commit(removed, {nv}, {}, presets);
    return m.curves.find(e);
  }
};

TopoDS_Edge edge_of(BRepBuilderAPI_MakeEdge& mk, const std::string& cmd) {
  if (!mk.IsDone()) fail(fmt::format("{}: the curve could not be built (OpenCASCADE edge error {})", cmd, int(mk.Error())));
  return mk.Edge();
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
bool is_sheet_volume(const Model& m, int volume) { return m.impl().is_sheet(volume); }

bool is_free(const Model& m, EntityType type, int id) {
  if (type == EntityType::Body || type == EntityType::Volume) return false;
  return free_id(m.impl(), type, id);
}

int create_vertex(Model& m, const Vec3& p) {
  Model::Impl& im = m.impl();
  TopoDS_Vertex v = BRepBuilderAPI_MakeVertex(to_pnt(p)).Vertex();
  im.commit({}, {NewVolume{im.fresh_free(), 0, v, {}}});
  return im.vertices.find(v);
}

int create_line(Model& m, int a, int b) {
  const std::string cmd = fmt::format("create curve vertex {} {}", a, b);
  gp_Pnt pa = vertex_point(m, a, cmd), pb = vertex_point(m, b, cmd);
  if (a == b || pa.Distance(pb) <= 1e-9 * detail::model_scale(m.impl()))
    fail(fmt::format("{}: the two vertices coincide; a line needs two distinct points", cmd));
  CurveBuild cb{m.impl(), {}, {}, {}};
  TopoDS_Vertex va = cb.at(a), vb = cb.at(b);
  return guarded(cmd, [&] {
    BRepBuilderAPI_MakeEdge mk(va, vb);
    return cb.commit(edge_of(mk, cmd));
  });
}

int create_arc_three(Model& m, int a, int b, int c, bool full) {
  const std::string cmd = fmt::format("create curve arc three vertex {} {} {}{}", a, b, c, full ? " full" : "");
  gp_Pnt pa = vertex_point(m, a, cmd), pb = vertex_point(m, b, cmd), pc = vertex_point(m, c, cmd);
  const double tol = 1e-9 * detail::model_scale(m.impl());
  if (gp_Vec(pa, pb).Crossed(gp_Vec(pa, pc)).Magnitude() <= tol * (pa.Distance(pb) + pa.Distance(pc)))
    fail(fmt::format("{}: the three vertices are collinear (or coincide); no circle passes through them", cmd));
  CurveBuild cb{m.impl(), {}, {}, {}};
  return guarded(cmd, [&] {
    if (full) {
      Handle(Geom_Circle) circ = GC_MakeCircle(pa, pb, pc).Value();
      const double t0 = ElCLib::Parameter(circ->Circ(), pa);
      TopoDS_Vertex va = cb.at(a);
      BRepBuilderAPI_MakeEdge mk(circ, va, va, t0, t0 + 2 * M_PI);
      return cb.commit(edge_of(mk, cmd));
    }
    Handle(Geom_TrimmedCurve) arc = GC_MakeArcOfCircle(pa, pb, pc).Value();
    TopoDS_Vertex va = cb.at(a), vc = cb.at(c);
    BRepBuilderAPI_MakeEdge mk(arc, va, vc);
    return cb.commit(edge_of(mk, cmd));
  });
}

int create_arc_center(Model& m, int center, int a, int b, std::optional<double> radius, std::optional<Vec3> normal,
                      bool full) {
  const std::string cmd = fmt::format("create curve arc center vertex {} {} {}", center, a, b);
  gp_Pnt pc = vertex_point(m, center, cmd), pa = vertex_point(m, a, cmd), pb = vertex_point(m, b, cmd);
  const double tol = 1e-9 * detail::model_scale(m.impl());
  gp_Vec da(pc, pa), db(pc, pb);
  if (da.Magnitude() <= tol) fail(fmt::format("{}: start vertex {} is at the centre", cmd, a));
  if (db.Magnitude() <= tol) fail(fmt::format("{}: end vertex {} is at the centre", cmd, b));
  gp_Vec n;
  if (normal) {
    n = gp_Vec(normal->x, normal->y, normal->z);
    if (n.Magnitude() == 0) fail(fmt::format("{}: the normal is zero", cmd));
  } else {
    n = da.Crossed(db);
    if (n.Magnitude() <= 1e-9 * da.Magnitude() * db.Magnitude())
      fail(fmt::format("{}: the centre and the two vertices are collinear; give the arc's 'normal <nx> <ny> <nz>'", cmd));
  }
  gp_Dir nd(n);
  const double r = radius ? *radius : da.Magnitude();
  if (!(r > 0)) fail(fmt::format("{}: radius {} must be positive", cmd, r));
  // directions projected onto the arc's plane
  gp_Vec ua = da - gp_Vec(nd) * da.Dot(gp_Vec(nd)), ub = db - gp_Vec(nd) * db.Dot(gp_Vec(nd));
  if (ua.Magnitude() <= tol || ub.Magnitude() <= tol)
    fail(fmt::format("{}: a vertex lies on the arc's axis (normal through the centre)", cmd));
  gp_Circ circ(gp_Ax2(pc, nd, gp_Dir(ua)), r);
  double t1 = ElCLib::Parameter(circ, pc.Translated(ub));
  if (full || t1 <= 1e-12) t1 = 2 * M_PI;
  const double rt = 1e-7 * (1 + r);
  const gp_Pnt qa = ElCLib::Value(0, circ), qb = ElCLib::Value(t1, circ);
  CurveBuild cb{m.impl(), {}, {}, {}};
  return guarded(cmd, [&] {
    TopoDS_Vertex va = qa.Distance(pa) <= rt ? cb.at(a) : cb.at_point(qa);
    TopoDS_Vertex vb = full ? va : (qb.Distance(pb) <= rt ? cb.at(b) : cb.at_point(qb));
    Handle(Geom_Circle) gc = new Geom_Circle(circ);
    BRepBuilderAPI_MakeEdge mk(gc, va, vb, 0, t1);
    return cb.commit(edge_of(mk, cmd));
  });
}

int create_spline(Model& m, const std::vector<int>& vs) {
  const std::string cmd = "create curve spline";
  if (vs.size() < 2) fail(fmt::format("{}: give at least two vertices ({} given)", cmd, vs.size()));
  const bool closed = vs.size() > 3 && vs.front() == vs.back();
  const size_t n = closed ? vs.size() - 1 : vs.size();
  Handle(TColgp_HArray1OfPnt) pts = new TColgp_HArray1OfPnt(1, int(n));
  const double tol = 1e-9 * detail::model_scale(m.impl());
  for (size_t i = 0; i < n; ++i) {
    pts->SetValue(int(i) + 1, vertex_point(m, vs[i], cmd));
    if (i > 0 && pts->Value(int(i)).Distance(pts->Value(int(i) + 1)) <= tol)
      fail(fmt::format("{}: vertices {} and {} coincide", cmd, vs[i - 1], vs[i]));
  }
  CurveBuild cb{m.impl(), {}, {}, {}};
  return guarded(cmd, [&] {
    GeomAPI_Interpolate ip(pts, closed, 1e-9);
    ip.Perform();
    if (!ip.IsDone()) fail(fmt::format("{}: no spline interpolates the vertices", cmd));
    Handle(Geom_BSplineCurve) bs = ip.Curve();
    Handle(Geom_Curve) c = bs;
    TopoDS_Vertex va = cb.at(vs.front());
    TopoDS_Vertex vb = closed ? va : cb.at(vs.back());
    BRepBuilderAPI_MakeEdge mk(c, va, vb, c->FirstParameter(), c->LastParameter());
    return cb.commit(edge_of(mk, cmd));
  });
}

int create_circle(Model& m, double radius, const Vec3& center, const Vec3& normal) {
  return create_arc_radius(m, radius, center, normal, 0, 360);
}

int create_arc_radius(Model& m, double radius, const Vec3& center, const Vec3& normal, double start_deg,
                      double stop_deg) {
  const std::string cmd = "create curve arc radius";
  if (!(radius > 0)) fail(fmt::format("{}: radius {} must be positive", cmd, radius));
  if (norm(normal) == 0) fail(fmt::format("{}: the normal is zero", cmd));
  double sweep = stop_deg - start_deg;
  if (!(sweep > 0) || sweep > 360 + 1e-9)
    fail(fmt::format("{}: stop angle {} must be above start angle {} by at most 360", cmd, stop_deg, start_deg));
  const bool full = std::abs(sweep - 360) <= 1e-9;
  gp_Dir nd(normal.x, normal.y, normal.z);
  gp_Circ circ(gp_Ax2(to_pnt(center), nd, plane_x(nd)), radius);
  const double t0 = start_deg * M_PI / 180, t1 = stop_deg * M_PI / 180;
  CurveBuild cb{m.impl(), {}, {}, {}};
  return guarded(cmd, [&] {
    TopoDS_Vertex va = cb.at_point(ElCLib::Value(t0, circ));
    TopoDS_Vertex vb = full ? va : cb.at_point(ElCLib::Value(t1, circ));
    Handle(Geom_Circle) gc = new Geom_Circle(circ);
    BRepBuilderAPI_MakeEdge mk(gc, va, vb, t0, full ? t0 + 2 * M_PI : t1);
    return cb.commit(edge_of(mk, cmd));
  });
}

// ---------------------------------------------------------------------------------------------------------
namespace {

/// Orient a planar face so that the largest component of its normal is positive (a zplane sheet faces +z).
TopoDS_Face orient_planar(const TopoDS_Face& f) {
  BRepAdaptor_Surface as(f);
  if (as.GetType() != GeomAbs_Plane) return f;
  gp_Dir n = as.Plane().Axis().Direction();
  if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
  double c[3] = {n.X(), n.Y(), n.Z()};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(c[i]) > std::abs(c[k]) + 1e-12) k = i;
  return c[k] < 0 ? TopoDS::Face(f.Reversed()) : f;
}

/// Surfaces from curves: shared vertices per point, closed loops, nesting.
struct SurfaceBuild {
  Model::Impl& m;
  std::string cmd;
  double tol;
  std::vector<int> removed;
  std::vector<int> free_curves, free_vertices;
  std::vector<gp_Pnt> points;            // one per point cluster
  std::vector<TopoDS_Vertex> cluster_v;  // the new vertex of each cluster

  int cluster(const gp_Pnt& p) {
    for (size_t i = 0; i < points.size(); ++i)
      if (points[i].Distance(p) <= tol) return int(i);
    points.push_back(p);
    cluster_v.push_back(BRepBuilderAPI_MakeVertex(p).Vertex());
    return int(points.size()) - 1;
  }

  void use_vertex(int id) {
    if (!free_id(m, EntityType::Vertex, id)) return;
    free_vertices.push_back(id);
    if (int key = consumable_owner(m, EntityType::Vertex, id)) removed.push_back(key);
  }
  void use_curve(int id) {
    if (!free_id(m, EntityType::Curve, id)) return;
    free_curves.push_back(id);
    if (int key = consumable_owner(m, EntityType::Curve, id)) removed.push_back(key);
  }

  /// The sheet bodies: register each face with the presets of the free inputs.
  std::vector<int> commit(const std::vector<TopoDS_Face>& faces) {
    std::sort(removed.begin(), removed.end());
    removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
    // every face's presets before the first commit consumes the inputs
    std::vector<std::vector<std::pair<TopoDS_Shape, int>>> presets(faces.size());
    for (size_t k = 0; k < faces.size(); ++k) {
      match_ids(m, faces[k], EntityType::Curve, free_curves, presets[k]);
      match_ids(m, faces[k], EntityType::Vertex, free_vertices, presets[k]);
    }
    std::vector<int> out;
    for (size_t k = 0; k < faces.size(); ++k) {
      const int v = detail::add_sheet(m, faces[k], k == 0 ? removed : std::vector<int>{}, presets[k]);
      out.push_back(m.sub_ids(m.solid(v), 2).front());
    }
    return out;
  }
};

/// A planar face on a wire, or a filled (plate) face when the wire is not planar and `fill` is allowed.
TopoDS_Face face_on_wire(const TopoDS_Wire& w, bool fill, const std::string& cmd) {
  BRepBuilderAPI_MakeFace mf(w, Standard_True);
  if (mf.IsDone()) {
    ShapeFix_Face fix(mf.Face());
    fix.FixOrientation();
    return fix.Face();
  }
  if (!fill) fail(fmt::format("{}: the loop is not planar", cmd));
  BRepOffsetAPI_MakeFilling fl;
  for (TopExp_Explorer ex(w, TopAbs_EDGE); ex.More(); ex.Next()) fl.Add(TopoDS::Edge(ex.Current()), GeomAbs_C0);
  fl.Build();
  if (!fl.IsDone()) fail(fmt::format("{}: the loop is not planar and OpenCASCADE could not fill it", cmd));
  TopoDS_Shape s = fl.Shape();
  TopExp_Explorer ex(s, TopAbs_FACE);
  if (!ex.More()) fail(fmt::format("{}: the filling produced no face", cmd));
  return TopoDS::Face(ex.Current());
}

}  // namespace

int create_surface_from_vertices(Model& m, const std::vector<int>& vin) {
  Model::Impl& im = m.impl();
  std::string cmd = "create surface vertex";
  std::vector<int> vs = vin;
  if (vs.size() > 3 && vs.front() == vs.back()) vs.pop_back();
  if (vs.size() < 3) fail(fmt::format("{}: a surface needs at least three vertices ({} given)", cmd, vs.size()));
  for (size_t i = 0; i < vs.size(); ++i)
    for (size_t j = i + 1; j < vs.size(); ++j)
      if (vs[i] == vs[j]) fail(fmt::format("{}: vertex {} is listed twice", cmd, vs[i]));
  SurfaceBuild sb{im, cmd, 1e-7 * detail::model_scale(im), {}, {}, {}, {}, {}};
  std::vector<int> cl;
  for (int v : vs) {
    gp_Pnt p = vertex_point(m, v, cmd);
    int c = sb.cluster(p);
    if (std::find(cl.begin(), cl.end(), c) != cl.end()) fail(fmt::format("{}: vertex {} coincides with another vertex", cmd, v));
    cl.push_back(c);
    sb.use_vertex(v);
  }
  return guarded(cmd, [&] {
    BRepBuilderAPI_MakeWire mw;
    for (size_t i = 0; i < cl.size(); ++i) {
      BRepBuilderAPI_MakeEdge me(sb.cluster_v[cl[i]], sb.cluster_v[cl[(i + 1) % cl.size()]]);
      mw.Add(edge_of(me, cmd));
    }
    if (!mw.IsDone()) fail(fmt::format("{}: the polygon could not be closed", cmd));
    TopoDS_Face f = orient_planar(face_on_wire(mw.Wire(), vs.size() <= 4, cmd + " (the vertices are not coplanar)"));
    return sb.commit({f}).front();
  });
}

std::vector<int> create_surfaces_from_curves(Model& m, const std::vector<int>& cin) {
  Model::Impl& im = m.impl();
  const std::string cmd = "create surface curve";
  std::vector<int> cs = cin;
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  if (cs.empty()) fail(fmt::format("{}: no curve given", cmd));
  SurfaceBuild sb{im, cmd, 1e-6 * detail::model_scale(im), {}, {}, {}, {}, {}};
  // rebuild every curve between one new vertex per point
  struct E { int curve; int a, b; TopoDS_Edge edge; };
  std::vector<E> es;
  for (int c : cs) {
    if (!m.exists(EntityType::Curve, c)) fail(fmt::format("{}: curve {} does not exist", cmd, c));
    const TopoDS_Edge& rep = im.edge(c);
    double f, l;
    Handle(Geom_Curve) g = BRep_Tool::Curve(rep, f, l);
    if (g.IsNull()) fail(fmt::format("{}: curve {} has no 3-D geometry", cmd, c));
    gp_Pnt p0 = g->Value(f), p1 = g->Value(l);
    int a = sb.cluster(p0), b = sb.cluster(p1);
    TopoDS_Edge e = guarded(cmd, [&] {
      BRepBuilderAPI_MakeEdge mk(g, sb.cluster_v[a], sb.cluster_v[b], f, l);
      return edge_of(mk, cmd);
    });
    es.push_back({c, a, b, e});
    sb.use_curve(c);
    for (int v : m.curve_vertices(c)) sb.use_vertex(v);
  }
  // closed loops: every point must end exactly two curve ends
  std::map<int, std::vector<int>> at;  // cluster -> curve indices (twice for a closed curve)
  for (size_t i = 0; i < es.size(); ++i) {
    at[es[i].a].push_back(int(i));
    at[es[i].b].push_back(int(i));
  }
  auto vertex_name = [&](int cl) {
    for (const E& e : es) {
      auto v = m.curve_vertices(e.curve);
      if (e.a == cl) return v[0];
      if (e.b == cl) return v[1];
    }
    return 0;
  };
  for (auto& [cl, list] : at)
    if (list.size() != 2)
      fail(fmt::format("{}: the curves do not form closed loops: {} of them end at vertex {} (a loop needs 2)", cmd,
                       list.size(), vertex_name(cl)));
  std::vector<bool> used(es.size(), false);
  std::vector<TopoDS_Wire> wires;
  std::vector<int> wire_first;  // lowest curve id of each loop
  for (size_t s = 0; s < es.size(); ++s) {
    if (used[s]) continue;
    BRepBuilderAPI_MakeWire mw;
    int cur = int(s), end = es[s].b;
    const int start = es[s].a;
    int lowest = es[s].curve;
    guarded(cmd, [&] { mw.Add(es[cur].edge); return 0; });
    used[cur] = true;
    while (end != start) {
      int next = -1;
      for (int k : at[end])
        if (!used[k]) next = k;
      if (next < 0) fail(fmt::format("{}: the loop through curve {} does not close", cmd, es[s].curve));
      guarded(cmd, [&] { mw.Add(es[next].edge); return 0; });
      if (!mw.IsDone()) fail(fmt::format("{}: curve {} does not connect to the loop of curve {}", cmd, es[next].curve, es[s].curve));
      used[next] = true;
      lowest = std::min(lowest, es[next].curve);
      end = es[next].a == end ? es[next].b : es[next].a;
    }
    wires.push_back(mw.Wire());
    wire_first.push_back(lowest);
  }
  // one face per loop, then nesting: a loop inside another (odd depth) is a hole of its parent
  const bool single = wires.size() == 1;
  std::vector<TopoDS_Face> faces;
  std::vector<double> areas;
  for (size_t k = 0; k < wires.size(); ++k) {
    TopoDS_Face f = guarded(cmd, [&] {
      return face_on_wire(wires[k], single, fmt::format("{} (loop of curve {})", cmd, wire_first[k]));
    });
    faces.push_back(f);
    areas.push_back(face_area_accurate(f));
  }
  auto inside = [&](size_t j, size_t i) {  // loop j inside face i
    if (areas[j] >= areas[i]) return false;
    BRepAdaptor_Surface si(faces[i]);
    for (TopExp_Explorer ex(wires[j], TopAbs_EDGE); ex.More(); ex.Next()) {
      double f, l;
      Handle(Geom_Curve) g = BRep_Tool::Curve(TopoDS::Edge(ex.Current()), f, l);
      gp_Pnt p = g->Value(0.5 * (f + l));
      if (si.GetType() == GeomAbs_Plane && std::abs(si.Plane().Distance(p)) > sb.tol) return false;
      BRepClass_FaceClassifier fc(faces[i], p, sb.tol);
      if (fc.State() != TopAbs_IN) return false;
    }
    return true;
  };
  std::vector<int> parent(wires.size(), -1), depth(wires.size(), 0);
  for (size_t j = 0; j < wires.size(); ++j)
    for (size_t i = 0; i < wires.size(); ++i)
      if (i != j && inside(j, i)) {
        ++depth[j];
        if (parent[j] < 0 || areas[i] < areas[size_t(parent[j])]) parent[j] = int(i);
      }
  std::vector<TopoDS_Face> out;
  std::vector<int> order;
  for (size_t i = 0; i < wires.size(); ++i)
    if (depth[i] % 2 == 0) order.push_back(int(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) { return wire_first[a] < wire_first[b]; });
  for (int i : order) {
    TopoDS_Face f = faces[size_t(i)];
    bool holes = false;
    BRepBuilderAPI_MakeFace mf(f);
    for (size_t j = 0; j < wires.size(); ++j)
      if (parent[j] == i && depth[j] % 2 == 1) {
        mf.Add(TopoDS::Wire(wires[j].Reversed()));
        holes = true;
      }
    if (holes) {
      f = guarded(cmd, [&] {
        ShapeFix_Face fix(mf.Face());
        fix.FixOrientation();
        return fix.Face();
      });
    }
    out.push_back(orient_planar(f));
  }
  return guarded(cmd, [&] { return sb.commit(out); });
}

int create_planar_surface(Model& m, const Plane& pl) {
  Model::Impl& im = m.impl();
  const std::string cmd = "create planar surface";
  if (norm(pl.normal) == 0) fail(fmt::format("{}: the plane's normal is zero", cmd));
  gp_Dir n(pl.normal.x, pl.normal.y, pl.normal.z);
  gp_Pln pln(gp_Ax3(to_pnt(pl.point), n, plane_x(n)));
  const BBox b = detail::model_extent(im, true);
  double u0 = -1, u1 = 1, v0 = -1, v1 = 1;
  if (b.lo.x <= b.hi.x) {
    u0 = v0 = 1e300;
    u1 = v1 = -1e300;
    for (int c = 0; c < 8; ++c) {
      gp_Pnt p(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
      double u, v;
      ElSLib::Parameters(pln, p, u, v);
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
    double ext = 0.1 * std::max({u1 - u0, v1 - v0, 1e-9});
    u0 -= ext, u1 += ext, v0 -= ext, v1 += ext;
  }
  return guarded(cmd, [&] {
    BRepBuilderAPI_MakeFace mf(pln, u0, u1, v0, v1);
    if (!mf.IsDone()) fail(fmt::format("{}: the face could not be built", cmd));
    const int v = detail::add_sheet(im, mf.Face(), {}, {});
    return im.sub_ids(im.solid(v), 2).front();
  });
}

std::vector<int> create_midsurface(Model& m, int volume, int a, int b) {
  Model::Impl& im = m.impl();
  const std::string cmd = fmt::format("create midsurface volume {} surface {} {}", volume, a, b);
  if (!m.exists(EntityType::Volume, volume)) fail(fmt::format("{}: volume {} does not exist", cmd, volume));
  if (im.is_sheet(volume)) fail(fmt::format("{}: volume {} is a sheet body", cmd, volume));
  const auto faces = m.volume_surfaces(volume);
  for (int s : {a, b})
    if (std::find(faces.begin(), faces.end(), s) == faces.end())
      fail(fmt::format("{}: surface {} is not a surface of volume {}", cmd, s, volume));
  if (a == b) fail(fmt::format("{}: give two different surfaces", cmd));
  auto pa = m.surface_plane(a), pb = m.surface_plane(b);
  if (!pa || !pb)
    fail(fmt::format("{}: surface {} is not planar; only the midsurface between two parallel planar surfaces is "
                     "supported (OpenCASCADE has no general midsurface extraction)", cmd, !pa ? a : b));
  if (std::abs(std::abs(dot(pa->normal, pb->normal)) - 1) > 1e-9)
    fail(fmt::format("{}: surfaces {} and {} are not parallel; only the midsurface between two parallel planar "
                     "surfaces is supported", cmd, a, b));
  const double gap = dot(pb->point - pa->point, pa->normal);
  if (std::abs(gap) <= 1e-9 * detail::model_scale(im)) fail(fmt::format("{}: surfaces {} and {} lie in one plane", cmd, a, b));
  const Vec3 mid = pa->point + pa->normal * (gap / 2);
  gp_Dir n(pa->normal.x, pa->normal.y, pa->normal.z);
  gp_Pln pln(gp_Ax3(to_pnt(mid), n, plane_x(n)));
  const BBox box = shape_bbox(im.solid(volume), true);
  const double big = 2 * (box.diagonal() + 1);
  double u, v;
  ElSLib::Parameters(pln, to_pnt(box.center()), u, v);
  return guarded(cmd, [&] {
    TopoDS_Face tool = BRepBuilderAPI_MakeFace(pln, u - big, u + big, v - big, v + big).Face();
    BRepAlgoAPI_Common common(im.solid(volume), tool);
    if (!common.IsDone() || common.HasErrors()) fail(fmt::format("{}: the section of volume {} failed", cmd, volume));
    std::vector<int> out;
    for (TopExp_Explorer ex(common.Shape(), TopAbs_FACE); ex.More(); ex.Next()) {
      TopoDS_Face f = TopoDS::Face(BRepBuilderAPI_Copy(ex.Current(), Standard_True, Standard_False).Shape());
      const int sv = detail::add_sheet(im, orient_planar(f), {}, {});
      out.push_back(im.sub_ids(im.solid(sv), 2).front());
    }
    if (out.empty()) fail(fmt::format("{}: the mid plane does not cut volume {}", cmd, volume));
    return out;
  });
}

int create_volume_from_surfaces(Model& m, const std::vector<int>& sin, bool heal) {
  Model::Impl& im = m.impl();
  const std::string cmd = "create volume surface";
  std::vector<int> ss = sin;
  std::sort(ss.begin(), ss.end());
  ss.erase(std::unique(ss.begin(), ss.end()), ss.end());
  if (ss.size() < 2) fail(fmt::format("{}: a closed volume needs at least two surfaces ({} given)", cmd, ss.size()));
  std::vector<TopoDS_Shape> faces;
  std::vector<int> removed, free_s, free_c, free_v;
  for (int s : ss) {
    if (!m.exists(EntityType::Surface, s)) fail(fmt::format("{}: surface {} does not exist", cmd, s));
    faces.push_back(BRepBuilderAPI_Copy(im.face(s), Standard_True, Standard_False).Shape());
    if (int key = consumable_owner(im, EntityType::Surface, s)) {
      removed.push_back(key);
      free_s.push_back(s);
      for (int c : m.surface_curves(s)) free_c.push_back(c);
      for (int v : m.surface_vertices(s)) free_v.push_back(v);
    }
  }
  const double tol = (heal ? 10 : 1) * std::max(im.merge_tol * 0.1, 1e-7 * detail::model_scale(im));
  TopoDS_Shape sol = guarded(cmd, [&] { return solid_from_faces(faces, tol); });
  if (sol.IsNull())
    fail(fmt::format("{}: the surfaces do not close a volume (sewing tolerance {:g}{})", cmd, tol,
                     heal ? "" : "; 'heal' sews with a 10x larger tolerance"));
  std::vector<std::pair<TopoDS_Shape, int>> presets;
  match_ids(im, sol, EntityType::Surface, free_s, presets);
  match_ids(im, sol, EntityType::Curve, free_c, presets);
  match_ids(im, sol, EntityType::Vertex, free_v, presets);
  std::vector<TopoDS_Face> order;
  for (auto& [shape, id] : presets)
    if (shape.ShapeType() == TopAbs_FACE) order.push_back(TopoDS::Face(shape));
  NewVolume nv{im.fresh_volume(), im.fresh_body(), sol, order};
  const int id = nv.id;
  im.commit(removed, {nv}, {}, presets);
  return id;
}

void delete_free(Model& m, EntityType type, const std::vector<int>& ids) {
  Model::Impl& im = m.impl();
  const std::string tn = to_string(type);
  std::vector<int> removed;
  for (int id : ids) {
    if (!m.exists(type, id)) fail(fmt::format("delete {} {}: {} {} does not exist", tn, id, tn, id));
    if (!free_id(im, type, id)) {
      const int v = im.space(type).aliases.at(id).front().volume;
      fail(fmt::format("delete {} {}: {} {} belongs to volume {}; delete the volume (or body) instead", tn, id, tn, id, v));
    }
    const int key = consumable_owner(im, type, id);
    if (!key) {
      std::string user;
      if (type == EntityType::Vertex) {
        for (int c : m.ids(EntityType::Curve))
          for (int v : m.curve_vertices(c))
            if (v == id && user.empty()) user = fmt::format("curve {}", c);
        for (int s : m.ids(EntityType::Surface))
          for (int v : m.surface_vertices(s))
            if (v == id && user.empty()) user = fmt::format("surface {}", s);
      } else if (type == EntityType::Curve) {
        for (int s : m.curve_surfaces(id))
          if (user.empty()) user = fmt::format("surface {}", s);
      }
      fail(fmt::format("delete {} {}: {} {} is used by {}; delete that first", tn, id, tn, id,
                       user.empty() ? std::string("another entity") : user));
    }
    removed.push_back(key);
  }
  im.commit(removed, {});
}

}  // namespace hexloom::geom
