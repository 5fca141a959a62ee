#include "detail/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"

namespace hexloom::surfmesh::detail {

Vec2 use_point(const geom::Model& model, const SurfaceDomain& dom, int surface, const DomainUse& u, double t) {
  if (dom.planar() || dom.sphere() || dom.projected()) return dom.to2d(model.curve_point(u.curve, t));
  auto uv = model.curve_uv_on_surface(u.curve, surface, t, u.side);
  return dom.uv_to2d(uv[0], uv[1]) + u.shift;
}

std::vector<Vec2> use_polyline(const geom::Model& model, const SurfaceDomain& dom, int surface, const DomainUse& u,
                               const std::vector<double>& t) {
  std::vector<Vec2> out;
  if (t.empty()) return out;
  out.push_back(use_point(model, dom, surface, u, t[0]));
  const double pu = dom.u_periodic() ? dom.u_period_2d() : 0, pv = dom.v_periodic() ? dom.v_period_2d() : 0;
  auto near = [&](Vec2 q, Vec2 ref) {
    if (pu > 0) q.x += pu * std::round((ref.x - q.x) / pu);
    if (pv > 0) q.y += pv * std::round((ref.y - q.y) / pv);
    return q;
  };
  for (std::size_t i = 1; i < t.size(); ++i) {
    Vec2 r = out.back();
    if (pu > 0 || pv > 0)  // unwrap through sub-samples: pcurve values may be wrapped into the period
      for (int j = 1; j < 4; ++j) r = near(use_point(model, dom, surface, u, t[i - 1] + (t[i] - t[i - 1]) * j / 4.0), r);
    out.push_back(near(use_point(model, dom, surface, u, t[i]), r));
  }
  return out;
}

namespace {

/// Parameters from the start to the end of a use (9 samples).
std::vector<double> use_params(const std::array<double, 2>& r, bool forward) {
  std::vector<double> t(9);
  for (int j = 0; j <= 8; ++j) t[j] = r[0] + (r[1] - r[0]) * j / 8.0;
  if (!forward) std::reverse(t.begin(), t.end());
  return t;
}

double angle_ccw(Vec2 from, Vec2 to) {
  double a = std::atan2(cross(from, to), dot(from, to));
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

int use_start_vertex(const geom::Model& model, const geom::CurveUse& cu) {
  const auto cv = model.curve_vertices(cu.curve);
  return cu.forward ? cv[0] : cv[1];
}
int use_end_vertex(const geom::Model& model, const geom::CurveUse& cu) {
  const auto cv = model.curve_vertices(cu.curve);
  return cu.forward ? cv[1] : cv[0];
}

/// Sphere faces: seams are interior lines of the azimuthal domain, so they are taken out of the loops. A wire
/// that ran through a seam (a spherical zone: circle, seam, circle, seam back) then falls apart into the
/// chains between its seam uses, which are joined end to start by their vertices into closed loops (the zone's
/// two circles). The loop of largest area in the domain comes first (the outer one; the domain is centred on
/// the face's mean direction).
std::vector<std::vector<geom::CurveUse>> sphere_loops(const geom::Model& model, const SurfaceDomain& dom,
                                                      const std::vector<std::vector<geom::CurveUse>>& gloops) {
  std::vector<std::vector<geom::CurveUse>> chains, out;
  for (const auto& gl : gloops) {
    const std::size_t n = gl.size();
    std::size_t first = n;  // the first use after a seam use
    for (std::size_t k = 0; k < n && first == n; ++k)
      if (model.curve_is_seam(gl[k].curve)) first = (k + 1) % n;
    if (first == n) {
      chains.push_back(gl);
      continue;
    }
    std::vector<geom::CurveUse> cur;
    for (std::size_t j = 0; j < n; ++j) {
      const geom::CurveUse& cu = gl[(first + j) % n];
      if (model.curve_is_seam(cu.curve)) {
        if (!cur.empty()) chains.push_back(std::move(cur));
        cur.clear();
      } else {
        cur.push_back(cu);
      }
    }
    if (!cur.empty()) chains.push_back(std::move(cur));
  }
  // join open chains end to start
  std::vector<char> used(chains.size(), 0);
  for (std::size_t i = 0; i < chains.size(); ++i) {
    if (used[i]) continue;
    used[i] = 1;
    std::vector<geom::CurveUse> loop = chains[i];
    for (bool grown = true; grown && use_end_vertex(model, loop.back()) != use_start_vertex(model, loop.front());) {
      grown = false;
      for (std::size_t j = 0; j < chains.size() && !grown; ++j)
        if (!used[j] && use_start_vertex(model, chains[j].front()) == use_end_vertex(model, loop.back())) {
          loop.insert(loop.end(), chains[j].begin(), chains[j].end());
          used[j] = 1;
          grown = true;
        }
    }
    out.push_back(std::move(loop));
  }
  auto area = [&](const std::vector<geom::CurveUse>& loop) {
    std::vector<Vec2> poly;
    for (const auto& cu : loop) {
      const auto r = model.curve_parameter_range(cu.curve);
      for (double t : use_params(r, cu.forward)) poly.push_back(dom.to2d(model.curve_point(cu.curve, t)));
    }
    return std::abs(signed_area(poly));
  };
  std::vector<double> a;
  for (const auto& l : out) a.push_back(area(l));
  if (!out.empty()) {
    const std::size_t big = static_cast<std::size_t>(std::max_element(a.begin(), a.end()) - a.begin());
    std::swap(out[0], out[big]);
  }
  return out;
}

}  // namespace

std::vector<DomainLoop> domain_loops(const geom::Model& model, const SurfaceDomain& dom, int surface) {
  std::vector<DomainLoop> out;
  if (dom.closed_ovoid()) return out;  // its loop is only the seam: nothing bounds the face (cubed_sphere meshes it)
  auto gloops = model.surface_loops(surface);
  if (dom.sphere()) gloops = sphere_loops(model, dom, gloops);
  Vec2 outer_lo{0, 0}, outer_hi{0, 0};  // the outer loop's box in the domain
  for (std::size_t li = 0; li < gloops.size(); ++li) {
    const auto& gl = gloops[li];
    const std::size_t n = gl.size();
    // free direction bits: closed curves (a seam used twice counts once; its second use is opposite)
    std::vector<int> var(n, -1);
    std::vector<int> first_use(n, -1);
    int nvar = 0;
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t j = 0; j < k; ++j)
        if (gl[j].curve == gl[k].curve) first_use[k] = static_cast<int>(j);
      if (first_use[k] < 0 && model.curve_is_closed(gl[k].curve)) var[k] = nvar++;
    }
    nvar = std::min(nvar, 10);
    std::vector<std::array<double, 2>> range(n);
    double scale = 0;
    for (std::size_t k = 0; k < n; ++k) {
      range[k] = model.curve_parameter_range(gl[k].curve);
      scale += model.curve_length(gl[k].curve);
    }
    const double tol = 1e-5 * scale + 1e-12;
    const double pu = dom.u_periodic() ? dom.u_period_2d() : 0, pv = dom.v_periodic() ? dom.v_period_2d() : 0;
    auto nearest_shift = [&](Vec2 from, Vec2 to) {  // shift for `from` to land closest to `to`
      Vec2 d{0, 0};
      if (pu > 0) d.x = pu * std::round((to.x - from.x) / pu);
      if (pv > 0) d.y = pv * std::round((to.y - from.y) / pv);
      return d;
    };
    bool closed = false;
    DomainLoop best;
    for (int combo = 0; combo < (1 << nvar) && !closed; ++combo) {
      DomainLoop L;
      Vec2 start, prev;
      double err = 0;
      for (std::size_t k = 0; k < n; ++k) {
        DomainUse u;
        u.curve = gl[k].curve;
        if (first_use[k] >= 0) u.forward = !L.uses[first_use[k]].forward;
        else if (var[k] >= 0 && var[k] < nvar) u.forward = ((combo >> var[k]) & 1) ? !gl[k].forward : gl[k].forward;
        else u.forward = gl[k].forward;
        auto t = use_params(range[k], u.forward);
        // pick the pcurve side (and period shift) continuing the previous use
        double best_d = 1e300;
        DomainUse pick = u;
        for (bool side : {gl[k].forward == u.forward, gl[k].forward != u.forward}) {
          // the second use of a seam runs on the other pcurve (at a cone apex both sides start at the
          // same point, so distance alone cannot tell)
          if (first_use[k] >= 0 && model.curve_is_seam(u.curve) && side == L.uses[first_use[k]].side) continue;
          DomainUse c = u;
          c.side = side;
          c.shift = {};
          Vec2 p0 = use_point(model, dom, surface, c, t.front());
          if (k > 0) c.shift = nearest_shift(p0, prev);
          double d = k > 0 ? norm(p0 + c.shift - prev) : 0;
          if (d < best_d - tol) best_d = d, pick = c;
          if (!model.curve_is_seam(u.curve)) break;
        }
        if (k > 0) err = std::max(err, best_d);
        auto poly_k = use_polyline(model, dom, surface, pick, t);
        Vec2 p1 = poly_k.back();
        if (k == 0) start = poly_k.front();
        prev = p1;
        L.uses.push_back(pick);
      }
      err = std::max(err, norm(prev - start));
      if (err < tol) closed = true;
      if (closed || combo == 0) best = L;
    }
    if (!closed)
      throw MeshError(fmt::format("surface {}: loop {} does not close in the parameter domain", surface, li + 1));
    DomainLoop& L = best;
    // signed area from samples; orientation: outer loop positive, holes negative
    std::vector<Vec2> poly;
    for (std::size_t k = 0; k < n; ++k) {
      auto t = use_params(range[k], L.uses[k].forward);
      auto pk = use_polyline(model, dom, surface, L.uses[k], t);
      poly.insert(poly.end(), pk.begin(), pk.end() - 1);
    }
    L.signed_area = signed_area(poly);
    // on a periodic face each loop is placed on its own: move a hole by whole periods into the outer loop's range
    // (a keyway's opening on a shaft came out one period away from the outer loop, and the indirect method meshed
    // the slot while the hole's loop sat outside the face)
    if (li == 0) {
      outer_lo = {1e300, 1e300}, outer_hi = {-1e300, -1e300};
      for (const Vec2& q : poly)
        outer_lo = {std::min(outer_lo.x, q.x), std::min(outer_lo.y, q.y)},
        outer_hi = {std::max(outer_hi.x, q.x), std::max(outer_hi.y, q.y)};
    } else if ((pu > 0 || pv > 0) && !poly.empty()) {
      Vec2 c{0, 0};
      for (const Vec2& q : poly) c += q * (1.0 / static_cast<double>(poly.size()));
      const Vec2 mid = (outer_lo + outer_hi) * 0.5;
      Vec2 d{0, 0};
      if (pu > 0) d.x = pu * std::round((mid.x - c.x) / pu);
      if (pv > 0) d.y = pv * std::round((mid.y - c.y) / pv);
      if (d.x != 0 || d.y != 0) {
        for (auto& u : L.uses) u.shift += d;
        for (auto& q : poly) q += d;
      }
    }
    if ((L.signed_area > 0) != (li == 0)) {
      std::reverse(L.uses.begin(), L.uses.end());
      for (auto& u : L.uses) u.forward = !u.forward;
      L.signed_area = -L.signed_area;
    }
    // interior angles at the start of each use
    L.angle.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const DomainUse& in = L.uses[(k + n - 1) % n];
      const DomainUse& outu = L.uses[k];
      auto rin = model.curve_parameter_range(in.curve), rout = model.curve_parameter_range(outu.curve);
      double din = 1e-3 * (rin[1] - rin[0]), dout = 1e-3 * (rout[1] - rout[0]);
      double tin = in.forward ? rin[1] : rin[0], tout = outu.forward ? rout[0] : rout[1];
      auto pin = use_polyline(model, dom, surface, in, {in.forward ? tin - din : tin + din, tin});
      auto pout = use_polyline(model, dom, surface, outu, {tout, outu.forward ? tout + dout : tout - dout});
      Vec2 ein = pin[1] - pin[0], eout = pout[1] - pout[0];
      L.angle[k] = angle_ccw(eout, ein * -1.0);
    }
    out.push_back(std::move(L));
  }
  return out;
}

std::vector<BoundaryLoop> boundary_loops(const geom::Model& model, const ModelMesh& mesh, const SurfaceDomain& dom,
                                         int surface, const std::vector<DomainLoop>& dloops) {
  std::vector<BoundaryLoop> out;
  for (const DomainLoop& dl : dloops) {
    BoundaryLoop L;
    for (std::size_t k = 0; k < dl.uses.size(); ++k) {
      const DomainUse& u = dl.uses[k];
      L.curves.push_back({u.curve, u.forward});
      auto it = mesh.curve_nodes.find(u.curve);
      if (it == mesh.curve_nodes.end())
        throw MeshError(fmt::format("surface {}: curve {} is not meshed", surface, u.curve));
      std::vector<NodeId> cn = it->second;
      const auto range = model.curve_parameter_range(u.curve);
      std::vector<double> t(cn.size());
      for (std::size_t i = 0; i < cn.size(); ++i)
        t[i] = i == 0 ? range[0] : i + 1 == cn.size() ? range[1] : model.curve_parameter(u.curve, mesh.position(cn[i]));
      if (!u.forward) {
        std::reverse(cn.begin(), cn.end());
        std::reverse(t.begin(), t.end());
      }
      auto cv = model.curve_vertices(u.curve);
      int v0 = u.forward ? cv[0] : cv[1];
      L.use_start.push_back(L.nodes.size());
      std::vector<Vec2> pts;
      if (!dom.planar() && !dom.sphere() && !dom.projected()) pts = use_polyline(model, dom, surface, u, t);
      for (std::size_t i = 0; i + 1 < cn.size(); ++i) {
        L.nodes.push_back(cn[i]);
        L.uv.push_back(pts.empty() ? dom.to2d(mesh.position(cn[i])) : pts[i]);
        L.use.push_back(static_cast<int>(k));
        L.vertex.push_back(i == 0 ? v0 : 0);
      }
    }
    L.signed_area = signed_area(L.uv);
    out.push_back(std::move(L));
  }
  return out;
}

VertexType vertex_type_from_angle(double a) {
  const double d = a * 180.0 / std::numbers::pi;
  if (d < 135) return VertexType::End;
  if (d < 225) return VertexType::Side;
  if (d < 315) return VertexType::Corner;
  return VertexType::Reversal;
}

int vertex_turn(VertexType t) {
  switch (t) {
    case VertexType::End: return 1;
    case VertexType::Side: return 0;
    case VertexType::Corner: return -1;
    case VertexType::Reversal: return -2;
  }
  return 0;
}

std::vector<VertexType> loop_vertex_types(const geom::Model& model, const DomainLoop& loop, const SurfaceSpec* spec) {
  std::vector<VertexType> t;
  for (std::size_t k = 0; k < loop.uses.size(); ++k) {
    const DomainUse& u = loop.uses[k];
    auto cv = model.curve_vertices(u.curve);
    int v = u.forward ? cv[0] : cv[1];
    if (spec) {
      if (auto it = spec->vertex_types.find(v); it != spec->vertex_types.end()) {
        t.push_back(it->second);
        continue;
      }
    }
    t.push_back(vertex_type_from_angle(loop.angle[k]));
  }
  return t;
}

std::vector<int> loop_directions(const std::vector<VertexType>& types) {
  int sum = 0, first_end = -1;
  for (std::size_t i = 0; i < types.size(); ++i) {
    sum += vertex_turn(types[i]);
    if (first_end < 0 && types[i] == VertexType::End) first_end = static_cast<int>(i);
  }
  if (sum != 4 || first_end < 0) return {};
  const int n = static_cast<int>(types.size());
  std::vector<int> dir(n);
  int d = 0;
  for (int k = 0; k < n; ++k) {
    int i = (first_end + k) % n;
    if (k > 0) d = ((d + vertex_turn(types[i])) % 4 + 4) % 4;
    dir[i] = d;
  }
  return dir;
}

}  // namespace hexloom::surfmesh::detail
