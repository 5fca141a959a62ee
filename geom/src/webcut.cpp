// geom::Model webcut with a plane (BRepAlgoAPI_Splitter with a planar face larger than the volume).
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pln.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_MapOfShape.hxx>
#include <gp_Ax2.hxx>
#include <functional>

#include <algorithm>
#include <fmt/format.h>

#include "hexloom/core/log.hpp"
#include "ids.hpp"
#include "sheet_detail.hpp"

namespace hexloom::geom {

namespace detail {
std::vector<int> split_volumes(Model& model, Model::Impl& m, const std::vector<int>& vin, const char* cmd,
                               const std::function<TopoDS_Shape(int volume)>& tool_for,
                               const std::function<double(const TopoDS_Shape& piece)>& score, const WebcutOptions& o,
                               const std::function<bool(double score)>& in_result2) {
  m.check_volumes(vin, cmd);
  std::vector<int> vols = vin;
  std::sort(vols.begin(), vols.end());
  vols.erase(std::unique(vols.begin(), vols.end()), vols.end());
  std::map<int, std::unique_ptr<BRepAlgoAPI_Splitter>> ops;
  std::map<int, std::vector<Handle(BRepTools_History)>> seam_histories;
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> out, changed;
  try {
    for (int v : vols) {
      auto sp = std::make_unique<BRepAlgoAPI_Splitter>();
      TopTools_ListOfShape args, tools;
      args.Append(m.solid(v));
      tools.Append(tool_for(v));
      sp->SetArguments(args);
      sp->SetTools(tools);
      sp->SetRunParallel(Standard_False);
      sp->Build();
      if (!sp->IsDone() || sp->HasErrors()) throw GeometryError(fmt::format("{}: splitting volume {} failed", cmd, v));
      const bool sheet = m.is_sheet(v);
      TopTools_MapOfShape cuts;
      if (sheet)
        for (const TopoDS_Shape& e : sp->SectionEdges()) cuts.Add(e);
      auto pieces = pieces_of(sp->Shape(), sheet, cuts);
      if (pieces.size() < 2) {  // the tool misses the volume: unchanged
        if (sp->HasWarnings())
          log::warn("geom", "{}: volume {} is not cut: the splitter returned one piece with a warning (the tool may "
                    "touch the volume only along a face or edge); volume {} is unchanged", cmd, v, v);
        continue;
      }
      // the old seams' images: a piece whose periodic face was opened has no seam (ids.hpp, drop_dead_seams)
      TopTools_MapOfShape seams;
      for (auto& [id, al] : m.curves.aliases)
        if (id < 0)
          for (const Alias& a : al)
            if (a.volume == v) {
              const TopTools_ListOfShape& mod = sp->Modified(a.shape);
              if (!mod.IsEmpty()) for (const TopoDS_Shape& e : mod) seams.Add(e);
              else if (!sp->IsDeleted(a.shape)) seams.Add(a.shape);
            }
      std::vector<std::pair<double, TopoDS_Shape>> sided;
      for (auto& p : pieces) {
        Handle(BRepTools_History) h;
        TopoDS_Shape q = ids::drop_dead_seams(p, seams, h);
        if (!h.IsNull()) seam_histories[v].push_back(h);
        Handle(BRepTools_History) hc;
        q = ids::join_sphere_circles(q, hc);
        if (!hc.IsNull()) seam_histories[v].push_back(hc);
        sided.push_back({score(q), q});
      }
      std::stable_sort(sided.begin(), sided.end(), [](auto& a, auto& b) { return a.first > b.first; });
      // R10, R5: volumes in the result order (result 1's pieces, then result 2's); result 1's first piece keeps
      // the body, result 2's first piece is a new body; every other piece is split off after both are built (its
      // volume's id as body id when free)
      std::stable_partition(sided.begin(), sided.end(), [&](auto& p) { return !in_result2(p.first); });
      const size_t first_added = added.size();
      const size_t r2 = static_cast<size_t>(
          std::find_if(sided.begin() + (sided.empty() ? 0 : 1), sided.end(), [&](auto& p) { return in_result2(p.first); }) -
          sided.begin());
      for (size_t k = 0; k < sided.size(); ++k) {
        int id = k == 0 ? v : m.fresh_volume();
        int body = k == 0 ? m.vols.at(v).body : 0;
        added.push_back({id, body, cs.add(sided[k].second, {v}), {}});
        out.push_back(id);
      }
      if (r2 < sided.size()) added[first_added + r2].body = m.fresh_body();
      for (size_t k = first_added; k < added.size(); ++k)
        if (!added[k].body) added[k].body = m.split_off_body(added[k].id, added);
      changed.push_back(v);
      ops[v] = std::move(sp);
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("{}: {}", cmd, e.GetMessageString()));
  }
  if (!changed.empty())
    m.commit(changed, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
      auto it = ops.find(ov);
      if (it == ops.end()) return;
      TopTools_ListOfShape mid;
      const TopTools_ListOfShape& mod = it->second->Modified(old);
      if (!mod.IsEmpty()) mid = mod;
      else if (!it->second->IsDeleted(old)) mid.Append(old);
      for (const Handle(BRepTools_History)& h : seam_histories[ov]) {
        TopTools_ListOfShape next;
        for (const TopoDS_Shape& s : mid) ids::through(h, s, next);
        mid = next;
      }
      for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
    });
  for (int v : vols)
    if (std::find(changed.begin(), changed.end(), v) == changed.end()) out.push_back(v);
  if (changed.empty())
    log::warn("geom", "{}: no volume was cut (the tool misses volume{} {})", cmd, vols.size() > 1 ? "s" : "",
              fmt::join(vols, " "));
  std::sort(out.begin(), out.end());
  if (o.imprint && out.size() >= 2) model.imprint(out);
  if (o.merge && out.size() >= 2) model.merge(out);
  return out;
}
}  // namespace detail

using detail::split_volumes;

std::vector<int> Model::webcut(const std::vector<int>& vin, const Plane& plane, const WebcutOptions& o) {
  const Vec3 n = normalized(plane.normal);
  if (!(norm(n) > 0)) throw GeometryError("webcut: the plane normal is zero");
  auto tool = [&](int v) {
    BBox b = bbox(EntityType::Volume, v);
    Vec3 c = b.center();
    Vec3 c_on = c - n * dot(c - plane.point, n);  // centre projected on the plane
    double S = b.diagonal() + norm(c - c_on) + 1.0;
    gp_Pln pln(to_pnt(c_on), gp_Dir(n.x, n.y, n.z));
    return TopoDS_Shape(BRepBuilderAPI_MakeFace(pln, -S, S, -S, S).Face());
  };
  auto score = [&](const TopoDS_Shape& p) { return ids::webcut_kept_side() * dot(shape_centroid(p) - plane.point, n); };
  return split_volumes(*this, *impl_, vin, "webcut", tool, score, o, detail::negative_side);
}

std::vector<int> Model::webcut_cylinder(const std::vector<int>& vin, double r, const Vec3& axis, const Vec3& center,
                                        const WebcutOptions& o) {
  if (!(r > 0)) throw GeometryError(fmt::format("webcut: cylinder radius {} must be positive", r));
  const Vec3 a = normalized(axis);
  if (!(norm(a) > 0)) throw GeometryError("webcut: the cylinder axis is zero");
  // one cylinder for the whole call, long enough to pass through every volume cut: its side is the tool, the solid
  // tells the inside pieces
  impl_->check_volumes(vin, "webcut");
  BBox all;
  for (int v : vin) {
    const BBox b = bbox(EntityType::Volume, v);
    all.add(b.lo);
    all.add(b.hi);
  }
  const double L = all.diagonal() + norm(all.center() - center) + 1.0;
  TopoDS_Shape solid, side;
  try {
    solid = BRepPrimAPI_MakeCylinder(gp_Ax2(to_pnt(center - a * L), gp_Dir(a.x, a.y, a.z)), r, 2 * L).Shape();
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("webcut: {}", e.GetMessageString()));
  }
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More() && side.IsNull(); ex.Next())
    if (BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() == GeomAbs_Cylinder) side = ex.Current();
  if (side.IsNull()) throw GeometryError("webcut: could not build the cylinder tool");
  auto tool = [&](int) { return side; };
  // R10: result 1 is body - cylinder (outside), result 2 body ^ cylinder (inside: the new volume); the score is the
  // largest radial extent of the piece's bounding box, negative inside (outside first, then the inside pieces)
  auto score = [&](const TopoDS_Shape& p) {
    BBox b = shape_bbox(p);
    double best = 0;
    for (int k = 0; k < 8; ++k) {
      Vec3 q{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
      Vec3 d = q - center;
      best = std::max(best, norm(d - a * dot(d, a)));
    }
    return detail::inside_fraction(p, solid) > 0.5 ? -best : best;
  };
  return split_volumes(*this, *impl_, vin, "webcut", tool, score, o, detail::negative_side);
}

std::optional<Plane> Model::surface_plane(int s) const {
  if (surface_kind(s) != SurfaceKind::Plane) return std::nullopt;
  Projection ip = surface_interior_point(s);
  return Plane{ip.point, surface_normal(s, ip.u, ip.v)};
}

}  // namespace hexloom::geom
