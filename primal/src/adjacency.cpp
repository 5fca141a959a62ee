// CSR adjacency for the smoothers (one pass over the hexes; sort-free neighbour dedup per node).
#include "hexloom/primal/adjacency.hpp"

#include <algorithm>
#include <optional>

#include "hexloom/mesh/numbering.hpp"

namespace hexloom::primal {

MeshAdjacency::MeshAdjacency(const HexMesh& m, std::shared_ptr<const FaceMatching> faces) : faces_(std::move(faces)) {
  const std::size_t nn = m.num_nodes(), nh = m.num_hexes();
  use_off_.assign(nn + 1, 0);
  for (const Hex& h : m.hexes())
    for (NodeId n : h) ++use_off_[n.idx() + 1];
  for (std::size_t i = 0; i < nn; ++i) use_off_[i + 1] += use_off_[i];
  uses_.resize(use_off_.back());
  std::vector<std::uint32_t> fill(use_off_.begin(), use_off_.end() - 1);
  for (std::uint32_t h = 0; h < nh; ++h) {
    const Hex& hx = m.hex(HexId(h));
    for (int l = 0; l < 8; ++l) uses_[fill[hx[l].idx()]++] = {h, static_cast<std::uint8_t>(l)};
  }
  // Edge neighbours: each use contributes its 3 corner neighbours; dedup within the node's small list.
  nbr_off_.assign(nn + 1, 0);
  std::vector<NodeId> tmp;
  std::vector<NodeId> all;
  all.reserve(uses_.size() * 3 / 2 + 8);
  for (std::size_t i = 0; i < nn; ++i) {
    tmp.clear();
    for (std::uint32_t k = use_off_[i]; k < use_off_[i + 1]; ++k) {
      const Hex& hx = m.hex(HexId(uses_[k].hex));
      for (int j : hexdesc::corner_neighbors[uses_[k].local]) tmp.push_back(hx[j]);
    }
    std::sort(tmp.begin(), tmp.end());
    tmp.erase(std::unique(tmp.begin(), tmp.end()), tmp.end());
    all.insert(all.end(), tmp.begin(), tmp.end());
    nbr_off_[i + 1] = static_cast<std::uint32_t>(all.size());
  }
  nbrs_ = std::move(all);
  boundary_.assign(nn, 0);
  std::optional<FaceMatching> own;
  bfaces_ = hexloom::boundary_faces(given_or_matched(m, faces_.get(), own));
  if (own) faces_ = std::make_shared<const FaceMatching>(std::move(*own));
  for (const HexFace& f : bfaces_)
    for (NodeId n : m.face_nodes(f.hex, f.face)) boundary_[n.idx()] = 1;
}

}  // namespace hexloom::primal
