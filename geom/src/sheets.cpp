// 2-D models: sheet primitives (create surface rectangle|circle|ellipse), the pieces of an operation on a sheet body,
// and the webcuts beyond a plane and a cylinder (sphere, tool body, sheet, extended sheet). hexloom/geom/sheets.hpp.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepPrimAPI_MakeSweep.hxx>
#include <TopoDS_Wire.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <BRepGProp.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_Surface.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Precision.hxx>
#include <TopoDS_Compound.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shell.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numeric>

#include "construct_detail.hpp"
#include "hexloom/geom/sheets.hpp"
#include "sheet_detail.hpp"

namespace hexloom::geom {

namespace detail {

std::vector<TopoDS_Shape> pieces_of(const TopoDS_Shape& result, bool sheet, const TopTools_MapOfShape& cuts) {
  if (!sheet) return solids_of(result);
  std::vector<TopoDS_Shape> out;
  if (result.IsNull()) return out;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(result, TopAbs_FACE, faces);
  const int n = faces.Extent();
  if (n == 0) return out;
  // connected components of faces through shared edges (not through the cut edges)
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(result, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  for (int e = 1; e <= edge_faces.Extent(); ++e) {
    if (cuts.Contains(edge_faces.FindKey(e))) continue;
    int first = -1;
    for (const TopoDS_Shape& f : edge_faces(e)) {
      const int k = faces.FindIndex(f) - 1;
      if (k < 0) continue;
      if (first < 0) first = k;
      else parent[root(k)] = root(first);
    }
  }
  std::map<int, std::vector<int>> groups;  // root -> faces, in the result's face order
  std::vector<int> order;
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (!groups.count(r)) order.push_back(r);
    groups[r].push_back(i);
  }
  BRep_Builder bb;
  for (int r : order) {
    const auto& g = groups[r];
    if (g.size() == 1) {
      out.push_back(faces(g[0] + 1));
      continue;
    }
    TopoDS_Shell sh;
    bb.MakeShell(sh);
    for (int i : g) bb.Add(sh, faces(i + 1));
    out.push_back(sh);
  }
  return out;
}

TopoDS_Shape one_piece(const TopoDS_Shape& result, bool sheet, const std::string& cmd) {
  if (sheet && (result.ShapeType() == TopAbs_FACE || result.ShapeType() == TopAbs_SHELL)) return result;
  auto p = pieces_of(result, sheet);
  if (p.size() != 1)
    throw GeometryError(fmt::format("{}: the result has {} pieces instead of one", cmd, p.size()));
  return p.front();
}

double body_measure(const TopoDS_Shape& s) {
  GProp_GProps g;
  if (!solids_of(s).empty()) {
    BRepGProp::VolumeProperties(s, g);
  } else {
    BRepGProp::SurfaceProperties(s, g);
  }
  return g.Mass();
}

}  // namespace detail

namespace {

using detail::guarded;

[[noreturn]] void fail(const std::string& msg) { throw GeometryError(msg); }

/// The plane normal to an axis through the origin, with the two in-plane axes in cyclic order.
gp_Ax2 axis_frame(Axis plane) {
  switch (plane) {
    case Axis::X: return gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0), gp_Dir(0, 1, 0));
    case Axis::Y: return gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0), gp_Dir(0, 0, 1));
    default: return gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0));
  }
}

int sheet_from_wire(Model& m, const TopoDS_Wire& w, const gp_Ax2& frame, const std::string& cmd) {
  Model::Impl& im = m.impl();
  BRepBuilderAPI_MakeFace mf(gp_Pln(gp_Ax3(frame)), w, Standard_True);
  if (!mf.IsDone()) fail(fmt::format("{}: the face could not be built", cmd));
  const int v = detail::add_sheet(im, mf.Face(), {}, {});
  return im.sub_ids(im.solid(v), 2).front();
}

}  // namespace

int create_surface_rectangle(Model& m, double w, double h, Axis plane) {
  const std::string cmd = "create surface rectangle";
  if (!(w > 0)) fail(fmt::format("{}: width {} must be positive", cmd, w));
  if (!(h > 0)) fail(fmt::format("{}: height {} must be positive", cmd, h));
  return guarded(cmd, [&] {
    const gp_Ax2 f = axis_frame(plane);
    const gp_Vec X(f.XDirection()), Y(f.YDirection());
    gp_Pnt c[4] = {gp_Pnt(0, 0, 0).Translated(X * (-w / 2) + Y * (-h / 2)),
                   gp_Pnt(0, 0, 0).Translated(X * (w / 2) + Y * (-h / 2)),
                   gp_Pnt(0, 0, 0).Translated(X * (w / 2) + Y * (h / 2)),
                   gp_Pnt(0, 0, 0).Translated(X * (-w / 2) + Y * (h / 2))};
    BRepBuilderAPI_MakeWire mw;
    for (int i = 0; i < 4; ++i) mw.Add(BRepBuilderAPI_MakeEdge(c[i], c[(i + 1) % 4]).Edge());
    if (!mw.IsDone()) fail(fmt::format("{}: the boundary could not be built", cmd));
    return sheet_from_wire(m, mw.Wire(), f, cmd);
  });
}

int create_surface_circle(Model& m, double r, Axis plane) {
  const std::string cmd = "create surface circle";
  if (!(r > 0)) fail(fmt::format("{}: radius {} must be positive", cmd, r));
  return guarded(cmd, [&] {
    const gp_Ax2 f = axis_frame(plane);
    TopoDS_Edge e = BRepBuilderAPI_MakeEdge(gp_Circ(f, r)).Edge();
    return sheet_from_wire(m, BRepBuilderAPI_MakeWire(e).Wire(), f, cmd);
  });
}

int create_surface_ellipse(Model& m, double a, double b, Axis plane) {
  const std::string cmd = "create surface ellipse";
  if (!(a > 0) || !(b > 0)) fail(fmt::format("{}: radii {} and {} must be positive", cmd, a, b));
  if (b > a) fail(fmt::format("{}: the minor radius {} is larger than the major radius {}", cmd, b, a));
  if (a == b) return create_surface_circle(m, a, plane);
  return guarded(cmd, [&] {
    const gp_Ax2 f = axis_frame(plane);
    TopoDS_Edge e = BRepBuilderAPI_MakeEdge(gp_Elips(f, a, b)).Edge();
    return sheet_from_wire(m, BRepBuilderAPI_MakeWire(e).Wire(), f, cmd);
  });
}

}  // namespace hexloom::geom

// ---------------------------------------------------------------------------------------------------------
// webcuts with a sphere, a tool, a sheet
namespace hexloom::geom {

double detail::inside_fraction(const TopoDS_Shape& piece, const TopoDS_Shape& solid) {
  const double all = detail::body_measure(piece);
  if (!(all > 0)) return 0;
  BRepAlgoAPI_Common c(piece, solid);
  if (!c.IsDone()) return 0;
  return detail::body_measure(c.Shape()) / all;
}

namespace {
using detail::inside_fraction;
/// R10: result 2 of a webcut by a closed tool is body ^ tool, the pieces mostly inside it (score: -inside fraction)
bool inside_tool(double score) { return score < -0.5; }

/// The whole underlying surface of a face, over the region of the target box: planes and the infinite direction
/// of cylinders and cones are bounded to cover the box (a cone stops at its apex); finite surfaces are whole.
TopoDS_Face extended_face(const TopoDS_Face& f, const BBox& box, const std::string& cmd) {
  Handle(Geom_Surface) gs = BRep_Tool::Surface(f);
  while (gs->IsKind(STANDARD_TYPE(Geom_RectangularTrimmedSurface)))
    gs = Handle(Geom_RectangularTrimmedSurface)::DownCast(gs)->BasisSurface();
  double u0, u1, v0, v1;
  gs->Bounds(u0, u1, v0, v1);
  const Vec3 c = box.center();
  GeomAPI_ProjectPointOnSurf pr(to_pnt(c), gs);
  double uc = 0, vc = 0, d = 0;
  if (pr.NbPoints() > 0) {
    pr.LowerDistanceParameters(uc, vc);
    d = pr.LowerDistance();
  }
  const double L = box.diagonal() + d + 1.0;
  if (Precision::IsInfinite(u0) || Precision::IsInfinite(u1)) u0 = uc - L, u1 = uc + L;
  if (Precision::IsInfinite(v0) || Precision::IsInfinite(v1)) v0 = vc - L, v1 = vc + L;
  if (auto cone = Handle(Geom_ConicalSurface)::DownCast(gs)) {
    const double apex = -cone->RefRadius() / std::sin(cone->SemiAngle());
    if (std::sin(cone->SemiAngle()) > 0) v0 = std::max(v0, apex);
    else v1 = std::min(v1, apex);
  }
  BRepBuilderAPI_MakeFace mf(gs, u0, u1, v0, v1, Precision::Confusion());
  if (!mf.IsDone()) fail(fmt::format("{}: the extended surface could not be built", cmd));
  TopoDS_Face out = mf.Face();
  if (f.Orientation() == TopAbs_REVERSED) out.Reverse();
  return out;
}

}  // namespace

std::vector<int> webcut_sphere(Model& m, const std::vector<int>& vols, double r, const Vec3& center,
                               const WebcutOptions& o) {
  if (!(r > 0)) fail(fmt::format("webcut: sphere radius {} must be positive", r));
  TopoDS_Shape ball = guarded("webcut", [&] { return BRepPrimAPI_MakeSphere(to_pnt(center), r).Shape(); });
  TopoDS_Shape face;
  for (TopExp_Explorer ex(ball, TopAbs_FACE); ex.More(); ex.Next()) face = ex.Current();
  return detail::split_volumes(
      m, m.impl(), vols, "webcut", [&](int) { return face; },
      [&](const TopoDS_Shape& p) { return -inside_fraction(p, ball); }, o, inside_tool);
}

namespace {
/// A webcut by a closed solid (tool volumes, a primitive, swept surfaces): split by its boundary; per volume the
/// pieces mostly inside it are result 2 (R10).
std::vector<int> split_by_solid(Model& m, const std::vector<int>& vols, const TopoDS_Shape& solid,
                                const WebcutOptions& o) {
  return detail::split_volumes(
      m, m.impl(), vols, "webcut", [&](int) { return solid; },
      [&](const TopoDS_Shape& p) { return -inside_fraction(p, solid); }, o, inside_tool);
}
}  // namespace

std::vector<int> webcut_tool(Model& m, const std::vector<int>& vols, const std::vector<int>& tools,
                             const WebcutOptions& o) {
  Model::Impl& im = m.impl();
  im.check_volumes(tools, "webcut");
  if (tools.empty()) fail("webcut: no tool volume given");
  BRep_Builder bb;
  TopoDS_Compound tool;
  bb.MakeCompound(tool);
  for (int t : tools) {
    if (std::find(vols.begin(), vols.end(), t) != vols.end())
      fail(fmt::format("webcut: volume {} is both cut and the tool", t));
    if (im.is_sheet(t))
      fail(fmt::format("webcut: tool volume {} is a sheet body (use 'with sheet body {}')", t, m.volume_body(t)));
    bb.Add(tool, im.solid(t));
  }
  return split_by_solid(m, vols, tool, o);
}

std::vector<int> webcut_primitive(Model& m, const std::vector<int>& vols, const ToolPrimitive& t,
                                  const WebcutOptions& o) {
  using K = ToolPrimitive::Kind;
  const Vec3 a = normalized(t.axis);
  if (t.kind != K::Brick && !(norm(a) > 0)) fail("webcut: the tool's axis is zero");
  if (t.kind == K::Brick && !(t.size.x > 0 && t.size.y > 0 && t.size.z > 0))
    fail(fmt::format("webcut: brick width {:g}, depth {:g} and height {:g} must be positive", t.size.x, t.size.y,
                     t.size.z));
  if (t.kind == K::Frustum) {
    if (!(t.height > 0)) fail(fmt::format("webcut: cone height {:g} must be positive", t.height));
    if (t.radius < 0 || t.top_radius < 0 || !(t.radius + t.top_radius > 0))
      fail(fmt::format("webcut: cone radius {:g} and top radius {:g} must be >= 0, not both 0", t.radius,
                       t.top_radius));
  }
  if (t.kind == K::Torus && !(t.minor_radius > 0 && t.major_radius > t.minor_radius))
    fail(fmt::format("webcut: torus radii must satisfy major > minor > 0 (major {:g}, minor {:g})", t.major_radius,
                     t.minor_radius));
  const TopoDS_Shape solid = guarded("webcut", [&]() -> TopoDS_Shape {
    switch (t.kind) {
      case K::Brick:
        return BRepPrimAPI_MakeBox(to_pnt(t.center - t.size * 0.5), t.size.x, t.size.y, t.size.z).Shape();
      case K::Frustum: {
        const gp_Ax2 ax(to_pnt(t.center - a * (t.height / 2)), gp_Dir(a.x, a.y, a.z));
        if (t.radius == t.top_radius) return BRepPrimAPI_MakeCylinder(ax, t.radius, t.height).Shape();
        return BRepPrimAPI_MakeCone(ax, t.radius, t.top_radius, t.height).Shape();
      }
      case K::Torus:
        return BRepPrimAPI_MakeTorus(gp_Ax2(to_pnt(t.center), gp_Dir(a.x, a.y, a.z)), t.major_radius, t.minor_radius)
            .Shape();
    }
    return {};
  });
  return split_by_solid(m, vols, solid, o);
}

namespace {
/// The part of a swept solid next to the face it was swept from, after cutting it with `cutter` (the faces met
/// there). @return the kept pieces (a compound) and how many pieces the cut made.
std::pair<TopoDS_Shape, int> part_next_to(const TopoDS_Shape& swept, const TopoDS_Shape& first,
                                          const TopoDS_Shape& cutter) {
  BRepAlgoAPI_Splitter sp;
  TopTools_ListOfShape args, tools;
  args.Append(swept);
  tools.Append(cutter);
  sp.SetArguments(args);
  sp.SetTools(tools);
  sp.SetRunParallel(Standard_False);
  sp.Build();
  if (!sp.IsDone() || sp.HasErrors()) fail("webcut: cutting the swept solid at the stop failed");
  TopTools_MapOfShape starts;  // the images of the face swept from
  const TopTools_ListOfShape& mod = sp.Modified(first);
  for (const TopoDS_Shape& f : mod) starts.Add(f);
  if (mod.IsEmpty() && !sp.IsDeleted(first)) starts.Add(first);
  const auto pieces = solids_of(sp.Shape());
  BRep_Builder bb;
  TopoDS_Compound kept;
  bb.MakeCompound(kept);
  for (const TopoDS_Shape& p : pieces) {
    bool next = false;
    for (TopExp_Explorer ex(p, TopAbs_FACE); ex.More() && !next; ex.Next()) next = starts.Contains(ex.Current());
    if (next) bb.Add(kept, p);
  }
  return {kept, static_cast<int>(pieces.size())};
}
}  // namespace

std::vector<int> webcut_sweep(Model& m, const std::vector<int>& vols, const std::vector<int>& surfaces,
                              const SweepPath& path, const SweepStop& stop, const WebcutOptions& o) {
  Model::Impl& im = m.impl();
  if (surfaces.empty()) fail("webcut: no surface to sweep");
  const bool along = path.kind == SweepPath::Kind::Curve;
  if (!along && path.kind != SweepPath::Kind::Vector)
    fail("webcut: a sweep webcut goes along a vector or a curve");
  const double len = norm(path.vector);
  if (!along && !(len > 0)) fail("webcut: the sweep vector is zero");
  if (!along && path.distance && !(*path.distance > 0))
    fail(fmt::format("webcut: sweep distance {} must be positive", *path.distance));
  if (stop.kind != SweepStop::Kind::Path && path.distance)
    fail("webcut: give a sweep distance or where the sweep stops (stop surface, up_to_next), not both");
  for (int s : surfaces)
    if (!m.exists(EntityType::Surface, s)) no_such(EntityType::Surface, s);
  if (stop.kind == SweepStop::Kind::Surface && !m.exists(EntityType::Surface, stop.surface))
    fail(fmt::format("webcut: stop surface {} does not exist", stop.surface));
  if (stop.kind == SweepStop::Kind::Surface)
    for (int s : surfaces)
      if (s == stop.surface) fail(fmt::format("webcut: surface {} is both swept and the stop surface", s));
  const TopoDS_Wire spine = along ? guarded("webcut", [&] { return detail::path_spine(im, path.curve, "webcut"); })
                                  : TopoDS_Wire();
  // along a vector, through_all (no distance): far enough to leave the boxes of the surfaces and of every volume cut
  gp_Vec sweep;
  if (!along) {
    BBox box;
    for (int v : vols) {
      const BBox b = m.bbox(EntityType::Volume, v);
      box.add(b.lo);
      box.add(b.hi);
    }
    for (int s : surfaces) {
      const BBox b = m.bbox(EntityType::Surface, s);
      box.add(b.lo);
      box.add(b.hi);
    }
    if (stop.kind == SweepStop::Kind::Surface) {
      const BBox b = m.bbox(EntityType::Surface, stop.surface);
      box.add(b.lo);
      box.add(b.hi);
    }
    const double d = path.distance ? *path.distance : 2 * box.diagonal() + 1;
    sweep = gp_Vec(path.vector.x / len * d, path.vector.y / len * d, path.vector.z / len * d);
  }
  const std::string how = along ? fmt::format("along curve {}", path.curve)
                                : fmt::format("along ({:g}, {:g}, {:g})", path.vector.x, path.vector.y, path.vector.z);
  struct Swept {
    int surface;
    TopoDS_Shape solid, first;  ///< the swept solid and the face it starts from
  };
  std::vector<Swept> swept;
  for (int s : surfaces) {
    const TopoDS_Face face = TopoDS::Face(im.face(s).Oriented(TopAbs_FORWARD));
    Swept sw{s, {}, {}};
    guarded("webcut", [&] {
      std::unique_ptr<BRepPrimAPI_MakeSweep> mk;
      if (along) mk = std::make_unique<BRepOffsetAPI_MakePipe>(spine, face);
      else mk = std::make_unique<BRepPrimAPI_MakePrism>(face, sweep);
      mk->Build();
      if (!mk->IsDone()) fail(fmt::format("webcut: surface {} could not be swept {}", s, how));
      sw.solid = mk->Shape();
      sw.first = mk->FirstShape();
    });
    if (detail::body_measure(sw.solid) < 0) sw.solid.Reverse();
    if (!(std::abs(detail::body_measure(sw.solid)) > 0))
      fail(fmt::format("webcut: sweeping surface {} {} gives no volume (the {} lies in the surface)", s, how,
                       along ? "curve" : "vector"));
    swept.push_back(sw);
  }
  BRep_Builder bb;
  if (stop.kind == SweepStop::Kind::Path) {
    TopoDS_Compound tool;
    bb.MakeCompound(tool);
    for (const Swept& sw : swept) bb.Add(tool, sw.solid);
    return split_by_solid(m, vols, tool, o);
  }
  // stop surface: the same tool for every volume; up_to_next: each volume's own (its surfaces stop the sweep)
  auto tool_for = [&](const TopoDS_Shape* volume) {
    TopoDS_Compound tool;
    bb.MakeCompound(tool);
    for (const Swept& sw : swept) {
      const TopoDS_Shape cutter =
          volume ? *volume
                 : guarded("webcut", [&] {
                     return TopoDS_Shape(extended_face(im.face(stop.surface), shape_bbox(sw.solid), "webcut"));
                   });
      auto [part, pieces] = guarded("webcut", [&] { return part_next_to(sw.solid, sw.first, cutter); });
      if (!volume && pieces < 2)
        fail(fmt::format("webcut: the sweep of surface {} {} does not reach stop surface {}", sw.surface, how,
                         stop.surface));
      if (pieces < 2) part = sw.solid;  // the sweep meets no surface of the volume
      bb.Add(tool, part);
    }
    return TopoDS_Shape(tool);
  };
  if (stop.kind == SweepStop::Kind::Surface) return split_by_solid(m, vols, tool_for(nullptr), o);
  // split_volumes asks for a volume's tool, then scores that volume's pieces: the score uses the last tool made
  TopoDS_Shape current;
  return detail::split_volumes(
      m, im, vols, "webcut",
      [&](int v) {
        current = tool_for(&im.solid(v));
        return current;
      },
      [&](const TopoDS_Shape& p) { return -inside_fraction(p, current); }, o, inside_tool);
}

std::vector<int> webcut_sheet(Model& m, const std::vector<int>& vols, const std::vector<int>& surfaces, bool extended,
                              const WebcutOptions& o) {
  Model::Impl& im = m.impl();
  if (surfaces.empty()) fail("webcut: no sheet surface given");
  for (int s : surfaces)
    if (!m.exists(EntityType::Surface, s)) no_such(EntityType::Surface, s);
  for (int v : vols)
    for (int s : surfaces)
      for (int sv : m.surface_volumes(s))
        if (sv == v) fail(fmt::format("webcut: surface {} belongs to volume {}, which it would cut", s, v));
  const int first = surfaces.front();
  auto tool = [&](int v) {
    BRep_Builder bb;
    TopoDS_Compound c;
    bb.MakeCompound(c);
    for (int s : surfaces) {
      const TopoDS_Face& f = im.face(s);
      if (extended) bb.Add(c, guarded("webcut", [&] { return extended_face(f, m.bbox(EntityType::Volume, v), "webcut"); }));
      else bb.Add(c, f);
    }
    return TopoDS_Shape(c);
  };
  // the side the first surface's normal points to: of the points inside the piece's faces, the one farthest from
  // the surface's underlying (untrimmed) surface says (a centroid can lie on the surface: a ring around a cylinder)
  const TopoDS_Face& ff = im.face(first);
  Handle(Geom_Surface) gs = BRep_Tool::Surface(ff);
  const double flip = ff.Orientation() == TopAbs_REVERSED ? -1 : 1;
  auto score = [&](const TopoDS_Shape& p) {
    double best = 0;
    for (TopExp_Explorer ex(p, TopAbs_FACE); ex.More(); ex.Next()) {
      const TopoDS_Face& pf = TopoDS::Face(ex.Current());
      for (const auto& uv : face_interior_uvs(pf, 1)) {
        const gp_Pnt q = BRepAdaptor_Surface(pf).Value(uv[0], uv[1]);
        GeomAPI_ProjectPointOnSurf pr(q, gs);
        if (pr.NbPoints() == 0) continue;
        double u, v;
        pr.LowerDistanceParameters(u, v);
        gp_Pnt on;
        gp_Vec du, dv;
        gs->D1(u, v, on, du, dv);
        gp_Vec n = du.Crossed(dv);
        if (n.Magnitude() < 1e-300) continue;
        const double side = flip * gp_Vec(on, q).Dot(n) / n.Magnitude();
        if (std::abs(side) > std::abs(best)) best = side;
      }
    }
    return best;
  };
  // R10: result 1 is the side the first surface's normal points to, result 2 the other
  return detail::split_volumes(m, im, vols, "webcut", tool, score, o, detail::negative_side);
}

}  // namespace hexloom::geom
