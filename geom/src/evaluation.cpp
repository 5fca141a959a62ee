// geom::Model: the meshers' interface (curve and surface evaluation, projection, classification).
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Curve2d.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "composite_detail.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

Vec3 Model::vertex_position(int v) const { return to_vec(BRep_Tool::Pnt(impl_->vertex(v))); }

CurveKind Model::curve_kind(int c) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) {  // a line when the members are collinear lines
    const Vec3 a = vertex_position(cc->ends[0]), b = vertex_position(cc->ends[1]);
    bool line = std::abs(distance(a, b) - cc->length) <= 1e-9 * (1 + cc->length);
    for (const CurveUse& u : cc->chain) line = line && curve_kind(u.curve) == CurveKind::Line;
    return line ? CurveKind::Line : CurveKind::Other;
  }
  BRepAdaptor_Curve ac(impl_->edge(c));
  switch (ac.GetType()) {
    case GeomAbs_Line: return CurveKind::Line;
    case GeomAbs_Circle: return CurveKind::Circle;
    case GeomAbs_Ellipse: return CurveKind::Ellipse;
    case GeomAbs_BSplineCurve: return CurveKind::BSpline;
    default: return CurveKind::Other;
  }
}

double arc_length(const BRepAdaptor_Curve& ac, double t0, double t1) {
  const GeomAbs_CurveType t = ac.GetType();
  if (t == GeomAbs_Line || t == GeomAbs_Circle) return GCPnts_AbscissaPoint::Length(ac, t0, t1);  // exact
  const double rough = GCPnts_AbscissaPoint::Length(ac, t0, t1);
  return GCPnts_AbscissaPoint::Length(ac, t0, t1, 1e-10 * std::max(rough, 1e-300));
}

double arc_parameter(const BRepAdaptor_Curve& ac, double s, double t0) {
  const GeomAbs_CurveType t = ac.GetType();
  if (t == GeomAbs_Line || t == GeomAbs_Circle) {
    GCPnts_AbscissaPoint ap(ac, s, t0);
    if (!ap.IsDone()) throw GeometryError(fmt::format("no point at arc length {}", s));
    return ap.Parameter();
  }
  GCPnts_AbscissaPoint ap(1e-10 * std::max(std::abs(s), 1e-300), ac, s, t0);
  if (!ap.IsDone()) throw GeometryError(fmt::format("no point at arc length {}", s));
  return ap.Parameter();
}

Vec3 Model::curve_point_at_length(int c, double s) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return detail::cc_locate(*impl_, *cc, s).point;
  BRepAdaptor_Curve ac(impl_->edge(c));
  double t0 = ac.FirstParameter(), t1 = ac.LastParameter();
  double len = arc_length(ac, t0, t1);
  if (s <= 0) return to_vec(ac.Value(t0));
  if (s >= len) return to_vec(ac.Value(t1));
  try {
    return to_vec(ac.Value(arc_parameter(ac, s, t0)));
  } catch (const GeometryError&) {
    throw GeometryError(fmt::format("curve {}: no point at arc length {}", c, s));
  }
}

Projection Model::project_to_curve(int c, const Vec3& p) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return detail::cc_project(*this, *cc, p);
  const TopoDS_Edge& e = impl_->edge(c);
  double f, l;
  Handle(Geom_Curve) crv = BRep_Tool::Curve(e, f, l);
  if (crv.IsNull()) throw GeometryError(fmt::format("curve {} has no 3D geometry", c));
  BRepAdaptor_Curve ac(e);
  gp_Pnt q = to_pnt(p);
  // the 3-argument BRep_Tool::Curve already applies the edge location (P16): same frame as the adaptor
  GeomAPI_ProjectPointOnCurve pr(q, crv, f, l);
  Projection out;
  double best = 1e300;
  if (pr.NbPoints() > 0) {
    out.u = pr.LowerDistanceParameter();
    best = pr.LowerDistance();
  }
  for (double t : {f, l})
    if (q.Distance(ac.Value(t)) < best - 1e-12) {
      best = q.Distance(ac.Value(t));
      out.u = t;
    }
  out.point = to_vec(ac.Value(out.u));
  out.distance = distance(out.point, p);
  return out;
}

double Model::curve_length_at_point(int c, const Vec3& p) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return detail::cc_project(*this, *cc, p).u;
  Projection pr = project_to_curve(c, p);
  BRepAdaptor_Curve ac(impl_->edge(c));
  return arc_length(ac, ac.FirstParameter(), pr.u);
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
  return f.Orientation() == TopAbs_REVERSED ? -n : n;  // P6
}

Vec3 Model::surface_normal_out_of(int s, int volume, double u, double v) const {
  return surface_normal(s, u, v) * double(surface_sense(s, volume));
}

std::array<Vec3, 2> Model::surface_derivatives(int s, double u, double v) const {
  BRepAdaptor_Surface as(impl_->face(s));
  gp_Pnt p;
  gp_Vec du, dv;
  as.D1(u, v, p, du, dv);
  return {to_vec(du), to_vec(dv)};
}

namespace {
/// (u, v) with periodic parameters moved by whole periods into face s's range.
std::array<double, 2> normalised_uv(const Model& m, const TopoDS_Face& f, int s, double u, double v) {
  BRepAdaptor_Surface as(f);
  UVBox b = m.surface_uv_bounds(s);
  if (as.IsUPeriodic()) {  // P7: normalise into the face's range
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
}  // namespace

std::array<double, 2> Model::surface_uv(int s, const Vec3& p) const {
  const gp_Pnt2d uv = impl_->uv_inverse(s).ValueOfUV(to_pnt(p), 1e-7);
  return normalised_uv(*this, impl_->face(s), s, uv.X(), uv.Y());
}

PointClass Model::classify_uv(int s, double u, double v) const {
  switch (impl_->uv_classifier(s).Perform(gp_Pnt2d(u, v))) {
    case TopAbs_IN: return PointClass::In;
    case TopAbs_ON: return PointClass::On;
    default: return PointClass::Out;
  }
}

namespace {
/// (u, v) of p on face s by a Newton step from (u0, v0), the foot of a point nearby (OCCT's global search when the
/// step fails), normalised as surface_uv's.
std::array<double, 2> surface_uv_near(const Model& m, int s, const Vec3& p, double u0, double v0) {
  const gp_Pnt2d uv = m.impl().uv_inverse(s).NextValueOfUV(gp_Pnt2d(u0, v0), to_pnt(p), 1e-7);
  return normalised_uv(m, m.impl().face(s), s, uv.X(), uv.Y());
}

/// The foot of p on face s's untrimmed surface, from the global search or, with `near` (a foot (u, v) nearby), from a
/// Newton step; *inside: whether it lies in the face.
Projection project_untrimmed(const Model& m, int s, const Vec3& p, bool* inside,
                             const std::array<double, 2>* near = nullptr) {
  const auto uv = near ? surface_uv_near(m, s, p, (*near)[0], (*near)[1]) : m.surface_uv(s, p);
  Projection out;
  out.u = uv[0];
  out.v = uv[1];
  out.point = m.surface_point(s, uv[0], uv[1]);
  out.distance = distance(out.point, p);
  *inside = m.classify_uv(s, uv[0], uv[1]) != PointClass::Out;
  return out;
}

/// The closest point of the bounded face s to p when its untrimmed foot `out` is outside the trim.
Projection project_outside_trim(const Model& m, int s, const Vec3& p, Projection out) {
  // outside the trim: the closest point of the bounded face (on its boundary, or another local minimum)
  BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(to_pnt(p)).Vertex(), m.impl().face(s));
  if (!d.IsDone() || d.NbSolution() == 0) return out;
  out.point = to_vec(d.PointOnShape2(1));
  out.distance = d.Value();
  if (d.SupportTypeShape2(1) == BRepExtrema_IsInFace) {
    double u, v;
    d.ParOnFaceS2(1, u, v);
    const auto n = normalised_uv(m, m.impl().face(s), s, u, v);  // the parameters found (no second search)
    out.u = n[0];
    out.v = n[1];
  } else {
    // on an edge or a vertex: its parameters from the untrimmed foot's, which is near
    const auto n = surface_uv_near(m, s, out.point, out.u, out.v);
    out.u = n[0];
    out.v = n[1];
  }
  return out;
}
}  // namespace

Projection closest_member(const Model& model, const CompositeSurface& cs, const Vec3& p, int* member) {
  const Model::Impl& impl = model.impl();
  // each member's untrimmed foot first; the trimmed search (BRepExtrema, 10-100 ms on a B-spline face) only for a
  // member whose foot is outside its trim and nearer than the best foot inside one (the trimmed distance is never
  // below the untrimmed one): every projection onto a composite of two B-spline faces paid one such search before
  // (Gmsh's pipe demo: 5-7 s per composite face of 24 quads)
  // members nearest their boxes first; a member whose box is farther than the best foot so far is skipped
  std::vector<std::pair<double, int>> order;
  for (int m : cs.members) {
    auto it = impl.cache.face_box.find(m);
    if (it == impl.cache.face_box.end()) it = impl.cache.face_box.emplace(m, shape_bbox(impl.face(m))).first;
    const BBox& b = it->second;
    const Vec3 q{std::clamp(p.x, b.lo.x, b.hi.x), std::clamp(p.y, b.lo.y, b.hi.y), std::clamp(p.z, b.lo.z, b.hi.z)};
    order.push_back({distance(q, p), m});
  }
  std::sort(order.begin(), order.end());
  Projection best;
  best.distance = 1e300;
  int best_member = cs.members.front();
  std::vector<std::pair<int, Projection>> outside;
  for (const auto& [box_distance, m] : order) {
    if (box_distance > best.distance) break;
    bool inside = false;
    Projection pr = project_untrimmed(model, m, p, &inside);
    if (!inside) outside.push_back({m, pr});
    else if (pr.distance < best.distance) best = pr, best_member = m;
  }
  for (const auto& [m, pr] : outside)
    if (pr.distance < best.distance)
      if (Projection t = project_outside_trim(model, m, p, pr); t.distance < best.distance) best = t, best_member = m;
  if (member) *member = best_member;
  return best;
}

Projection Model::project_to_surface(int s, const Vec3& p) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) {  // the closest member; (u, v) on the first member
    int member = 0;
    Projection best = closest_member(*this, *cs, p, &member);
    best.member = member;  // and its (u, v) there, for project_to_surface_near
    best.member_u = best.u;
    best.member_v = best.v;
    auto uv = surface_uv(cs->members.front(), best.point);
    best.u = uv[0];
    best.v = uv[1];
    return best;
  }
  bool inside = false;
  Projection out = project_untrimmed(*this, s, p, &inside);
  return inside ? out : project_outside_trim(*this, s, p, out);
}

Projection Model::project_to_surface_near(int s, const Vec3& p, const Projection& previous) const {
  bool inside = false;
  if (const CompositeSurface* cs = impl_->csurface(s)) {
    const int m = previous.member;
    if (m == 0 || std::find(cs->members.begin(), cs->members.end(), m) == cs->members.end())
      return project_to_surface(s, p);
    const std::array<double, 2> at{previous.member_u, previous.member_v};
    Projection out = project_untrimmed(*this, m, p, &inside, &at);
    if (!inside) return project_to_surface(s, p);  // it crossed into another member, or onto the boundary
    out.member = m;
    out.member_u = out.u;
    out.member_v = out.v;
    const auto n = surface_uv_near(*this, cs->members.front(), out.point, previous.u, previous.v);
    out.u = n[0];
    out.v = n[1];
    return out;
  }
  const std::array<double, 2> at{previous.u, previous.v};
  Projection out = project_untrimmed(*this, s, p, &inside, &at);
  return inside ? out : project_outside_trim(*this, s, p, out);
}

bool Model::surface_u_periodic(int s) const { return BRepAdaptor_Surface(impl_->face(s)).IsUPeriodic(); }
bool Model::surface_v_periodic(int s) const { return BRepAdaptor_Surface(impl_->face(s)).IsVPeriodic(); }
double Model::surface_u_period(int s) const {
  BRepAdaptor_Surface as(impl_->face(s));
  return as.IsUPeriodic() ? as.UPeriod() : 0.0;
}
double Model::surface_v_period(int s) const {
  BRepAdaptor_Surface as(impl_->face(s));
  return as.IsVPeriodic() ? as.VPeriod() : 0.0;
}

std::vector<int> Model::surface_seams(int s) const {
  std::vector<int> out;
  for (TopExp_Explorer ex(impl_->face(s), TopAbs_EDGE); ex.More(); ex.Next()) {
    int id = impl_->curves.find(ex.Current());
    if (id < 0 && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  return out;
}

bool Model::curve_is_seam(int c) const {
  if (impl_->ccurve(c)) return false;
  impl_->edge(c);
  return c < 0;
}

bool Model::curve_is_closed(int c) const {
  auto v = curve_vertices(c);
  return v[0] == v[1];
}

std::vector<SurfaceSingularity> Model::surface_singularities(int s) const {
  const TopoDS_Face& f = impl_->face(s);
  std::vector<SurfaceSingularity> out;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    if (!BRep_Tool::Degenerated(e)) continue;
    double a, b;
    Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, f, a, b);
    SurfaceSingularity sg;
    TopoDS_Vertex vx = TopExp::FirstVertex(e);
    sg.point = to_vec(BRep_Tool::Pnt(vx));
    sg.vertex = impl_->vertices.find(vx);
    if (!pc.IsNull()) {
      gp_Pnt2d p0 = pc->Value(a), p1 = pc->Value(b);
      sg.u0 = p0.X(); sg.v0 = p0.Y(); sg.u1 = p1.X(); sg.v1 = p1.Y();
    }
    out.push_back(sg);
  }
  return out;
}

PointClass Model::classify_point(int volume, const Vec3& p, double tol) const {
  BRepClass3d_SolidClassifier& cl = impl_->solid_classifier(volume);
  cl.Perform(to_pnt(p), tol);
  switch (cl.State()) {
    case TopAbs_IN: return PointClass::In;
    case TopAbs_ON: return PointClass::On;
    default: return PointClass::Out;
  }
}

std::array<double, 2> Model::curve_parameter_range(int c) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return {0.0, cc->length};
  BRepAdaptor_Curve ac(impl_->edge(c));
  return {ac.FirstParameter(), ac.LastParameter()};
}
Vec3 Model::curve_point(int c, double t) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return detail::cc_locate(*impl_, *cc, t).point;
  return to_vec(BRepAdaptor_Curve(impl_->edge(c)).Value(t));
}
Vec3 Model::curve_tangent(int c, double t) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return detail::cc_locate(*impl_, *cc, t).tangent;
  BRepAdaptor_Curve ac(impl_->edge(c));
  gp_Pnt p;
  gp_Vec d;
  ac.D1(t, p, d);
  return normalized(to_vec(d));
}
double Model::curve_parameter(int c, const Vec3& p) const { return project_to_curve(c, p).u; }
double Model::curve_length_between(int c, double t0, double t1) const {
  if (impl_->ccurve(c)) return std::abs(t1 - t0);
  BRepAdaptor_Curve ac(impl_->edge(c));
  return arc_length(ac, std::min(t0, t1), std::max(t0, t1));
}

std::array<double, 2> Model::curve_uv_on_surface(int c, int s, double t, bool forward) const {
  const CompositeCurve* cc = impl_->ccurve(c);
  const CompositeSurface* cs = impl_->csurface(s);
  if (cc || cs) {  // through a member curve on a member face; a composite surface's (u, v) are its first member's
    int mc = c;
    double mt = t;
    if (cc) {
      auto at = detail::cc_locate(*impl_, *cc, t);
      mc = at.member;
      mt = at.t;
    }
    int ms = s;
    if (cs) {
      ms = 0;
      for (int m : cs->members)
        for (const auto& loop : raw_surface_loops(*impl_, m))
          for (const CurveUse& u : loop)
            if (u.curve == mc && ms == 0) ms = m;
      if (ms == 0) throw GeometryError(fmt::format("curve {} is not on surface {}", c, s));
    }
    auto uv = curve_uv_on_surface(mc, ms, mt, forward);
    if (cs && ms != cs->members.front()) return surface_uv(cs->members.front(), surface_point(ms, uv[0], uv[1]));
    return uv;
  }
  const TopoDS_Face& f = impl_->face(s);
  const TopoDS_Edge& rep = impl_->edge(c);
  TopoDS_Edge use, any;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {  // P7: the edge as oriented in this face
    if (impl_->curves.find(ex.Current()) != c) continue;
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    if (any.IsNull()) any = e;
    if ((e.Orientation() == TopAbs_FORWARD) == forward) { use = e; break; }
  }
  if (use.IsNull()) use = any;
  if (use.IsNull()) throw GeometryError(fmt::format("curve {} is not on surface {}", c, s));
  double tt = t;
  if (!use.IsSame(rep)) {  // merged alias: convert the parameter through the 3D point
    Vec3 p = curve_point(c, t);
    double f0, l0;
    Handle(Geom_Curve) crv = BRep_Tool::Curve(use, f0, l0);  // located (P16)
    if (crv.IsNull()) throw GeometryError(fmt::format("curve {} has no 3D geometry", c));
    GeomAPI_ProjectPointOnCurve pr(to_pnt(p), crv, f0, l0);
    if (pr.NbPoints() > 0) tt = pr.LowerDistanceParameter();
  }
  BRepAdaptor_Curve2d pc(use, f);
  gp_Pnt2d uv = pc.Value(tt);
  return {uv.X(), uv.Y()};
}

Projection Model::surface_interior_point(int s) const {
  auto uv = face_interior_uvs(impl_->face(s), 1);
  if (uv.empty()) throw GeometryError(fmt::format("surface {}: no interior point found", s));
  return {surface_point(s, uv[0][0], uv[0][1]), uv[0][0], uv[0][1], 0};
}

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
        const auto r = curve_parameter_range(cu.curve);  // composite curves too
        bool use_last = (at_end == cu.forward);
        Vec3 dv = curve_tangent(cu.curve, use_last ? r[1] : r[0]);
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
