// geom::Model: construction, id lists, topology and measures.
#include "hexloom/geom/model.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <gp_Pnt2d.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <BRepGProp.hxx>
#include <Message.hxx>
#include <Message_Printer.hxx>
#include <Message_PrinterOStream.hxx>
#include <Message_Messenger.hxx>
#include <TCollection_AsciiString.hxx>
#include <OSD.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <fmt/format.h>
#include <mutex>
#include <set>

#include "hexloom/core/log.hpp"
#include "composite_detail.hpp"
#include "hexloom/geom/composite.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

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

namespace {
/// OCCT messenger output goes to hexloom::log (channel "occt", debug level), never to the console (P13).
class LogPrinter : public Message_Printer {
 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity) const override {
    log::debug("occt", "{}", text.ToCString());
  }
};

void init_occt_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    OSD::SetSignal(Standard_False);  // P14: OCCT's own guards turn signals into exceptions
    const Handle(Message_Messenger)& msg = Message::DefaultMessenger();
    msg->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    msg->AddPrinter(new LogPrinter());
  });
}
}  // namespace

Model::Model() : impl_(std::make_unique<Impl>()) { init_occt_once(); }
Model::~Model() = default;

void Model::reset() { impl_ = std::make_unique<Impl>(); }

std::vector<int> Model::ids(EntityType t) const {
  std::vector<int> out;
  switch (t) {
    case EntityType::Body: for (auto& [k, v] : impl_->bodies) out.push_back(k); break;
    case EntityType::Volume: for (auto& [k, v] : impl_->vols) out.push_back(k); break;
    default:
      for (auto& [k, v] : impl_->space(t).aliases)
        if (k > 0) out.push_back(k);
      out = impl_->view(t, out);
  }
  return out;
}

bool Model::exists(EntityType t, int id) const {
  switch (t) {
    case EntityType::Body: return impl_->bodies.count(id) != 0;
    case EntityType::Volume: return impl_->vols.count(id) != 0;
    default:
      return impl_->space(t).has(id) || (t == EntityType::Curve && impl_->ccurve(id)) ||
             (t == EntityType::Surface && impl_->csurface(id));
  }
}

std::vector<int> Model::volume_surfaces(int v) const {
  return impl_->view(EntityType::Surface, impl_->sub_ids(impl_->solid(v), 2));
}
std::vector<int> Model::volume_curves(int v) const {
  return impl_->view(EntityType::Curve, impl_->sub_ids(impl_->solid(v), 1));
}
std::vector<int> Model::volume_vertices(int v) const {
  return impl_->view(EntityType::Vertex, impl_->sub_ids(impl_->solid(v), 0));
}
std::vector<int> Model::surface_curves(int s) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) {
    std::vector<int> all;
    for (int m : cs->members)
      for (int c : impl_->sub_ids(impl_->face(m), 1)) all.push_back(c);
    return impl_->view(EntityType::Curve, all);
  }
  return impl_->view(EntityType::Curve, impl_->sub_ids(impl_->face(s), 1));
}
std::vector<int> Model::surface_vertices(int s) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) {
    std::vector<int> all;
    for (int m : cs->members)
      for (int c : impl_->sub_ids(impl_->face(m), 0)) all.push_back(c);
    return impl_->view(EntityType::Vertex, all);
  }
  return impl_->view(EntityType::Vertex, impl_->sub_ids(impl_->face(s), 0));
}

std::array<int, 2> Model::curve_vertices(int c) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return cc->ends;
  const TopoDS_Edge& e = impl_->edge(c);
  return {impl_->vertices.find(TopExp::FirstVertex(e)), impl_->vertices.find(TopExp::LastVertex(e))};
}

std::vector<int> Model::surface_volumes(int s) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) return surface_volumes(cs->members.front());
  if (!impl_->surfaces.has(s)) no_such(EntityType::Surface, s);
  std::vector<int> out;
  for (const Alias& a : impl_->surfaces.aliases.at(s)) out.push_back(a.volume);
  return out;
}

std::vector<int> Model::curve_surfaces(int c) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return curve_surfaces(cc->chain.front().curve);
  if (!impl_->curves.has(c)) no_such(EntityType::Curve, c);
  std::set<int> out;
  for (const Alias& a : impl_->curves.aliases.at(c)) {
    TopTools_IndexedDataMapOfShapeListOfShape ef;
    TopExp::MapShapesAndAncestors(impl_->owner(a.volume), TopAbs_EDGE, TopAbs_FACE, ef);
    if (const TopTools_ListOfShape* fs = ef.Seek(a.shape))
      for (const TopoDS_Shape& f : *fs)
        if (int id = impl_->surfaces.find(f)) out.insert(id);
  }
  return impl_->view(EntityType::Surface, {out.begin(), out.end()});
}

std::vector<int> Model::vertex_curves(int v) const {
  if (!impl_->vertices.has(v)) no_such(EntityType::Vertex, v);
  std::set<int> out;
  for (const Alias& a : impl_->vertices.aliases.at(v)) {
    TopTools_IndexedDataMapOfShapeListOfShape ve;
    TopExp::MapShapesAndAncestors(impl_->owner(a.volume), TopAbs_VERTEX, TopAbs_EDGE, ve);
    if (const TopTools_ListOfShape* es = ve.Seek(a.shape))
      for (const TopoDS_Shape& e : *es) {
        int id = impl_->curves.find(e);
        if (id > 0) out.insert(id);
      }
  }
  return impl_->view(EntityType::Curve, {out.begin(), out.end()});
}

std::vector<std::vector<CurveUse>> raw_surface_loops(const Model::Impl& impl, int s) {
  const TopoDS_Face& f = impl.face(s);
  // walk the wires of the FORWARD face (counter-clockwise about the surface's natural normal), then reverse the
  // loops of a REVERSED face so that they run counter-clockwise about the normal returned by surface_normal
  const TopoDS_Face ff = TopoDS::Face(f.Oriented(TopAbs_FORWARD));
  const bool reversed = f.Orientation() == TopAbs_REVERSED;
  std::vector<std::vector<CurveUse>> loops;
  TopoDS_Wire outer = BRepTools::OuterWire(ff);
  std::vector<TopoDS_Wire> wires;
  for (TopExp_Explorer wx(ff, TopAbs_WIRE); wx.More(); wx.Next()) {
    TopoDS_Wire w = TopoDS::Wire(wx.Current());
    if (w.IsSame(outer)) wires.insert(wires.begin(), w);
    else wires.push_back(w);
  }
  for (const TopoDS_Wire& w : wires) {
    std::vector<CurveUse> loop;
    for (BRepTools_WireExplorer ex(w, ff); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = ex.Current();
      if (BRep_Tool::Degenerated(e)) continue;
      // the use orientation is Current().Orientation(); WireExplorer::Orientation() is not the same thing.
      // It is relative to this edge; a merged alias may run opposite to the curve's representative.
      const int c = impl.curves.find(e);
      const bool fwd = e.Orientation() == TopAbs_FORWARD;
      loop.push_back({c, c != 0 && !impl.same_direction_as_rep(c, e) ? !fwd : fwd});
    }
    if (reversed) {
      std::reverse(loop.begin(), loop.end());
      for (CurveUse& u : loop) u.forward = !u.forward;
    }
    if (!loop.empty()) loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<std::vector<CurveUse>> Model::surface_loops(int s) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) return impl_->collapse_loops(cs->loops);
  return impl_->collapse_loops(raw_surface_loops(*impl_, s));
}

int Model::surface_sense(int s, int v) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) return surface_sense(cs->members.front(), v);
  const TopoDS_Face& rep = impl_->face(s);
  const TopoDS_Shape* al = impl_->surfaces.in_volume(s, v);
  if (!al) throw GeometryError(fmt::format("surface {} is not in volume {}", s, v));
  if (al->IsSame(rep)) return al->Orientation() == rep.Orientation() ? 1 : -1;
  // a merged alias: compare its outward normal with the representative's normal at a common point
  Projection ip = surface_interior_point(s);
  Vec3 n_rep = surface_normal(s, ip.u, ip.v);
  const TopoDS_Face& fa = TopoDS::Face(*al);
  Handle(Geom_Surface) gs = BRep_Tool::Surface(fa);
  BRepAdaptor_Surface as(fa);
  gp_Pnt p = to_pnt(ip.point);
  ShapeAnalysis_Surface sas(gs);
  gp_Pnt2d uv = sas.ValueOfUV(p, 1e-7);
  BRepLProp_SLProps pr(as, uv.X(), uv.Y(), 1, 1e-9);
  if (!pr.IsNormalDefined()) throw GeometryError(fmt::format("surface {}: no normal for the sense test", s));
  Vec3 n = to_vec(gp_Vec(pr.Normal().XYZ()));
  if (fa.Orientation() == TopAbs_REVERSED) n = -n;
  return dot(n, n_rep) > 0 ? 1 : -1;
}

int Model::volume_body(int v) const {
  auto it = impl_->vols.find(v);
  if (it == impl_->vols.end()) no_such(EntityType::Volume, v);
  return it->second.body;
}

std::vector<int> Model::body_volumes(int b) const {
  auto it = impl_->bodies.find(b);
  if (it == impl_->bodies.end()) no_such(EntityType::Body, b);
  return it->second;
}

std::vector<int> Model::bodies_volumes(const std::vector<int>& bs) const {
  std::set<int> out;
  for (int b : bs)
    for (int v : body_volumes(b)) out.insert(v);
  return {out.begin(), out.end()};
}

double Model::volume_measure(int v) const {
  // cached: the curvature sizing of the automatic sizes asks for the volumes of each curve (B-spline solids take the
  // adaptive integration, tenths of a second)
  if (auto it = impl_->cache.solid_volume.find(v); it != impl_->cache.solid_volume.end()) return it->second;
  const double m = shape_volume(impl_->solid(v));
  impl_->cache.solid_volume[v] = m;
  return m;
}
double Model::surface_area(int s) const {
  if (const CompositeSurface* cs = impl_->csurface(s)) {
    double a = 0;
    for (int m : cs->members) a += surface_area(m);
    return a;
  }
  // cached: the automatic composite pass asks for every face's area on each of its rounds (Gmsh's pipe demo: 10 s)
  if (auto it = impl_->cache.face_area.find(s); it != impl_->cache.face_area.end()) return it->second;
  const double a = face_area_accurate(impl_->face(s));
  impl_->cache.face_area[s] = a;
  return a;
}
double Model::curve_length(int c) const {
  if (const CompositeCurve* cc = impl_->ccurve(c)) return cc->length;
  BRepAdaptor_Curve ac(impl_->edge(c));
  return arc_length(ac, ac.FirstParameter(), ac.LastParameter());
}

BBox Model::bbox(EntityType t, int id) const {
  switch (t) {
    case EntityType::Body: {
      BBox b;
      for (int v : body_volumes(id)) {
        BBox bv = bbox(EntityType::Volume, v);
        b.add(bv.lo);
        b.add(bv.hi);
      }
      return b;
    }
    case EntityType::Volume: return shape_bbox(impl_->solid(id));
    case EntityType::Surface:
    case EntityType::Curve:
      if (auto mem = composite_members(*this, t, id); !mem.empty()) {
        BBox b;
        for (int m : mem) {
          BBox bm = bbox(t, m);
          b.add(bm.lo);
          b.add(bm.hi);
        }
        return b;
      }
      return t == EntityType::Surface ? shape_bbox(impl_->face(id)) : shape_bbox(impl_->edge(id));
    case EntityType::Vertex: return shape_bbox(impl_->vertex(id));
  }
  return {};
}

BBox Model::model_bbox() const {
  BBox b;
  for (auto& [id, rec] : impl_->vols) {
    BBox bv = bbox(EntityType::Volume, id);
    b.add(bv.lo);
    b.add(bv.hi);
  }
  return b;
}

}  // namespace hexloom::geom
