// geom::Model booleans (subtract / unite / intersect) and imprint / merge.
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepTools_History.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shell.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <BRepAdaptor_Surface.hxx>

#include <algorithm>
#include <fmt/format.h>
#include <set>
#include <functional>

#include "hexloom/core/log.hpp"
#include "ids.hpp"
#include "sheet_detail.hpp"

namespace hexloom::geom {

namespace {

std::vector<int> unique_sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/// Images of an input sub-shape in the result of a BOP (itself when unmodified and kept).
void bop_images(BRepAlgoAPI_BuilderAlgo& op, const TopoDS_Shape& old, TopTools_ListOfShape& out) {
  const TopTools_ListOfShape& mod = op.Modified(old);
  if (!mod.IsEmpty()) {
    for (const TopoDS_Shape& s : mod) out.Append(s);
  } else if (!op.IsDeleted(old)) {
    out.Append(old);
  }
}

/// The images through `images` of the hidden seams of `vols` (ids.hpp, drop_dead_seams: a periodic face opened by
/// the boolean has no seam in CUBIT).
TopTools_MapOfShape seam_images(const Model::Impl& m, const std::vector<int>& vols,
                                const std::function<void(const TopoDS_Shape&, TopTools_ListOfShape&)>& images) {
  TopTools_MapOfShape seams;
  for (const auto& [id, al] : m.curves.aliases)
    if (id < 0)
      for (const Alias& a : al)
        if (std::find(vols.begin(), vols.end(), a.volume) != vols.end()) {
          TopTools_ListOfShape imgs;
          images(a.shape, imgs);
          for (const TopoDS_Shape& e : imgs) seams.Add(e);
        }
  return seams;
}

/// A boolean's piece with the circles of its spheres as ACIS has them: the faces on both sides of an old seam joined
/// (drop_dead_seams), then the arcs of one circle joined (join_sphere_circles); the histories are appended.
TopoDS_Shape acis_circles(const TopoDS_Shape& piece, const TopTools_MapOfShape& seams,
                          std::vector<Handle(BRepTools_History)>& histories) {
  // only the seams of spheres: a boolean's cylinders and cones keep OCCT's faces (as before; the meshers' tests of
  // CAD parts count them)
  TopTools_MapOfShape sphere_seams;
  TopTools_IndexedDataMapOfShapeListOfShape ef;
  TopExp::MapShapesAndUniqueAncestors(piece, TopAbs_EDGE, TopAbs_FACE, ef);
  for (int i = 1; i <= ef.Extent(); ++i) {
    if (!seams.Contains(ef.FindKey(i))) continue;
    bool sphere = false;
    for (const TopoDS_Shape& f : ef(i)) sphere = sphere || BRepAdaptor_Surface(TopoDS::Face(f)).GetType() == GeomAbs_Sphere;
    if (sphere) sphere_seams.Add(ef.FindKey(i));
  }
  Handle(BRepTools_History) h;
  TopoDS_Shape q = ids::drop_dead_seams(piece, sphere_seams, h);
  if (!h.IsNull()) histories.push_back(h);
  Handle(BRepTools_History) hc;
  q = ids::join_sphere_circles(q, hc);
  if (!hc.IsNull()) histories.push_back(hc);
  return q;
}

void check_done(BRepAlgoAPI_BuilderAlgo& op, const std::string& cmd) {
  if (!op.IsDone() || op.HasErrors()) throw GeometryError(fmt::format("{}: the boolean operation failed", cmd));
}

/// Sheets and solids do not unite: refuse a mix, naming the two volumes.
void require_one_kind(const Model::Impl& m, const std::vector<int>& vols, const char* cmd) {
  for (int v : vols)
    if (m.is_sheet(v) != m.is_sheet(vols[0]))
      throw GeometryError(fmt::format("{}: volume {} is {} and volume {} is {}; sheets and solids do not {}", cmd,
                                      vols[0], m.is_sheet(vols[0]) ? "a sheet body" : "a solid", v,
                                      m.is_sheet(v) ? "a sheet body" : "a solid", cmd));
}

bool any_sheet(const Model::Impl& m, const std::vector<int>& vols) {
  for (int v : vols)
    if (m.is_sheet(v)) return true;
  return false;
}

/// One face, or a shell of every face of the images (the imprinted sheet stays one body).
TopoDS_Shape sheet_of(const TopTools_ListOfShape& faces) {
  if (faces.Extent() == 1) return faces.First();
  BRep_Builder bb;
  TopoDS_Shell sh;
  bb.MakeShell(sh);
  for (const TopoDS_Shape& f : faces) bb.Add(sh, f);
  return sh;
}

TopTools_ListOfShape list_of(const Model::Impl& m, const std::vector<int>& vols) {
  TopTools_ListOfShape l;
  for (int v : vols) l.Append(m.solid(v));
  return l;
}

}  // namespace

std::vector<int> Model::subtract(const std::vector<int>& tools_in, const std::vector<int>& blanks_in,
                                 const BooleanOptions& o) {
  Impl& m = *impl_;
  m.check_volumes(tools_in, "subtract");
  m.check_volumes(blanks_in, "subtract");
  auto tools = unique_sorted(tools_in), blanks = unique_sorted(blanks_in);
  for (int t : tools)
    if (std::binary_search(blanks.begin(), blanks.end(), t))
      throw GeometryError(fmt::format("subtract: volume {} is both tool and blank", t));
  for (int b : blanks)
    if (!m.is_sheet(b))
      for (int t : tools)
        if (m.is_sheet(t))
          throw GeometryError(fmt::format("subtract: volume {} is a sheet body and takes nothing away from the solid "
                                          "volume {} (cut the solid with 'webcut ... with sheet')", t, b));
  std::map<int, std::unique_ptr<BRepAlgoAPI_Cut>> cuts;
  std::map<int, std::vector<Handle(BRepTools_History)>> circle_histories;
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> out;
  try {
    for (int b : blanks) {
      auto cut = std::make_unique<BRepAlgoAPI_Cut>();
      TopTools_ListOfShape args;
      args.Append(m.solid(b));
      cut->SetArguments(args);
      cut->SetTools(list_of(m, tools));
      cut->SetRunParallel(Standard_False);
      cut->Build();
      check_done(*cut, fmt::format("subtract from volume {}", b));
      auto pieces = detail::pieces_of(cut->Shape(), m.is_sheet(b));  // P5: a COMPOUND
      if (pieces.empty()) throw GeometryError(fmt::format("subtract: nothing is left of volume {}", b));
      // a sphere's circles as ACIS has them (ids.hpp, join_sphere_circles): a spherical dimple's rim is one curve
      {
        std::vector<int> inputs = tools;
        inputs.push_back(b);
        const TopTools_MapOfShape seams =
            seam_images(m, inputs, [&](const TopoDS_Shape& e, TopTools_ListOfShape& out) { bop_images(*cut, e, out); });
        for (TopoDS_Shape& p : pieces) p = acis_circles(p, seams, circle_histories[b]);
      }
      for (size_t k = 0; k < pieces.size(); ++k) {
        bool reuse = !o.keep && k == 0;
        int id = reuse ? b : m.fresh_volume();
        // R5: a lump split off the blank's result is its own body, with its volume's id when free; with keep the
        // result is a new body
        int body = reuse ? m.vols.at(b).body : (!o.keep && k > 0 ? m.split_off_body(id, added) : m.fresh_body());
        added.push_back({id, body, cs.add(pieces[k], {b}), {}});
        out.push_back(id);
      }
      cuts[b] = std::move(cut);
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("subtract: {}", e.GetMessageString()));
  }
  std::vector<int> removed;
  if (!o.keep) removed = blanks;
  if (!o.keep && !o.keep_tool) removed.insert(removed.end(), tools.begin(), tools.end());
  m.commit(removed, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    auto it = cuts.find(ov);
    if (it == cuts.end()) return;  // tool shapes: the hole faces get new ids
    TopTools_ListOfShape mid;
    bop_images(*it->second, old, mid);
    for (const Handle(BRepTools_History)& h : circle_histories[ov]) {
      TopTools_ListOfShape next;
      for (const TopoDS_Shape& s : mid) ids::through(h, s, next);
      mid = next;
    }
    for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
  });
  std::sort(out.begin(), out.end());
  if (o.imprint && (o.keep || o.keep_tool)) {
    std::vector<int> set = out;
    set.insert(set.end(), tools.begin(), tools.end());
    imprint(set);
  }
  return out;
}

std::vector<int> Model::unite(const std::vector<int>& vin, const BooleanOptions& o) {
  Impl& m = *impl_;
  m.check_volumes(vin, "unite");
  auto vols = unique_sorted(vin);
  if (vols.size() < 2) throw GeometryError("unite: need at least two volumes");
  const bool sheets = m.is_sheet(vols[0]);
  require_one_kind(m, vols, "unite");
  BRepAlgoAPI_Fuse fuse;
  ShapeUpgrade_UnifySameDomain usd;
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> out;
  try {
    TopTools_ListOfShape args, tools;
    args.Append(m.solid(vols[0]));
    for (size_t k = 1; k < vols.size(); ++k) tools.Append(m.solid(vols[k]));
    fuse.SetArguments(args);
    fuse.SetTools(tools);
    fuse.SetRunParallel(Standard_False);
    fuse.Build();
    check_done(fuse, "unite");
    usd.Initialize(fuse.Shape(), Standard_True, Standard_True, Standard_False);
    usd.Build();
    auto pieces = detail::pieces_of(usd.Shape(), sheets);
    if (pieces.empty()) throw GeometryError("unite: empty result");
    bool reuse = !o.keep && (o.unite_keeps_lowest_id || ids::unite_keeps_first_id());
    int body = reuse ? m.vols.at(vols[0]).body : m.fresh_body();
    for (size_t k = 0; k < pieces.size(); ++k) {
      int id = (reuse && k == 0) ? vols[0] : m.fresh_volume();
      added.push_back({id, body, cs.add(pieces[k]), {}});
      out.push_back(id);
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("unite: {}", e.GetMessageString()));
  }
  Handle(BRepTools_History) h = usd.History();
  m.commit(o.keep ? std::vector<int>{} : vols, added, [&](int, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    TopTools_ListOfShape a, b;
    bop_images(fuse, old, a);
    for (const TopoDS_Shape& s : a) ids::through(h, s, b);
    for (const TopoDS_Shape& s : b) cs.images(s, imgs);
  });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> Model::intersect(const std::vector<int>& vin, const BooleanOptions& o) {
  Impl& m = *impl_;
  m.check_volumes(vin, "intersect");
  auto vols = unique_sorted(vin);
  if (vols.size() < 2) throw GeometryError("intersect: need at least two volumes");
  CopySet cs;
  std::vector<NewVolume> added;
  std::vector<int> out;
  // Common of all: fold pairwise, keeping each step's history
  std::vector<std::unique_ptr<BRepAlgoAPI_Common>> steps;
  std::vector<Handle(BRepTools_History)> circle_histories;
  try {
    TopoDS_Shape acc = m.solid(vols[0]);
    for (size_t k = 1; k < vols.size(); ++k) {
      auto c = std::make_unique<BRepAlgoAPI_Common>();
      TopTools_ListOfShape a, t;
      a.Append(acc);
      t.Append(m.solid(vols[k]));
      c->SetArguments(a);
      c->SetTools(t);
      c->SetRunParallel(Standard_False);
      c->Build();
      check_done(*c, "intersect");
      acc = c->Shape();
      steps.push_back(std::move(c));
    }
    auto pieces = detail::pieces_of(acc, any_sheet(m, vols));
    if (pieces.empty()) throw GeometryError("intersect: the volumes do not overlap (empty result)");
    // a sphere's circles as ACIS has them (ids.hpp, join_sphere_circles)
    const TopTools_MapOfShape seams = seam_images(m, vols, [&](const TopoDS_Shape& e, TopTools_ListOfShape& out) {
      TopTools_ListOfShape cur;
      cur.Append(e);
      for (auto& st : steps) {
        TopTools_ListOfShape next;
        for (const TopoDS_Shape& x : cur) bop_images(*st, x, next);
        cur = next;
      }
      out.Append(cur);
    });
    for (TopoDS_Shape& p : pieces) p = acis_circles(p, seams, circle_histories);
    int body = o.keep ? m.fresh_body() : m.vols.at(vols[0]).body;
    for (size_t k = 0; k < pieces.size(); ++k) {
      int id = (!o.keep && k == 0) ? vols[0] : m.fresh_volume();
      added.push_back({id, body, cs.add(pieces[k]), {}});
      out.push_back(id);
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("intersect: {}", e.GetMessageString()));
  }
  m.commit(o.keep ? std::vector<int>{} : vols, added, [&](int, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    TopTools_ListOfShape cur;
    cur.Append(old);
    for (auto& st : steps) {
      TopTools_ListOfShape next;
      for (const TopoDS_Shape& s : cur) bop_images(*st, s, next);
      cur = next;
    }
    for (const Handle(BRepTools_History)& h : circle_histories) {
      TopTools_ListOfShape next;
      for (const TopoDS_Shape& s : cur) ids::through(h, s, next);
      cur = next;
    }
    for (const TopoDS_Shape& s : cur) cs.images(s, imgs);
  });
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------------------------------------
void Model::imprint(const std::vector<int>& vin) {
  Impl& m = *impl_;
  m.check_volumes(vin, "imprint");
  auto vols = unique_sorted(vin);
  if (vols.size() < 2) return;
  // pairs merged before: re-merged after the imprint
  std::vector<std::pair<int, int>> merged_pairs;
  for (int v : vols)
    for (int p : m.merge_partners(v))
      if (p > v && std::binary_search(vols.begin(), vols.end(), p)) merged_pairs.push_back({v, p});
  BRepAlgoAPI_BuilderAlgo gf;
  CopySet cs;
  std::vector<NewVolume> added;
  try {
    gf.SetArguments(list_of(m, vols));
    gf.SetRunParallel(Standard_False);
    gf.SetNonDestructive(Standard_True);
    gf.Build();
    check_done(gf, "imprint");
    for (int v : vols) {
      if (m.is_sheet(v)) {  // the images of its faces, one body
        TopTools_ListOfShape faces;
        for (TopExp_Explorer ex(m.solid(v), TopAbs_FACE); ex.More(); ex.Next()) bop_images(gf, ex.Current(), faces);
        if (faces.IsEmpty()) throw GeometryError(fmt::format("imprint: nothing is left of sheet volume {}", v));
        added.push_back({v, m.vols.at(v).body, cs.add(sheet_of(faces), {v}), {}});
        continue;
      }
      TopTools_ListOfShape imgs;
      bop_images(gf, m.solid(v), imgs);
      auto sols = imgs.IsEmpty() ? std::vector<TopoDS_Shape>{} : solids_of(imgs.First());
      if (imgs.Extent() != 1 || sols.size() != 1)
        throw GeometryError(fmt::format("imprint: volume {} overlaps another volume (imprint needs touching volumes)", v));
      added.push_back({v, m.vols.at(v).body, cs.add(sols[0], {v}), {}});
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError(fmt::format("imprint: {}", e.GetMessageString()));
  }
  m.commit(vols, added, [&](int ov, const TopoDS_Shape& old, TopTools_ListOfShape& imgs) {
    TopTools_ListOfShape mid;
    bop_images(gf, old, mid);
    for (const TopoDS_Shape& s : mid) cs.images(s, imgs, ov);
  });
  for (auto [a, b] : merged_pairs) m.merge_ids({a, b});
}

void Model::imprint_all() {
  if (impl_->vols.size() >= 2) imprint(ids(EntityType::Volume));
}

int Model::merge(const std::vector<int>& vols) {
  impl_->check_volumes(vols, "merge");
  return impl_->merge_ids(vols);
}

int Model::merge_all() { return impl_->merge_ids(ids(EntityType::Volume)); }

int Model::merge_entities(EntityType t, const std::vector<int>& ents) {
  Impl& m = *impl_;
  if (t == EntityType::Volume) return merge(ents);
  if (t == EntityType::Body) return merge(bodies_volumes(ents));
  // the listed entities and their children: a pair merges when one side is among them
  std::set<int> own[5];
  for (int id : ents) {
    if (!exists(t, id)) no_such(t, id);
    own[int(t)].insert(id);
    if (t == EntityType::Surface) {
      for (int c : surface_curves(id)) own[int(EntityType::Curve)].insert(c);
      for (int c : surface_seams(id)) own[int(EntityType::Curve)].insert(c);
      for (int v : surface_vertices(id)) own[int(EntityType::Vertex)].insert(v);
    } else if (t == EntityType::Curve) {
      for (int v : curve_vertices(id)) own[int(EntityType::Vertex)].insert(v);
    }
  }
  return m.merge_ids(ids(EntityType::Volume), [&](EntityType et, int a, int b) {
    return own[int(et)].count(a) != 0 || own[int(et)].count(b) != 0;
  });
}

void Model::set_mergeable(EntityType t, const std::vector<int>& ents, bool on) {
  if (t == EntityType::Body || t == EntityType::Volume) {
    std::vector<int> vols = t == EntityType::Body ? bodies_volumes(ents) : ents;
    impl_->check_volumes(vols, "merge off");
    for (int v : vols) {
      for (int s : volume_surfaces(v)) set_mergeable(EntityType::Surface, {s}, on);
      for (int c : volume_curves(v)) set_mergeable(EntityType::Curve, {c}, on);
      for (int x : volume_vertices(v)) set_mergeable(EntityType::Vertex, {x}, on);
    }
    return;
  }
  for (int id : ents) {
    if (!exists(t, id)) no_such(t, id);
    if (on) impl_->no_merge[int(t)].erase(id);
    else impl_->no_merge[int(t)].insert(id);
  }
}

void Model::set_merge_tolerance(double t) {
  if (!(t > 0)) throw GeometryError(fmt::format("merge tolerance {} must be positive", t));
  if (t < 1e-6) {
    log::warn("geom", "merge tolerance {} is below the floor 1e-6; using 1e-6", t);
    t = 1e-6;
  }
  impl_->merge_tol = t;
}

double Model::merge_tolerance() const { return impl_->merge_tol; }

void Model::unmerge_all() {
  impl_->invalidate();
  for (IdSpace* sp : {&impl_->surfaces, &impl_->curves, &impl_->vertices}) {
    std::vector<std::pair<int, Alias>> split;
    for (auto& [id, al] : sp->aliases)
      while (al.size() > 1) {
        split.push_back({id, al.back()});
        al.pop_back();
      }
    for (auto& [id, a] : split) {
      sp->index.UnBind(a.shape);
      sp->bind(sp->fresh(id < 0), a.volume, a.shape);
    }
  }
}

}  // namespace hexloom::geom
