// Id bookkeeping of geom::Model: commit (history-driven id reassignment), id-level merge, coincidence tests,
// compress_ids and check_valid.
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Curve2d.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <Poly_Triangulation.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <TColStd_ListOfInteger.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeListOfInteger.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <fmt/format.h>
#include <set>
#include <tuple>

#include "ids.hpp"
#include "model_impl.hpp"

namespace hexloom::geom {

void no_such(EntityType t, int id) { throw GeometryError(fmt::format("{} {} does not exist", to_string(t), id)); }

IdSpace& Model::Impl::space(EntityType t) {
  return t == EntityType::Surface ? surfaces : (t == EntityType::Curve ? curves : vertices);
}
const IdSpace& Model::Impl::space(EntityType t) const {
  return t == EntityType::Surface ? surfaces : (t == EntityType::Curve ? curves : vertices);
}

const TopoDS_Shape& Model::Impl::solid(int v) const {
  auto it = vols.find(v);
  if (it == vols.end()) no_such(EntityType::Volume, v);
  return it->second.solid;
}
const TopoDS_Shape& Model::Impl::owner(int key) const {
  if (key > 0) return solid(key);
  auto it = free.find(key);
  if (it == free.end()) throw GeometryError(fmt::format("internal: free entity owner {} is missing", key));
  return it->second;
}
bool Model::Impl::is_sheet(int v) const {
  const TopoDS_Shape& s = solid(v);
  return s.ShapeType() == TopAbs_FACE || s.ShapeType() == TopAbs_SHELL;
}
const TopoDS_Face& Model::Impl::face(int s) const {
  auto it = surfaces.aliases.find(s);
  if (it == surfaces.aliases.end() && !composites.surfaces.empty())
    if (auto c = composites.surfaces.find(s); c != composites.surfaces.end()) return face(c->second.members.front());
  if (it == surfaces.aliases.end()) no_such(EntityType::Surface, s);
  return TopoDS::Face(it->second.front().shape);
}
const TopoDS_Edge& Model::Impl::edge(int c) const {
  auto it = curves.aliases.find(c);
  if (it == curves.aliases.end() && composites.curves.count(c))
    throw GeometryError(fmt::format("curve {} is a composite curve (this query needs a real curve)", c));
  if (it == curves.aliases.end()) no_such(EntityType::Curve, c);
  return TopoDS::Edge(it->second.front().shape);
}
const TopoDS_Vertex& Model::Impl::vertex(int v) const {
  auto it = vertices.aliases.find(v);
  if (it == vertices.aliases.end()) no_such(EntityType::Vertex, v);
  return TopoDS::Vertex(it->second.front().shape);
}

BRepTopAdaptor_FClass2d& Model::Impl::uv_classifier(int s) const {
  auto& c = cache.uv_classifier[s];
  if (!c) c = std::make_unique<BRepTopAdaptor_FClass2d>(face(s), 1e-9);
  return *c;
}
ShapeAnalysis_Surface& Model::Impl::uv_inverse(int s) const {
  auto& c = cache.uv_inverse[s];
  if (c.IsNull()) c = new ShapeAnalysis_Surface(BRep_Tool::Surface(face(s)));  // located copy (P16)
  return *c;
}
BRepClass3d_SolidClassifier& Model::Impl::solid_classifier(int v) const {
  auto& c = cache.solid_classifier[v];
  if (!c) {
    c = std::make_unique<BRepClass3d_SolidClassifier>();
    c->Load(solid(v));
  }
  return *c;
}

bool Model::Impl::same_direction_as_rep(int c, const TopoDS_Edge& alias) const {
  const TopoDS_Edge& rep = edge(c);
  if (alias.IsSame(rep)) return true;
  const TopoDS_Edge af = TopoDS::Edge(alias.Oriented(TopAbs_FORWARD));
  const int r0 = vertices.find(TopExp::FirstVertex(rep)), r1 = vertices.find(TopExp::LastVertex(rep));
  if (r0 != r1) return vertices.find(TopExp::FirstVertex(af)) == r0;
  // closed curve: compare the tangents at the representative's start point
  BRepAdaptor_Curve cr(rep), ca(af);
  gp_Pnt p, q;
  gp_Vec tr, ta;
  cr.D1(cr.FirstParameter(), p, tr);
  double f, l;
  Handle(Geom_Curve) g = BRep_Tool::Curve(af, f, l);
  double t = ca.FirstParameter();
  if (!g.IsNull()) {
    GeomAPI_ProjectPointOnCurve pr(p, g, f, l);
    if (pr.NbPoints() > 0) t = pr.LowerDistanceParameter();
  }
  ca.D1(t, q, ta);
  return tr.Dot(ta) > 0;
}

void Model::Impl::check_volumes(const std::vector<int>& in, const char* cmd) const {
  if (in.empty()) throw GeometryError(fmt::format("{}: no volume given", cmd));
  for (int v : in)
    if (!vols.count(v)) throw GeometryError(fmt::format("{}: volume {} does not exist", cmd, v));
}

// ---------------------------------------------------------------------------------------------------------
std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& s) {
  std::vector<TopoDS_Shape> out;
  if (s.IsNull()) return out;
  for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next()) out.push_back(ex.Current());
  return out;
}

double shape_volume(const TopoDS_Shape& s) {
  // BRepGProp's default Gauss rule is exact on elementary surfaces but ~1% off on B-splines (non-uniform
  // scale, lofts); the adaptive mode is right there (and 1e-8-close elsewhere)
  bool elementary = true;
  for (TopExp_Explorer ex(s, TopAbs_FACE); ex.More() && elementary; ex.Next()) {
    GeomAbs_SurfaceType t = BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType();
    elementary = t == GeomAbs_Plane || t == GeomAbs_Cylinder || t == GeomAbs_Cone || t == GeomAbs_Sphere ||
                 t == GeomAbs_Torus;
  }
  GProp_GProps g;
  if (elementary) BRepGProp::VolumeProperties(s, g);
  else BRepGProp::VolumeProperties(s, g, 1e-9);
  return g.Mass();
}

Vec3 shape_centroid(const TopoDS_Shape& s) {
  GProp_GProps g;
  if (s.ShapeType() <= TopAbs_SOLID) BRepGProp::VolumeProperties(s, g);
  else if (s.ShapeType() == TopAbs_FACE || s.ShapeType() == TopAbs_SHELL) BRepGProp::SurfaceProperties(s, g);
  else BRepGProp::LinearProperties(s, g);
  return to_vec(g.CentreOfMass());
}

BBox shape_bbox(const TopoDS_Shape& s, bool exact) {
  Bnd_Box box;
  if (exact) BRepBndLib::AddOptimal(s, box, false, false);
  else BRepBndLib::Add(s, box, false);
  BBox b;
  if (box.IsVoid()) return b;
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  b.add({x0, y0, z0});
  b.add({x1, y1, z1});
  return b;
}

const TopoDS_Shape& CopySet::add(const TopoDS_Shape& solid, std::vector<int> origins) {
  BRepBuilderAPI_Copy cp(solid, Standard_True, Standard_False);
  copies_.push_back(cp.Shape());
  origins_.push_back(std::move(origins));
  maps_.emplace_back();
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(solid, m);
  for (int i = 1; i <= m.Extent(); ++i) maps_.back().Bind(m(i), cp.ModifiedShape(m(i)));
  return copies_.back();
}

void CopySet::images(const TopoDS_Shape& s, TopTools_ListOfShape& out, int origin) const {
  for (size_t k = 0; k < copies_.size(); ++k) {
    const auto& o = origins_[k];
    if (origin != 0 && !o.empty() && std::find(o.begin(), o.end(), origin) == o.end()) continue;
    if (const TopoDS_Shape* x = maps_[k].Seek(s)) out.Append(*x);
  }
}

std::vector<std::array<double, 2>> face_interior_uvs(const TopoDS_Face& f, int n) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  BRepTopAdaptor_FClass2d cls(f, 1e-9);
  std::vector<std::array<double, 2>> in;
  for (int g : {9, 33}) {
    for (int i = 1; i < g; ++i)
      for (int j = 1; j < g; ++j) {
        double u = u0 + (u1 - u0) * i / g, v = v0 + (v1 - v0) * j / g;
        if (cls.Perform(gp_Pnt2d(u, v)) == TopAbs_IN) in.push_back({u, v});
      }
    if (int(in.size()) >= n) break;
  }
  if (in.empty()) {  // sliver faces: centroids of the triangles of a fine triangulation
    TopoDS_Face copy = TopoDS::Face(BRepBuilderAPI_Copy(f, Standard_True, Standard_False).Shape());
    BRepMesh_IncrementalMesh mesh(copy, 1e-3 * (1 + shape_bbox(f, false).diagonal()), Standard_False, 0.2);
    TopLoc_Location loc;
    Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(copy, loc);
    if (!tri.IsNull() && tri->HasUVNodes())
      for (int t = 1; t <= tri->NbTriangles(); ++t) {
        int a, b, c;
        tri->Triangle(t).Get(a, b, c);
        gp_Pnt2d p = tri->UVNode(a), q = tri->UVNode(b), r = tri->UVNode(c);
        double u = (p.X() + q.X() + r.X()) / 3, v = (p.Y() + q.Y() + r.Y()) / 3;
        if (cls.Perform(gp_Pnt2d(u, v)) == TopAbs_IN) in.push_back({u, v});
      }
  }
  std::vector<std::array<double, 2>> out;
  if (in.empty()) return out;
  if (n == 1) {  // the one nearest the centre of the UV box
    const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1), su = std::max(u1 - u0, 1e-300), sv = std::max(v1 - v0, 1e-300);
    auto d = [&](const std::array<double, 2>& p) { return std::hypot((p[0] - cu) / su, (p[1] - cv) / sv); };
    return {*std::min_element(in.begin(), in.end(), [&](auto& a, auto& b) { return d(a) < d(b); })};
  }
  for (int k = 0; k < n; ++k) out.push_back(in[(in.size() - 1) * k / std::max(1, n - 1)]);
  return out;
}

namespace {
/// Signed area of the face's UV domain (Green's theorem on the pcurves of every edge use).
double uv_domain_area(const TopoDS_Face& f) {
  double a = 0;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    BRepAdaptor_Curve2d c(e, f);
    const int n = 64;
    double t0 = c.FirstParameter(), t1 = c.LastParameter();
    if (e.Orientation() == TopAbs_REVERSED) std::swap(t0, t1);
    gp_Pnt2d p = c.Value(t0);
    for (int i = 1; i <= n; ++i) {
      gp_Pnt2d q = c.Value(t0 + (t1 - t0) * i / n);
      a += 0.5 * (p.X() + q.X()) * (q.Y() - p.Y());
      p = q;
    }
  }
  return a;
}

/// Composite Gauss-Legendre (8 points) of |Su x Sv| over a UV rectangle with n x n panels.
double rect_area(const BRepAdaptor_Surface& as, double u0, double u1, double v0, double v1, int n) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double du = (u1 - u0) / n, dv = (v1 - v0) / n;
  double sum = 0;
  gp_Pnt p;
  gp_Vec su, sv;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b) {
          double u = u0 + du * (i + 0.5 * (x[a] + 1)), v = v0 + dv * (j + 0.5 * (x[b] + 1));
          as.D1(u, v, p, su, sv);
          sum += w[a] * w[b] * su.Crossed(sv).Magnitude();
        }
  return sum * du * dv / 4;
}
}  // namespace

double face_area_accurate(const TopoDS_Face& f) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  BRepAdaptor_Surface as(f);
  const double rect = (u1 - u0) * (v1 - v0);
  if (as.GetType() != GeomAbs_Plane && rect > 0 && std::abs(std::abs(uv_domain_area(f)) - rect) <= 1e-9 * rect) {
    // untrimmed rectangle (lateral faces of primitives): integrate exactly; OCCT's Gauss default is ~1e-5 off on
    // extrusions of ellipses and its adaptive mode is worse
    double prev = rect_area(as, u0, u1, v0, v1, 8);
    for (int n = 16; n <= 64; n *= 2) {
      double cur = rect_area(as, u0, u1, v0, v1, n);
      if (std::abs(cur - prev) <= 1e-11 * std::abs(cur)) return cur;
      prev = cur;
    }
    return prev;
  }
  GProp_GProps g;
  if (as.GetType() == GeomAbs_BSplineSurface || as.GetType() == GeomAbs_BezierSurface)
    BRepGProp::SurfaceProperties(f, g, 1e-9);
  else
    BRepGProp::SurfaceProperties(f, g);
  return g.Mass();
}

// ---------------------------------------------------------------------------------------------------------
namespace {

double dist_to(const gp_Pnt& p, const TopoDS_Shape& s) {
  BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(p).Vertex(), s);
  if (!d.IsDone() || d.NbSolution() == 0) return 1e300;
  return d.Value();
}

/// Up to n interior sample points of a face.
std::vector<gp_Pnt> face_samples(const TopoDS_Face& f, int n) {
  BRepAdaptor_Surface as(f);
  std::vector<gp_Pnt> out;
  for (const auto& uv : face_interior_uvs(f, n)) out.push_back(as.Value(uv[0], uv[1]));
  return out;
}

double face_area(const TopoDS_Shape& f) { return face_area_accurate(TopoDS::Face(f)); }

bool boxes_close(const BBox& a, const BBox& b, double tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a.lo[k] - b.lo[k]) > tol || std::abs(a.hi[k] - b.hi[k]) > tol) return false;
  return true;
}

}  // namespace

bool coincident(const TopoDS_Shape& a, const TopoDS_Shape& b, double tol) {
  if (a.ShapeType() != b.ShapeType()) return false;
  switch (a.ShapeType()) {
    case TopAbs_VERTEX:
      return BRep_Tool::Pnt(TopoDS::Vertex(a)).Distance(BRep_Tool::Pnt(TopoDS::Vertex(b))) <= tol;
    case TopAbs_EDGE: {
      const TopoDS_Edge& ea = TopoDS::Edge(a);
      const TopoDS_Edge& eb = TopoDS::Edge(b);
      if (BRep_Tool::Degenerated(ea) || BRep_Tool::Degenerated(eb)) return false;
      gp_Pnt a0 = BRep_Tool::Pnt(TopExp::FirstVertex(ea)), a1 = BRep_Tool::Pnt(TopExp::LastVertex(ea));
      gp_Pnt b0 = BRep_Tool::Pnt(TopExp::FirstVertex(eb)), b1 = BRep_Tool::Pnt(TopExp::LastVertex(eb));
      bool same = a0.Distance(b0) <= tol && a1.Distance(b1) <= tol;
      bool swapped = a0.Distance(b1) <= tol && a1.Distance(b0) <= tol;
      if (!same && !swapped) return false;
      BRepAdaptor_Curve ca(ea), cb(eb);
      double la = GCPnts_AbscissaPoint::Length(ca), lb = GCPnts_AbscissaPoint::Length(cb);
      if (std::abs(la - lb) > 2 * tol + 1e-6 * std::max(la, lb)) return false;
      for (double f : {0.25, 0.5, 0.75}) {
        double t = ca.FirstParameter() + f * (ca.LastParameter() - ca.FirstParameter());
        if (dist_to(ca.Value(t), eb) > tol) return false;
      }
      return true;
    }
    case TopAbs_FACE: {
      double aa = face_area(a), ab = face_area(b);
      double m = std::max(aa, ab);
      if (std::abs(aa - ab) > 1e-5 * m + 4 * tol * std::sqrt(m)) return false;
      if (!boxes_close(shape_bbox(a, false), shape_bbox(b, false), 4 * tol + 1e-6)) return false;
      auto sa = face_samples(TopoDS::Face(a), 3), sb = face_samples(TopoDS::Face(b), 3);
      if (sa.empty() || sb.empty()) return false;
      for (const gp_Pnt& p : sa)
        if (dist_to(p, b) > tol) return false;
      for (const gp_Pnt& p : sb)
        if (dist_to(p, a) > tol) return false;
      return true;
    }
    default: return false;
  }
}

// ---------------------------------------------------------------------------------------------------------
namespace {

/// Candidate old ids of the new sub-shapes of one commit (R2, R7, R8; docs/ids.md).
struct Candidates {
  /// new shape -> (old id, key of the old alias it continues: old volume, or 0 for presets). An old entity that
  /// was split or trimmed is no candidate: its pieces are new (R8).
  TopTools_DataMapOfShapeListOfInteger keep_id, keep_from;
  /// new face -> lowest old surface id it comes from (split pieces included), for the order of new faces (R6).
  TopTools_DataMapOfShapeInteger origin;
  /// (id space, id, old alias key) already taken in this commit: a later image of the same old entity is new (R7).
  std::set<std::tuple<const IdSpace*, int, int>> claimed;

  void add_keep(const TopoDS_Shape& y, int id, int from) {
    if (!keep_id.IsBound(y)) {
      keep_id.Bind(y, TColStd_ListOfInteger());
      keep_from.Bind(y, TColStd_ListOfInteger());
    }
    keep_id.ChangeFind(y).Append(id);
    keep_from.ChangeFind(y).Append(from);
  }
  void add_origin(const TopoDS_Shape& y, int id) {
    if (int* o = origin.ChangeSeek(y)) *o = std::min(*o, std::abs(id));
    else origin.Bind(y, std::abs(id));
  }
};

/// Same measure (area of a face, length of an edge): an image that is not split nor trimmed.
bool same_measure(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  GProp_GProps ga, gb;
  if (a.ShapeType() == TopAbs_FACE) {
    BRepGProp::SurfaceProperties(a, ga);
    BRepGProp::SurfaceProperties(b, gb);
  } else if (a.ShapeType() == TopAbs_EDGE) {
    BRepGProp::LinearProperties(a, ga);
    BRepGProp::LinearProperties(b, gb);
  } else {
    return true;
  }
  return std::abs(ga.Mass() - gb.Mass()) <= 1e-7 * std::max(std::abs(ga.Mass()), std::abs(gb.Mass())) + 1e-300;
}

struct Registrar {
  Model::Impl& m;
  Candidates& cand;
  int vol;

  void assign(IdSpace& sp, const TopoDS_Shape& s, bool hidden) {
    if (sp.find(s)) return;
    std::vector<std::pair<int, int>> c;  // (id, from)
    if (const TColStd_ListOfInteger* l = cand.keep_id.Seek(s)) {
      const TColStd_ListOfInteger& f = cand.keep_from.Find(s);
      auto fi = f.begin();
      for (int id : *l) c.push_back({id, *fi++});
    }
    std::sort(c.begin(), c.end(), [](auto a, auto b) { return std::abs(a.first) < std::abs(b.first); });
    c.erase(std::unique(c.begin(), c.end()), c.end());
    for (auto [id, from] : c) {
      if ((id < 0) != hidden || sp.used_in(id, vol)) continue;
      if (from != 0 && cand.claimed.count({&sp, id, from})) continue;
      auto it = sp.aliases.find(id);
      if (it != sp.aliases.end()) {
        // identity of images, not a user merge: a tight tolerance (the merge tolerance is absolute, 5e-4 by
        // default, far too loose on millimetre-sized models)
        const double tol = std::min(m.merge_tol, 1e-5 * (1 + shape_bbox(s, false).diagonal()));
        bool ok = true;
        for (const Alias& a : it->second) ok = ok && coincident(a.shape, s, tol);
        if (!ok) continue;
      }
      if (from != 0) cand.claimed.insert({&sp, id, from});
      sp.bind(id, vol, s);
      return;
    }
    sp.bind(sp.fresh(hidden), vol, s);
  }

  void run(const TopoDS_Shape& sol, const std::vector<TopoDS_Face>& order) {
    const std::vector<TopoDS_Face> faces = ids::face_build_order(sol, order, [&](const TopoDS_Face& f) {
      const int* o = cand.origin.Seek(f);
      return o ? *o : 0;
    });
    TopTools_IndexedDataMapOfShapeListOfShape ef, ve;
    TopExp::MapShapesAndAncestors(sol, TopAbs_EDGE, TopAbs_FACE, ef);
    TopExp::MapShapesAndAncestors(sol, TopAbs_VERTEX, TopAbs_EDGE, ve);
    auto is_seam = [&](const TopoDS_Edge& e) {
      const TopTools_ListOfShape* fs = ef.Seek(e);
      if (!fs || fs->IsEmpty()) return false;
      for (const TopoDS_Shape& f : *fs)
        if (!BRep_Tool::IsClosed(e, TopoDS::Face(f))) return false;
      return true;
    };
    auto hidden_vertex = [&](const TopoDS_Vertex& v) {
      const TopTools_ListOfShape* es = ve.Seek(v);
      if (!es || es->IsEmpty()) return false;  // a free vertex is visible
      for (const TopoDS_Shape& e : *es) {
        const TopoDS_Edge& ed = TopoDS::Edge(e);
        if (!BRep_Tool::Degenerated(ed) && !is_seam(ed)) return false;
      }
      return true;
    };
    // R4: surfaces in build order; then, walking each surface's loops, each curve when first met, then the
    // vertex where the walk enters it and the one where it leaves it
    for (const TopoDS_Face& f : faces) assign(m.surfaces, f, false);
    auto vertex = [&](const TopoDS_Vertex& v) { assign(m.vertices, v, hidden_vertex(v)); };
    for (const TopoDS_Face& f : faces)
      for (const auto& loop : ids::walk_loops(f))
        for (const ids::EdgeUse& u : loop) {
          assign(m.curves, u.edge, is_seam(u.edge));
          vertex(u.start());
          vertex(u.end());
        }
    // curves and vertices of no face (free curves, wire bodies)
    for (TopExp_Explorer ex(sol, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge e = TopoDS::Edge(ex.Current().Oriented(TopAbs_FORWARD));
      if (BRep_Tool::Degenerated(e)) continue;
      assign(m.curves, e, is_seam(e));
      vertex(TopExp::FirstVertex(e));
      vertex(TopExp::LastVertex(e));
    }
    for (TopExp_Explorer ex(sol, TopAbs_VERTEX); ex.More(); ex.Next()) vertex(TopoDS::Vertex(ex.Current()));
  }
};

}  // namespace

void Model::Impl::commit(const std::vector<int>& removed, std::vector<NewVolume> added, const ImageFn& images,
                         const std::vector<std::pair<TopoDS_Shape, int>>& preset, bool keep_modified) {
  invalidate();
  Candidates cand;
  for (const auto& [y, id] : preset) cand.add_keep(y, id, 0);
  if (images) {
    for (IdSpace* sp : {&surfaces, &curves, &vertices})
      for (auto& [id, al] : sp->aliases)
        for (const Alias& a : al) {
          if (std::find(removed.begin(), removed.end(), a.volume) == removed.end()) continue;
          TopTools_ListOfShape raw;
          images(a.volume, a.shape, raw);
          TopTools_IndexedMapOfShape imgs;
          for (const TopoDS_Shape& y : raw) imgs.Add(y);
          // R8: a split or trimmed surface or curve loses its id (vertices are never split: the first image keeps it)
          const bool vertex = sp == &vertices;
          const bool kept = vertex || (imgs.Extent() == 1 && (keep_modified || same_measure(a.shape, imgs(1))));
          for (int i = 1; i <= imgs.Extent(); ++i) {
            if (kept) cand.add_keep(imgs(i), id, a.volume);
            if (sp == &surfaces) cand.add_origin(imgs(i), id);
          }
        }
  }
  for (int v : removed) {
    for (IdSpace* sp : {&surfaces, &curves, &vertices}) sp->unbind_volume(v);
    if (v < 0) { free.erase(v); continue; }
    auto it = vols.find(v);
    if (it == vols.end()) continue;
    auto& bv = bodies[it->second.body];
    bv.erase(std::remove(bv.begin(), bv.end(), v), bv.end());
    if (bv.empty()) bodies.erase(it->second.body);
    vols.erase(it);
  }
  for (const NewVolume& nv : added) {
    if (nv.id < 0) { free[nv.id] = nv.solid; continue; }
    vols[nv.id] = {nv.solid, nv.body};
    auto& bv = bodies[nv.body];
    bv.push_back(nv.id);
    std::sort(bv.begin(), bv.end());
  }
  // R5: the results are built in the order given (the operation's result order), each completely
  for (const NewVolume& nv : added) Registrar{*this, cand, nv.id}.run(nv.solid, nv.face_order);
  prune_names();
  prune_composites();
}

int Model::Impl::split_off_body(int volume, const std::vector<NewVolume>& pending) {
  bool taken = bodies.count(volume) > 0;
  for (const NewVolume& nv : pending) taken = taken || nv.body == volume;
  if (taken || volume <= 0) return fresh_body();
  last_body = volume;
  next_body = std::max(next_body, volume + 1);
  return volume;
}

int Model::Impl::add_solid(const TopoDS_Shape& sol, const std::vector<TopoDS_Face>& face_order, int body) {
  NewVolume nv{fresh_volume(), body ? body : fresh_body(), sol, face_order};
  commit({}, {nv});
  return nv.id;
}

void Model::Impl::prune_names() {
  for (auto it = names[int(EntityType::Volume)].begin(); it != names[int(EntityType::Volume)].end();)
    it = vols.count(it->first) ? std::next(it) : names[int(EntityType::Volume)].erase(it);
  for (auto it = names[int(EntityType::Body)].begin(); it != names[int(EntityType::Body)].end();)
    it = bodies.count(it->first) ? std::next(it) : names[int(EntityType::Body)].erase(it);
  for (EntityType t : {EntityType::Surface, EntityType::Curve, EntityType::Vertex}) {
    auto& nm = names[int(t)];
    for (auto it = nm.begin(); it != nm.end();) it = space(t).has(it->first) ? std::next(it) : nm.erase(it);
    auto& nom = no_merge[int(t)];
    for (auto it = nom.begin(); it != nom.end();) it = space(t).has(*it) ? std::next(it) : nom.erase(it);
  }
}

std::vector<int> Model::Impl::sub_ids(const TopoDS_Shape& s, int type, bool hidden) const {
  TopTools_IndexedMapOfShape map;
  const IdSpace* sp = nullptr;
  switch (type) {
    case 2: TopExp::MapShapes(s, TopAbs_FACE, map); sp = &surfaces; break;
    case 1: TopExp::MapShapes(s, TopAbs_EDGE, map); sp = &curves; break;
    case 0: TopExp::MapShapes(s, TopAbs_VERTEX, map); sp = &vertices; break;
    default: return {};
  }
  std::vector<int> out;
  for (int i = 1; i <= map.Extent(); ++i) {
    if (type == 1 && BRep_Tool::Degenerated(TopoDS::Edge(map(i)))) continue;
    int id = sp->find(map(i));
    if (id > 0 || (hidden && id < 0)) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> Model::Impl::merge_partners(int v) const {
  std::set<int> out;
  for (const IdSpace* sp : {&surfaces, &curves, &vertices})
    for (auto& [id, al] : sp->aliases) {
      bool mine = false;
      for (const Alias& a : al) mine = mine || a.volume == v;
      if (mine)
        for (const Alias& a : al)
          if (a.volume != v && a.volume > 0) out.insert(a.volume);
    }
  return {out.begin(), out.end()};
}

int Model::Impl::merge_ids(const std::vector<int>& in, const std::function<bool(EntityType, int, int)>& allowed) {
  invalidate();
  int merged_faces = 0;
  std::vector<int> vs = in;
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  std::map<int, BBox> boxes;
  for (int v : vs) boxes[v] = shape_bbox(solid(v), false);
  auto unify = [&](IdSpace& sp, int keep, int drop) {
    auto dit = sp.aliases.find(drop);
    if (dit == sp.aliases.end() || !sp.has(keep)) return false;
    for (const Alias& a : dit->second)
      if (sp.used_in(keep, a.volume)) return false;
    std::vector<Alias> moving = dit->second;
    sp.aliases.erase(dit);
    for (const Alias& a : moving) {
      sp.index.UnBind(a.shape);
      sp.bind(keep, a.volume, a.shape);
    }
    return true;
  };
  for (size_t i = 0; i < vs.size(); ++i)
    for (size_t j = i + 1; j < vs.size(); ++j) {
      const int A = vs[i], B = vs[j];
      const BBox &ba = boxes[A], &bb = boxes[B];
      bool apart = false;
      for (int k = 0; k < 3; ++k)
        apart = apart || ba.lo[k] > bb.hi[k] + merge_tol || bb.lo[k] > ba.hi[k] + merge_tol;
      if (apart) continue;
      for (EntityType t : {EntityType::Surface, EntityType::Curve, EntityType::Vertex}) {
        IdSpace& sp = space(t);
        std::vector<std::pair<int, TopoDS_Shape>> la, lb;
        for (auto& [id, al] : sp.aliases)
          for (const Alias& a : al) {
            if (a.volume == A) la.push_back({id, a.shape});
            if (a.volume == B) lb.push_back({id, a.shape});
          }
        std::vector<BBox> bxa, bxb;
        for (auto& [id, s] : la) bxa.push_back(shape_bbox(s, false));
        for (auto& [id, s] : lb) bxb.push_back(shape_bbox(s, false));
        std::vector<std::pair<int, int>> pairs;
        for (size_t p = 0; p < la.size(); ++p)
          for (size_t q = 0; q < lb.size(); ++q) {
            if (la[p].first == lb[q].first || (la[p].first < 0) != (lb[q].first < 0)) continue;
            if (no_merge[int(t)].count(la[p].first) || no_merge[int(t)].count(lb[q].first)) continue;
            if (allowed && !allowed(t, la[p].first, lb[q].first)) continue;
            if (!boxes_close(bxa[p], bxb[q], 4 * merge_tol + 1e-6)) continue;
            if (coincident(la[p].second, lb[q].second, merge_tol)) pairs.push_back({la[p].first, lb[q].first});
          }
        for (auto [a, b] : pairs) {
          int keep = std::abs(a) < std::abs(b) ? a : b, drop = keep == a ? b : a;
          if (unify(sp, keep, drop) && t == EntityType::Surface) ++merged_faces;
        }
      }
    }
  prune_names();
  prune_composites();
  return merged_faces;
}

// ---------------------------------------------------------------------------------------------------------
std::vector<std::string> check_valid(const Model& model) {
  const Model::Impl& m = model.impl();
  std::vector<std::string> out;
  for (auto& [v, rec] : m.vols) {
    BRepCheck_Analyzer an(rec.solid);
    if (!an.IsValid()) out.push_back(fmt::format("volume {}: BRepCheck reports an invalid solid", v));
    if (!m.is_sheet(v) && !(shape_volume(rec.solid) > 0)) out.push_back(fmt::format("volume {}: non-positive volume", v));
    if (!m.bodies.count(rec.body)) out.push_back(fmt::format("volume {}: body {} missing", v, rec.body));
    for (auto [type, sp] : {std::pair{TopAbs_FACE, &m.surfaces}, {TopAbs_EDGE, &m.curves}, {TopAbs_VERTEX, &m.vertices}}) {
      TopTools_IndexedMapOfShape map;
      TopExp::MapShapes(rec.solid, type, map);
      for (int i = 1; i <= map.Extent(); ++i) {
        if (type == TopAbs_EDGE && BRep_Tool::Degenerated(TopoDS::Edge(map(i)))) continue;
        int id = sp->find(map(i));
        if (!id) out.push_back(fmt::format("volume {}: a sub-shape of type {} has no id", v, int(type)));
        else if (!sp->used_in(id, v)) out.push_back(fmt::format("volume {}: id {} not recorded for the volume", v, id));
      }
    }
  }
  for (auto [t, sp] : {std::pair{EntityType::Surface, &m.surfaces}, {EntityType::Curve, &m.curves},
                       {EntityType::Vertex, &m.vertices}}) {
    for (auto& [id, al] : sp->aliases) {
      std::set<int> seen;
      for (const Alias& a : al) {
        if (a.volume > 0 ? !m.vols.count(a.volume) : !m.free.count(a.volume)) out.push_back(fmt::format("{} {}: alias in missing volume {}", to_string(t), id, a.volume));
        if (!seen.insert(a.volume).second) out.push_back(fmt::format("{} {}: used twice in volume {}", to_string(t), id, a.volume));
        if (!coincident(al.front().shape, a.shape, m.merge_tol))
          out.push_back(fmt::format("{} {}: merged aliases do not coincide", to_string(t), id));
      }
    }
  }
  for (auto& [key, shape] : m.free) {
    BRepCheck_Analyzer an(shape);
    if (!an.IsValid()) out.push_back(fmt::format("free entity {}: BRepCheck reports an invalid shape", key));
    for (auto [type, sp] : {std::pair{TopAbs_EDGE, &m.curves}, {TopAbs_VERTEX, &m.vertices}}) {
      TopTools_IndexedMapOfShape map;
      TopExp::MapShapes(shape, type, map);
      for (int i = 1; i <= map.Extent(); ++i)
        if (!sp->find(map(i))) out.push_back(fmt::format("free entity {}: a sub-shape has no id", key));
    }
  }
  for (auto& [b, vs] : m.bodies)
    for (int v : vs)
      if (!m.vols.count(v) || m.vols.at(v).body != b) out.push_back(fmt::format("body {}: bad volume {}", b, v));
  // every loop is a closed chain of curve uses (meshers walk them)
  std::vector<int> loop_surfaces;
  for (auto& [s, al] : m.surfaces.aliases) loop_surfaces.push_back(s);
  for (auto& [s, cs] : m.composites.surfaces) loop_surfaces.push_back(s);
  for (int s : loop_surfaces) {
    auto loops = model.surface_loops(s);
    for (size_t l = 0; l < loops.size(); ++l) {
      const auto& loop = loops[l];
      for (size_t i = 0; i < loop.size(); ++i) {
        if (loop[i].curve == 0) {
          out.push_back(fmt::format("surface {} loop {}: a curve has no id", s, l));
          continue;
        }
        const CurveUse& a = loop[i];
        const CurveUse& b = loop[(i + 1) % loop.size()];
        if (b.curve == 0) continue;
        auto va = model.curve_vertices(a.curve), vb = model.curve_vertices(b.curve);
        if ((a.forward ? va[1] : va[0]) != (b.forward ? vb[0] : vb[1]))
          out.push_back(fmt::format("surface {} loop {}: curve {} does not end where curve {} starts", s, l, a.curve, b.curve));
      }
    }
  }
  return out;
}

}  // namespace hexloom::geom
