// geom::Model transforms: move, rotate, reflect, scale, copy (rigid ones through BRepBuilderAPI_Transform with
// copy=true so every volume keeps its own topology; non-uniform scale through BRepBuilderAPI_GTransform).
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_GTransform.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_GTrsf.hxx>
#include <gp_Mat.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <fmt/format.h>
#include <memory>
#include <set>

#include "sheet_detail.hpp"

namespace hexloom::geom {

namespace {

using MakeOp = std::function<std::unique_ptr<BRepBuilderAPI_ModifyShape>(const TopoDS_Shape&)>;

std::vector<int> unique_sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<int> run(Model& model, Model::Impl& m, std::vector<int> vols, const TransformOptions& o, const MakeOp& make,
                     const char* cmd) {
  m.check_volumes(vols, cmd);
  vols = unique_sorted(vols);
  if (o.include_merged) vols = model.merged_closure(vols);
  std::map<int, std::unique_ptr<BRepBuilderAPI_ModifyShape>> ops;
  try {
    for (int v : vols) {
      ops[v] = make(m.solid(v));
      if (!ops[v]->IsDone()) throw GeometryError(fmt::format("{}: transform of volume {} failed", cmd, v));
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("{}: {}", cmd, e.GetMessageString()));
  }
  std::vector<NewVolume> added;
  std::vector<int> out;
  if (o.copy) {
    std::map<int, int> body_map;
    for (int v : vols) {
      int b = m.vols.at(v).body;
      if (!body_map.count(b)) body_map[b] = m.fresh_body();
      int nv = m.fresh_volume();
      std::vector<TopoDS_Face> order;  // the copy numbers its surfaces in the source's id order
      for (int s : m.sub_ids(m.solid(v), 2))
        if (const TopoDS_Shape* f = m.surfaces.in_volume(s, v)) try {
            const TopTools_ListOfShape& l = ops[v]->Modified(*f);
            if (!l.IsEmpty()) order.push_back(TopoDS::Face(l.First()));
          } catch (const Standard_Failure&) {
          }
      added.push_back({nv, body_map[b], detail::one_piece(ops[v]->Shape(), m.is_sheet(v), cmd), order});
      out.push_back(nv);
    }
    m.commit({}, added);
    return out;
  }
  for (int v : vols) added.push_back({v, m.vols.at(v).body, detail::one_piece(ops[v]->Shape(), m.is_sheet(v), cmd), {}});
  m.commit(vols, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    try {
      for (const TopoDS_Shape& s : ops.at(ov)->Modified(old)) imgs.Append(s);
    } catch (const Standard_Failure&) {
    }
  }, {}, /*keep_modified=*/true);
  return vols;
}

MakeOp rigid(const gp_Trsf& t) {
  return [t](const TopoDS_Shape& s) { return std::make_unique<BRepBuilderAPI_Transform>(s, t, Standard_True); };
}

}  // namespace

std::vector<int> Model::merged_closure(const std::vector<int>& vols) const {
  std::set<int> seen(vols.begin(), vols.end());
  std::vector<int> todo(vols.begin(), vols.end());
  while (!todo.empty()) {
    int v = todo.back();
    todo.pop_back();
    for (int p : impl_->merge_partners(v))
      if (seen.insert(p).second) todo.push_back(p);
  }
  return {seen.begin(), seen.end()};
}

std::vector<int> Model::move(const std::vector<int>& vols, const Vec3& d, const TransformOptions& o) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(d.x, d.y, d.z));
  return run(*this, *impl_, vols, o, rigid(t), "move");
}

std::vector<int> Model::move_to(const std::vector<int>& vols, const Vec3& loc, const TransformOptions& o) {
  impl_->check_volumes(vols, "move");
  BBox b;
  for (int v : vols) {
    BBox bv = bbox(EntityType::Volume, v);
    b.add(bv.lo);
    b.add(bv.hi);
  }
  return move(vols, loc - b.center(), o);
}

std::vector<int> Model::rotate(const std::vector<int>& vols, double angle_deg, Axis axis, const Vec3& center,
                               const TransformOptions& o) {
  return rotate(vols, angle_deg, axis_vector(axis), center, o);
}

std::vector<int> Model::rotate(const std::vector<int>& vols, double angle_deg, const Vec3& dir, const Vec3& center,
                               const TransformOptions& o) {
  if (!(norm(dir) > 0)) throw GeometryError("rotate: the axis direction is zero");
  gp_Trsf t;
  t.SetRotation(gp_Ax1(to_pnt(center), gp_Dir(dir.x, dir.y, dir.z)), angle_deg * M_PI / 180.0);
  return run(*this, *impl_, vols, o, rigid(t), "rotate");
}

std::vector<int> Model::reflect(const std::vector<int>& vols, const Vec3& n, const Vec3& point,
                                const TransformOptions& o) {
  if (!(norm(n) > 0)) throw GeometryError("reflect: the plane normal is zero");
  gp_Trsf t;
  t.SetMirror(gp_Ax2(to_pnt(point), gp_Dir(n.x, n.y, n.z)));
  return run(*this, *impl_, vols, o, rigid(t), "reflect");
}

std::vector<int> Model::scale(const std::vector<int>& vols, double f, const Vec3& about, const TransformOptions& o) {
  if (!(f > 0)) throw GeometryError(fmt::format("scale: factor {} must be positive", f));
  gp_Trsf t;
  t.SetScale(to_pnt(about), f);
  return run(*this, *impl_, vols, o, rigid(t), "scale");
}

std::vector<int> Model::scale(const std::vector<int>& vols, const Vec3& f, const Vec3& about,
                              const TransformOptions& o) {
  if (!(f.x > 0 && f.y > 0 && f.z > 0))
    throw GeometryError(fmt::format("scale: factors {} {} {} must be positive", f.x, f.y, f.z));
  if (f.x == f.y && f.y == f.z) return scale(vols, f.x, about, o);
  gp_GTrsf g;
  g.SetVectorialPart(gp_Mat(f.x, 0, 0, 0, f.y, 0, 0, 0, f.z));
  g.SetTranslationPart(gp_XYZ(about.x * (1 - f.x), about.y * (1 - f.y), about.z * (1 - f.z)));
  return run(*this, *impl_, vols, o,
             [g](const TopoDS_Shape& s) { return std::make_unique<BRepBuilderAPI_GTransform>(s, g, Standard_True); },
             "scale");
}

std::vector<int> Model::copy(const std::vector<int>& vols) {
  TransformOptions o;
  o.copy = true;
  return run(*this, *impl_, vols, o,
             [](const TopoDS_Shape& s) {
               gp_Trsf id;
               return std::make_unique<BRepBuilderAPI_Transform>(s, id, Standard_True);
             },
             "copy");
}

}  // namespace hexloom::geom
