/// Paving a whole sphere as two domes that share the equator (see detail/sphere_pave.hpp).
#include "detail/sphere_pave.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numbers>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"

namespace hexloom::surfmesh::detail {
namespace {

/// The equator as the boundary loop of the dome about `pole` (counter-clockwise in its domain).
BoundaryLoop dome_loop(const SurfaceDomain& cap, const ModelMesh& mesh, const std::vector<NodeId>& ring) {
  BoundaryLoop L;
  for (NodeId n : ring) {
    L.nodes.push_back(n);
    L.uv.push_back(cap.to2d(mesh.position(n)));
  }
  L.signed_area = signed_area(L.uv);
  if (L.signed_area < 0) {
    std::reverse(L.nodes.begin() + 1, L.nodes.end());
    std::reverse(L.uv.begin() + 1, L.uv.end());
    L.signed_area = -L.signed_area;
  }
  L.use.assign(L.nodes.size(), 0);
  L.vertex.assign(L.nodes.size(), 0);
  L.use_start = {0};
  return L;
}

}  // namespace

int sphere_equator_nodes(double radius, double size) {
  const double n = 2 * std::numbers::pi * radius / std::max(size, 1e-12 * radius);
  return std::max(18, 2 * static_cast<int>(std::lround(0.5 * n)));
}

std::vector<Quad> pave_whole_sphere(const SurfaceDomain& dom, ModelMesh& mesh, int n_equator, const Vec3& pole,
                                    PaveMethod* used) {
  const int s = dom.surface();
  if (n_equator < 18 || n_equator % 2 != 0)
    throw MeshError(fmt::format("pave surface {}: the equator of the sphere needs an even node count >= 18, got {}", s,
                                n_equator));
  const Vec3 axis = normalized(pole);
  const Vec3 t = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(t, axis)), e2 = cross(axis, e1);
  const Vec3 c = dom.sphere_center();
  const double R = dom.sphere_radius();
  std::vector<NodeId> ring;
  ring.reserve(n_equator);
  for (int k = 0; k < n_equator; ++k) {
    const double phi = 2 * std::numbers::pi * k / n_equator;
    ring.push_back(mesh.add_node(c + (e1 * std::cos(phi) + e2 * std::sin(phi)) * R, GeomRef::surface(s)));
  }
  // the north dome is paved; the south dome is its mirror image through the equator's plane (the two
  // domes are congruent and share the ring), so the sphere's quad count is twice the dome's: even
  const SurfaceDomain cap = dom.sphere_cap(axis, true);
  const BoundaryLoop L = dome_loop(cap, mesh, ring);
  PaveOptions opt = default_pave_options();
  opt.front.match_parity = false;
  PaveMethod method = PaveMethod::None;
  const std::size_t first_new = mesh.num_nodes();
  std::vector<Quad> quads = pave_loops(cap, mesh, {L}, 2 * std::numbers::pi * R / n_equator, opt, &method);
  const std::size_t last_new = mesh.num_nodes();
  // in 3-D an edge between two ring nodes that are not neighbours on the ring is a chord through the
  // sphere, not a path on the dome (a closure of a small loop could make one; >= 18 ring nodes prevents it)
  std::map<NodeId, int> ring_pos;
  for (int k = 0; k < n_equator; ++k) ring_pos[ring[k]] = k;
  for (const Quad& q : quads)
    for (int k = 0; k < 4; ++k) {
      auto a = ring_pos.find(q[k]), b = ring_pos.find(q[(k + 1) % 4]);
      if (a == ring_pos.end() || b == ring_pos.end()) continue;
      const int d = std::abs(a->second - b->second);
      if (d != 1 && d != n_equator - 1)
        throw MeshError(fmt::format("pave surface {}: the dome mesh joins two equator nodes across the dome", s));
    }
  std::vector<NodeId> mirror(last_new - first_new);
  for (std::size_t i = first_new; i < last_new; ++i) {
    const Vec3 p = mesh.position(NodeId(static_cast<std::uint32_t>(i)));
    const Vec3 q = p - axis * (2 * dot(p - c, axis));
    mirror[i - first_new] = mesh.add_node(c + normalized(q - c) * R, GeomRef::surface(s));
  }
  auto image = [&](NodeId n) {
    return n.idx() >= first_new && n.idx() < last_new ? mirror[n.idx() - first_new] : n;
  };
  const std::size_t dome = quads.size();
  for (std::size_t k = 0; k < dome; ++k) {
    const Quad q = quads[k];
    quads.push_back({image(q[0]), image(q[3]), image(q[2]), image(q[1])});  // mirrored: reversed
  }
  log::info("surfmesh", "pave surface {}: whole sphere as two domes on a {}-node equator, {} quads ({})", s, n_equator,
            quads.size(), to_string(method));
  record_pave_method(s, method);
  if (used) *used = method;
  return quads;
}

}  // namespace hexloom::surfmesh::detail
