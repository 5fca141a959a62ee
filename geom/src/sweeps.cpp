// Sweeps of geometry: `sweep surface|curve <ids> {vector|perpendicular|along curve|axis}` (OCCT's
// BRepPrimAPI_MakePrism, BRepPrimAPI_MakeRevol, BRepOffsetAPI_MakePipe). hexloom/geom/construct.hpp.
//
// Ids (docs/geometry.md): a sheet surface's sheet body becomes the result (body and volume ids kept; the profile
// keeps its surface, curve and vertex ids where it stays in the result); a surface of a solid or a curve a volume
// uses is copied into a new body. New surfaces are numbered: the faces swept from the profile's curves in the
// order of its loops, then the end cap; curves and vertices in the order those faces meet them (cubit-ids.md R4).
#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax1.hxx>

#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "construct_detail.hpp"
#include "hexloom/geom/construct.hpp"

namespace hexloom::geom {

namespace {

[[noreturn]] void fail(const std::string& msg) { throw GeometryError(msg); }

/// The swept shape of a profile (a face or an edge) with its history.
struct Swept {
  TopoDS_Shape shape;
  std::vector<TopoDS_Face> order;  // faces swept from the profile's edges (loop order), then the rest
};

void add_unique(std::vector<TopoDS_Face>& v, const TopoDS_Shape& f) {
  if (f.ShapeType() != TopAbs_FACE) return;
  for (const TopoDS_Face& x : v)
    if (x.IsSame(f)) return;
  v.push_back(TopoDS::Face(f));
}

/// Unit normal of a face at an interior point, as the user sees it (orientation applied).
gp_Dir face_normal(const TopoDS_Face& f) {
  auto uvs = face_interior_uvs(f, 1);
  if (uvs.empty()) fail("sweep: the surface has no interior point");
  BRepAdaptor_Surface as(f);
  BRepLProp_SLProps pr(as, uvs[0][0], uvs[0][1], 1, 1e-9);
  if (!pr.IsNormalDefined()) fail("sweep: the surface has no normal at its interior point");
  gp_Dir n = pr.Normal();
  if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
  return n;
}

Swept sweep_shape(Model::Impl& m, const TopoDS_Shape& profile, const SweepPath& p, const std::string& cmd) {
  // edges of the profile in loop order (outer loop first), for the numbering of the swept faces
  std::vector<TopoDS_Shape> edges;
  if (profile.ShapeType() == TopAbs_FACE) {
    const TopoDS_Face& f = TopoDS::Face(profile);
    for (TopExp_Explorer wx(f, TopAbs_WIRE); wx.More(); wx.Next())
      for (BRepTools_WireExplorer ex(TopoDS::Wire(wx.Current()), f); ex.More(); ex.Next()) edges.push_back(ex.Current());
  } else {
    edges.push_back(profile);
  }
  std::unique_ptr<BRepBuilderAPI_MakeShape> mk;
  TopoDS_Shape last;
  switch (p.kind) {
    case SweepPath::Kind::Vector:
    case SweepPath::Kind::Perpendicular: {
      gp_Vec v;
      if (p.kind == SweepPath::Kind::Perpendicular) {
        if (profile.ShapeType() != TopAbs_FACE) fail(fmt::format("{}: a curve has no normal; give a vector", cmd));
        if (!p.distance) fail(fmt::format("{}: 'perpendicular' needs 'distance <d>'", cmd));
        v = gp_Vec(face_normal(TopoDS::Face(profile))) * *p.distance;
      } else {
        v = gp_Vec(p.vector.x, p.vector.y, p.vector.z);
        if (v.Magnitude() == 0) fail(fmt::format("{}: the sweep vector is zero", cmd));
        if (p.distance) v = v.Normalized() * *p.distance;
      }
      if (v.Magnitude() <= 1e-12 * detail::model_scale(m)) fail(fmt::format("{}: the sweep distance is zero", cmd));
      auto pr = std::make_unique<BRepPrimAPI_MakePrism>(profile, v, Standard_True);
      pr->Build();
      if (pr->IsDone()) last = pr->LastShape();
      mk = std::move(pr);
      break;
    }
    case SweepPath::Kind::Axis: {
      if (norm(p.axis) == 0) fail(fmt::format("{}: the axis direction is zero", cmd));
      if (!(std::abs(p.angle_deg) > 0) || std::abs(p.angle_deg) > 360 + 1e-9)
        fail(fmt::format("{}: the angle {} must be in (0, 360] (or negative)", cmd, p.angle_deg));
      gp_Ax1 ax(to_pnt(p.point), gp_Dir(p.axis.x, p.axis.y, p.axis.z));
      const double a = std::abs(std::abs(p.angle_deg) - 360) <= 1e-9 ? 2 * M_PI : p.angle_deg * M_PI / 180;
      auto rv = std::make_unique<BRepPrimAPI_MakeRevol>(profile, ax, a, Standard_True);
      rv->Build();
      if (rv->IsDone() && std::abs(a) < 2 * M_PI) last = rv->LastShape();
      mk = std::move(rv);
      break;
    }
    case SweepPath::Kind::Curve: {
      auto pp = std::make_unique<BRepOffsetAPI_MakePipe>(detail::path_spine(m, p.curve, cmd), profile);
      pp->Build();
      if (pp->IsDone()) last = pp->LastShape();
      mk = std::move(pp);
      break;
    }
  }
  if (!mk->IsDone()) fail(fmt::format("{}: OpenCASCADE could not sweep the profile", cmd));
  Swept out;
  out.shape = mk->Shape();
  if (profile.ShapeType() == TopAbs_FACE) {
    auto sols = solids_of(out.shape);
    if (sols.size() != 1) fail(fmt::format("{}: the sweep made {} solids (expected one)", cmd, sols.size()));
    out.shape = sols[0];
    if (shape_volume(out.shape) < 0) {  // inside out (a reversed profile): let ShapeFix orient it
      ShapeFix_Solid fix(TopoDS::Solid(sols[0]));
      fix.Perform();
      auto fs = solids_of(fix.Solid());
      if (!fs.empty()) out.shape = fs[0];
    }
    if (!(shape_volume(out.shape) > 0)) fail(fmt::format("{}: the swept volume is empty or inside out", cmd));
  } else {
    TopExp_Explorer ex(out.shape, TopAbs_FACE);
    if (!ex.More()) fail(fmt::format("{}: the sweep made no surface", cmd));
  }
  if (!BRepCheck_Analyzer(out.shape).IsValid())
    fail(fmt::format("{}: the swept shape is not valid (does the profile cross the path, lie along it, or cross the "
                     "axis?)", cmd));
  // numbering order (fix may have rebuilt faces: keep only faces present in the final shape)
  std::vector<TopoDS_Face> order;
  for (const TopoDS_Shape& e : edges)
    for (const TopoDS_Shape& g : mk->Generated(e)) add_unique(order, g);
  if (!last.IsNull())
    for (TopExp_Explorer ex(last, TopAbs_FACE); ex.More(); ex.Next()) add_unique(order, ex.Current());
  for (const TopoDS_Face& f : order)
    for (TopExp_Explorer ex(out.shape, TopAbs_FACE); ex.More(); ex.Next())
      if (ex.Current().IsSame(f)) { out.order.push_back(TopoDS::Face(ex.Current())); break; }
  return out;
}

using detail::guarded;

}  // namespace

TopoDS_Wire detail::path_spine(const Model::Impl& m, int curve, const std::string& cmd) {
  if (!m.curves.has(curve)) fail(fmt::format("{}: path curve {} does not exist", cmd, curve));
  const TopoDS_Edge e = TopoDS::Edge(BRepBuilderAPI_Copy(m.edge(curve), Standard_True, Standard_False).Shape());
  return BRepBuilderAPI_MakeWire(e).Wire();
}

std::vector<int> sweep_surfaces(Model& m, const std::vector<int>& surfaces, const SweepPath& path) {
  Model::Impl& im = m.impl();
  if (surfaces.empty()) fail("sweep surface: no surface given");
  std::vector<int> out;
  for (int s : surfaces) {
    const std::string cmd = fmt::format("sweep surface {}", s);
    if (!m.exists(EntityType::Surface, s)) fail(fmt::format("{}: surface {} does not exist", cmd, s));
    const int sheet = detail::consumable_owner(im, EntityType::Surface, s);
    const TopoDS_Face profile = TopoDS::Face(BRepBuilderAPI_Copy(im.face(s), Standard_True, Standard_False).Shape());
    Swept sw = guarded(cmd, [&] { return sweep_shape(im, profile, path, cmd); });
    std::vector<std::pair<TopoDS_Shape, int>> presets;
    std::vector<int> removed;
    NewVolume nv;
    if (sheet) {
      detail::match_ids(im, sw.shape, EntityType::Surface, {s}, presets);
      detail::match_ids(im, sw.shape, EntityType::Curve, m.surface_curves(s), presets);
      detail::match_ids(im, sw.shape, EntityType::Vertex, m.surface_vertices(s), presets);
      removed.push_back(sheet);
      nv = NewVolume{sheet, im.vols.at(sheet).body, sw.shape, {}};
    } else {
      nv = NewVolume{im.fresh_volume(), im.fresh_body(), sw.shape, {}};
    }
    for (auto& [shape, id] : presets)
      if (shape.ShapeType() == TopAbs_FACE) nv.face_order.push_back(TopoDS::Face(shape));
    nv.face_order.insert(nv.face_order.end(), sw.order.begin(), sw.order.end());
    im.commit(removed, {nv}, {}, presets);
    out.push_back(nv.id);
  }
  return out;
}

std::vector<int> sweep_curves(Model& m, const std::vector<int>& curves, const SweepPath& path) {
  Model::Impl& im = m.impl();
  if (curves.empty()) fail("sweep curve: no curve given");
  std::vector<int> out;
  for (int c : curves) {
    const std::string cmd = fmt::format("sweep curve {}", c);
    if (!m.exists(EntityType::Curve, c)) fail(fmt::format("{}: curve {} does not exist", cmd, c));
    if (path.kind == SweepPath::Kind::Curve && path.curve == c) fail(fmt::format("{}: the path is the curve itself", cmd));
    const int key = detail::consumable_owner(im, EntityType::Curve, c);
    const TopoDS_Edge profile = TopoDS::Edge(BRepBuilderAPI_Copy(im.edge(c), Standard_True, Standard_False).Shape());
    Swept sw = guarded(cmd, [&] { return sweep_shape(im, profile, path, cmd); });
    TopoDS_Shape sheet = sw.shape;
    {  // a single face rather than a shell of one face
      TopTools_IndexedMapOfShape fs;
      TopExp::MapShapes(sheet, TopAbs_FACE, fs);
      if (fs.Extent() == 1) sheet = fs(1);
    }
    std::vector<std::pair<TopoDS_Shape, int>> presets;
    std::vector<int> removed;
    if (key) {
      detail::match_ids(im, sheet, EntityType::Curve, {c}, presets);
      auto vs = m.curve_vertices(c);
      detail::match_ids(im, sheet, EntityType::Vertex, {vs[0], vs[1]}, presets);
      removed.push_back(key);
    }
    const int v = detail::add_sheet(im, sheet, removed, presets);
    for (int s : im.sub_ids(im.solid(v), 2)) out.push_back(s);
  }
  return out;
}

}  // namespace hexloom::geom
