/// @file corner_marks.cpp
/// Geometric corner marks, Tautges, Blacker & Mitchell 1996, section 3 (Rule 1) and the co-planarity footnote.
#include "hexloom/weave/corner_marks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "hexloom/core/error.hpp"

namespace hexloom::weave {

namespace {
Vec3 quad_normal(const QuadMesh& m, QuadId q) {
  const Quad& n = m.quad(q);
  return normalized(cross(m.position(n[2]) - m.position(n[0]), m.position(n[3]) - m.position(n[1])));
}
Vec3 quad_centroid(const QuadMesh& m, QuadId q) {
  Vec3 c;
  for (NodeId n : m.quad(q)) c += m.position(n);
  return c * 0.25;
}
}  // namespace

std::vector<std::array<double, 4>> dihedral_angles(const QuadMesh& surface) {
  std::vector<std::array<double, 4>> out(surface.num_quads());
  for (QuadId q : id_range<QuadId>(surface.num_quads())) {
    Vec3 n1 = quad_normal(surface, q);
    for (int k = 0; k < 4; ++k) {
      EdgeId e = surface.quad_edge(q, k);
      auto qs = surface.edge_quads(e);
      if (qs.size() != 2)
        throw MeshError(fmt::format("weave: edge {} of quad {} is in {} quads (need a closed surface)", e.v, q.v,
                                    qs.size()));
      QuadId o = qs[0] == q ? qs[1] : qs[0];
      Vec3 n2 = quad_normal(surface, o);
      double c = std::clamp(dot(n1, n2), -1.0, 1.0);
      double bend = std::acos(c) * 180.0 / std::numbers::pi;
      const Quad& qn = surface.quad(q);
      Vec3 mid = (surface.position(qn[k]) + surface.position(qn[(k + 1) % 4])) * 0.5;
      double side = dot(n1, quad_centroid(surface, o) - mid);
      out[q.idx()][k] = side <= 0 ? 180.0 - bend : 180.0 + bend;
    }
  }
  return out;
}

std::vector<std::array<bool, 4>> corner_marks(const QuadMesh& surface, double corner_angle_deg) {
  auto ang = dihedral_angles(surface);
  std::vector<std::array<bool, 4>> out(ang.size());
  for (std::size_t q = 0; q < ang.size(); ++q)
    for (int k = 0; k < 4; ++k) out[q][k] = ang[q][k] < corner_angle_deg - 1e-6;  // exact-threshold angles: no mark, in every frame
  return out;
}

}  // namespace hexloom::weave
