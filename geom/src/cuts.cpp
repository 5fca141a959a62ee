// Splits and imprints of lower-dimensional shapes on volumes: split surface across two boundary points, split curve
// at a point, imprint volumes with curves (hexloom/geom/sheets.hpp). Each is one BRepAlgoAPI_Splitter per volume
// with the tool (an edge or a vertex); the volume stays one volume, its split faces and edges get new ids.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCE2d_MakeSegment.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <Geom_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <set>

#include "construct_detail.hpp"
#include "hexloom/geom/sheets.hpp"
#include "sheet_detail.hpp"

namespace hexloom::geom {

namespace {

[[noreturn]] void fail(const std::string& msg) { throw GeometryError(msg); }

/// Rebuild volumes split by a tool of lower dimension (each stays one volume); `check` sees each splitter before
/// anything changes. Pairs of the volumes merged before are merged again.
void imprint_tool(Model::Impl& m, std::vector<int> vols, const TopoDS_Shape& tool, const std::string& cmd,
                  const std::function<void(int, BRepAlgoAPI_Splitter&)>& check = {}) {
  std::sort(vols.begin(), vols.end());
  vols.erase(std::unique(vols.begin(), vols.end()), vols.end());
  m.check_volumes(vols, cmd.c_str());
  std::vector<std::pair<int, int>> merged_pairs;
  for (int v : vols)
    for (int p : m.merge_partners(v))
      if (p > v && std::binary_search(vols.begin(), vols.end(), p)) merged_pairs.push_back({v, p});
  std::map<int, std::unique_ptr<BRepAlgoAPI_Splitter>> ops;
  CopySet cs;
  std::vector<NewVolume> added;
  try {
    for (int v : vols) {
      auto sp = std::make_unique<BRepAlgoAPI_Splitter>();
      TopTools_ListOfShape args, tools;
      args.Append(m.solid(v));
      tools.Append(tool);
      sp->SetArguments(args);
      sp->SetTools(tools);
      sp->SetRunParallel(Standard_False);
      sp->Build();
      if (!sp->IsDone() || sp->HasErrors()) fail(fmt::format("{}: OpenCASCADE could not split volume {}", cmd, v));
      if (check) check(v, *sp);
      auto pieces = detail::pieces_of(sp->Shape(), m.is_sheet(v));
      if (pieces.size() != 1)
        fail(fmt::format("{}: volume {} would fall into {} pieces (use webcut to cut volumes)", cmd, v, pieces.size()));
      added.push_back({v, m.vols.at(v).body, cs.add(pieces[0], {v}), {}});
      ops[v] = std::move(sp);
    }
  } catch (const Standard_Failure& e) {
    fail(fmt::format("{}: OpenCASCADE failed: {}", cmd, e.GetMessageString()));
  }
  m.commit(vols, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    auto it = ops.find(ov);
    if (it == ops.end()) return;
    TopTools_ListOfShape mid;
    const TopTools_ListOfShape& mod = it->second->Modified(old);
    if (!mod.IsEmpty()) mid = mod;
    else if (!it->second->IsDeleted(old)) mid.Append(old);
    for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
  });
  for (auto [a, b] : merged_pairs) m.merge_ids({a, b});
}

/// Volumes (solids and sheets) that use an entity; free owners are refused.
std::vector<int> owners(const Model::Impl& m, EntityType t, int id, const std::string& cmd) {
  const IdSpace& sp = m.space(t);
  auto it = sp.aliases.find(id);
  if (it == sp.aliases.end()) no_such(t, id);
  std::vector<int> out;
  for (const Alias& a : it->second) {
    if (a.volume < 0)
      fail(fmt::format("{}: {} {} is free (it bounds no volume or sheet); only entities of volumes and sheets are "
                       "split", cmd, to_string(t), id));
    out.push_back(a.volume);
  }
  return out;
}

std::string point_text(const Vec3& p) { return fmt::format("({:g}, {:g}, {:g})", p.x, p.y, p.z); }

}  // namespace

std::vector<int> split_surface(Model& m, int s, const Vec3& p1, const Vec3& p2) {
  Model::Impl& im = m.impl();
  const std::string cmd = fmt::format("split surface {}", s);
  if (!m.exists(EntityType::Surface, s)) no_such(EntityType::Surface, s);
  const std::vector<int> vols = owners(im, EntityType::Surface, s, cmd);
  const double tol = 1e-6 * detail::model_scale(im);
  // both ends on the surface's boundary
  std::vector<int> boundary = m.surface_curves(s);
  for (int c : m.surface_seams(s)) boundary.push_back(c);
  for (const Vec3& p : {p1, p2}) {
    double best = 1e300;
    for (int c : boundary) best = std::min(best, m.project_to_curve(c, p).distance);
    if (best > 1e3 * tol)
      fail(fmt::format("{}: location {} is not on the boundary of surface {} (it is {:g} away)", cmd, point_text(p), s,
                       best));
  }
  if (distance(p1, p2) <= tol) fail(fmt::format("{}: the two locations coincide", cmd));
  const TopoDS_Face& f = im.face(s);
  TopoDS_Edge edge = detail::guarded(cmd, [&] {
    auto a = m.surface_uv(s, p1), b = m.surface_uv(s, p2);
    Handle(Geom_Surface) gs = BRep_Tool::Surface(f);
    GCE2d_MakeSegment seg(gp_Pnt2d(a[0], a[1]), gp_Pnt2d(b[0], b[1]));
    if (!seg.IsDone()) fail(fmt::format("{}: the two locations have the same surface parameters", cmd));
    BRepBuilderAPI_MakeEdge mk(seg.Value(), gs);
    if (!mk.IsDone()) fail(fmt::format("{}: the splitting curve could not be built", cmd));
    TopoDS_Edge e = mk.Edge();
    BRepLib::BuildCurves3d(e);
    return e;
  });
  std::set<int> before;
  for (int v : vols)
    for (int g : m.volume_surfaces(v)) before.insert(g);
  imprint_tool(im, vols, edge, cmd, [&](int v, BRepAlgoAPI_Splitter& sp) {
    const TopoDS_Shape* fv = im.surfaces.in_volume(s, v);
    if (!fv || sp.Modified(*fv).Extent() < 2)
      fail(fmt::format("{}: the line from {} to {} does not split surface {} (it must run inside the surface between "
                       "two points of its boundary)", cmd, point_text(p1), point_text(p2), s));
  });
  std::set<int> out;  // the pieces: the new ids, and the old one if a piece kept it
  for (int v : vols)
    for (int g : m.volume_surfaces(v))
      if (!before.count(g) || g == s) out.insert(g);
  return {out.begin(), out.end()};
}

std::vector<int> split_curve(Model& m, int c, const Vec3& at) {
  Model::Impl& im = m.impl();
  const std::string cmd = fmt::format("split curve {}", c);
  if (!m.exists(EntityType::Curve, c)) no_such(EntityType::Curve, c);
  const std::vector<int> vols = owners(im, EntityType::Curve, c, cmd);
  const Projection pr = m.project_to_curve(c, at);
  const double tol = 1e-6 * detail::model_scale(im);
  const auto ends = m.curve_vertices(c);
  for (int v : ends)
    if (distance(m.vertex_position(v), pr.point) <= 1e3 * tol && !m.curve_is_closed(c))
      fail(fmt::format("{}: the point {} is at the end vertex {} of the curve; nothing to split", cmd,
                       point_text(pr.point), v));
  std::set<int> before;
  for (int v : vols)
    for (int g : m.volume_curves(v)) before.insert(g);
  TopoDS_Shape vx = BRepBuilderAPI_MakeVertex(to_pnt(pr.point)).Vertex();
  imprint_tool(im, vols, vx, cmd, [&](int v, BRepAlgoAPI_Splitter& sp) {
    const TopoDS_Shape* ev = im.curves.in_volume(c, v);
    if (!ev || sp.Modified(*ev).Extent() < 2)
      fail(fmt::format("{}: the point {} does not split the curve", cmd, point_text(pr.point)));
  });
  std::set<int> out;  // the pieces: the new ids, and the old one if a piece kept it
  for (int v : vols)
    for (int g : m.volume_curves(v))
      if (!before.count(g) || g == c) out.insert(g);
  return {out.begin(), out.end()};
}

void imprint_curves(Model& m, const std::vector<int>& vols, const std::vector<int>& curves) {
  Model::Impl& im = m.impl();
  const std::string cmd = "imprint with curve";
  if (curves.empty()) fail(fmt::format("{}: no curve given", cmd));
  BRep_Builder bb;
  TopoDS_Compound tool;
  bb.MakeCompound(tool);
  for (int c : curves) {
    if (!m.exists(EntityType::Curve, c)) no_such(EntityType::Curve, c);
    bb.Add(tool, BRepBuilderAPI_Copy(im.edge(c)).Shape());  // no TShape shared with the volumes
  }
  imprint_tool(im, vols, tool, cmd);
}

}  // namespace hexloom::geom
