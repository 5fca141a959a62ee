// `volume <v> scheme tetprimitive`: CUBIT's hex primitive of a volume bounded by four three-sided surfaces (a tet, a
// sphere octant). Each surface is meshed by the triangle primitive (its centroid joined to the midpoints of its three
// curves: three mapped patches), and the volume by the tet primitive (its centre joined to the four surface centroids
// and the six curve midpoints: four mapped corner blocks), the dicing of a triangle into three quads and of a tet into
// four hexes (docs/fill.md) made structured: with 2n intervals on every curve, each patch is n x n quads and each
// block n x n x n hexes (4 hexes at the minimum, 2 intervals per curve). Interior nodes by transfinite interpolation
// from the surfaces; surface nodes projected onto their surface.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "named_schemes.hpp"
#include "structured.hpp"

namespace hexloom::volmesh::detail {

namespace {

/// Integer barycentric coordinates (scaled by 12 n^3) of a node of the tet primitive: the same key whichever block
/// or surface patch reaches it.
using Key = std::array<long long, 4>;

struct Tet {
  std::array<int, 4> vertex{};             ///< geometry vertices, sorted
  std::map<std::pair<int, int>, int> edge;  ///< (a, b) vertex slots a < b -> curve
  std::array<int, 4> face{};               ///< face[s] = the surface opposite vertex slot s
  int n = 1;                               ///< half the interval count of every curve
};

/// Block of vertex slot `a`: axes toward the other three slots in increasing order.
std::array<int, 3> others(int a) {
  std::array<int, 3> o{};
  int k = 0;
  for (int s = 0; s < 4; ++s)
    if (s != a) o[static_cast<std::size_t>(k++)] = s;
  return o;
}

/// Key of node (idx[0], idx[1], idx[2]) of the corner block of slot `a` (idx along the axes toward others(a)).
Key block_key(int a, const std::array<int, 3>& idx, int n) {
  const std::array<int, 3> o = others(a);
  Key key{0, 0, 0, 0};
  // the block's corners in barycentric coordinates times 12: the vertex, three midpoints, three face centroids, centre
  for (int bx = 0; bx < 2; ++bx)
    for (int by = 0; by < 2; ++by)
      for (int bz = 0; bz < 2; ++bz) {
        const std::array<int, 3> bits{bx, by, bz};
        long long w = 1;
        for (int d = 0; d < 3; ++d) w *= bits[static_cast<std::size_t>(d)] ? idx[static_cast<std::size_t>(d)] : n - idx[static_cast<std::size_t>(d)];
        const int ones = bx + by + bz;
        const long long share = 12 / (ones + 1);  // 12, 6, 4, 3
        key[static_cast<std::size_t>(a)] += w * share;
        for (int d = 0; d < 3; ++d)
          if (bits[static_cast<std::size_t>(d)]) key[static_cast<std::size_t>(o[static_cast<std::size_t>(d)])] += w * share;
      }
  return key;
}

struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (long long v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

/// The nodes of curve c from vertex `from` to its other end.
std::vector<NodeId> chain(const geom::Model& model, const ModelMesh& mesh, int c, int from) {
  std::vector<NodeId> nodes = mesh.curve_nodes.at(c);
  if (model.curve_vertices(c)[0] != from) std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

/// Check the topology and label the vertices, curves and faces. @throw MeshError saying what the volume has.
Tet label(const geom::Model& model, int v) {
  const std::vector<int> surfs = model.volume_surfaces(v);
  const std::vector<int> verts = model.volume_vertices(v);
  const std::vector<int> curves = model.volume_curves(v);
  std::string why;
  if (surfs.size() != 4)
    why = fmt::format("it has {} surfaces", surfs.size());
  for (int f : surfs) {
    if (!why.empty()) break;
    const auto loops = model.surface_loops(f);
    if (loops.size() != 1 || loops[0].size() != 3)
      why = fmt::format("surface {} has {} loop{} of {} curves", f, loops.size(), loops.size() == 1 ? "" : "s",
                        loops.empty() ? 0 : loops[0].size());
  }
  if (why.empty() && (verts.size() != 4 || curves.size() != 6))
    why = fmt::format("it has {} vertices and {} curves", verts.size(), curves.size());
  Tet t;
  if (why.empty()) {
    std::copy(verts.begin(), verts.end(), t.vertex.begin());
    auto slot = [&](int vert) {
      return static_cast<int>(std::find(t.vertex.begin(), t.vertex.end(), vert) - t.vertex.begin());
    };
    for (int c : curves) {
      auto cv = model.curve_vertices(c);
      int a = slot(cv[0]), b = slot(cv[1]);
      if (a == b || a == 4 || b == 4 || t.edge.count({std::min(a, b), std::max(a, b)})) {
        why = fmt::format("curve {} does not join two of its vertices once", c);
        break;
      }
      t.edge[{std::min(a, b), std::max(a, b)}] = c;
    }
    for (int f : surfs) {
      if (!why.empty()) break;
      std::vector<int> fv = model.surface_vertices(f);
      if (fv.size() != 3) {
        why = fmt::format("surface {} has {} vertices", f, fv.size());
        break;
      }
      int missing = 0 + 1 + 2 + 3;
      for (int x : fv) missing -= slot(x);
      t.face[static_cast<std::size_t>(missing)] = f;
    }
    if (why.empty()) {
      std::array<int, 4> sorted = t.face;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) why = "two of its surfaces have the same vertices";
    }
  }
  if (!why.empty())
    throw MeshError(fmt::format("volume {}: scheme tetprimitive needs a volume bounded by four three-sided surfaces "
                                "(4 vertices, 6 curves), like a tet or a sphere octant; {}",
                                v, why));
  return t;
}

/// The same even interval count 2n on the six curves: fixed by curves already meshed, else from the curves' sizes.
int choose_half_intervals(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs, int v,
                          const Tet& t) {
  std::optional<std::pair<int, int>> fixed;  // (curve, count)
  double sum = 0;
  for (auto [e, c] : t.edge) {
    if (auto it = mesh.curve_nodes.find(c); it != mesh.curve_nodes.end()) {
      const int k = static_cast<int>(it->second.size()) - 1;
      if (k % 2 != 0)
        throw MeshError(fmt::format("volume {}: scheme tetprimitive needs an even interval count on every curve; curve "
                                    "{} is meshed with {}",
                                    v, c, k));
      if (fixed && fixed->second != k)
        throw MeshError(fmt::format("volume {}: scheme tetprimitive needs the same interval count on its six curves; "
                                    "curve {} is meshed with {} and curve {} with {}",
                                    v, fixed->first, fixed->second, c, k));
      fixed = std::pair{c, k};
    }
    if (auto it = specs.curves.find(c); !mesh.curve_nodes.count(c) && it != specs.curves.end() && it->second.hard &&
                                        it->second.intervals) {
      const int k = *it->second.intervals;
      if (k % 2 != 0 || (fixed && fixed->second != k))
        throw MeshError(fmt::format("volume {}: scheme tetprimitive needs the same even interval count on its six "
                                    "curves; curve {} has the hard count {}{}",
                                    v, c, k, fixed ? fmt::format(" and curve {} {}", fixed->first, fixed->second) : ""));
      fixed = std::pair{c, k};
    }
    sum += surfmesh::curve_target(model, mesh, specs, c).target;
  }
  if (fixed) return fixed->second / 2;
  return std::max(1, static_cast<int>(std::lround(sum / 6.0 / 2.0)));
}

/// Mesh surface `f` (opposite slot `s`) by the triangle primitive from its curves' nodes.
void triprimitive_surface(const geom::Model& model, ModelMesh& mesh, const Tet& t, int s) {
  const int f = t.face[static_cast<std::size_t>(s)];
  const int n = t.n;
  const GeomRef owner = GeomRef::surface(f);
  std::array<int, 3> corner = others(s);  // slots of the surface's corners
  auto curve = [&](int a, int b) { return t.edge.at({std::min(a, b), std::max(a, b)}); };
  auto project = [&](const Vec3& p) { return model.project_to_surface(f, p).point; };
  // the three curve midpoints and the centroid
  std::map<std::pair<int, int>, NodeId> mid;
  Vec3 g{};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const int a = corner[static_cast<std::size_t>(i)], b = corner[static_cast<std::size_t>(j)];
      const NodeId m = chain(model, mesh, curve(a, b), t.vertex[static_cast<std::size_t>(a)])[static_cast<std::size_t>(n)];
      mid[{a, b}] = mid[{b, a}] = m;
      g = g + mesh.position(m) / 3.0;
    }
  const NodeId centroid = mesh.add_node(project(g), owner);
  // the internal curves midpoint -> centroid
  std::map<std::pair<int, int>, std::vector<NodeId>> spoke;
  for (auto& [ab, m] : mid) {
    if (spoke.count({ab.second, ab.first})) {
      spoke[ab] = spoke[{ab.second, ab.first}];
      continue;
    }
    std::vector<NodeId> nodes{m};
    const Vec3 p0 = mesh.position(m), p1 = mesh.position(centroid);
    for (int k = 1; k < n; ++k) nodes.push_back(mesh.add_node(project(p0 + (p1 - p0) * (static_cast<double>(k) / n)), owner));
    nodes.push_back(centroid);
    spoke[ab] = nodes;
  }
  std::vector<Quad> quads;
  for (int a : corner) {
    std::array<int, 2> bc{};
    int k = 0;
    for (int x : corner)
      if (x != a) bc[static_cast<std::size_t>(k++)] = x;
    const std::vector<NodeId> ab = chain(model, mesh, curve(a, bc[0]), t.vertex[static_cast<std::size_t>(a)]);
    const std::vector<NodeId> ac = chain(model, mesh, curve(a, bc[1]), t.vertex[static_cast<std::size_t>(a)]);
    const std::vector<NodeId>& sb = spoke.at({a, bc[0]});  // midpoint of a-b -> centroid
    const std::vector<NodeId>& sc = spoke.at({a, bc[1]});
    // patch (i along a->b, j along a->c): row i = n is the spoke of a-b, column j = n the spoke of a-c
    std::vector<NodeId> id(static_cast<std::size_t>((n + 1) * (n + 1)));
    auto at = [&](int i, int j) -> NodeId& { return id[static_cast<std::size_t>(i * (n + 1) + j)]; };
    Grid2 x(n, n);
    for (int i = 0; i <= n; ++i) {
      at(i, 0) = ab[static_cast<std::size_t>(i)];
      at(0, i) = ac[static_cast<std::size_t>(i)];
      at(n, i) = sb[static_cast<std::size_t>(i)];
      at(i, n) = sc[static_cast<std::size_t>(i)];
    }
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        if (i == 0 || j == 0 || i == n || j == n) x.at(i, j) = mesh.position(at(i, j));
    coons_fill(x);
    for (int i = 1; i < n; ++i)
      for (int j = 1; j < n; ++j) at(i, j) = mesh.add_node(project(x.at(i, j)), owner);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Quad q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        const Vec3 p0 = mesh.position(q[0]), p1 = mesh.position(q[1]), p2 = mesh.position(q[2]), p3 = mesh.position(q[3]);
        const geom::Projection pr = model.project_to_surface(f, (p0 + p1 + p2 + p3) / 4.0);
        if (dot(cross(p2 - p0, p3 - p1), model.surface_normal(f, pr.u, pr.v)) < 0) std::swap(q[1], q[3]);
        quads.push_back(q);
      }
  }
  mesh.surface_quads[f] = std::move(quads);
}

/// The patch of surface `f` (opposite slot s) at corner slot a, recovered from the surface's quads: node (i, j) with i
/// along a -> b and j along a -> c (b < c the two other corners). @throw MeshError when the surface mesh is not the
/// triangle primitive's.
std::vector<NodeId> recover_patch(const geom::Model& model, const ModelMesh& mesh, const Tet& t, int s, int a, int v,
                                  const std::unordered_map<std::uint32_t, std::vector<std::size_t>>& node_quads) {
  const int f = t.face[static_cast<std::size_t>(s)];
  const int n = t.n;
  std::array<int, 2> bc{};
  int k = 0;
  for (int x : others(s))
    if (x != a) bc[static_cast<std::size_t>(k++)] = x;
  auto curve = [&](int p, int q) { return t.edge.at({std::min(p, q), std::max(p, q)}); };
  const std::vector<NodeId> ab = chain(model, mesh, curve(a, bc[0]), t.vertex[static_cast<std::size_t>(a)]);
  const std::vector<NodeId> ac = chain(model, mesh, curve(a, bc[1]), t.vertex[static_cast<std::size_t>(a)]);
  const std::vector<Quad>& quads = mesh.surface_quads.at(f);
  std::vector<NodeId> id(static_cast<std::size_t>((n + 1) * (n + 1)));
  auto at = [&](int i, int j) -> NodeId& { return id[static_cast<std::size_t>(i * (n + 1) + j)]; };
  for (int i = 0; i <= n; ++i) {
    at(i, 0) = ab[static_cast<std::size_t>(i)];
    at(0, i) = ac[static_cast<std::size_t>(i)];
  }
  auto fail = [&]() -> MeshError {
    return MeshError(fmt::format("volume {}: surface {} is meshed, but not by the triangle primitive with {} intervals "
                                 "per curve that scheme tetprimitive needs (delete its mesh or mesh the neighbour with "
                                 "tetprimitive too)",
                                 v, f, 2 * n));
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const NodeId p = at(i, j), q = at(i + 1, j), r = at(i, j + 1);
      auto it = node_quads.find(p.v);
      if (it == node_quads.end()) throw fail();
      bool found = false;
      for (std::size_t qi : it->second) {
        const Quad& quad = quads[qi];
        const int pp = static_cast<int>(std::find(quad.begin(), quad.end(), p) - quad.begin());
        const NodeId next = quad[static_cast<std::size_t>((pp + 1) % 4)], prev = quad[static_cast<std::size_t>((pp + 3) % 4)];
        if ((next == q && prev == r) || (next == r && prev == q)) {
          at(i + 1, j + 1) = quad[static_cast<std::size_t>((pp + 2) % 4)];
          found = true;
          break;
        }
      }
      if (!found) throw fail();
    }
  return id;
}

}  // namespace

NamedSchemeResult tetprimitive_volume(const geom::Model& model, ModelMesh& mesh, const surfmesh::MeshSpecs& specs,
                                      int v) {
  Tet t = label(model, v);
  t.n = choose_half_intervals(model, mesh, specs, v, t);
  const int n = t.n;
  for (auto [e, c] : t.edge)
    if (!mesh.curve_nodes.count(c)) {
      auto it = specs.curves.find(c);
      surfmesh::mesh_curve(model, mesh, c, 2 * n, it == specs.curves.end() ? surfmesh::CurveSpec{} : it->second);
    }
  NamedSchemeResult out;
  for (int s = 0; s < 4; ++s)
    if (!mesh.is_meshed(GeomRef::surface(t.face[static_cast<std::size_t>(s)]))) {
      triprimitive_surface(model, mesh, t, s);
      out.messages.push_back(fmt::format("surface {}: triangle primitive, {} quads", t.face[static_cast<std::size_t>(s)],
                                         3 * n * n));
    }

  NamedSchemeResult& r = out;
  const std::unordered_map<std::uint32_t, NodeId> g2l = start_from_boundary(model, mesh, v, r);
  HexMesh& hm = r.hexes;
  std::unordered_map<Key, NodeId, KeyHash> node_of;
  // the surface patches: block a's face where the axis toward the opposite slot s is 0
  for (int s = 0; s < 4; ++s) {
    const int f = t.face[static_cast<std::size_t>(s)];
    const std::vector<Quad>& quads = mesh.surface_quads.at(f);
    if (quads.size() != static_cast<std::size_t>(3 * n * n))
      throw MeshError(fmt::format("volume {}: surface {} is meshed with {} quads, not the {} of the triangle primitive "
                                  "that scheme tetprimitive needs",
                                  v, f, quads.size(), 3 * n * n));
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> node_quads;
    for (std::size_t i = 0; i < quads.size(); ++i)
      for (NodeId x : quads[i]) node_quads[x.v].push_back(i);
    for (int a : others(s)) {
      const std::vector<NodeId> patch = recover_patch(model, mesh, t, s, a, v, node_quads);
      const std::array<int, 3> o = others(a);
      std::array<int, 2> bc{};
      int k = 0;
      for (int x : others(s))
        if (x != a) bc[static_cast<std::size_t>(k++)] = x;
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          std::array<int, 3> idx{};
          for (int d = 0; d < 3; ++d) {
            const int toward = o[static_cast<std::size_t>(d)];
            idx[static_cast<std::size_t>(d)] = toward == bc[0] ? i : toward == bc[1] ? j : 0;
          }
          const NodeId g = patch[static_cast<std::size_t>(i * (n + 1) + j)];
          auto it = g2l.find(g.v);
          if (it == g2l.end()) throw MeshError(fmt::format("volume {}: surface {} is not on its boundary mesh", v, f));
          node_of[block_key(a, idx, n)] = it->second;
        }
    }
  }
  const GeomRef inside = GeomRef::volume(v);
  auto known = [&](int a, int i, int j, int k) -> std::optional<NodeId> {
    auto it = node_of.find(block_key(a, {i, j, k}, n));
    if (it == node_of.end()) return std::nullopt;
    return it->second;
  };
  auto add = [&](int a, int i, int j, int k, const Vec3& p) {
    const Key key = block_key(a, {i, j, k}, n);
    if (!node_of.count(key)) node_of[key] = hm.add_node(p, inside);
  };
  // the centre and the spokes face centroid -> centre (block a: two axes at n, the third from 0 to n)
  Vec3 centre{};
  for (int a = 0; a < 4; ++a) {
    for (int d = 0; d < 3; ++d) {
      std::array<int, 3> idx{n, n, n};
      idx[static_cast<std::size_t>(d)] = 0;
      centre = centre + hm.position(*known(a, idx[0], idx[1], idx[2])) / 12.0;  // each centroid 3 times
    }
  }
  for (int a = 0; a < 4; ++a)
    for (int d = 0; d < 3; ++d)
      for (int k = 0; k <= n; ++k) {
        std::array<int, 3> idx{n, n, n}, base{n, n, n};
        idx[static_cast<std::size_t>(d)] = k;
        base[static_cast<std::size_t>(d)] = 0;
        const Vec3 g = hm.position(*known(a, base[0], base[1], base[2]));
        add(a, idx[0], idx[1], idx[2], g + (centre - g) * (static_cast<double>(k) / n));
      }
  // the six internal faces (block a's face with one axis at n), by the Coons patch of their four sides
  for (int a = 0; a < 4; ++a)
    for (int d = 0; d < 3; ++d) {
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      Grid2 x(n, n);
      auto idx_of = [&](int i, int j) {
        std::array<int, 3> idx{};
        idx[static_cast<std::size_t>(d)] = n;
        idx[static_cast<std::size_t>(e1)] = i;
        idx[static_cast<std::size_t>(e2)] = j;
        return idx;
      };
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
          if (i == 0 || j == 0 || i == n || j == n) {
            auto idx = idx_of(i, j);
            x.at(i, j) = hm.position(*known(a, idx[0], idx[1], idx[2]));
          }
      coons_fill(x);
      for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j) {
          auto idx = idx_of(i, j);
          add(a, idx[0], idx[1], idx[2], x.at(i, j));
        }
    }
  // the block interiors by transfinite interpolation, then the hexes
  for (int a = 0; a < 4; ++a) {
    Grid3 x(n, n, n);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k)
          if (auto id = known(a, i, j, k)) x.at(i, j, k) = hm.position(*id);
    tfi_fill(x);
    for (int i = 1; i < n; ++i)
      for (int j = 1; j < n; ++j)
        for (int k = 1; k < n; ++k) add(a, i, j, k, x.at(i, j, k));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          Hex h{*known(a, i, j, k),         *known(a, i + 1, j, k),     *known(a, i + 1, j + 1, k),
                *known(a, i, j + 1, k),     *known(a, i, j, k + 1),     *known(a, i + 1, j, k + 1),
                *known(a, i + 1, j + 1, k + 1), *known(a, i, j + 1, k + 1)};
          hm.add_hex(positively_oriented(hm, h), inside);
        }
  }
  r.method = fmt::format("tetprimitive: 4 blocks of {}x{}x{}", n, n, n);
  return out;
}

}  // namespace hexloom::volmesh::detail
