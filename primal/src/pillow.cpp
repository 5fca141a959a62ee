// Pillowing (Mitchell & Tautges, IMR 1995; CUBIT "pillow"; smoothing-notes.md §4) and doublet detection.
#include "hexloom/primal/pillow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <numeric>

#include "detail/doublets.hpp"
#include "detail/face_key.hpp"
#include "detail/front_offset.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/primal/smooth.hpp"

namespace hexloom::primal {

namespace {
Vec3 face_area_vector(const HexMesh& m, const Quad& q) {
  return cross(m.position(q[2]) - m.position(q[0]), m.position(q[3]) - m.position(q[1])) * 0.5;
}
std::uint32_t find_root(std::vector<std::uint32_t>& p, std::uint32_t i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}
}  // namespace

PillowResult pillow(HexMesh& m, std::span<const HexId> shrink, const PillowOptions& opt) {
  PillowResult res;
  const std::size_t nh = m.num_hexes(), nn = m.num_nodes();
  std::vector<std::uint8_t> in_s(nh, 0);
  for (HexId h : shrink) {
    if (!h.valid() || h.idx() >= nh) {
      res.status = Status::failed(fmt::format("pillow: hex {} does not exist", h.v));
      return res;
    }
    in_s[h.idx()] = 1;
  }
  if (std::none_of(in_s.begin(), in_s.end(), [](auto v) { return v != 0; })) {
    res.status = Status::failed("pillow: the shrink set is empty");
    return res;
  }
  // dS: faces of S hexes that are on the mesh boundary or shared with a hex outside S (outward from S).
  // Mesh-boundary faces on a `through` surface stay out of dS: the pillow passes through them.
  const auto faces = detail::sorted_faces(m);
  std::vector<HexFace> ds;
  std::vector<Vec3> through_normal(nn);  // summed outward area vectors of the through faces at a node
  std::vector<int> through_surface(nn, 0);
  auto through_of = [&](const Quad& q) {
    for (NodeId n : q) {
      GeomRef g = m.node_owner(n);
      if (g.dim == 2 && std::find(opt.through_surfaces.begin(), opt.through_surfaces.end(), g.id) !=
                            opt.through_surfaces.end())
        return g.id;
    }
    return 0;
  };
  detail::for_each_face(faces, [&](std::size_t i, std::size_t j) {
    std::size_t ins = 0;
    for (std::size_t k = i; k < j; ++k) ins += in_s[faces[k].hf.hex.idx()];
    if (ins != 1) return;
    if (j - i == 1 && !opt.through_surfaces.empty()) {
      Quad q = m.face_nodes(faces[i].hf.hex, faces[i].hf.face);
      if (int sid = through_of(q)) {
        Vec3 av = face_area_vector(m, q);
        for (NodeId n : q) {
          through_normal[n.idx()] += av;
          through_surface[n.idx()] = sid;
        }
        return;
      }
    }
    for (std::size_t k = i; k < j; ++k)
      if (in_s[faces[k].hf.hex.idx()]) ds.push_back(faces[k].hf);
  });
  std::sort(ds.begin(), ds.end(), [](const HexFace& x, const HexFace& y) {
    return x.hex != y.hex ? x.hex < y.hex : x.face < y.face;
  });
  // dS must be a 2-manifold: every edge in two faces (one where dS meets a through surface), every node's
  // faces connected through its edges.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(ds.size() * 4);
  std::vector<std::vector<std::uint32_t>> node_faces(nn);
  for (std::uint32_t i = 0; i < ds.size(); ++i) {
    Quad q = m.face_nodes(ds[i].hex, ds[i].face);
    for (int e = 0; e < 4; ++e) {
      std::uint32_t a = q[e].v, b = q[(e + 1) % 4].v;
      edges.emplace_back(std::min(a, b), std::max(a, b));
      node_faces[q[e].idx()].push_back(i);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const bool open_ok = j - i == 1 && through_surface[edges[i].first] && through_surface[edges[i].second];
    if (j - i != 2 && !open_ok) {
      res.status = Status::failed(fmt::format("pillow: boundary of the shrink set is non-manifold at edge {}-{} "
                                              "({} faces)", edges[i].first, edges[i].second, j - i));
      return res;
    }
    i = j;
  }
  std::vector<std::uint32_t> parent;
  for (std::size_t n = 0; n < nn; ++n) {
    const auto& fl = node_faces[n];
    if (fl.size() < 2) continue;
    parent.resize(fl.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (std::size_t i = 0; i < fl.size(); ++i)
      for (std::size_t j = i + 1; j < fl.size(); ++j) {
        Quad a = m.face_nodes(ds[fl[i]].hex, ds[fl[i]].face), b = m.face_nodes(ds[fl[j]].hex, ds[fl[j]].face);
        int shared = 0;
        for (NodeId x : a)
          for (NodeId y : b)
            if (x == y) ++shared;
        if (shared >= 2) parent[find_root(parent, i)] = find_root(parent, j);
      }
    std::size_t comps = 0;
    for (std::uint32_t i = 0; i < fl.size(); ++i)
      if (find_root(parent, i) == i) ++comps;
    if (comps > 1) {
      res.status = Status::failed(fmt::format("pillow: boundary of the shrink set is non-manifold at node {}", n));
      return res;
    }
  }
  // Copies of the dS nodes, offset inward into S.
  std::vector<NodeId> copy(nn);
  std::vector<std::vector<Vec3>> normals(nn);
  std::vector<std::vector<double>> weights(nn);
  std::vector<double> hsum(nn, 0), hcnt(nn, 0);
  for (const HexFace& f : ds) {
    Quad q = m.face_nodes(f.hex, f.face);
    Vec3 av = face_area_vector(m, q);
    double a = norm(av);
    for (int i = 0; i < 4; ++i) {
      std::size_t n = q[i].idx();
      if (a > 0) {
        normals[n].push_back(-av / a);
        weights[n].push_back(a);
      }
      hsum[n] += distance(m.position(q[i]), m.position(q[(i + 1) % 4])) +
                 distance(m.position(q[i]), m.position(q[(i + 3) % 4]));
      hcnt[n] += 2;
    }
  }
  HexMesh out;
  for (NodeId n : id_range<NodeId>(nn)) out.add_node(m.position(n), m.node_owner(n));
  std::vector<GeomRef> copy_owner(nn);
  for (const HexFace& f : ds)
    for (NodeId n : m.face_nodes(f.hex, f.face))
      if (m.hex_owner(f.hex).dim == 3) copy_owner[n.idx()] = m.hex_owner(f.hex);
  for (std::size_t n = 0; n < nn; ++n) {
    if (hcnt[n] == 0) continue;
    Vec3 t = detail::front_offset(normals[n], weights[n], opt.depth * hsum[n] / hcnt[n]);
    if (through_surface[n]) {  // the copy stays on the through surface (exact for planar surfaces)
      Vec3 tn = normalized(through_normal[n]);
      t -= tn * dot(t, tn);
      copy_owner[n] = GeomRef::surface(through_surface[n]);
    }
    copy[n] = out.add_node(m.position(NodeId(n)) + t, copy_owner[n]);
    ++res.new_nodes;
  }
  for (HexId h : id_range<HexId>(nh)) {
    Hex hx = m.hex(h);
    if (in_s[h.idx()])
      for (NodeId& n : hx)
        if (copy[n.idx()].valid()) n = copy[n.idx()];
    out.add_hex(hx, m.hex_owner(h));
  }
  for (const HexFace& f : ds) {
    Quad q = m.face_nodes(f.hex, f.face);
    out.add_hex({copy[q[0].idx()], copy[q[1].idx()], copy[q[2].idx()], copy[q[3].idx()], q[0], q[1], q[2], q[3]},
                m.hex_owner(f.hex));
    ++res.new_hexes;
  }
  auto problems = check_valid(out);
  if (!problems.empty()) {
    res = PillowResult{};
    res.status = Status::failed("pillow: result would be invalid: " + problems.front());
    return res;
  }
  m = std::move(out);
  log::info("primal", "pillow: {} hexes in the shrink set, {} new hexes, {} new nodes", shrink.size(), res.new_hexes,
            res.new_nodes);
  if (opt.smooth) {
    res.smoothing = smooth_shape(m, opt.smoothing);
    if (!res.smoothing.success)
      res.status = Status::degraded(fmt::format("pillow: {} inverted hexes after smoothing",
                                                res.smoothing.inverted_after));
  }
  return res;
}

std::string DoubletReport::to_string() const {
  std::string s = fmt::format("{} hexes with two faces on one flat boundary patch, {} hex pairs sharing two faces",
                              flat_boundary_hexes.size(), face_pairs.size());
  return s;
}

namespace detail {

bool boundary_doublet(const HexMesh& m, HexId h, std::span<const int> bf, const DoubletOptions& opt) {
  if (bf.size() < 2) return false;
  const double cos_flat = std::cos(opt.flat_angle_deg * M_PI / 180.0);
  auto surface_of = [&](const Quad& q) {
    for (NodeId n : q)
      if (m.node_owner(n).dim == 2) return m.node_owner(n).id;
    return -1;
  };
  for (std::size_t i = 0; i < bf.size(); ++i)
    for (std::size_t j = i + 1; j < bf.size(); ++j) {
      Quad a = m.face_nodes(h, bf[i]), b = m.face_nodes(h, bf[j]);
      std::vector<NodeId> shared;
      for (NodeId x : a)
        for (NodeId y : b)
          if (x == y) shared.push_back(x);
      if (shared.size() != 2) continue;
      Vec3 na = normalized(face_area_vector(m, a)), nb = normalized(face_area_vector(m, b));
      bool flat = dot(na, nb) > cos_flat;
      int sa = surface_of(a), sb = surface_of(b);
      bool edge_on_curve = m.node_owner(shared[0]).dim == 0 || m.node_owner(shared[0]).dim == 1 ||
                           m.node_owner(shared[1]).dim == 0 || m.node_owner(shared[1]).dim == 1;
      bool same_patch = sa >= 0 && sa == sb && !edge_on_curve;
      if (flat || same_patch) return true;
    }
  return false;
}

}  // namespace detail

DoubletReport find_doublets(const HexMesh& m, const DoubletOptions& opt, const FaceMatching* faces) {
  DoubletReport r;
  // faces matched in linear time (buckets by smallest node), not by sorting all 6n faces; or the caller's
  std::optional<FaceMatching> own;
  const FaceMatching& fm = given_or_matched(m, faces, own);
  std::vector<std::vector<int>> bfaces(m.num_hexes());
  std::vector<std::array<std::uint32_t, 6>> nbr(m.num_hexes());
  std::vector<std::uint8_t> nnbr(m.num_hexes(), 0);
  for (std::uint32_t h = 0; h < m.num_hexes(); ++h)
    for (int f = 0; f < 6; ++f) {
      const std::size_t i = std::size_t{h} * 6 + static_cast<std::size_t>(f);
      if (fm.uses[i] == 1) bfaces[h].push_back(f);
      // a face of exactly two hexes: each hex lists the other once
      if (fm.uses[i] == 2 && nnbr[h] < 6) nbr[h][nnbr[h]++] = fm.neighbour[i].hex.v;
    }
  for (std::uint32_t h = 0; h < m.num_hexes(); ++h) {
    std::sort(nbr[h].begin(), nbr[h].begin() + nnbr[h]);
    for (int k = 1; k < nnbr[h]; ++k)
      if (nbr[h][k] == nbr[h][k - 1] && h < nbr[h][k] && (k < 2 || nbr[h][k - 2] != nbr[h][k]))
        r.face_pairs.emplace_back(HexId(h), HexId(nbr[h][k]));
  }
  for (HexId h : id_range<HexId>(m.num_hexes())) {
    auto& bf = bfaces[h.idx()];
    std::sort(bf.begin(), bf.end());
    if (detail::boundary_doublet(m, h, bf, opt)) r.flat_boundary_hexes.push_back(h);
  }
  return r;
}

std::vector<HexId> grow_hex_set(const HexMesh& m, std::span<const HexId> seeds, int rings) {
  std::vector<std::uint8_t> in(m.num_hexes(), 0);
  for (HexId h : seeds) in[h.idx()] = 1;
  if (rings > 0) {
    std::vector<std::vector<std::uint32_t>> node_hexes(m.num_nodes());
    for (HexId h : id_range<HexId>(m.num_hexes()))
      for (NodeId n : m.hex(h)) node_hexes[n.idx()].push_back(h.v);
    for (int r = 0; r < rings; ++r) {
      std::vector<std::uint8_t> grown = in;
      for (HexId h : id_range<HexId>(m.num_hexes()))
        if (in[h.idx()])
          for (NodeId n : m.hex(h))
            for (std::uint32_t o : node_hexes[n.idx()]) grown[o] = 1;
      in.swap(grown);
    }
  }
  std::vector<HexId> out;
  for (HexId h : id_range<HexId>(m.num_hexes()))
    if (in[h.idx()]) out.push_back(h);
  return out;
}

PillowResult auto_pillow(HexMesh& m, const PillowOptions& opt, const DoubletOptions& dopt, const FaceMatching* faces) {
  phases::Scope phase("pillow (doublet search)");
  DoubletReport d = find_doublets(m, dopt, faces);
  if (d.empty()) return {};
  log::info("primal", "auto pillow: {}", d.to_string());
  if (opt.scope == PillowScope::Local) {
    std::vector<HexId> seeds = d.flat_boundary_hexes;
    for (auto [a, b] : d.face_pairs) {
      seeds.push_back(a);
      seeds.push_back(b);
    }
    for (int extra = 0; extra <= opt.max_extra_rings; ++extra) {
      std::vector<HexId> s = grow_hex_set(m, seeds, opt.local_rings + extra);
      if (s.size() == m.num_hexes()) break;
      PillowResult r = pillow(m, s, opt);
      if (!r.status.failed()) return r;
      log::debug("primal", "auto pillow: {} hexes ({} rings): {}", s.size(), opt.local_rings + extra, r.status.message);
    }
    log::info("primal", "auto pillow: no manifold local shrink set; pillowing the whole mesh");
  }
  std::vector<HexId> all;
  for (HexId h : id_range<HexId>(m.num_hexes())) all.push_back(h);
  return pillow(m, all, opt);
}

}  // namespace hexloom::primal
