#include "hexloom/geom/model.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <OSD.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "model_impl.hpp"

namespace hexloom::geom {

namespace {
Vec3 to_vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 to_vec(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
gp_Pnt to_pnt(const Vec3& v) { return {v.x, v.y, v.z}; }

[[noreturn]] void no_such(const char* what, int id) {
  throw GeometryError(fmt::format("{} {} does not exist", what, id));
}
const TopoDS_Shape& lookup(const IdSpace& s, int id, const char* what) {
  auto it = s.shapes.find(id);
  if (it == s.shapes.end()) no_such(what, id);
  return it->second;
}
}  // namespace

std::string to_string(EntityType t) {
  switch (t) {
    case EntityType::Body: return "body";
    case EntityType::Volume: return "volume";
    case EntityType::Surface: return "surface";
    case EntityType::Curve: return "curve";
    case EntityType::Vertex: return "vertex";
  }
  return "?";
}

const TopoDS_Solid& Model::Impl::solid(int v) const { return TopoDS::Solid(lookup(volumes, v, "volume")); }
const TopoDS_Face& Model::Impl::face(int s) const { return TopoDS::Face(lookup(surfaces, s, "surface")); }
const TopoDS_Edge& Model::Impl::edge(int c) const { return TopoDS::Edge(lookup(curves, c, "curve")); }
const TopoDS_Vertex& Model::Impl::vertex(int v) const { return TopoDS::Vertex(lookup(vertices, v, "vertex")); }

int Model::Impl::add_volume(const TopoDS_Shape& sol, const std::vector<TopoDS_Face>& face_order, int body) {
  int vid = volumes.add(sol);
  std::vector<TopoDS_Face> faces = face_order;
  if (faces.empty())
    for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next()) faces.push_back(TopoDS::Face(ex.Current()));
  for (const TopoDS_Face& f : faces) {
    // store each face oriented as in this (its first) solid: explorer gives the composed orientation
    TopoDS_Face used = f;
    for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next())
      if (ex.Current().IsSame(f)) { used = TopoDS::Face(ex.Current()); break; }
    if (!surfaces.find(used)) surfaces.add(used);
  }
  // curves and vertices: in surface order, loop order
  for (const TopoDS_Face& f : faces) {
    for (TopExp_Explorer wx(f, TopAbs_WIRE); wx.More(); wx.Next()) {
      for (BRepTools_WireExplorer ex(TopoDS::Wire(wx.Current()), f); ex.More(); ex.Next()) {
        const TopoDS_Edge& e = ex.Current();
        if (BRep_Tool::Degenerated(e)) continue;
        if (!curves.find(e)) curves.add(e.Oriented(TopAbs_FORWARD));
        TopoDS_Vertex a = TopExp::FirstVertex(TopoDS::Edge(e.Oriented(TopAbs_FORWARD)));
        TopoDS_Vertex b = TopExp::LastVertex(TopoDS::Edge(e.Oriented(TopAbs_FORWARD)));
        vertices.add(a);
        vertices.add(b);
      }
    }
  }
  if (body == 0) body = vid;
  bodies[body].push_back(vid);
  volume_body[vid] = body;
  return vid;
}

std::vector<int> Model::Impl::sub_ids(const TopoDS_Shape& s, int type) const {
  TopTools_IndexedMapOfShape map;
  const IdSpace* sp = nullptr;
  switch (type) {
    case 2: TopExp::MapShapes(s, TopAbs_FACE, map); sp = &surfaces; break;
    case 1: TopExp::MapShapes(s, TopAbs_EDGE, map); sp = &curves; break;
    case 0: TopExp::MapShapes(s, TopAbs_VERTEX, map); sp = &vertices; break;
    default: return {};
  }
  std::vector<int> out;
  for (int i = 1; i <= map.Extent(); ++i) {
    if (type == 1 && BRep_Tool::Degenerated(TopoDS::Edge(map(i)))) continue;
    if (int id = sp->find(map(i))) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Model::Model() : impl_(std::make_unique<Impl>()) { OSD::SetSignal(Standard_False); }
Model::~Model() = default;

void Model::reset() { impl_ = std::make_unique<Impl>(); }

int Model::brick(double x, double y, double z) {
  if (!(x > 0) || !(y > 0) || !(z > 0))
    throw GeometryError(fmt::format("brick: dimensions must be positive (x {} y {} z {})", x, y, z));
  BRepPrimAPI_MakeBox mk(gp_Pnt(-x / 2, -y / 2, -z / 2), x, y, z);
  TopoDS_Shape sol = mk.Solid();
  // CUBIT order: +z, -z, -y, -x, +y, +x, identified by face centroids
  std::vector<TopoDS_Face> order(6);
  const Vec3 dirs[6] = {{0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}, {1, 0, 0}};
  for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next()) {
    GProp_GProps g;
    BRepGProp::SurfaceProperties(ex.Current(), g);
    Vec3 c = to_vec(g.CentreOfMass());
    Vec3 half{x / 2, y / 2, z / 2};
    for (int i = 0; i < 6; ++i) {
      int a = dirs[i].x != 0 ? 0 : (dirs[i].y != 0 ? 1 : 2);
      if (std::abs(c[a] - dirs[i][a] * half[a]) < 1e-9 * (1 + half[a])) order[i] = TopoDS::Face(ex.Current());
    }
  }
  return impl_->add_volume(sol, order);
}

std::vector<int> Model::ids(EntityType t) const {
  std::vector<int> out;
  auto collect = [&](const auto& m) { for (auto& [k, v] : m) out.push_back(k); };
  switch (t) {
    case EntityType::Body: collect(impl_->bodies); break;
    case EntityType::Volume: collect(impl_->volumes.shapes); break;
    case EntityType::Surface: collect(impl_->surfaces.shapes); break;
    case EntityType::Curve: collect(impl_->curves.shapes); break;
    case EntityType::Vertex: collect(impl_->vertices.shapes); break;
  }
  return out;
}

bool Model::exists(EntityType t, int id) const {
  switch (t) {
    case EntityType::Body: return impl_->bodies.count(id) != 0;
    case EntityType::Volume: return impl_->volumes.shapes.count(id) != 0;
    case EntityType::Surface: return impl_->surfaces.shapes.count(id) != 0;
    case EntityType::Curve: return impl_->curves.shapes.count(id) != 0;
    case EntityType::Vertex: return impl_->vertices.shapes.count(id) != 0;
  }
  return false;
}

std::vector<int> Model::volume_surfaces(int v) const { return impl_->sub_ids(impl_->solid(v), 2); }
std::vector<int> Model::volume_curves(int v) const { return impl_->sub_ids(impl_->solid(v), 1); }
std::vector<int> Model::volume_vertices(int v) const { return impl_->sub_ids(impl_->solid(v), 0); }
std::vector<int> Model::surface_curves(int s) const { return impl_->sub_ids(impl_->face(s), 1); }
std::vector<int> Model::surface_vertices(int s) const { return impl_->sub_ids(impl_->face(s), 0); }

std::array<int, 2> Model::curve_vertices(int c) const {
  const TopoDS_Edge& e = impl_->edge(c);
  return {impl_->vertices.find(TopExp::FirstVertex(e)), impl_->vertices.find(TopExp::LastVertex(e))};
}

std::vector<int> Model::surface_volumes(int s) const {
  const TopoDS_Face& f = impl_->face(s);
  std::vector<int> out;
  for (auto& [id, sol] : impl_->volumes.shapes)
    for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next())
      if (ex.Current().IsSame(f)) { out.push_back(id); break; }
  return out;
}

std::vector<int> Model::curve_surfaces(int c) const {
  const TopoDS_Edge& e = impl_->edge(c);
  std::vector<int> out;
  for (auto& [id, f] : impl_->surfaces.shapes)
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next())
      if (ex.Current().IsSame(e)) { out.push_back(id); break; }
  return out;
}

std::vector<int> Model::vertex_curves(int v) const {
  const TopoDS_Vertex& vx = impl_->vertex(v);
  std::vector<int> out;
  for (auto& [id, e] : impl_->curves.shapes)
    for (TopExp_Explorer ex(e, TopAbs_VERTEX); ex.More(); ex.Next())
      if (ex.Current().IsSame(vx)) { out.push_back(id); break; }
  return out;
}

std::vector<std::vector<CurveUse>> Model::surface_loops(int s) const {
  const TopoDS_Face& f = impl_->face(s);
  std::vector<std::vector<CurveUse>> loops;
  TopoDS_Wire outer = BRepTools::OuterWire(f);
  std::vector<TopoDS_Wire> wires;
  for (TopExp_Explorer wx(f, TopAbs_WIRE); wx.More(); wx.Next()) {
    TopoDS_Wire w = TopoDS::Wire(wx.Current());
    if (w.IsSame(outer)) wires.insert(wires.begin(), w);
    else wires.push_back(w);
  }
  for (const TopoDS_Wire& w : wires) {
    std::vector<CurveUse> loop;
    for (BRepTools_WireExplorer ex(w, f); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = ex.Current();
      if (BRep_Tool::Degenerated(e)) continue;
      loop.push_back({impl_->curves.find(e), ex.Orientation() == TopAbs_FORWARD});
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

int Model::surface_sense(int s, int v) const {
  const TopoDS_Face& f = impl_->face(s);
  for (TopExp_Explorer ex(impl_->solid(v), TopAbs_FACE); ex.More(); ex.Next())
    if (ex.Current().IsSame(f)) return ex.Current().Orientation() == f.Orientation() ? 1 : -1;
  throw GeometryError(fmt::format("surface {} is not in volume {}", s, v));
}

int Model::volume_body(int v) const {
  auto it = impl_->volume_body.find(v);
  if (it == impl_->volume_body.end()) no_such("volume", v);
  return it->second;
}

double Model::volume_measure(int v) const {
  GProp_GProps g;
  BRepGProp::VolumeProperties(impl_->solid(v), g);
  return g.Mass();
}
double Model::surface_area(int s) const {
  GProp_GProps g;
  BRepGProp::SurfaceProperties(impl_->face(s), g);
  return g.Mass();
}
double Model::curve_length(int c) const {
  BRepAdaptor_Curve ac(impl_->edge(c));
  return GCPnts_AbscissaPoint::Length(ac);
}

BBox Model::bbox(EntityType t, int id) const {
  TopoDS_Shape s;
  switch (t) {
    case EntityType::Body: {
      BBox b;
      auto it = impl_->bodies.find(id);
      if (it == impl_->bodies.end()) no_such("body", id);
      for (int v : it->second) {
        BBox bv = bbox(EntityType::Volume, v);
        b.add(bv.lo);
        b.add(bv.hi);
      }
      return b;
    }
    case EntityType::Volume: s = impl_->solid(id); break;
    case EntityType::Surface: s = impl_->face(id); break;
    case EntityType::Curve: s = impl_->edge(id); break;
    case EntityType::Vertex: s = impl_->vertex(id); break;
  }
  Bnd_Box box;
  BRepBndLib::AddOptimal(s, box, false, false);
  BBox b;
  if (box.IsVoid()) return b;
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  b.add({x0, y0, z0});
  b.add({x1, y1, z1});
  return b;
}

BBox Model::model_bbox() const {
  BBox b;
  for (auto& [id, s] : impl_->volumes.shapes) {
    BBox bv = bbox(EntityType::Volume, id);
    b.add(bv.lo);
    b.add(bv.hi);
  }
  return b;
}

Vec3 Model::vertex_position(int v) const { return to_vec(BRep_Tool::Pnt(impl_->vertex(v))); }

CurveKind Model::curve_kind(int c) const {
  BRepAdaptor_Curve ac(impl_->edge(c));
  switch (ac.GetType()) {
    case GeomAbs_Line: return CurveKind::Line;
    case GeomAbs_Circle: return CurveKind::Circle;
    case GeomAbs_Ellipse: return CurveKind::Ellipse;
    case GeomAbs_BSplineCurve: return CurveKind::BSpline;
    default: return CurveKind::Other;
  }
}

Vec3 Model::curve_point_at_length(int c, double s) const {
  BRepAdaptor_Curve ac(impl_->edge(c));
  double t0 = ac.FirstParameter(), t1 = ac.LastParameter();
  double len = GCPnts_AbscissaPoint::Length(ac);
  if (s <= 0) return to_vec(ac.Value(t0));
  if (s >= len) return to_vec(ac.Value(t1));
  GCPnts_AbscissaPoint ap(ac, s, t0);
  if (!ap.IsDone()) throw GeometryError(fmt::format("curve {}: no point at arc length {}", c, s));
  return to_vec(ac.Value(ap.Parameter()));
}

Projection Model::project_to_curve(int c, const Vec3& p) const {
  const TopoDS_Edge& e = impl_->edge(c);
  double f, l;
  Handle(Geom_Curve) crv = BRep_Tool::Curve(e, f, l);
  if (crv.IsNull()) throw GeometryError(fmt::format("curve {} has no 3D geometry", c));
  TopLoc_Location loc;
  gp_Pnt q = to_pnt(p);
  GeomAPI_ProjectPointOnCurve pr(q, crv, f, l);
  Projection out;
  BRepAdaptor_Curve ac(e);
  if (pr.NbPoints() == 0) {
    gp_Pnt a = ac.Value(f), b = ac.Value(l);
    out.u = q.Distance(a) <= q.Distance(b) ? f : l;
  } else {
    out.u = pr.LowerDistanceParameter();
  }
  out.point = to_vec(ac.Value(out.u));
  out.distance = distance(out.point, p);
  return out;
}

double Model::curve_length_at_point(int c, const Vec3& p) const {
  Projection pr = project_to_curve(c, p);
  BRepAdaptor_Curve ac(impl_->edge(c));
  return GCPnts_AbscissaPoint::Length(ac, ac.FirstParameter(), pr.u);
}

SurfaceKind Model::surface_kind(int s) const {
  BRepAdaptor_Surface as(impl_->face(s));
  switch (as.GetType()) {
    case GeomAbs_Plane: return SurfaceKind::Plane;
    case GeomAbs_Cylinder: return SurfaceKind::Cylinder;
    case GeomAbs_Cone: return SurfaceKind::Cone;
    case GeomAbs_Sphere: return SurfaceKind::Sphere;
    case GeomAbs_Torus: return SurfaceKind::Torus;
    case GeomAbs_BSplineSurface: return SurfaceKind::BSpline;
    default: return SurfaceKind::Other;
  }
}

UVBox Model::surface_uv_bounds(int s) const {
  UVBox b;
  BRepTools::UVBounds(impl_->face(s), b.u0, b.u1, b.v0, b.v1);
  return b;
}

Vec3 Model::surface_point(int s, double u, double v) const {
  BRepAdaptor_Surface as(impl_->face(s));
  return to_vec(as.Value(u, v));
}

Vec3 Model::surface_normal(int s, double u, double v) const {
  const TopoDS_Face& f = impl_->face(s);
  BRepAdaptor_Surface as(f);
  BRepLProp_SLProps pr(as, u, v, 1, 1e-9);
  if (!pr.IsNormalDefined()) return {};
  Vec3 n = to_vec(gp_Vec(pr.Normal().XYZ()));
  return f.Orientation() == TopAbs_REVERSED ? -n : n;
}

std::array<double, 2> Model::surface_uv(int s, const Vec3& p) const {
  const TopoDS_Face& f = impl_->face(s);
  Handle(Geom_Surface) surf = BRep_Tool::Surface(f);
  ShapeAnalysis_Surface sas(surf);
  gp_Pnt2d uv = sas.ValueOfUV(to_pnt(p), 1e-7);
  double u = uv.X(), v = uv.Y();
  BRepAdaptor_Surface as(f);
  UVBox b = surface_uv_bounds(s);
  if (as.IsUPeriodic()) {
    double T = as.UPeriod();
    while (u < b.u0 - 1e-9) u += T;
    while (u > b.u1 + 1e-9) u -= T;
  }
  if (as.IsVPeriodic()) {
    double T = as.VPeriod();
    while (v < b.v0 - 1e-9) v += T;
    while (v > b.v1 + 1e-9) v -= T;
  }
  return {u, v};
}

Projection Model::project_to_surface(int s, const Vec3& p) const {
  auto uv = surface_uv(s, p);
  Projection out;
  out.u = uv[0];
  out.v = uv[1];
  out.point = surface_point(s, uv[0], uv[1]);
  out.distance = distance(out.point, p);
  return out;
}

bool Model::surface_u_periodic(int s) const { return BRepAdaptor_Surface(impl_->face(s)).IsUPeriodic(); }
bool Model::surface_v_periodic(int s) const { return BRepAdaptor_Surface(impl_->face(s)).IsVPeriodic(); }

double Model::vertex_angle(int s, int vtx) const {
  Vec3 vp = vertex_position(vtx);
  for (const auto& loop : surface_loops(s)) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      const CurveUse& in = loop[i];
      const CurveUse& out = loop[(i + 1) % n];
      auto iv = curve_vertices(in.curve);
      int end_in = in.forward ? iv[1] : iv[0];
      if (end_in != vtx) continue;
      // tangents in traversal direction at the vertex
      auto tangent = [&](const CurveUse& cu, bool at_end) {
        BRepAdaptor_Curve ac(impl_->edge(cu.curve));
        bool use_last = (at_end == cu.forward);
        double t = use_last ? ac.LastParameter() : ac.FirstParameter();
        gp_Pnt p;
        gp_Vec d;
        ac.D1(t, p, d);
        Vec3 dv = normalized(to_vec(d));
        return cu.forward ? dv : -dv;
      };
      Vec3 din = tangent(in, true), dout = tangent(out, false);
      auto uv = surface_uv(s, vp);
      Vec3 nrm = surface_normal(s, uv[0], uv[1]);
      double turn = std::atan2(dot(nrm, cross(din, dout)), dot(din, dout));
      return M_PI - turn;
    }
  }
  throw GeometryError(fmt::format("vertex {} is not on a loop of surface {}", vtx, s));
}

}  // namespace hexloom::geom
