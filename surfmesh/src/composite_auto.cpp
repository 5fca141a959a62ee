/// The automatic composite pass (hexloom/surfmesh/composite_auto.hpp).
#include "hexloom/surfmesh/composite_auto.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <array>
#include <map>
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

/// The targets of the curves (curve_target), each computed once until the model changes: a round of the pass asks for
/// a curve's target from every face it bounds, and a target costs about 13 x 13 distance checks per other loop of
/// those faces (curve_gap). A composite changes the curves' faces, so every made composite drops them (clear()).
class Targets {
 public:
  Targets(const geom::Model& model, const ModelMesh& mesh, const MeshSpecs& specs) : model_(model), mesh_(mesh), specs_(specs) {}
  const CurveTarget& operator()(int c) {
    auto it = cache_.find(c);
    if (it == cache_.end()) it = cache_.emplace(c, curve_target(model_, mesh_, specs_, c)).first;
    return it->second;
  }
  /// The size a curve asks for: its length over its target intervals.
  double size(int c) { return model_.curve_length(c) / std::max(1.0, (*this)(c).target); }
  void clear() { cache_.clear(); }

 private:
  const geom::Model& model_;
  const ModelMesh& mesh_;
  const MeshSpecs& specs_;
  std::map<int, CurveTarget> cache_;
};

/// Members to composite when `c` joins `d`: composites are flattened (a composite of composites is one chain).
std::vector<int> flat(const geom::Model& model, int c) {
  if (geom::is_composite(model, EntityType::Curve, c)) return geom::composite_members(model, EntityType::Curve, c);
  return {c};
}
/// Whether two curves of surface s leave one of its vertices in the same direction (a corner under 5 degrees): the
/// flanks of a chamfered hex nut meet the top circle tangentially, and no quad at such a corner is better than flat
/// (component8.step at factor 2: inverted quads on all six corner faces, 0.9 wide for a size of 1.7).
bool has_cusp(const geom::Model& model, int s) {
  const std::vector<int> cs = model.surface_curves(s);
  std::map<int, std::vector<Vec3>> leaving;  // vertex -> unit directions of the curves leaving it
  for (int c : cs) {
    const auto ends = model.curve_vertices(c);
    if (ends[0] == ends[1]) continue;
    const double len = model.curve_length(c), d = 0.02 * len;
    if (!(len > 0)) continue;
    const Vec3 a = model.vertex_position(ends[0]), b = model.vertex_position(ends[1]);
    const Vec3 da = model.curve_point_at_length(c, d) - a, db = model.curve_point_at_length(c, len - d) - b;
    if (norm(da) > 0) leaving[ends[0]].push_back(normalized(da));
    if (norm(db) > 0) leaving[ends[1]].push_back(normalized(db));
  }
  for (const auto& [v, dirs] : leaving)
    for (size_t i = 0; i < dirs.size(); ++i)
      for (size_t j = i + 1; j < dirs.size(); ++j)
        if (dot(dirs[i], dirs[j]) > std::cos(5.0 * M_PI / 180.0)) return true;
  return false;
}

/// A face with a corner under 5 degrees is a sliver up to this fraction of its size (whatever `fraction` is).
constexpr double kCuspFraction = 0.75;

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
  Targets targets(model, mesh, specs);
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
      double perimeter = 0, longest = 0;
      for (int c : cs) {
        const double l = model.curve_length(c);
        perimeter += l;
        longest = std::max(longest, l);
      }
      const double width = 2 * model.surface_area(s) / std::max(1e-300, perimeter);
      // a curve's size is at most its length: cheap test first
      if (width >= std::max(fraction, kCuspFraction) * longest) continue;
      // the size: the largest its curves ask for (a sliver's short ends would pull a mean down)
      double h = 0;
      for (int c : cs) h = std::max(h, targets.size(c));
      const bool cusp = width >= fraction * h && width < kCuspFraction * h && has_cusp(model, s);
      if (width >= fraction * h && !cusp) continue;
      // neighbours across curves, longest shared curve first
      std::vector<std::pair<double, int>> nb;
      for (int c : cs)
        for (int n : model.curve_surfaces(c))
          if (n != s && unmeshed_surface(n) && model.surface_volumes(n) == model.surface_volumes(s))
            nb.push_back({-model.curve_length(c), n});
      if (nb.empty()) continue;
      std::sort(nb.begin(), nb.end());
      // one normal per face (at an interior point), before the pairwise comparisons below
      std::map<int, Vec3> normals;
      auto normal_at_interior = [&](int f) {
        const geom::Projection ip = model.surface_interior_point(f);
        return model.surface_normal(f, ip.u, ip.v);
      };
      normals[s] = normal_at_interior(s);
      for (const auto& [negl, n] : nb)
        if (!normals.count(n)) normals[n] = normal_at_interior(n);
      auto normal_of = [&](int f) -> const Vec3& { return normals.at(f); };
      const Vec3 ns = normal_of(s);
      // the neighbours across all its long sides first when they continue each other (a step face between two
      // parallel faces joins both, so that the short curves at its ends end up inside one chain), then each
      // neighbour alone, the smoothest continuation first (the largest normal . normal), then the longest side
      std::vector<std::vector<int>> groups;
      {
        std::vector<int> all;
        for (const auto& [negl, n] : nb)
          if (-negl >= 0.5 * -nb.front().first && std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
        bool parallel = all.size() > 1;
        for (size_t i = 0; parallel && i < all.size(); ++i)
          for (size_t j = i + 1; parallel && j < all.size(); ++j) parallel = dot(normal_of(all[i]), normal_of(all[j])) > 0.9;
        if (parallel) groups.push_back(all);
        std::vector<std::pair<std::pair<double, double>, int>> single;
        for (const auto& [negl, n] : nb) single.push_back({{-dot(ns, normal_of(n)), negl}, n});
        std::sort(single.begin(), single.end());
        for (const auto& [key, n] : single)
          if (std::none_of(groups.begin(), groups.end(), [&](auto& g) { return g.size() == 1 && g[0] == n; }))
            groups.push_back({n});
      }
      for (const std::vector<int>& group : groups) {
        std::vector<int> members = flat_surface(model, s);
        for (int n : group)
          for (int m : flat_surface(model, n)) members.push_back(m);
        std::sort(members.begin(), members.end());
        members.erase(std::unique(members.begin(), members.end()), members.end());
        // composites being merged go away first; put them back if geom refuses the union
        std::vector<int> dropped;
        std::vector<int> touched = group;
        touched.push_back(s);
        for (int x : touched)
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
        a.message = fmt::format("composite surface {} from surfaces {} (surface {} is {:.3g} wide{}, size {:.3g})", id,
                                ids_text(members), s, width, cusp ? " with a corner under 5 degrees" : "", h);
        made.push_back(a);
        targets.clear();
        for (int x : touched) surfaces.erase(x);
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
    // the curves at each vertex, from the loops of the surfaces (a cheap stand-in for Model::vertex_curves, which
    // maps the whole solid; geom checks every composite exactly)
    std::set<int> curves;
    std::map<int, std::set<int>> at;
    std::map<int, double> length;
    std::map<int, std::array<int, 2>> ends;
    for (int s : surfaces) {
      if (!model.exists(EntityType::Surface, s)) continue;
      for (const auto& loop : model.surface_loops(s))
        for (const geom::CurveUse& u : loop) {
          if (!length.count(u.curve)) {
            length[u.curve] = model.curve_length(u.curve);
            ends[u.curve] = model.curve_vertices(u.curve);
          }
          for (int v : ends[u.curve]) at[v].insert(u.curve);
          if (unmeshed_surface(s)) curves.insert(u.curve);
        }
    }
    for (int c : curves) {
      if (ends[c][0] == ends[c][1]) continue;
      const double len = length[c];
      bool candidate = false;  // shorter than fraction times a neighbour's length (a size is at most a length)
      for (int v : ends[c])
        for (int d : at[v]) candidate = candidate || (d != c && len < fraction * length[d]);
      if (!candidate || !unmeshed_curve(c)) continue;
      std::vector<std::pair<double, int>> nb;  // (-size, neighbour)
      for (int v : ends[c]) {
        if (at[v].size() > 2) continue;
        const std::vector<int> vc = model.vertex_curves(v);
        if (vc.size() != 2) continue;
        const int d = vc[0] == c ? vc[1] : vc[0];
        if (d == c || !unmeshed_curve(d) || model.curve_is_closed(d)) continue;
        if (model.curve_surfaces(d) != model.curve_surfaces(c)) continue;
        nb.push_back({-targets.size(d), d});
      }
      if (nb.empty()) continue;
      std::sort(nb.begin(), nb.end());
      // both neighbours first (the short curve then lies inside the chain, not at an end where its direction would
      // make the chain's end look like a corner), then the one asking for the larger size
      std::vector<std::pair<double, std::vector<int>>> groups;  // (size, neighbours)
      if (nb.size() == 2 && nb[0].second != nb[1].second) groups.push_back({-nb[0].first, {nb[0].second, nb[1].second}});
      for (const auto& [negh, d] : nb) groups.push_back({-negh, {d}});
      for (const auto& [hn, group] : groups) {
        const double h = std::max(hn, len / std::max(1.0, targets(c).target));
        if (len >= fraction * h) continue;
        std::vector<int> members = flat(model, c);
        for (int d : group)
          for (int m : flat(model, d)) members.push_back(m);
        std::vector<std::vector<int>> old_members;
        std::vector<int> dropped;
        std::vector<int> touched = group;
        touched.push_back(c);
        for (int x : touched)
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
        targets.clear();
        again = true;
        break;
      }
      if (again) break;
    }
  }
  return made;
}

}  // namespace hexloom::surfmesh
