#include "hexloom/io/fe_model.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "hexloom/mesh/numbering.hpp"

namespace hexloom::io {

namespace {
using Key = std::array<std::uint32_t, 4>;
Key key_of(const Quad& q) {
  Key k{q[0].v, q[1].v, q[2].v, q[3].v};
  std::sort(k.begin(), k.end());
  return k;
}
struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ v) * 1099511628211ull;
    return h;
  }
};
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

ExodusModel assemble_exodus(const ModelMesh& mesh, const geom::Model& model, const FeModel& fe, int dimension,
                            const std::string& title) {
  ExodusModel ex;
  ex.title = title;
  ex.dimension = dimension;

  std::vector<BlockDef> blocks;
  for (auto& [id, b] : fe.blocks) blocks.push_back(b);
  if (blocks.empty()) {
    for (auto& [v, hexes] : mesh.volume_hexes)
      if (!hexes.empty()) blocks.push_back({v, "", "", {GeomRef::volume(v)}});
    if (blocks.empty())
      for (auto& [s, quads] : mesh.surface_quads)
        if (!quads.empty()) blocks.push_back({s, "", "", {GeomRef::surface(s)}});
  }
  if (blocks.empty()) throw ExodusError("nothing is meshed: there are no elements to export");

  // node renumbering: global NodeId -> 1-based file index
  std::vector<std::int64_t> file_index(mesh.num_nodes(), 0);
  auto use = [&](NodeId n) {
    if (file_index[n.idx()] == 0) {
      ex.coords.push_back(mesh.position(n));
      ex.node_map.push_back(static_cast<std::int64_t>(n.v) + 1);
      file_index[n.idx()] = static_cast<std::int64_t>(ex.coords.size());
    }
    return file_index[n.idx()];
  };

  // file element number of the first hex of each exported volume (for side sets)
  std::map<int, std::int64_t> volume_first_elem;
  std::int64_t elem_no = 0;
  for (const BlockDef& b : blocks) {
    ExodusBlock eb;
    eb.id = b.id;
    eb.name = b.name;
    if (b.entities.empty()) throw ExodusError(fmt::format("block {} is empty", b.id));
    int dim = b.entities.front().dim;
    for (const GeomRef& g : b.entities) {
      if (g.dim != dim) throw ExodusError(fmt::format("block {} mixes volumes and surfaces", b.id));
      if (!mesh.is_meshed(g)) throw ExodusError(fmt::format("block {}: {} is not meshed", b.id, fmt::streamed(g)));
    }
    if (dim == 3) {
      eb.elem_type = b.elem_type.empty() ? "HEX8" : upper(b.elem_type);
      if (eb.elem_type == "HEX") eb.elem_type = "HEX8";
      if (eb.elem_type != "HEX8")
        throw ExodusError(fmt::format("block {}: element type {} is not supported for hex meshes (use HEX8)", b.id,
                                      eb.elem_type));
      eb.nodes_per_elem = 8;
      for (const GeomRef& g : b.entities) {
        volume_first_elem.emplace(g.id, elem_no + 1);
        for (const Hex& h : mesh.volume_hexes.at(g.id)) {
          ++elem_no;
          for (NodeId n : h) eb.conn.push_back(use(n));
        }
      }
    } else if (dim == 2) {
      eb.elem_type = b.elem_type.empty() ? "QUAD4" : upper(b.elem_type);
      if (eb.elem_type == "QUAD") eb.elem_type = "QUAD4";
      if (eb.elem_type == "SHELL") eb.elem_type = "SHELL4";
      if (eb.elem_type != "QUAD4" && eb.elem_type != "SHELL4")
        throw ExodusError(fmt::format("block {}: element type {} is not supported for quad meshes (use QUAD4 or SHELL4)",
                                      b.id, eb.elem_type));
      eb.nodes_per_elem = 4;
      for (const GeomRef& g : b.entities)
        for (const Quad& q : mesh.surface_quads.at(g.id)) {
          ++elem_no;
          for (NodeId n : q) eb.conn.push_back(use(n));
        }
    } else {
      throw ExodusError(fmt::format("block {}: only volumes and surfaces can be in blocks", b.id));
    }
    ex.blocks.push_back(std::move(eb));
  }
  for (std::int64_t i = 1; i <= elem_no; ++i) ex.elem_map.push_back(i);

  for (auto& [id, s] : fe.node_sets) {
    ExodusNodeSet ns;
    ns.id = id;
    ns.name = s.name;
    std::vector<NodeId> nodes;
    for (const GeomRef& g : s.entities) {
      if (!mesh.is_meshed(g)) throw ExodusError(fmt::format("nodeset {}: {} is not meshed", id, fmt::streamed(g)));
      auto n = mesh.nodes_of(g);
      nodes.insert(nodes.end(), n.begin(), n.end());
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    for (NodeId n : nodes) {
      if (file_index[n.idx()] == 0)
        throw ExodusError(fmt::format("nodeset {}: node {} is not in any exported block", id, n.v + 1));
      ns.nodes.push_back(file_index[n.idx()]);
    }
    ex.node_sets.push_back(std::move(ns));
  }

  for (auto& [id, s] : fe.side_sets) {
    ExodusSideSet ss;
    ss.id = id;
    ss.name = s.name;
    for (const GeomRef& g : s.entities) {
      if (g.dim != 2) throw ExodusError(fmt::format("sideset {}: only surfaces are supported", id));
      auto it = mesh.surface_quads.find(g.id);
      if (it == mesh.surface_quads.end()) throw ExodusError(fmt::format("sideset {}: surface {} is not meshed", id, g.id));
      // the surface's quads, looked up among the hex faces of its volumes
      std::unordered_map<Key, std::size_t, KeyHash> wanted;
      for (std::size_t i = 0; i < it->second.size(); ++i) wanted.emplace(key_of(it->second[i]), i);
      std::vector<std::pair<std::int64_t, std::int64_t>> found(it->second.size(), {0, 0});
      // CUBIT's default (forward): sides of the hexes in the volume the surface normal points away from
      std::vector<int> vols = model.surface_volumes(g.id);
      std::stable_sort(vols.begin(), vols.end(),
                       [&](int a, int b) { return model.surface_sense(g.id, a) > model.surface_sense(g.id, b); });
      for (int v : vols) {
        auto first = volume_first_elem.find(v);
        if (first == volume_first_elem.end()) continue;
        const auto& hexes = mesh.volume_hexes.at(v);
        for (std::size_t e = 0; e < hexes.size(); ++e)
          for (int f = 0; f < 6; ++f) {
            const auto& fn = hexdesc::face_nodes[f];
            const Hex& h = hexes[e];
            auto w = wanted.find(key_of({h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]}));
            if (w != wanted.end() && found[w->second].first == 0)
              found[w->second] = {first->second + static_cast<std::int64_t>(e), f + 1};
          }
      }
      for (auto [elem, side] : found) {
        if (elem == 0)
          throw ExodusError(fmt::format("sideset {}: surface {} has no adjacent hex in an exported block", id, g.id));
        ss.elems.push_back(elem);
        ss.sides.push_back(side);
      }
    }
    ex.side_sets.push_back(std::move(ss));
  }
  return ex;
}

}  // namespace hexloom::io
