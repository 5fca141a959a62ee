// Fillets and chamfers of solid edges (hexloom/geom/blends.hpp): OCCT's BRepFilletAPI_MakeFillet / MakeChamfer
// per volume, the result registered through Model::Impl::commit with the builder's history (kept and trimmed
// faces, edges and vertices keep their ids; the blend faces are new).
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Tool.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <memory>

#include "hexloom/geom/blends.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

namespace {

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (int i : ids) s += (s.empty() ? "" : " ") + std::to_string(i);
  return s;
}

/// The curves grouped by the one solid each is an edge of; throws naming the curve otherwise.
std::map<int, std::vector<int>> curves_by_volume(const Model::Impl& m, const std::vector<int>& curves,
                                                 const std::string& cmd) {
  std::map<int, std::vector<int>> out;
  for (int c : curves) {
    auto it = m.curves.aliases.find(c);
    if (it == m.curves.aliases.end()) no_such(EntityType::Curve, c);
    std::vector<int> vols;
    for (const Alias& a : it->second) vols.push_back(a.volume);
    if (vols.size() == 1 && vols[0] < 0)
      throw GeometryError(fmt::format("{}: curve {} is a free curve; only edges of solids can be blended", cmd, c));
    if (vols.size() > 1)
      throw GeometryError(fmt::format("{}: curve {} is merged between volumes {}; blend it before merging", cmd, c,
                                      id_list(vols)));
    if (m.is_sheet(vols[0]))
      throw GeometryError(
          fmt::format("{}: curve {} belongs to sheet body volume {}; only edges of solids can be blended", cmd, c,
                      vols[0]));
    if (BRep_Tool::Degenerated(m.edge(c)))
      throw GeometryError(fmt::format("{}: curve {} is degenerate", cmd, c));
    auto& l = out[vols[0]];
    if (std::find(l.begin(), l.end(), c) == l.end()) l.push_back(c);
  }
  return out;
}

double distance_to(const gp_Pnt& p, const TopoDS_Shape& s) {
  BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(p).Vertex(), s);
  return d.IsDone() ? d.Value() : 1e300;
}

/// Images of the old solid's edges and vertices in the blended one. OCCT's blend builders rebuild every edge and
/// vertex and report history for faces only, so: the builder's Modified() when it has any, else the new edges that
/// lie on the old edge (itself or trimmed by the blend: both ends and three inner points within tol), and the new
/// vertex at the old vertex's point.
TopTools_DataMapOfShapeListOfShape edge_vertex_images(const TopoDS_Shape& old_solid, const TopoDS_Shape& result,
                                                      BRepBuilderAPI_MakeShape& op, double tol) {
  TopTools_DataMapOfShapeListOfShape out;
  for (TopAbs_ShapeEnum type : {TopAbs_EDGE, TopAbs_VERTEX}) {
    TopTools_IndexedMapOfShape olds, news;
    TopExp::MapShapes(old_solid, type, olds);
    TopExp::MapShapes(result, type, news);
    for (int i = 1; i <= olds.Extent(); ++i) {
      const TopoDS_Shape& o = olds(i);
      TopTools_ListOfShape imgs;
      try {
        for (const TopoDS_Shape& x : op.Modified(o)) imgs.Append(x);
      } catch (const Standard_Failure&) {
      }
      if (imgs.IsEmpty() && news.Contains(o)) imgs.Append(o);
      if (imgs.IsEmpty() && type == TopAbs_VERTEX) {
        const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(o));
        for (int j = 1; j <= news.Extent(); ++j)
          if (BRep_Tool::Pnt(TopoDS::Vertex(news(j))).Distance(p) <= tol) imgs.Append(news(j));
      }
      if (imgs.IsEmpty() && type == TopAbs_EDGE && !BRep_Tool::Degenerated(TopoDS::Edge(o))) {
        for (int j = 1; j <= news.Extent(); ++j) {
          const TopoDS_Edge& e = TopoDS::Edge(news(j));
          if (BRep_Tool::Degenerated(e)) continue;
          if (distance_to(BRep_Tool::Pnt(TopExp::FirstVertex(e)), o) > tol ||
              distance_to(BRep_Tool::Pnt(TopExp::LastVertex(e)), o) > tol)
            continue;
          BRepAdaptor_Curve c(e);
          bool on = true;
          for (double f : {0.25, 0.5, 0.75})
            if (on && distance_to(c.Value(c.FirstParameter() + f * (c.LastParameter() - c.FirstParameter())), o) > tol)
              on = false;
          if (on) imgs.Append(e);
        }
      }
      if (!imgs.IsEmpty()) out.Bind(o, imgs);
    }
  }
  return out;
}

/// Run one blend builder per volume, check each result, and commit them all with the builders' history.
template <class Builder>
std::vector<int> blend(Model& model, const std::vector<int>& curves, double size, const char* what,
                       const std::string& cmd) {
  Model::Impl& m = model.impl();
  if (curves.empty()) throw GeometryError(fmt::format("{}: no curves given", cmd));
  if (!(size > 0)) throw GeometryError(fmt::format("{}: the radius {} must be positive", cmd, size));
  auto groups = curves_by_volume(m, curves, cmd);
  std::map<int, std::unique_ptr<Builder>> ops;
  std::map<int, TopTools_DataMapOfShapeListOfShape> sub_images;
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> changed;
  for (auto& [v, cs_ids] : groups) {
    const std::string which = fmt::format("{} of curve{} {} of volume {} with radius {}", what,
                                          cs_ids.size() == 1 ? "" : "s", id_list(cs_ids), v, size);
    const TopoDS_Shape& solid = m.solid(v);
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
    TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    auto op = std::make_unique<Builder>(solid);
    TopoDS_Shape result;
    try {
      for (int c : cs_ids) {
        const TopoDS_Shape* e = m.curves.in_volume(c, v);
        const TopTools_ListOfShape* faces = edge_faces.Seek(*e);
        if (!faces || faces->Extent() < 2)
          throw GeometryError(fmt::format("{}: curve {} is not between two surfaces of volume {}", cmd, c, v));
        op->Add(size, TopoDS::Edge(*e));
      }
      op->Build();
      if (op->IsDone()) result = op->Shape();
    } catch (const GeometryError&) {
      throw;
    } catch (const Standard_Failure& e) {
      throw GeometryError(fmt::format("{}: OCCT could not build the {} ({}); the radius is probably larger than the "
                                      "surfaces next to the curves allow",
                                      cmd, which, e.GetMessageString()));
    }
    if (result.IsNull())
      throw GeometryError(fmt::format("{}: OCCT could not build the {}; the radius is probably larger than the "
                                      "surfaces next to the curves allow",
                                      cmd, which));
    auto sols = solids_of(result);
    if (sols.size() != 1 || !BRepCheck_Analyzer(sols[0]).IsValid())
      throw GeometryError(fmt::format("{}: the {} gives an invalid solid; the radius is probably larger than the "
                                      "surfaces next to the curves allow",
                                      cmd, which));
    sub_images[v] = edge_vertex_images(solid, sols[0], *op, 1e-6 * std::max(1.0, shape_bbox(solid, false).diagonal()));
    added.push_back({v, m.vols.at(v).body, cs.add(sols[0], {v}), {}});
    changed.push_back(v);
    ops[v] = std::move(op);
  }
  m.commit(changed, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    auto it = ops.find(ov);
    if (it == ops.end()) return;
    TopTools_ListOfShape mid;
    if (old.ShapeType() == TopAbs_EDGE || old.ShapeType() == TopAbs_VERTEX) {
      if (const TopTools_ListOfShape* l = sub_images.at(ov).Seek(old))
        for (const TopoDS_Shape& s : *l) cs.images(s, imgs, ov);
      return;
    }
    try {
      const TopTools_ListOfShape& mod = it->second->Modified(old);
      if (!mod.IsEmpty()) mid = mod;
      else if (!it->second->IsDeleted(old)) mid.Append(old);
    } catch (const Standard_Failure&) {
      return;  // no history for this sub-shape: its images get fresh ids
    }
    for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
  }, {}, /*keep_modified=*/true);  // a blend edits the faces and curves it trims, it does not split them (docs/ids.md)
  return changed;
}

std::string command_text(const char* kind, const std::vector<int>& curves, double r) {
  return fmt::format("tweak curve {} {} radius {}", id_list(curves), kind, r);
}

}  // namespace

std::vector<int> fillet_curves(Model& m, const std::vector<int>& curves, double radius) {
  return blend<BRepFilletAPI_MakeFillet>(m, curves, radius, "fillet", command_text("fillet", curves, radius));
}

std::vector<int> chamfer_curves(Model& m, const std::vector<int>& curves, double distance) {
  return blend<BRepFilletAPI_MakeChamfer>(m, curves, distance, "chamfer", command_text("chamfer", curves, distance));
}

}  // namespace hexloom::geom
