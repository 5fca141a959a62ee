// geom::Model primitives, centred at the origin like CUBIT's (axis along z).
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <GProp_GProps.hxx>
#include <ShapeFix_Solid.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax2.hxx>
#include <gp_Elips.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "model_impl.hpp"

namespace hexloom::geom {

namespace {

void require(bool ok, const std::string& msg) {
  if (!ok) throw GeometryError(msg);
}

/// Faces ordered: planar top (+z normal), planar bottom (-z), then the rest by the polar angle of their centroid
/// about the z axis, counter-clockwise from +x (prism and pyramid sides: side k between corners k and k + 1,
/// corner 0 on +x). CUBIT's order of these sides is not known (docs/ids.md); this one does not depend on OCCT's.
std::vector<TopoDS_Face> top_bottom_rest(const TopoDS_Shape& sol) {
  std::vector<TopoDS_Face> top, bottom, rest;
  for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    BRepAdaptor_Surface as(f);
    if (as.GetType() == GeomAbs_Plane) {
      gp_Dir n = as.Plane().Axis().Direction();
      if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
      if (n.Z() > 1 - 1e-9) { top.push_back(f); continue; }
      if (n.Z() < -1 + 1e-9) { bottom.push_back(f); continue; }
    }
    rest.push_back(f);
  }
  auto angle = [](const TopoDS_Face& f) {
    const Vec3 c = shape_centroid(f);
    if (std::hypot(c.x, c.y) <= 1e-9 * (1 + std::abs(c.z))) return 0.0;  // a lateral face all around the axis
    double a = std::atan2(c.y, c.x);
    if (a < -1e-9) a += 2 * M_PI;
    return std::max(a, 0.0);
  };
  std::vector<std::pair<double, TopoDS_Face>> sides;
  for (const TopoDS_Face& f : rest) sides.push_back({angle(f), f});
  std::stable_sort(sides.begin(), sides.end(), [](const auto& a, const auto& b) { return a.first < b.first - 1e-9; });
  top.insert(top.end(), bottom.begin(), bottom.end());
  for (const auto& [a, f] : sides) top.push_back(f);
  return top;
}

/// n-gon with a vertex on +x, radii a (x) and b (y), at height z.
TopoDS_Wire polygon(int n, double a, double b, double z) {
  BRepBuilderAPI_MakePolygon mp;
  for (int k = 0; k < n; ++k) {
    double t = 2 * M_PI * k / n;
    mp.Add(gp_Pnt(a * std::cos(t), b * std::sin(t), z));
  }
  mp.Close();
  return mp.Wire();
}

TopoDS_Wire ellipse_wire(double a, double b, double z) {
  gp_Ax2 ax(gp_Pnt(0, 0, z), gp_Dir(0, 0, 1), a >= b ? gp_Dir(1, 0, 0) : gp_Dir(0, 1, 0));
  gp_Elips el(ax, std::max(a, b), std::min(a, b));
  return BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(el).Edge()).Wire();
}

TopoDS_Shape first_solid(const TopoDS_Shape& s, const char* what) {
  auto sols = solids_of(s);
  require(!sols.empty(), fmt::format("{}: construction produced no solid", what));
  return sols.front();
}

}  // namespace

/// Sew faces into a closed, outward-oriented solid (used by pyramid and by import healing). Only a closed shell (every
/// edge but seams and degenerate ones shared by two faces) makes a solid: an open tube of two faces (a STEP surface
/// model, Gmsh's `ThruSections{}` without caps) is no volume, though MakeSolid takes it and gives it a positive measure.
TopoDS_Shape solid_from_faces(const std::vector<TopoDS_Shape>& faces, double tol) {
  BRepBuilderAPI_Sewing sew(tol);
  for (const TopoDS_Shape& f : faces) sew.Add(f);
  sew.Perform();
  TopoDS_Shape sewn = sew.SewedShape();
  for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next()) {
    if (!BRep_Tool::IsClosed(ex.Current())) continue;
    BRepBuilderAPI_MakeSolid ms(TopoDS::Shell(ex.Current()));
    if (!ms.IsDone()) continue;
    ShapeFix_Solid fix(ms.Solid());
    fix.Perform();
    TopoDS_Shape sol = fix.Solid();
    if (!solids_of(sol).empty() && shape_volume(sol) > 0) return solids_of(sol).front();
  }
  return {};
}

int Model::brick(double x, double y, double z) {
  require(x > 0 && y > 0 && z > 0, fmt::format("brick: dimensions must be positive (x {} y {} z {})", x, y, z));
  BRepPrimAPI_MakeBox mk(gp_Pnt(-x / 2, -y / 2, -z / 2), x, y, z);
  TopoDS_Shape sol = mk.Solid();
  // CUBIT order: +z, -z, -y, -x, +y, +x, identified by face centroids
  std::vector<TopoDS_Face> order(6);
  const Vec3 dirs[6] = {{0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}, {1, 0, 0}};
  const Vec3 half{x / 2, y / 2, z / 2};
  for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next()) {
    Vec3 c = shape_centroid(ex.Current());
    for (int i = 0; i < 6; ++i) {
      int a = dirs[i].x != 0 ? 0 : (dirs[i].y != 0 ? 1 : 2);
      if (std::abs(c[a] - dirs[i][a] * half[a]) < 1e-9 * (1 + half[a])) order[i] = TopoDS::Face(ex.Current());
    }
  }
  return impl_->add_solid(sol, order);
}

int Model::cylinder(double h, double r) {
  require(h > 0 && r > 0, fmt::format("cylinder: height {} and radius {} must be positive", h, r));
  BRepPrimAPI_MakeCylinder mk(gp_Ax2(gp_Pnt(0, 0, -h / 2), gp_Dir(0, 0, 1)), r, h);
  TopoDS_Shape sol = mk.Solid();
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

int Model::cylinder(double h, double a, double b) {
  require(h > 0 && a > 0 && b > 0, fmt::format("cylinder: height {}, major {} and minor {} must be positive", h, a, b));
  if (std::abs(a - b) <= 1e-12 * a) return cylinder(h, a);
  TopoDS_Face base = BRepBuilderAPI_MakeFace(ellipse_wire(a, b, -h / 2), Standard_True).Face();
  TopoDS_Shape sol = first_solid(BRepPrimAPI_MakePrism(base, gp_Vec(0, 0, h)).Shape(), "cylinder");
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

int Model::sphere(double r, const SphereOptions& o) {
  require(r > 0, fmt::format("sphere: radius {} must be positive", r));
  require(o.inner_radius >= 0 && o.inner_radius < r,
          fmt::format("sphere: inner radius {} must be in [0, radius {})", o.inner_radius, r));
  TopoDS_Shape sol = BRepPrimAPI_MakeSphere(r).Solid();
  if (o.inner_radius > 0) sol = first_solid(BRepAlgoAPI_Cut(sol, BRepPrimAPI_MakeSphere(o.inner_radius).Solid()).Shape(), "sphere");
  if (o.x || o.y || o.z) {
    const double R = 2 * r;
    auto range = [&](int s) { return s > 0 ? std::pair{0.0, R} : (s < 0 ? std::pair{-R, 0.0} : std::pair{-R, R}); };
    auto [x0, x1] = range(o.x);
    auto [y0, y1] = range(o.y);
    auto [z0, z1] = range(o.z);
    TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Solid();
    if (o.delete_portion) sol = first_solid(BRepAlgoAPI_Cut(sol, box).Shape(), "sphere");
    else sol = first_solid(BRepAlgoAPI_Common(sol, box).Shape(), "sphere");
  }
  // order: outer spherical face, inner spherical face, planar faces
  std::vector<TopoDS_Face> sph, pl;
  for (TopExp_Explorer ex(sol, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    BRepAdaptor_Surface as(f);
    if (as.GetType() == GeomAbs_Sphere) sph.push_back(f);
    else pl.push_back(f);
  }
  std::stable_sort(sph.begin(), sph.end(), [](const TopoDS_Face& a, const TopoDS_Face& b) {
    return BRepAdaptor_Surface(a).Sphere().Radius() > BRepAdaptor_Surface(b).Sphere().Radius();
  });
  sph.insert(sph.end(), pl.begin(), pl.end());
  return impl_->add_solid(sol, sph);
}

int Model::torus(double R, double r) {
  require(R > 0 && r > 0 && r < R, fmt::format("torus: need major radius {} > minor radius {} > 0", R, r));
  return impl_->add_solid(BRepPrimAPI_MakeTorus(R, r).Solid());
}

int Model::frustum(double h, double r, double top) {
  require(h > 0 && r > 0 && top >= 0, fmt::format("frustum: need height {} > 0, radius {} > 0, top {} >= 0", h, r, top));
  if (std::abs(top - r) <= 1e-12 * r) return cylinder(h, r);
  BRepPrimAPI_MakeCone mk(gp_Ax2(gp_Pnt(0, 0, -h / 2), gp_Dir(0, 0, 1)), r, top, h);
  TopoDS_Shape sol = mk.Solid();
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

int Model::frustum(double h, double a, double b, double top) {
  require(h > 0 && a > 0 && b > 0 && top >= 0,
          fmt::format("frustum: need height {} > 0, major {} > 0, minor {} > 0, top {} >= 0", h, a, b, top));
  if (std::abs(a - b) <= 1e-12 * a) return frustum(h, a, top);
  BRepOffsetAPI_ThruSections ts(Standard_True, Standard_True);
  ts.AddWire(ellipse_wire(a, b, -h / 2));
  if (top > 0) ts.AddWire(ellipse_wire(top, b * top / a, h / 2));
  else ts.AddVertex(BRepBuilderAPI_MakeVertex(gp_Pnt(0, 0, h / 2)).Vertex());
  ts.Build();
  require(ts.IsDone(), "frustum: loft failed");
  TopoDS_Shape sol = first_solid(ts.Shape(), "frustum");
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

int Model::prism(double h, int n, double r) { return prism(h, n, r, r); }

int Model::prism(double h, int n, double a, double b) {
  require(h > 0 && a > 0 && b > 0, fmt::format("prism: height {}, radii {} {} must be positive", h, a, b));
  require(n >= 3, fmt::format("prism: sides {} must be >= 3", n));
  TopoDS_Face base = BRepBuilderAPI_MakeFace(polygon(n, a, b, -h / 2), Standard_True).Face();
  TopoDS_Shape sol = first_solid(BRepPrimAPI_MakePrism(base, gp_Vec(0, 0, h)).Shape(), "prism");
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

int Model::pyramid(double h, int n, double r, double top) { return pyramid(h, n, r, r, top); }

int Model::pyramid(double h, int n, double a, double b, double top) {
  require(h > 0 && a > 0 && b > 0 && top >= 0,
          fmt::format("pyramid: need height {} > 0, radii {} {} > 0, top {} >= 0", h, a, b, top));
  require(n >= 3, fmt::format("pyramid: sides {} must be >= 3", n));
  const double s = top / a;
  std::vector<gp_Pnt> lo, hi;
  for (int k = 0; k < n; ++k) {
    double t = 2 * M_PI * k / n;
    lo.emplace_back(a * std::cos(t), b * std::sin(t), -h / 2);
    hi.emplace_back(s * a * std::cos(t), s * b * std::sin(t), h / 2);
  }
  auto face = [](const std::vector<gp_Pnt>& pts) {
    BRepBuilderAPI_MakePolygon mp;
    for (const gp_Pnt& p : pts) mp.Add(p);
    mp.Close();
    return BRepBuilderAPI_MakeFace(mp.Wire(), Standard_True).Shape();
  };
  std::vector<TopoDS_Shape> faces;
  faces.push_back(face(lo));
  if (top > 0) faces.push_back(face(hi));
  for (int k = 0; k < n; ++k) {
    int k1 = (k + 1) % n;
    if (top > 0) faces.push_back(face({lo[k], lo[k1], hi[k1], hi[k]}));
    else faces.push_back(face({lo[k], lo[k1], gp_Pnt(0, 0, h / 2)}));
  }
  TopoDS_Shape sol = solid_from_faces(faces, 1e-7 * (a + b + h));
  require(!sol.IsNull(), "pyramid: could not close the solid");
  return impl_->add_solid(sol, top_bottom_rest(sol));
}

}  // namespace hexloom::geom
