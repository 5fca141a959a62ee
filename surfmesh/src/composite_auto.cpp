/// The automatic composite pass (hexloom/surfmesh/composite_auto.hpp).
#include "hexloom/surfmesh/composite_auto.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/geom/composite.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"

namespace hexloom::surfmesh {

namespace {
using geom::EntityType;

std::string ids_text(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? " " : "", v[i]);
  return s;
}

bool hard(const MeshSpecs& specs, int c) {
  auto it = specs.curves.find(c);
  return it != specs.curves.end() && it->second.intervals && it->second.hard;
}

/// The size a curve asks for: its length over its target intervals.
double curve_size(const geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs, int c) {
  const CurveTarget t = curve_target(model, mesh, specs, c);
  return model.curve_length(c) / std::max(1.0, t.target);
}

/// Members to composite when `c` joins `d`: composites are flattened (a composite of composites is one chain).
std::vector<int> flat(const geom::Model& model, int c) {
  if (geom::is_composite(model, EntityType::Curve, c)) return geom::composite_members(model, EntityType::Curve, c);
  return {c};
}
std::vector<int> flat_surface(const geom::Model& model, int s) {
  if (geom::is_composite(model, EntityType::Surface, s)) return geom::composite_members(model, EntityType::Surface, s);
  return {s};
}
}  // namespace

std::vector<AutoComposite> auto_composite(geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs,
                                          const std::vector<int>& surfaces_in, double fraction) {
  std::vector<AutoComposite> made;
  if (!(fraction > 0)) return made;
  std::set<int> surfaces(surfaces_in.begin(), surfaces_in.end());
  auto unmeshed_surface = [&](int s) {
    if (mesh.is_meshed(GeomRef::surface(s))) return false;
    for (int m : flat_surface(model, s))
      if (mesh.is_meshed(GeomRef::surface(m))) return false;
    return true;
  };
  auto unmeshed_curve = [&](int c) {
    for (int m : flat(model, c))
      if (mesh.is_meshed(GeomRef::curve(m)) || hard(specs, m)) return false;
    return !mesh.is_meshed(GeomRef::curve(c)) && !hard(specs, c);
  };
  // 1. sliver faces
  for (bool again = true; again;) {
    again = false;
    for (int s : std::vector<int>(surfaces.begin(), surfaces.end())) {
      if (!model.exists(EntityType::Surface, s) || !unmeshed_surface(s)) continue;
      const std::vector<int> cs = model.surface_curves(s);
      if (cs.empty()) continue;
      double perimeter = 0, hsum = 0;
      for (int c : cs) {
        perimeter += model.curve_length(c);
        hsum += curve_size(model, mesh, specs, c);
      }
      const double width = 2 * model.surface_area(s) / std::max(1e-300, perimeter);
      // the size: the longest curves' (a sliver's short ends would pull the mean down)
      double h = 0;
      for (int c : cs) h = std::max(h, curve_size(model, mesh, specs, c));
      (void)hsum;
      if (width >= fraction * h) continue;
      // neighbours across curves, longest shared curve first
      std::vector<std::pair<double, int>> nb;
      for (int c : cs)
        for (int n : model.curve_surfaces(c))
          if (n != s && unmeshed_surface(n) && model.surface_volumes(n) == model.surface_volumes(s))
            nb.push_back({-model.curve_length(c), n});
      std::sort(nb.begin(), nb.end());
      for (const auto& [negl, n] : nb) {
        std::vector<int> members = flat_surface(model, s);
        for (int m : flat_surface(model, n)) members.push_back(m);
        std::sort(members.begin(), members.end());
        members.erase(std::unique(members.begin(), members.end()), members.end());
        // composites being merged go away first; put them back if geom refuses the union
        std::vector<int> dropped;
        for (int x : {s, n})
          if (geom::is_composite(model, EntityType::Surface, x)) dropped.push_back(x);
        std::vector<std::vector<int>> old_members;
        for (int x : dropped) {
          old_members.push_back(geom::composite_members(model, EntityType::Surface, x));
          geom::delete_composite(model, EntityType::Surface, x);
        }
        int id = 0;
        try {
          id = geom::composite_surfaces(model, members);
        } catch (const GeometryError&) {
          for (const auto& om : old_members) geom::composite_surfaces(model, om);
          continue;
        }
        AutoComposite a{EntityType::Surface, id, members, s, width, h, ""};
        a.message = fmt::format("composite surface {} from surfaces {} (surface {} is {:.3g} wide, size {:.3g})", id,
                                ids_text(members), s, width, h);
        made.push_back(a);
        for (int x : dropped) surfaces.erase(x);
        surfaces.erase(s);
        surfaces.erase(n);
        surfaces.insert(id);
        again = true;
        break;
      }
      if (again) break;
    }
  }
  // 2. short curves
  for (bool again = true; again;) {
    again = false;
    std::set<int> curves;
    for (int s : surfaces)
      if (model.exists(EntityType::Surface, s) && unmeshed_surface(s))
        for (int c : model.surface_curves(s)) curves.insert(c);
    for (int c : curves) {
      if (!unmeshed_curve(c) || model.curve_is_closed(c)) continue;
      const double len = model.curve_length(c);
      std::vector<std::pair<double, int>> nb;  // (-size, neighbour)
      for (int v : model.curve_vertices(c)) {
        const std::vector<int> vc = model.vertex_curves(v);
        if (vc.size() != 2) continue;
        const int d = vc[0] == c ? vc[1] : vc[0];
        if (d == c || !unmeshed_curve(d) || model.curve_is_closed(d)) continue;
        if (model.curve_surfaces(d) != model.curve_surfaces(c)) continue;
        nb.push_back({-curve_size(model, mesh, specs, d), d});
      }
      if (nb.empty()) continue;
      std::sort(nb.begin(), nb.end());
      for (const auto& [negh, d] : nb) {
        const double h = std::max(-negh, len / std::max(1.0, curve_target(model, mesh, specs, c).target));
        if (len >= fraction * h) continue;
        std::vector<int> members = flat(model, c);
        for (int m : flat(model, d)) members.push_back(m);
        std::vector<std::vector<int>> old_members;
        std::vector<int> dropped;
        for (int x : {c, d})
          if (geom::is_composite(model, EntityType::Curve, x)) dropped.push_back(x);
        for (int x : dropped) {
          old_members.push_back(geom::composite_members(model, EntityType::Curve, x));
          geom::delete_composite(model, EntityType::Curve, x);
        }
        int id = 0;
        try {
          id = geom::composite_curves(model, members);
        } catch (const GeometryError&) {
          for (const auto& om : old_members) geom::composite_curves(model, om);
          continue;
        }
        std::vector<int> sorted = members;
        std::sort(sorted.begin(), sorted.end());
        AutoComposite a{EntityType::Curve, id, sorted, c, len, h, ""};
        a.message = fmt::format("composite curve {} from curves {} (curve {} is {:.3g} long, size {:.3g})", id,
                                ids_text(sorted), c, len, h);
        made.push_back(a);
        again = true;
        break;
      }
      if (again) break;
    }
  }
  return made;
}

}  // namespace hexloom::surfmesh
