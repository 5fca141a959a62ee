// Knife detection and resolution by base-chord collapse (see knife.hpp; Tautges, Blacker & Mitchell 1996,
// "Knife Formation"; Blacker, Mitchell, Tautges, Murdoch, Benzley, "Forming and resolving wedges in the STC").
#include "hexloom/primal/knife.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "detail/face_key.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::primal {

std::optional<KnifeShape> knife_shape(const DegenerateHex& e) {
  int pairs = 0, pi = -1, pj = -1;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (e.nodes[i] == e.nodes[j]) {
        ++pairs;
        pi = i;
        pj = j;
      }
  if (pairs != 1) return std::nullopt;
  for (int f = 0; f < 6; ++f) {
    const auto& fn = hexdesc::face_nodes[f];
    for (int k = 0; k < 2; ++k)
      if ((fn[k] == pi && fn[k + 2] == pj) || (fn[k] == pj && fn[k + 2] == pi))
        return KnifeShape{f, hexdesc::opposite_face[f], {pi, pj}};
  }
  return std::nullopt;
}

std::vector<DegenerateHex> add_elements(HexMesh& m, std::span<const std::array<NodeId, 8>> raw, GeomRef owner) {
  std::vector<DegenerateHex> out;
  for (const auto& e : raw) {
    bool repeated = false;
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) repeated = repeated || e[i] == e[j];
    if (repeated) out.push_back({e, owner});
    else m.add_hex(e, owner);
  }
  return out;
}

std::string KnifeReport::to_string() const {
  return fmt::format("{} knives: {} collapsed to the boundary, {} cancelled in pairs, {} unresolved; {} other "
                     "degenerate elements; {} hexes removed, {} node pairs merged, {} boundary quads removed",
                     knives, collapsed, cancelled, unresolved, other_degenerate, removed_hexes, merged_nodes,
                     removed_boundary_quads);
}

namespace {

struct State {
  std::vector<Hex> hexes;
  std::vector<GeomRef> hex_owner;
  std::vector<std::uint8_t> hex_alive;
  std::vector<DegenerateHex> deg;
  std::vector<std::uint8_t> deg_alive;
  std::vector<std::uint32_t> parent;
  std::vector<Vec3> pos;
  std::vector<GeomRef> owner;

  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  NodeId rep(NodeId n) { return NodeId(find(n.v)); }
  void merge(NodeId a, NodeId b) {
    std::uint32_t ra = find(a.v), rb = find(b.v);
    if (ra == rb) return;
    if (rb < ra) std::swap(ra, rb);
    // Keep the node on the lower-dimensional geometry where it is; average equals.
    int da = owner[ra].valid() ? owner[ra].dim : 3, db = owner[rb].valid() ? owner[rb].dim : 3;
    if (db < da) {
      pos[ra] = pos[rb];
      owner[ra] = owner[rb];
    } else if (da == db) {
      pos[ra] = (pos[ra] + pos[rb]) * 0.5;
    }
    parent[rb] = ra;
  }
};

/// An element using a face: regular hex (deg = false) or degenerate element, with the local face.
struct FaceUse {
  std::uint32_t elem;
  bool deg;
  int face;
};

std::unordered_map<detail::FaceKey, std::vector<FaceUse>, detail::FaceKeyHash> face_map(State& s) {
  std::unordered_map<detail::FaceKey, std::vector<FaceUse>, detail::FaceKeyHash> fm;
  auto add = [&](const std::array<NodeId, 8>& e, std::uint32_t idx, bool deg) {
    for (int f = 0; f < 6; ++f) {
      const auto& fn = hexdesc::face_nodes[f];
      Quad q{s.rep(e[fn[0]]), s.rep(e[fn[1]]), s.rep(e[fn[2]]), s.rep(e[fn[3]])};
      bool distinct = true;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) distinct = distinct && q[i] != q[j];
      if (distinct) fm[detail::face_key(q)].push_back({idx, deg, f});
    }
  };
  for (std::uint32_t h = 0; h < s.hexes.size(); ++h)
    if (s.hex_alive[h]) add(s.hexes[h], h, false);
  for (std::uint32_t d = 0; d < s.deg.size(); ++d)
    if (s.deg_alive[d]) add(s.deg[d].nodes, d, true);
  return fm;
}

HexMesh build(State& s, std::vector<NodeId>& map_out) {
  const std::size_t nn = s.pos.size();
  std::vector<std::uint8_t> used(nn, 0);
  for (std::size_t h = 0; h < s.hexes.size(); ++h)
    if (s.hex_alive[h])
      for (NodeId n : s.hexes[h]) used[s.find(n.v)] = 1;
  for (std::size_t d = 0; d < s.deg.size(); ++d)
    if (s.deg_alive[d])
      for (NodeId n : s.deg[d].nodes) used[s.find(n.v)] = 1;
  HexMesh out;
  std::vector<NodeId> newid(nn);
  for (std::size_t i = 0; i < nn; ++i)
    if (used[i] && s.find(static_cast<std::uint32_t>(i)) == i) newid[i] = out.add_node(s.pos[i], s.owner[i]);
  map_out.assign(nn, NodeId());
  for (std::size_t i = 0; i < nn; ++i) map_out[i] = newid[s.find(static_cast<std::uint32_t>(i))];
  for (std::size_t h = 0; h < s.hexes.size(); ++h) {
    if (!s.hex_alive[h]) continue;
    Hex x;
    for (int k = 0; k < 8; ++k) x[k] = map_out[s.hexes[h][k].idx()];
    out.add_hex(x, s.hex_owner[h]);  // throws MeshError on repeated nodes
  }
  return out;
}

}  // namespace

KnifeReport resolve_knives(HexMesh& m, std::vector<DegenerateHex>& degenerate, const KnifeOptions& opt,
                           std::vector<NodeId>* node_map) {
  KnifeReport rep;
  State s;
  s.hexes = m.hexes().raw();
  for (HexId h : id_range<HexId>(m.num_hexes())) s.hex_owner.push_back(m.hex_owner(h));
  s.hex_alive.assign(s.hexes.size(), 1);
  s.deg = degenerate;
  s.deg_alive.assign(s.deg.size(), 1);
  s.parent.resize(m.num_nodes());
  std::iota(s.parent.begin(), s.parent.end(), 0u);
  s.pos = m.positions().raw();
  for (NodeId n : id_range<NodeId>(m.num_nodes())) s.owner.push_back(m.node_owner(n));

  for (std::size_t ki = 0; ki < s.deg.size(); ++ki) {
    if (!s.deg_alive[ki]) continue;
    DegenerateHex cur = s.deg[ki];
    for (NodeId& n : cur.nodes) n = s.rep(n);
    auto shape = knife_shape(cur);
    if (!shape) {
      ++rep.other_degenerate;
      rep.messages.push_back(fmt::format("degenerate element {}: not a knife, left in place", ki));
      continue;
    }
    ++rep.knives;
    if (!opt.collapse) {
      ++rep.unresolved;
      continue;
    }
    // Walk the base chord from the knife to the boundary (or to a cancelling knife).
    const int axis = hexdesc::face_axis[shape->collapsed_face];
    NodeId u = cur.nodes[hexdesc::corner_neighbors[shape->merged[0]][axis]];
    NodeId v = cur.nodes[hexdesc::corner_neighbors[shape->merged[1]][axis]];
    auto quad_of = [](const std::array<NodeId, 8>& e, int f) {
      const auto& fn = hexdesc::face_nodes[f];
      return Quad{e[fn[0]], e[fn[1]], e[fn[2]], e[fn[3]]};
    };
    Quad face = quad_of(cur.nodes, shape->base_face);
    auto fm = face_map(s);
    std::vector<std::pair<NodeId, NodeId>> merges{{u, v}};
    std::vector<std::uint32_t> chain_hexes;
    std::optional<std::uint32_t> partner;
    std::string failure;
    bool at_boundary = false;
    std::uint32_t from_elem = static_cast<std::uint32_t>(ki);
    bool from_deg = true;
    for (std::size_t guard = 0; guard <= s.hexes.size() + 1; ++guard) {
      std::vector<FaceUse> others;
      for (const FaceUse& fu : fm[detail::face_key(face)])
        if (!(fu.elem == from_elem && fu.deg == from_deg)) others.push_back(fu);
      if (others.empty()) {
        at_boundary = true;
        break;
      }
      if (others.size() > 1) {
        failure = "base chord reaches a non-manifold face";
        break;
      }
      const FaceUse fu = others[0];
      std::array<NodeId, 8> e;
      if (fu.deg) {
        e = s.deg[fu.elem].nodes;
      } else {
        e = s.hexes[fu.elem];
      }
      for (NodeId& n : e) n = s.rep(n);
      int su = -1, sv = -1;
      for (int k = 0; k < 8; ++k) {
        if (e[k] == u) su = k;
        if (e[k] == v) sv = k;
      }
      if (fu.deg) {
        auto other = knife_shape({e, {}});
        if (!other || other->base_face != fu.face) {
          failure = "base chord runs into a degenerate element that is not a knife based on that face";
          break;
        }
        int ax = hexdesc::face_axis[other->collapsed_face];
        NodeId ou = e[hexdesc::corner_neighbors[other->merged[0]][ax]];
        NodeId ov = e[hexdesc::corner_neighbors[other->merged[1]][ax]];
        if (!((ou == u && ov == v) || (ou == v && ov == u))) {
          failure = "base chord meets a knife whose collapsed diagonal is crossed";
          break;
        }
        partner = fu.elem;
        break;
      }
      if (std::find(chain_hexes.begin(), chain_hexes.end(), fu.elem) != chain_hexes.end()) {
        failure = "base chord passes a hex twice";
        break;
      }
      const auto& fn = hexdesc::face_nodes[fu.face];
      bool diag = false;
      for (int k = 0; k < 2; ++k)
        diag = diag || (fn[k] == su && fn[k + 2] == sv) || (fn[k] == sv && fn[k + 2] == su);
      if (!diag) {
        failure = fmt::format("the diagonal does not continue through hex {}", fu.elem);
        break;
      }
      chain_hexes.push_back(fu.elem);
      const int ax = hexdesc::face_axis[fu.face];
      u = e[hexdesc::corner_neighbors[su][ax]];
      v = e[hexdesc::corner_neighbors[sv][ax]];
      merges.emplace_back(u, v);
      face = quad_of(e, hexdesc::opposite_face[fu.face]);
      from_elem = fu.elem;
      from_deg = false;
    }
    if (failure.empty() && !at_boundary && !partner) failure = "base chord does not end";
    if (!failure.empty()) {
      ++rep.unresolved;
      rep.messages.push_back(fmt::format("knife {}: not resolved: {}", ki, failure));
      continue;
    }
    // Tentative collapse; keep it only if the remaining hexes form a valid mesh.
    State backup = s;
    for (auto& [a, b] : merges) s.merge(a, b);
    s.deg_alive[ki] = 0;
    if (partner) s.deg_alive[*partner] = 0;
    for (std::uint32_t h : chain_hexes) s.hex_alive[h] = 0;
    std::string why;
    try {
      std::vector<NodeId> tmp_map;
      HexMesh trial = build(s, tmp_map);
      auto problems = check_valid(trial);
      if (!problems.empty()) why = problems.front();
    } catch (const MeshError& e) {
      why = fmt::format("a neighbouring hex would degenerate ({})", e.what());
    }
    if (!why.empty()) {
      s = std::move(backup);
      ++rep.unresolved;
      rep.messages.push_back(fmt::format("knife {}: collapse rejected: {}", ki, why));
      continue;
    }
    rep.removed_hexes += chain_hexes.size();
    rep.merged_nodes += merges.size();
    if (partner) {
      rep.cancelled += 2;
      ++rep.knives;  // the partner is a knife too, resolved here
      rep.messages.push_back(fmt::format("knife {}: cancelled with knife {} through {} hexes", ki, *partner,
                                         chain_hexes.size()));
    } else {
      ++rep.collapsed;
      ++rep.removed_boundary_quads;
      rep.messages.push_back(
          fmt::format("knife {}: collapsed with {} hexes of its base chord to the boundary", ki, chain_hexes.size()));
    }
  }
  std::vector<NodeId> map;
  m = build(s, map);
  std::vector<DegenerateHex> left;
  for (std::size_t d = 0; d < s.deg.size(); ++d)
    if (s.deg_alive[d]) {
      DegenerateHex e = s.deg[d];
      for (NodeId& n : e.nodes) n = map[n.idx()];
      left.push_back(e);
    }
  degenerate = std::move(left);
  if (node_map) *node_map = std::move(map);
  log::info("primal", "knives: {}", rep.to_string());
  return rep;
}

}  // namespace hexloom::primal
