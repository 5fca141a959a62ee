/// @file sample_surfaces.cpp
/// Closed quad meshes built in code (voxel blocks, irregular cube, O-grid cylinder).
#include "hexloom/weave/sample_surfaces.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::weave {

QuadMesh voxel_surface(int nx, int ny, int nz, const std::vector<bool>& cells, double h) {
  QuadMesh m;
  auto cell = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return false;
    return static_cast<bool>(cells[static_cast<std::size_t>(i + nx * (j + ny * k))]);
  };
  const std::size_t nn = static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1);
  std::vector<NodeId> id(nn);
  std::map<std::array<int, 3>, int> plane_id;  // built once, not a hot path
  auto node = [&](int i, int j, int k) {
    std::size_t g = static_cast<std::size_t>(i + (nx + 1) * (j + (ny + 1) * k));
    if (!id[g].valid()) id[g] = m.add_node(Vec3(i * h, j * h, k * h));
    return id[g];
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!cell(i, j, k)) continue;
        for (int f = 0; f < 6; ++f) {
          int ax = hexdesc::face_axis[f];
          // face f is on the + side when its nodes have param 1 along ax
          int side = hexdesc::node_param[hexdesc::face_nodes[f][0]][ax];
          int d[3] = {0, 0, 0};
          d[ax] = side ? 1 : -1;
          if (cell(i + d[0], j + d[1], k + d[2])) continue;
          Quad q;
          for (int c = 0; c < 4; ++c) {
            const auto& p = hexdesc::node_param[hexdesc::face_nodes[f][c]];
            q[c] = node(i + p[0], j + p[1], k + p[2]);
          }
          int coord = (ax == 0 ? i : ax == 1 ? j : k) + side;
          auto [it, ins] = plane_id.try_emplace({ax, side, coord}, static_cast<int>(plane_id.size()) + 1);
          m.add_quad(q, GeomRef::surface(it->second));
        }
      }
  return m;
}

QuadMesh brick_surface(int a, int b, int c, double h) {
  return voxel_surface(a, b, c, std::vector<bool>(static_cast<std::size_t>(a) * b * c, true), h);
}

QuadMesh l_block_surface(int n, int m) {
  int nx = 2 * n, ny = 2 * n;
  std::vector<bool> cells(static_cast<std::size_t>(nx) * ny * m, false);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) cells[static_cast<std::size_t>(i + nx * (j + ny * k))] = !(i >= n && j >= n);
  return voxel_surface(nx, ny, m, cells);
}

QuadMesh t_block_surface(int n, int m) {
  int nx = 3 * n, ny = 3 * n;
  std::vector<bool> cells(static_cast<std::size_t>(nx) * ny * m, false);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        cells[static_cast<std::size_t>(i + nx * (j + ny * k))] = (j >= 2 * n) || (i >= n && i < 2 * n);
  return voxel_surface(nx, ny, m, cells);
}

QuadMesh irregular_cube_surface(int n) {
  if (n < 4 || n % 2) throw MeshError("irregular_cube_surface: n must be even and >= 4");
  QuadMesh cube = brick_surface(n, n, n);
  // Collect quads per surface; on each face flip the edge between the two quads left and right of the centre
  // node, along the axis that rotates with the face index (so the six faces differ).
  std::vector<Quad> quads(cube.quads().begin(), cube.quads().end());
  std::vector<GeomRef> owners;
  for (QuadId q : id_range<QuadId>(cube.num_quads())) owners.push_back(cube.quad_owner(q));
  std::vector<bool> done(7, false);
  int count = 0;
  for (QuadId q : id_range<QuadId>(cube.num_quads())) {
    int s = cube.quad_owner(q).id;
    if (done[static_cast<std::size_t>(s)]) continue;
    // the centre node of this face: the node of the face's quads that is in 4 quads of this surface and is
    // the middle of the face (closest to the face centroid)
    Vec3 c;
    int nqs = 0;
    for (QuadId o : id_range<QuadId>(cube.num_quads()))
      if (cube.quad_owner(o).id == s) {
        for (NodeId v : cube.quad(o)) c += cube.position(v);
        nqs += 4;
      }
    c = c / nqs;
    NodeId centre;
    double best = 1e300;
    for (QuadId o : id_range<QuadId>(cube.num_quads()))
      if (cube.quad_owner(o).id == s)
        for (NodeId v : cube.quad(o))
          if (distance(cube.position(v), c) < best) best = distance(cube.position(v), c), centre = v;
    // pick the edge from the centre to a neighbour: the k-th (by node id order) edge, k = face counter
    std::vector<std::pair<NodeId, std::pair<int, int>>> cand;  // neighbour, (quad a, quad b)
    auto qs = cube.node_quads(centre);
    for (QuadId a : qs) {
      if (cube.quad_owner(a).id != s) continue;
      const Quad& qa = cube.quad(a);
      int ia = 0;
      while (qa[ia] != centre) ++ia;
      NodeId nb = qa[(ia + 1) % 4];  // edge centre->nb in a; the other quad has nb->centre
      for (QuadId b : qs)
        if (b != a) {
          const Quad& qb = cube.quad(b);
          int ib = 0;
          while (qb[ib] != centre) ++ib;
          if (qb[(ib + 3) % 4] == nb) cand.push_back({nb, {static_cast<int>(a.idx()), static_cast<int>(b.idx())}});
        }
    }
    std::sort(cand.begin(), cand.end(), [](auto& x, auto& y) { return x.first < y.first; });
    auto [nb, ab] = cand[static_cast<std::size_t>(count % static_cast<int>(cand.size()))];
    // hexagon: a = (centre, nb, x1, x2) and b = (nb?, ...): a has centre->nb, b has nb->centre
    Quad qa = quads[static_cast<std::size_t>(ab.first)], qb = quads[static_cast<std::size_t>(ab.second)];
    int ia = 0;
    while (qa[ia] != centre) ++ia;
    int ib = 0;
    while (qb[ib] != nb) ++ib;
    // qa = centre, nb, a2, a3 ; qb = nb, centre, b2, b3 ; hexagon boundary: nb a2 a3 centre b2 b3
    NodeId a2 = qa[(ia + 2) % 4], a3 = qa[(ia + 3) % 4], b2 = qb[(ib + 2) % 4], b3 = qb[(ib + 3) % 4];
    // re-split along a3-b3... hexagon in order: centre, b2, b3, nb, a2, a3 ; split along b2 - a2
    quads[static_cast<std::size_t>(ab.first)] = Quad{b2, b3, nb, a2};
    quads[static_cast<std::size_t>(ab.second)] = Quad{a2, a3, centre, b2};
    done[static_cast<std::size_t>(s)] = true;
    ++count;
  }
  QuadMesh out;
  for (NodeId v : id_range<NodeId>(cube.num_nodes())) out.add_node(cube.position(v));
  for (std::size_t i = 0; i < quads.size(); ++i) out.add_quad(quads[i], owners[i]);
  return out;
}

QuadMesh pillowed_patch_cube_surface(int n, int k) {
  if (k < 1 || k > n - 2 || (n - k) % 2)
    throw MeshError("pillowed_patch_cube_surface: need 1 <= k <= n - 2 and n - k even");
  QuadMesh cube = brick_surface(n, n, n);
  std::vector<Vec3> pos;
  for (NodeId v : id_range<NodeId>(cube.num_nodes())) pos.push_back(cube.position(v));
  std::vector<Quad> quads(cube.quads().begin(), cube.quads().end());
  std::vector<GeomRef> owners;
  for (QuadId q : id_range<QuadId>(cube.num_quads())) owners.push_back(cube.quad_owner(q));
  auto coord = [](const Vec3& p, int a) { return a == 0 ? p.x : a == 1 ? p.y : p.z; };
  const double mid = 0.5 * n, half = 0.5 * k;
  // the face's normal axis (all four nodes share that coordinate) and whether the quad is in the central patch
  std::vector<int> normal_axis(quads.size());
  std::vector<char> in(quads.size(), 0);
  for (std::size_t i = 0; i < quads.size(); ++i) {
    Vec3 c;
    for (NodeId v : quads[i]) c += pos[v.idx()];
    c = c / 4.0;
    for (int a = 0; a < 3; ++a)
      if (std::abs(coord(pos[quads[i][0].idx()], a) - coord(c, a)) < 1e-9) normal_axis[i] = a;
    bool inside = true;
    for (int a = 0; a < 3; ++a)
      if (a != normal_axis[i]) inside = inside && std::abs(coord(c, a) - mid) < half;
    in[i] = inside ? 1 : 0;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> by_edge;  // directed edge -> quad
  for (std::size_t i = 0; i < quads.size(); ++i)
    for (int e = 0; e < 4; ++e) by_edge[{quads[i][e].v, quads[i][(e + 1) % 4].v}] = i;
  // inner copies of the patch boundary nodes, a quarter cell towards the patch centre
  std::map<std::uint32_t, NodeId> copy;
  std::vector<std::pair<Quad, GeomRef>> ring;
  for (std::size_t i = 0; i < quads.size(); ++i) {
    if (!in[i]) continue;
    for (int e = 0; e < 4; ++e) {
      NodeId a = quads[i][e], b = quads[i][(e + 1) % 4];
      if (in[by_edge.at({b.v, a.v})]) continue;
      for (NodeId v : {a, b})
        if (!copy.count(v.v)) {
          Vec3 p = pos[v.idx()];
          double d[3] = {p.x, p.y, p.z};
          for (int ax = 0; ax < 3; ++ax)
            if (ax != normal_axis[i] && std::abs(std::abs(d[ax] - mid) - half) < 1e-9) d[ax] -= 0.25 * (d[ax] > mid ? 1 : -1);
          copy[v.v] = NodeId(static_cast<std::uint32_t>(pos.size()));
          pos.push_back(Vec3(d[0], d[1], d[2]));
        }
      ring.push_back({Quad{a, b, copy.at(b.v), copy.at(a.v)}, owners[i]});
    }
  }
  for (std::size_t i = 0; i < quads.size(); ++i)
    if (in[i])
      for (NodeId& v : quads[i])
        if (auto it = copy.find(v.v); it != copy.end()) v = it->second;
  QuadMesh out;
  for (const Vec3& p : pos) out.add_node(p);
  for (std::size_t i = 0; i < quads.size(); ++i) out.add_quad(quads[i], owners[i]);
  for (const auto& [q, o] : ring) out.add_quad(q, o);
  return out;
}

QuadMesh cylinder_surface(int k, int m, double radius, double height) {
  // cap: centre square of k*k quads (nodes (k+1)^2) at half radius, then a ring to the circle of 4k nodes.
  QuadMesh q;
  const int nring = 4 * k;
  // square boundary in counter-clockwise order, 4k nodes
  auto square_boundary = [&](int t, int& i, int& j) {
    int side = t / k, o = t % k;
    if (side == 0) { i = o; j = 0; }
    else if (side == 1) { i = k; j = o; }
    else if (side == 2) { i = k - o; j = k; }
    else { i = 0; j = k - o; }
  };
  std::vector<std::vector<NodeId>> circle(static_cast<std::size_t>(m + 1));
  for (int l = 0; l <= m; ++l)
    for (int t = 0; t < nring; ++t) {
      double a = 2 * std::numbers::pi * t / nring - 0.75 * std::numbers::pi;
      circle[static_cast<std::size_t>(l)].push_back(
          q.add_node(Vec3(radius * std::cos(a), radius * std::sin(a), height * l / m)));
    }
  for (int cap = 0; cap < 2; ++cap) {
    double z = cap ? height : 0.0;
    std::vector<NodeId> sq(static_cast<std::size_t>((k + 1) * (k + 1)));
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i <= k; ++i) {
        double s = 0.5 * radius / std::sqrt(2.0);
        sq[static_cast<std::size_t>(i + (k + 1) * j)] =
            q.add_node(Vec3(s * (2.0 * i / k - 1), s * (2.0 * j / k - 1), z));
      }
    auto S = [&](int i, int j) { return sq[static_cast<std::size_t>(i + (k + 1) * j)]; };
    const auto& C = circle[static_cast<std::size_t>(cap ? m : 0)];
    GeomRef owner = GeomRef::surface(cap ? 3 : 2);
    // outward normal: -z for the bottom cap, +z for the top; quads (i,j) counter-clockwise seen from +z
    auto add = [&](NodeId a, NodeId b, NodeId c, NodeId d) {
      if (cap) q.add_quad({a, b, c, d}, owner);
      else q.add_quad({a, d, c, b}, owner);
    };
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) add(S(i, j), S(i + 1, j), S(i + 1, j + 1), S(i, j + 1));
    for (int t = 0; t < nring; ++t) {
      int i0, j0, i1, j1;
      square_boundary(t, i0, j0);
      square_boundary((t + 1) % nring, i1, j1);
      add(S(i0, j0), C[static_cast<std::size_t>(t)], C[static_cast<std::size_t>((t + 1) % nring)], S(i1, j1));
    }
  }
  for (int l = 0; l < m; ++l)
    for (int t = 0; t < nring; ++t) {
      const auto& A = circle[static_cast<std::size_t>(l)];
      const auto& B = circle[static_cast<std::size_t>(l + 1)];
      std::size_t t1 = static_cast<std::size_t>((t + 1) % nring), t0 = static_cast<std::size_t>(t);
      q.add_quad({A[t0], A[t1], B[t1], B[t0]}, GeomRef::surface(1));
    }
  return q;
}

QuadMesh prism_surface(int k, int m) {
  QuadMesh q;
  // per level: centre, k corners, k midpoints (midpoint i between corner i and i+1)
  std::vector<NodeId> centre, corner, mid;
  auto C = [&](int l) { return centre[static_cast<std::size_t>(l)]; };
  auto K = [&](int l, int i) { return corner[static_cast<std::size_t>(l * k + ((i % k) + k) % k)]; };
  auto M = [&](int l, int i) { return mid[static_cast<std::size_t>(l * k + ((i % k) + k) % k)]; };
  for (int l = 0; l <= m; ++l) {
    double z = l;
    centre.push_back(q.add_node(Vec3(0, 0, z)));
    for (int i = 0; i < k; ++i) {
      double a = 2 * std::numbers::pi * i / k;
      corner.push_back(q.add_node(Vec3(std::cos(a), std::sin(a), z)));
    }
    for (int i = 0; i < k; ++i) {
      double a = 2 * std::numbers::pi * i / k, b = 2 * std::numbers::pi * (i + 1) / k;
      mid.push_back(q.add_node(Vec3(0.5 * (std::cos(a) + std::cos(b)), 0.5 * (std::sin(a) + std::sin(b)), z)));
    }
  }
  for (int i = 0; i < k; ++i) {
    // top cap (+z, counter-clockwise seen from above): corner i, mid i, centre, mid i-1
    q.add_quad({K(m, i), M(m, i), C(m), M(m, i - 1)}, GeomRef::surface(2));
    q.add_quad({K(0, i), M(0, i - 1), C(0), M(0, i)}, GeomRef::surface(1));
  }
  for (int l = 0; l < m; ++l)
    for (int i = 0; i < k; ++i) {
      q.add_quad({K(l, i), M(l, i), M(l + 1, i), K(l + 1, i)},
                 GeomRef::surface(3 + i));
      q.add_quad({M(l, i), K(l, i + 1), K(l + 1, i + 1), M(l + 1, i)}, GeomRef::surface(3 + i));
    }
  return q;
}

QuadMesh rotated(const QuadMesh& m, const std::array<double, 3>& axis, double degrees,
                 const std::array<double, 3>& shift) {
  Vec3 k = normalized(Vec3(axis[0], axis[1], axis[2]));
  double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  QuadMesh out;
  for (NodeId v : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(v);
    Vec3 r = p * c + cross(k, p) * s + k * (dot(k, p) * (1 - c));
    out.add_node(r + Vec3(shift[0], shift[1], shift[2]), m.node_owner(v));
  }
  for (QuadId q : id_range<QuadId>(m.num_quads())) out.add_quad(m.quad(q), m.quad_owner(q));
  return out;
}

QuadMesh resplit_quad_pair(const QuadMesh& m, const Vec3& pa, const Vec3& pb) {
  auto find = [&](const Vec3& p) {
    for (NodeId n : id_range<NodeId>(m.num_nodes()))
      if (norm(m.position(n) - p) < 1e-9) return n;
    throw MeshError(fmt::format("resplit_quad_pair: no node at ({}, {}, {})", p.x, p.y, p.z));
  };
  const NodeId centre = find(pa), mid = find(pb);
  std::vector<QuadId> pair;
  for (QuadId q : id_range<QuadId>(m.num_quads())) {
    const Quad& n = m.quad(q);
    if (std::count(n.begin(), n.end(), centre) && std::count(n.begin(), n.end(), mid)) pair.push_back(q);
  }
  if (pair.size() != 2) throw MeshError(fmt::format("resplit_quad_pair: edge n{}-n{} is in {} quads", centre.v, mid.v, pair.size()));
  // the hexagon bounding the two quads, in their orientation: qa has the edge centre -> mid, qc mid -> centre
  auto at = [](const Quad& q, NodeId n) { return static_cast<int>(std::find(q.begin(), q.end(), n) - q.begin()); };
  QuadId qa = pair[0], qc = pair[1];
  if (m.quad(qa)[(at(m.quad(qa), centre) + 1) % 4] != mid) std::swap(qa, qc);
  const Quad a = m.quad(qa), c = m.quad(qc);
  const int ia = at(a, centre), ic = at(c, centre);
  const std::array<NodeId, 6> hexagon{mid, a[(ia + 2) % 4], a[(ia + 3) % 4], centre, c[(ic + 1) % 4], c[(ic + 2) % 4]};
  QuadMesh out;
  for (NodeId n : id_range<NodeId>(m.num_nodes())) out.add_node(m.position(n), m.node_owner(n));
  Vec3 p;
  for (NodeId n : hexagon) p += m.position(n);
  const NodeId w = out.add_node(p / 6.0, m.node_owner(centre));
  for (QuadId q : id_range<QuadId>(m.num_quads()))
    if (q != qa && q != qc) out.add_quad(m.quad(q), m.quad_owner(q));
  for (int k = 0; k < 3; ++k)
    out.add_quad({w, hexagon[(3 + 2 * k) % 6], hexagon[(4 + 2 * k) % 6], hexagon[(5 + 2 * k) % 6]}, m.quad_owner(qa));
  return out;
}

}  // namespace hexloom::weave
