// geom::Model webcut with a plane (BRepAlgoAPI_Splitter with a planar face larger than the volume).
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <fmt/format.h>

#include "model_impl.hpp"

namespace hexloom::geom {

std::vector<int> Model::webcut(const std::vector<int>& vin, const Plane& plane, const WebcutOptions& o) {
  Impl& m = *impl_;
  m.check_volumes(vin, "webcut");
  std::vector<int> vols = vin;
  std::sort(vols.begin(), vols.end());
  vols.erase(std::unique(vols.begin(), vols.end()), vols.end());
  const Vec3 n = normalized(plane.normal);
  if (!(norm(n) > 0)) throw GeometryError("webcut: the plane normal is zero");
  std::map<int, std::unique_ptr<BRepAlgoAPI_Splitter>> ops;
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> out, changed;
  try {
    for (int v : vols) {
      BBox b = bbox(EntityType::Volume, v);
      Vec3 c = b.center();
      Vec3 c_on = c - n * dot(c - plane.point, n);  // centre projected on the plane
      double S = b.diagonal() + norm(c - c_on) + 1.0;
      gp_Pln pln(to_pnt(c_on), gp_Dir(n.x, n.y, n.z));
      TopoDS_Face tool = BRepBuilderAPI_MakeFace(pln, -S, S, -S, S).Face();
      auto sp = std::make_unique<BRepAlgoAPI_Splitter>();
      TopTools_ListOfShape args, tools;
      args.Append(m.solid(v));
      tools.Append(tool);
      sp->SetArguments(args);
      sp->SetTools(tools);
      sp->SetRunParallel(Standard_False);
      sp->Build();
      if (!sp->IsDone() || sp->HasErrors()) throw GeometryError(fmt::format("webcut: splitting volume {} failed", v));
      auto pieces = solids_of(sp->Shape());
      if (pieces.size() < 2) continue;  // the plane misses the volume: unchanged
      std::vector<std::pair<double, TopoDS_Shape>> sided;
      for (auto& p : pieces) sided.push_back({dot(shape_centroid(p) - plane.point, n), p});
      std::stable_sort(sided.begin(), sided.end(), [](auto& a, auto& b) { return a.first > b.first; });
      for (size_t k = 0; k < sided.size(); ++k) {
        int id = k == 0 ? v : m.fresh_volume();
        int body = k == 0 ? m.vols.at(v).body : m.fresh_body();
        added.push_back({id, body, cs.add(sided[k].second, {v}), {}});
        out.push_back(id);
      }
      changed.push_back(v);
      ops[v] = std::move(sp);
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("webcut: {}", e.GetMessageString()));
  }
  if (!changed.empty())
    m.commit(changed, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
      auto it = ops.find(ov);
      if (it == ops.end()) return;
      TopTools_ListOfShape mid;
      const TopTools_ListOfShape& mod = it->second->Modified(old);
      if (!mod.IsEmpty()) mid = mod;
      else if (!it->second->IsDeleted(old)) mid.Append(old);
      for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
    });
  for (int v : vols)
    if (std::find(changed.begin(), changed.end(), v) == changed.end()) out.push_back(v);
  std::sort(out.begin(), out.end());
  if (o.imprint && out.size() >= 2) imprint(out);
  if (o.merge && out.size() >= 2) merge(out);
  return out;
}

}  // namespace hexloom::geom
