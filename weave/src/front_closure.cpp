/// @file front_closure.cpp
/// Constructive closure of a stalled weave: each connected part of the front (a cavity) is filled by loop
/// contraction and sheet insertion (closure.hpp); a fill is accepted only if no new hex takes two faces of
/// one woven hex (the two would share two faces).
#include "front_closure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hexloom/core/log.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/timer.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/weave/closure.hpp"
#include "keys.hpp"

namespace hexloom::weave::detail {

namespace {

/// Connected parts of the front (faces sharing an edge).
std::vector<std::vector<U>> front_components(const Front& F) {
  std::vector<U> faces;
  for (U f = 0; f < F.faces.size(); ++f)
    if (F.faces[f].front) faces.push_back(f);
  std::unordered_map<std::uint64_t, U> by_edge;  // undirected edge -> one front face (index into faces)
  Dsu parts(faces.size());
  for (U i = 0; i < faces.size(); ++i) {
    const auto& n = F.faces[faces[i]].n;
    for (int k = 0; k < 4; ++k) {
      auto [it, fresh] = by_edge.emplace(pair_key(n[k], n[(k + 1) % 4]), i);
      if (!fresh) parts.unite(i, it->second);
    }
  }
  std::unordered_map<U, std::vector<U>> groups;
  for (U i = 0; i < faces.size(); ++i) groups[parts.find(i)].push_back(faces[i]);
  std::vector<std::vector<U>> out;
  for (auto& [root, list] : groups) out.push_back(std::move(list));
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace

FrontClosure close_front(const Front& F, const WeaveOptions& opts, double max_seconds) {
  FrontClosure out;
  const Timer clock;
  phases::Progress progress("weave/closure");
  const U first_new = static_cast<U>(F.nodes.size());
  CavityFillOptions fo;
  fo.max_quads = opts.closure_max_cavity;
  fo.budget = opts.closure_cavity_budget;
  fo.self_crossing = opts.closure_self_crossing;
  const std::vector<std::vector<U>> comps = front_components(F);
  for (const std::vector<U>& comp : comps) {
    ++out.cavities;
    if (max_seconds > 0) {
      fo.max_seconds = max_seconds - clock.seconds();
      if (fo.max_seconds <= 0) {
        out.out_of_time = true;
        out.report += fmt::format("cavity of {} front faces not tried: the time budget of {:.1f} s ran out\n",
                                  comp.size(), max_seconds);
        continue;
      }
    }
    if (progress.due())
      progress.say(fmt::format("cavity {} of {} ({} closed so far)", out.cavities, comps.size(), out.closed));
    std::vector<CavityQuad> quads;
    std::vector<std::uint32_t> outside;  // the woven hex behind each quad
    std::unordered_map<std::array<U, 4>, U, FaceKeyHash> woven_hex;  // front face -> the hex it belongs to
    Vec3 centre;
    std::vector<U> seen;
    for (U f : comp) {
      const FaceRec& r = F.faces[f];
      quads.push_back(r.n);
      outside.push_back(r.hex_in == kNone ? 0xffffffffu : r.hex_in);
      woven_hex[face_key(r.n)] = r.hex_in;
      for (U v : r.n) seen.push_back(v);
    }
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (U v : seen) centre += F.nodes[v].pos;
    centre = centre / static_cast<double>(seen.size());
    const U base = first_new + static_cast<U>(out.new_pos.size());
    auto accept = [&](const std::vector<CavityHex>& hexes) {
      for (const CavityHex& h : hexes) {
        U owners[6];
        int n = 0;
        for (const auto& fn : hexdesc::face_nodes) {
          auto it = woven_hex.find(face_key({h[fn[0]], h[fn[1]], h[fn[2]], h[fn[3]]}));
          if (it == woven_hex.end() || it->second == kNone) continue;
          for (int i = 0; i < n; ++i)
            if (owners[i] == it->second) return false;  // the two hexes would share two faces
          owners[n++] = it->second;
        }
      }
      return true;
    };
    CavityFill fill = fill_cavity(quads, base, fo, accept, outside);
    if (!fill.closed) {
      // a search stopped by the clock counts as the time budget (the weave reports that one), not the surfaces'
      if (fill.budget_exhausted && fill.reason.find("time budget") != std::string::npos) out.out_of_time = true;
      else if (fill.budget_exhausted) ++out.budget_exhausted;
      out.report += fmt::format("cavity of {} front faces not closed: {} ({} surfaces examined)\n", quads.size(),
                                fill.reason, fill.surfaces_examined);
      continue;
    }
    ++out.closed;
    out.closed_faces += quads.size();
    out.sheets += fill.sheets;
    out.report += fmt::format("cavity of {} front faces closed by {} hexes ({} sheets inserted{}, {} seams, {} surfaces "
                              "examined)\n",
                              quads.size(), fill.hexes.size(), fill.sheets,
                              fill.pillowed ? " of which one pillows the whole cavity" : "", fill.seams,
                              fill.surfaces_examined);
    // initial positions: copies pushed towards the cavity centre, deeper sheets further in
    for (const CavityNode& c : fill.nodes) {
      Vec3 p = F.nodes[c.source].pos;
      if (!c.mean_of.empty()) {
        p = Vec3{};
        for (U v : c.mean_of) p += F.nodes[v].pos;
        p = p / static_cast<double>(c.mean_of.size());
      }
      const double t = 1.0 - std::pow(0.7, c.depth + 1);
      out.new_pos.push_back(p + (centre - p) * t);
    }
    for (const CavityHex& h : fill.hexes) out.hexes.push_back(h);
  }
  if (out.closed) log::info("weave", "constructive closure: {}", out.report);
  return out;
}

}  // namespace hexloom::weave::detail
