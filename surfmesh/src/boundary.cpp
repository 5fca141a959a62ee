#include "detail/boundary.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"

namespace hexloom::surfmesh::detail {

std::vector<BoundaryLoop> boundary_loops(const geom::Model& model, const ModelMesh& mesh, const SurfaceDomain& dom,
                                         int surface) {
  std::vector<BoundaryLoop> out;
  const bool periodic = dom.u_periodic() || dom.v_periodic();
  for (const auto& gl : model.surface_loops(surface)) {
    BoundaryLoop L;
    L.curves = gl;
    bool first = true;
    Vec2 prev;
    for (std::size_t k = 0; k < gl.size(); ++k) {
      const geom::CurveUse& cu = gl[k];
      auto it = mesh.curve_nodes.find(cu.curve);
      if (it == mesh.curve_nodes.end())
        throw MeshError(fmt::format("surface {}: curve {} is not meshed", surface, cu.curve));
      std::vector<NodeId> cn = it->second;
      if (!cu.forward) std::reverse(cn.begin(), cn.end());
      auto cv = model.curve_vertices(cu.curve);
      int v0 = cu.forward ? cv[0] : cv[1];
      const double len = model.curve_length(cu.curve);
      L.use_start.push_back(L.nodes.size());
      auto arc = [&](std::size_t idx) {
        if (idx == 0) return cu.forward ? 0.0 : len;
        if (idx + 1 == cn.size()) return cu.forward ? len : 0.0;
        return model.curve_length_at_point(cu.curve, mesh.position(cn[idx]));
      };
      for (std::size_t i = 0; i + 1 < cn.size(); ++i) {
        Vec3 p = mesh.position(cn[i]);
        Vec2 q;
        if (first) {
          q = dom.to2d(p);
          first = false;
        } else if (periodic && i > 0) {
          // unwrap through sub-samples of the curve so steps stay far below half a period
          double s0 = arc(i - 1), s1 = arc(i);
          Vec2 r = prev;
          for (int j = 1; j <= 4; ++j) r = dom.to2d_near(model.curve_point_at_length(cu.curve, s0 + (s1 - s0) * j / 4.0), r);
          q = r;
        } else {
          q = dom.to2d_near(p, prev);
        }
        prev = q;
        L.nodes.push_back(cn[i]);
        L.uv.push_back(q);
        L.use.push_back(static_cast<int>(k));
        L.vertex.push_back(i == 0 ? v0 : 0);
      }
      // unwrap the last interval of this curve as well, to carry continuity into the next curve
      if (periodic && cn.size() >= 2) {
        double s0 = arc(cn.size() - 2), s1 = arc(cn.size() - 1);
        Vec2 r = prev;
        for (int j = 1; j <= 4; ++j) r = dom.to2d_near(model.curve_point_at_length(cu.curve, s0 + (s1 - s0) * j / 4.0), r);
        prev = r;
      }
    }
    double a = 0;
    for (std::size_t i = 0; i < L.uv.size(); ++i) a += cross(L.uv[i], L.uv[(i + 1) % L.uv.size()]);
    L.signed_area = 0.5 * a;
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

std::vector<VertexType> loop_vertex_types(const geom::Model& model, int surface, const std::vector<geom::CurveUse>& loop,
                                          const SurfaceSpec* spec) {
  std::vector<VertexType> t;
  for (const auto& cu : loop) {
    auto cv = model.curve_vertices(cu.curve);
    int v = cu.forward ? cv[0] : cv[1];
    if (spec) {
      if (auto it = spec->vertex_types.find(v); it != spec->vertex_types.end()) {
        t.push_back(it->second);
        continue;
      }
    }
    t.push_back(vertex_type_from_angle(model.vertex_angle(surface, v)));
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
