// Best-first search of hex meshes of small closed quad surfaces (search.hpp).
#include <algorithm>
#include <chrono>
#include <iterator>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hexloom/hexsearch/search.hpp"

#include <fmt/ranges.h>

#include "hexloom/core/log.hpp"
#include "geometry.hpp"
#include "links.hpp"
#include "surface_ops.hpp"

namespace hexloom::hexsearch {

namespace {

using detail::Adjacency;

/// Outward faces of a HEX8 (Exodus order).
constexpr std::array<std::array<int, 4>, 6> kHexFaces{{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

std::array<std::uint32_t, 4> sorted4(std::array<std::uint32_t, 4> a) {
  std::sort(a.begin(), a.end());
  return a;
}

bool same_cycle(const SQuad& a, const SQuad& b) {
  for (int r = 0; r < 4; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) & 3] && a[2] == b[(r + 2) & 3] && a[3] == b[(r + 3) & 3]) return true;
  return false;
}

struct State {
  std::vector<SQuad> quads;
  std::vector<std::int32_t> owner;  ///< index of the hex behind each quad in the path, or -1 (input quad)
  std::int32_t parent = -1;
  SHex hex{};                       ///< the hex glued by the move from the parent (or the table's first hex)
  bool has_hex = false;
  std::int32_t depth = 0;           ///< hexes on the path (the index of the next one)
  std::uint32_t next_node = 0;
  std::vector<std::array<double, 3>> fresh_pos;  ///< rule from geometry: positions of the hex's new nodes
};

/// Rule from geometry: every node's position on the path to state s (the input's, then each move's new nodes).
std::vector<std::array<double, 3>> path_positions(const std::vector<State>& states, std::int32_t s,
                                                  const std::vector<std::array<double, 3>>& input) {
  std::vector<std::array<double, 3>> pos = input;
  pos.resize(states[s].next_node);
  for (std::int32_t t = s; t >= 0; t = states[t].parent) {
    if (!states[t].has_hex) continue;
    const std::uint32_t first = states[t].next_node - static_cast<std::uint32_t>(states[t].fresh_pos.size());
    for (std::size_t k = 0; k < states[t].fresh_pos.size(); ++k) pos[first + k] = states[t].fresh_pos[k];
  }
  return pos;
}

/// The hexes on the path to state s, in order.
std::vector<SHex> path_hexes(const std::vector<State>& states, std::int32_t s) {
  std::vector<SHex> out;
  for (; s >= 0; s = states[s].parent)
    if (states[s].has_hex) out.push_back(states[s].hex);
  std::reverse(out.begin(), out.end());
  return out;
}

/// Is the (sorted) face a face of one of the hexes on the path to s?
bool face_on_path(const std::vector<State>& states, std::int32_t s, const std::array<std::uint32_t, 4>& key) {
  for (; s >= 0; s = states[s].parent)
    if (states[s].has_hex)
      for (const auto& f : kHexFaces) {
      const SHex& h = states[s].hex;
      if (sorted4({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}) == key) return true;
    }
  return false;
}

constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

/// The nodes `ns` (sorted) are an edge (2) or a face (4) of hex h.
bool is_cell_of(const SHex& h, const std::vector<std::uint32_t>& ns) {
  if (ns.size() == 2) {
    for (const auto& e : kHexEdges)
      if (std::min(h[e[0]], h[e[1]]) == ns[0] && std::max(h[e[0]], h[e[1]]) == ns[1]) return true;
    return false;
  }
  if (ns.size() == 4) {
    for (const auto& f : kHexFaces)
      if (sorted4({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}) == std::array<std::uint32_t, 4>{ns[0], ns[1], ns[2], ns[3]})
        return true;
    return false;
  }
  return ns.size() <= 1;
}

/// The new hex against every hex on the path to s: a pair sharing more than `free_up_to` nodes must share them as a
/// cell of both hexes (an edge or a face), or with `face_only` exactly as a face of both.
bool meets_path(const std::vector<State>& states, std::int32_t s, const SHex& hex, std::size_t free_up_to,
                bool face_only) {
  auto mine = hex;
  std::sort(mine.begin(), mine.end());
  std::vector<std::uint32_t> common;
  for (; s >= 0; s = states[s].parent) {
    if (!states[s].has_hex) continue;
    auto other = states[s].hex;
    std::sort(other.begin(), other.end());
    common.clear();
    std::set_intersection(mine.begin(), mine.end(), other.begin(), other.end(), std::back_inserter(common));
    if (common.size() <= free_up_to) continue;
    if ((face_only && common.size() != 4) || !is_cell_of(hex, common) || !is_cell_of(states[s].hex, common))
      return false;
  }
  return true;
}

/// The new hex meets every hex on the path to s in one face, one edge, one node or not at all.
bool meets_path_properly(const std::vector<State>& states, std::int32_t s, const SHex& hex) {
  return meets_path(states, s, hex, 1, false);
}

/// Rule::links_faces: the new hex shares 3 or more nodes with no older hex unless exactly a face of both.
bool meets_path_in_faces(const std::vector<State>& states, std::int32_t s, const SHex& hex) {
  return meets_path(states, s, hex, 2, true);
}

/// Rule::manifold_links: after gluing `hex` (the child of states[s], whose surface is `surface`), the link of each of
/// its nodes is still what it can be (links.hpp). Nodes below input_limit are the search's input surface.
bool links_stay_manifold(const std::vector<State>& states, std::int32_t s, const SHex& hex,
                         const std::vector<SQuad>& surface, std::uint32_t input_limit) {
  std::vector<std::pair<std::size_t, SHex>> around{{0, hex}};
  auto touches = [&](const SHex& h) {
    for (auto a : h)
      for (auto b : hex)
        if (a == b) return true;
    return false;
  };
  for (std::size_t i = 1; s >= 0; s = states[s].parent)
    if (states[s].has_hex && touches(states[s].hex)) around.push_back({i++, states[s].hex});
  std::vector<std::pair<std::size_t, SHex>> at;
  for (auto p : hex) {
    at.clear();
    for (const auto& e : around)
      if (std::find(e.second.begin(), e.second.end(), p) != e.second.end()) at.push_back(e);
    bool on_surface = false;
    for (const auto& q : surface)
      if (q[0] == p || q[1] == p || q[2] == p || q[3] == p) { on_surface = true; break; }
    const bool input = p < input_limit;
    using detail::LinkState;
    const LinkState st = !on_surface ? (input ? LinkState::final_boundary : LinkState::final_interior)
                                     : (input ? LinkState::open_partial : LinkState::open_disc);
    if (!detail::check_link(p, at, st).empty()) return false;
  }
  return true;
}

double score_of(const std::vector<std::uint32_t>& valence, std::size_t quads, int depth, const SearchOptions& o) {
  double irregular = 0;
  for (auto v : valence) irregular += std::abs(static_cast<double>(v) - 4.0);
  return static_cast<double>(quads) + o.valence_weight * irregular + o.hex_weight * depth;
}

/// Every admissible move from states[si]: calls emit(child, valences of the child's surface) for each child whose
/// surface is empty or a closed quad sphere of at most max_quads quads; stops when emit returns false.
template <class Emit>
void expand(const std::vector<State>& states, std::int32_t si, std::size_t max_quads, Rule rule,
            std::uint32_t input_limit, Emit&& emit, std::int64_t only_quad = -1) {
  // copy what we need: states may reallocate while children are added
    const std::vector<SQuad> q = states[si].quads;
    const std::vector<std::int32_t> own = states[si].owner;
    const std::uint32_t nn = states[si].next_node;
    const std::int32_t depth = states[si].depth;
    Adjacency adj;
    adj.build(q);
    auto across = [&](std::uint32_t a, std::uint32_t b) -> std::int64_t { return adj.find(a, b); };

    for (std::uint32_t i = 0; i < q.size(); ++i) {
      if (only_quad >= 0 && i != static_cast<std::uint32_t>(only_quad)) continue;
      for (std::uint32_t r = 0; r < 4; ++r) {
        SHex h{};
        h[0] = q[i][r];
        h[3] = q[i][(r + 1) & 3];
        h[2] = q[i][(r + 2) & 3];
        h[1] = q[i][(r + 3) & 3];
        // the quads across the four sides of q[i] that hold side faces of the hex: (h_a -> h_b, X, Y)
        // S01: (h0, h1, X=h5, Y=h4); S12: (h1, h2, X=h6, Y=h5); S23: (h2, h3, X=h7, Y=h6); S30: (h3, h0, X=h4, Y=h7)
        constexpr std::array<std::array<int, 4>, 4> kSide{{{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
        std::array<std::int64_t, 4> side_quad{};
        std::array<std::array<std::uint32_t, 2>, 4> side_xy{};
        for (int s = 0; s < 4; ++s) {
          const std::int64_t e = across(h[kSide[s][0]], h[kSide[s][1]]);
          side_quad[s] = e < 0 ? -1 : e / 4;
          if (e >= 0) {
            const SQuad& nq = q[static_cast<std::size_t>(e / 4)];
            const int l = static_cast<int>(e & 3);
            side_xy[s] = {nq[(l + 2) & 3], nq[(l + 3) & 3]};
          }
        }
        for (int mask = 0; mask < 16; ++mask) {
          if (mask == 0 && r > 0) continue;  // one quad alone: the same move for every rotation
          std::array<std::int64_t, 8> node{};
          for (int k = 0; k < 4; ++k) node[k] = h[k];
          for (int k = 4; k < 8; ++k) node[k] = -1;
          std::vector<std::uint32_t> absorbed{i};
          bool ok = true;
          for (int s = 0; s < 4 && ok; ++s) {
            if (!(mask >> s & 1)) continue;
            if (side_quad[s] < 0) { ok = false; break; }
            const auto sq = static_cast<std::uint32_t>(side_quad[s]);
            if (std::find(absorbed.begin(), absorbed.end(), sq) != absorbed.end()) { ok = false; break; }
            absorbed.push_back(sq);
            const int xi = kSide[s][2], yi = kSide[s][3];
            for (auto [slot, val] : {std::pair{xi, side_xy[s][0]}, std::pair{yi, side_xy[s][1]}}) {
              if (node[slot] >= 0 && node[slot] != val) ok = false;
              node[slot] = val;
            }
          }
          if (!ok) continue;
          std::uint32_t fresh = nn;
          for (int k = 4; k < 8; ++k)
            if (node[k] < 0) node[k] = fresh++;
          SHex hex{};
          for (int k = 0; k < 8; ++k) hex[k] = static_cast<std::uint32_t>(node[k]);
          {
            auto sorted = hex;
            std::sort(sorted.begin(), sorted.end());
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
          }
          // the other faces: already on the surface (then they must be taken too), or new
          std::vector<SQuad> added;
          for (int fi = 1; fi < 6 && ok; ++fi) {
            const int s = fi - 2;  // side index for fi >= 2
            if (fi >= 2 && (mask >> s & 1)) continue;
            const auto& f = kHexFaces[fi];
            const SQuad face{hex[f[0]], hex[f[1]], hex[f[2]], hex[f[3]]};
            bool all_old = true;
            for (auto n : face) all_old = all_old && n < nn;
            if (all_old) {
              // the face exists on the surface with the hex's outward orientation: the hex takes it (the top
              // face) or this move is another mask's (a side face)
              const std::int64_t e = across(face[0], face[1]);
              if (e >= 0 && same_cycle(q[static_cast<std::size_t>(e / 4)], face)) {
                if (fi >= 2) { ok = false; break; }
                const auto tq = static_cast<std::uint32_t>(e / 4);
                if (std::find(absorbed.begin(), absorbed.end(), tq) != absorbed.end()) { ok = false; break; }
                absorbed.push_back(tq);
                continue;
              }
              // a face of a hex behind the surface: it would be in three hexes
              if (face_on_path(states, si, sorted4(face))) { ok = false; break; }
            }
            added.push_back({face[0], face[3], face[2], face[1]});  // reversed: it bounds what is left
          }
          if (!ok) continue;
          // the complex stays polyhedral: the new hex meets each older one in a face, an edge, a node or nothing
          if (rule == Rule::complex && !meets_path_properly(states, si, hex)) continue;
          if (rule == Rule::links_faces && !meets_path_in_faces(states, si, hex)) continue;
          // no two hexes share two faces
          {
            std::vector<std::int32_t> owners;
            for (auto a : absorbed)
              if (own[a] >= 0) owners.push_back(own[a]);
            std::sort(owners.begin(), owners.end());
            if (std::adjacent_find(owners.begin(), owners.end()) != owners.end()) continue;
          }
          State child;
          child.quads.reserve(q.size() + added.size());
          child.owner.reserve(q.size() + added.size());
          std::vector<char> gone(q.size(), 0);
          for (auto a : absorbed) gone[a] = 1;
          for (std::uint32_t k = 0; k < q.size(); ++k)
            if (!gone[k]) { child.quads.push_back(q[k]); child.owner.push_back(own[k]); }
          for (const auto& a : added) { child.quads.push_back(a); child.owner.push_back(depth); }
          child.parent = si;
          child.hex = hex;
          child.depth = depth + 1;
          child.next_node = fresh;
          child.has_hex = true;
          std::vector<std::uint32_t> val;
          if (!child.quads.empty()) {
            if (child.quads.size() > max_quads) continue;
            if (!detail::check_surface(child.quads, &val, nullptr).empty()) continue;
          }
          // every node's link stays a sphere or a disc (or can still become one), without digons
          if ((rule == Rule::manifold_links || rule == Rule::links_faces) &&
              !links_stay_manifold(states, si, hex, child.quads, input_limit))
            continue;
          if (!emit(std::move(child), val)) return;
        }
      }
    }
}

}  // namespace

namespace {

/// The rule from geometry, depth first: at each surface, every quad's admissible moves (with their new nodes
/// placed) are counted, and the search branches on the moves of the quad that the fewest of them take (among the
/// quads that some move takes), best placed first. A heuristic, not an exhaustive search: the hex that a mesh has on
/// that quad may only be gluable after others (every surface on the way must stay a sphere), and surfaces that led
/// nowhere are remembered by canonical code only, whatever their geometry.
struct DepthFirst {
  const SearchOptions& opts;
  std::uint32_t first_new_node;
  std::vector<State> states;
  std::unordered_set<std::string> dead;
  SearchResult& res;
  std::chrono::steady_clock::time_point t0;
  std::int32_t found = -1;
  bool stop = false;

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

  void run(std::int32_t si) {
    if (stop || found >= 0) return;
    if (res.expanded >= opts.max_expanded) {
      res.reason = "search budget of " + std::to_string(opts.max_expanded) + " surfaces exhausted";
      stop = true;
      return;
    }
    if (elapsed() > opts.seconds) {
      res.reason = "time limit of " + std::to_string(opts.seconds) + " s reached after " +
                   std::to_string(res.expanded) + " surfaces";
      stop = true;
      return;
    }
    ++res.expanded;
    if (states[si].depth >= static_cast<std::int32_t>(opts.max_hexes)) return;
    const std::vector<std::array<double, 3>> parent_pos = path_positions(states, si, opts.positions);
    const std::uint32_t parent_next = states[si].next_node;
    const std::vector<SQuad> parent_quads = states[si].quads;
    struct Move {
      State child;
      double min_sj;
    };
    // every admissible move, placed; then the quad that the fewest of them take
    std::vector<Move> all;
    std::vector<std::vector<std::uint32_t>> takes;  // per move: the parent quads it absorbs
    std::map<std::array<std::uint32_t, 4>, std::uint32_t> index_of;
    for (std::uint32_t k = 0; k < parent_quads.size(); ++k) index_of[sorted4(parent_quads[k])] = k;
    std::set<SHex> seen;
    expand(states, si, opts.max_quads, opts.rule, first_new_node, [&](State&& child, const std::vector<std::uint32_t>&) {
      // (a hex is fixed by its old nodes and how many new ones it has)
      const auto key = old_nodes_key(child.hex, parent_next);
      if (!seen.insert(key).second) return true;
      std::vector<std::array<double, 3>> pos = parent_pos;
      pos.resize(child.next_node);
      const double m = detail::place_new_nodes(child.hex, parent_next, parent_quads, pos);
      if (states[si].depth < opts.trace_depth) log::info("hexsearch", "  hex {}: {:g}", fmt::join(child.hex, " "), m);
      if (!(m > opts.min_corner)) {
        ++res.rejected_by_geometry;
        return true;
      }
      child.fresh_pos.assign(pos.begin() + parent_next, pos.end());
      std::vector<std::uint32_t> absorbed;
      for (const auto& f : kHexFaces) {
        auto it = index_of.find(sorted4({child.hex[f[0]], child.hex[f[1]], child.hex[f[2]], child.hex[f[3]]}));
        if (it != index_of.end()) absorbed.push_back(it->second);
      }
      takes.push_back(std::move(absorbed));
      all.push_back({std::move(child), m});
      return true;
    });
    std::vector<std::size_t> count(parent_quads.size(), 0);
    for (const auto& t : takes)
      for (auto k : t) ++count[k];
    // (a quad no move can take now may still be taken after others, since every surface on the way must stay a
    // sphere: the branching is on the quad with the fewest moves among those with some)
    std::uint32_t pick = 0;
    for (std::uint32_t k = 1; k < parent_quads.size(); ++k)
      if (count[k] > 0 && (count[pick] == 0 || count[k] < count[pick])) pick = k;
    if (states[si].depth < opts.trace_depth)
      log::info("hexsearch", "depth {}: {} moves; quad {} ({}) taken by {}", states[si].depth, all.size(), pick,
                fmt::join(parent_quads[pick], " "), count[pick]);
    std::vector<Move> best;
    for (std::size_t m = 0; m < all.size(); ++m)
      if (std::find(takes[m].begin(), takes[m].end(), pick) != takes[m].end()) best.push_back(std::move(all[m]));
    std::stable_sort(best.begin(), best.end(), [](const Move& a, const Move& b) {
      if (a.child.quads.size() != b.child.quads.size()) return a.child.quads.size() < b.child.quads.size();
      return a.min_sj > b.min_sj;
    });
    for (auto& mv : best) {
      if (stop || found >= 0) return;
      if (mv.child.quads.empty()) {
        states.push_back(std::move(mv.child));
        found = static_cast<std::int32_t>(states.size() - 1);
        return;
      }
      std::string code = canonical_code(mv.child.quads);
      if (dead.count(code)) continue;
      if (states[si].depth < opts.trace_depth)
        log::info("hexsearch", "depth {} takes hex {} ({:g})", states[si].depth, fmt::join(mv.child.hex, " "), mv.min_sj);
      const std::size_t mark = states.size();
      states.push_back(std::move(mv.child));
      run(static_cast<std::int32_t>(mark));
      if (found >= 0 || stop) return;
      states.resize(mark);
      dead.insert(std::move(code));
    }
  }

  static SHex old_nodes_key(SHex h, std::uint32_t first_fresh) {
    for (auto& n : h)
      if (n >= first_fresh) n = 0xffffffffu;
    std::sort(h.begin(), h.end());
    return h;
  }
};

}  // namespace

SearchResult search_hex_mesh(const std::vector<SQuad>& input, std::uint32_t first_new_node, const SearchOptions& opts) {
  SearchResult res;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (const std::string why = check_sphere(input); !why.empty()) {
    res.reason = "the input is not a closed quad sphere: " + why;
    return res;
  }
  if (input.size() % 2) {
    res.reason = "the input has an odd number of quads (" + std::to_string(input.size()) +
                 "): no hex mesh has it as its boundary";
    return res;
  }
  for (const auto& q : input)
    for (auto n : q)
      if (n >= first_new_node) {
        res.reason = "node " + std::to_string(n) + " is not below first_new_node";
        return res;
      }

  const bool geometry = !opts.positions.empty();
  if (geometry && opts.positions.size() < first_new_node) {
    res.reason = "the positions do not cover the input nodes (" + std::to_string(opts.positions.size()) +
                 " positions, first_new_node " + std::to_string(first_new_node) + ")";
    return res;
  }
  const MeshTable* table = geometry ? nullptr : opts.table;
  if (table && opts.rule != Rule::weak && table->rule() != opts.rule) {
    res.reason = std::string("the table was built with the ") + rule_name(table->rule()) +
                 " rule, not the " + rule_name(opts.rule) + " rule that this search enforces";
    return res;
  }

  if (geometry && opts.depth_first) {
    DepthFirst df{opts, first_new_node, {}, {}, res, t0};
    State s0;
    s0.quads = input;
    s0.owner.assign(input.size(), -1);
    s0.next_node = first_new_node;
    df.states.push_back(std::move(s0));
    df.run(0);
    res.visited = df.dead.size();
    res.seconds = elapsed();
    if (df.found < 0) {
      if (res.reason.empty())
        res.reason = "no sequence of glued hexes empties the surface (" + std::to_string(df.dead.size()) +
                     " surfaces led nowhere)";
      return res;
    }
    res.hexes = path_hexes(df.states, df.found);
    res.positions = path_positions(df.states, df.found, opts.positions);
    std::uint32_t top = first_new_node;
    for (const auto& h : res.hexes)
      for (auto n : h) top = std::max(top, n + 1);
    res.new_nodes = top - first_new_node;
    res.closed = true;
    if (const std::string why = check_mesh_of(res.hexes, input, opts.rule); !why.empty()) {
      res.closed = false;
      res.reason = "internal: the mesh found fails its check: " + why;
      res.hexes.clear();
    }
    return res;
  }

  std::vector<State> states;
  states.reserve(1024);
  {
    State s0;
    s0.quads = input;
    s0.owner.assign(input.size(), -1);
    s0.next_node = first_new_node;
    states.push_back(std::move(s0));
  }
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::unordered_set<std::string> visited;
  visited.insert(canonical_code(input));
  {
    std::vector<std::uint32_t> val;
    detail::check_surface(input, &val, nullptr);
    open.push({score_of(val, input.size(), 0, opts), 0});
  }

  std::int32_t found = -1;
  std::vector<SHex> table_mesh;  // a complete mesh that ends with a table's mesh
  if (table) {
    if (auto m = table->lookup(input, first_new_node)) {
      table_mesh = std::move(*m);
      found = 0;
    }
  }
  while (!open.empty() && found < 0) {
    if (res.expanded >= opts.max_expanded) {
      res.reason = "search budget of " + std::to_string(opts.max_expanded) + " surfaces exhausted";
      break;
    }
    if ((res.expanded & 63) == 0 && elapsed() > opts.seconds) {
      res.reason = "time limit of " + std::to_string(opts.seconds) + " s reached after " +
                   std::to_string(res.expanded) + " surfaces";
      break;
    }
    const std::int32_t si = open.top().second;
    open.pop();
    ++res.expanded;
    if (states[si].depth >= static_cast<std::int32_t>(opts.max_hexes)) continue;
    std::vector<std::array<double, 3>> parent_pos;
    if (geometry) parent_pos = path_positions(states, si, opts.positions);
    const std::uint32_t parent_next = states[si].next_node;
    const std::vector<SQuad> parent_quads = geometry ? states[si].quads : std::vector<SQuad>{};
    expand(states, si, opts.max_quads, opts.rule, first_new_node, [&](State&& child, const std::vector<std::uint32_t>& val) {
      if (geometry) {
        std::vector<std::array<double, 3>> pos = parent_pos;
        pos.resize(child.next_node);
        const double m = detail::place_new_nodes(child.hex, parent_next, parent_quads, pos);
        if (!(m > opts.min_corner)) {
          ++res.rejected_by_geometry;
          return true;
        }
        child.fresh_pos.assign(pos.begin() + parent_next, pos.end());
      }
      if (child.quads.empty()) {
        states.push_back(std::move(child));
        found = static_cast<std::int32_t>(states.size() - 1);
        return false;
      }
      std::string code = canonical_code(child.quads);
      if (table && table->contains_code(code)) {
        auto rest = table->lookup(child.quads, child.next_node);
        if (rest) {
          auto hexes = path_hexes(states, si);
          hexes.push_back(child.hex);
          hexes.insert(hexes.end(), rest->begin(), rest->end());
          if (check_mesh_of(hexes, input, opts.rule).empty()) {
            if (res.alternatives.size() + 1 < opts.max_results) {
              res.alternatives.push_back(std::move(hexes));  // keep it, and look for more
              return true;
            }
            table_mesh = std::move(hexes);
            found = si;
            return false;
          }
        }
      }
      if (!visited.insert(std::move(code)).second) return true;
      const double sc = score_of(val, child.quads.size(), child.depth, opts);
      states.push_back(std::move(child));
      open.push({sc, static_cast<std::int32_t>(states.size() - 1)});
      return true;
    });
  }
  res.visited = visited.size();
  res.seconds = elapsed();
  if (found < 0 && !res.alternatives.empty()) {  // fewer than max_results found: the last one is the result
    table_mesh = std::move(res.alternatives.back());
    res.alternatives.pop_back();
    found = 0;
  }
  if (found >= 0) {
    res.closed = true;
    res.reason.clear();
    res.hexes = table_mesh.empty() ? path_hexes(states, found) : std::move(table_mesh);
    if (geometry) res.positions = path_positions(states, found, opts.positions);
    std::uint32_t top = first_new_node;
    for (const auto& h : res.hexes)
      for (auto n : h) top = std::max(top, n + 1);
    res.new_nodes = top - first_new_node;
    if (const std::string why = check_mesh_of(res.hexes, input, opts.rule); !why.empty()) {
      res.closed = false;
      res.reason = "internal: the mesh found fails its check: " + why;
      res.hexes.clear();
    }
  } else if (res.reason.empty()) {
    res.reason = "no sequence of glued hexes empties the surface (" + std::to_string(visited.size()) +
                 " surfaces seen)";
  }
  return res;
}

const char* rule_name(Rule r) {
  switch (r) {
    case Rule::weak: return "weak";
    case Rule::manifold_links: return "manifold_links";
    case Rule::complex: return "complex";
    case Rule::links_faces: return "links_faces";
  }
  return "?";
}

std::string check_mesh_of(const std::vector<SHex>& hexes, const std::vector<SQuad>& quads, Rule rule) {
  std::map<std::array<std::uint32_t, 4>, std::vector<std::pair<std::size_t, SQuad>>> faces;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    auto s = hexes[h];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) return "hex " + std::to_string(h) + " repeats a node";
    for (const auto& f : kHexFaces) {
      const SQuad face{hexes[h][f[0]], hexes[h][f[1]], hexes[h][f[2]], hexes[h][f[3]]};
      faces[sorted4(face)].push_back({h, face});
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, int> shared;
  std::vector<SQuad> boundary;
  for (const auto& [key, list] : faces) {
    if (list.size() > 2) return "a face is in " + std::to_string(list.size()) + " hexes";
    if (list.size() == 2) {
      SQuad rev{list[1].second[0], list[1].second[3], list[1].second[2], list[1].second[1]};
      if (!same_cycle(list[0].second, rev)) return "two hexes share a face with the same orientation";
      auto p = std::minmax(list[0].first, list[1].first);
      if (++shared[{p.first, p.second}] > 1)
        return "hexes " + std::to_string(p.first) + " and " + std::to_string(p.second) + " share two faces";
    } else {
      boundary.push_back(list[0].second);
    }
  }
  if (boundary.size() != quads.size())
    return "the boundary has " + std::to_string(boundary.size()) + " quads, the surface " + std::to_string(quads.size());
  // two hexes meet in one face, one edge, one node or not at all (a polyhedral complex)
  if (rule == Rule::manifold_links || rule == Rule::links_faces) {
    std::map<std::uint32_t, std::vector<std::pair<std::size_t, SHex>>> at;
    for (std::size_t h = 0; h < hexes.size(); ++h)
      for (auto n : hexes[h]) at[n].push_back({h, hexes[h]});
    std::vector<char> on_boundary;
    for (const auto& q : quads)
      for (auto n : q) {
        if (n >= on_boundary.size()) on_boundary.resize(n + 1, 0);
        on_boundary[n] = 1;
      }
    for (const auto& [n, hs] : at) {
      const bool bnd = n < on_boundary.size() && on_boundary[n];
      const std::string why =
          detail::check_link(n, hs, bnd ? detail::LinkState::final_boundary : detail::LinkState::final_interior);
      if (!why.empty()) return why;
    }
  }
  if (rule == Rule::complex || rule == Rule::links_faces) {
    std::map<std::uint32_t, std::vector<std::size_t>> at;
    for (std::size_t h = 0; h < hexes.size(); ++h)
      for (auto n : hexes[h]) at[n].push_back(h);
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::uint32_t>> common;
    for (const auto& [n, hs] : at)
      for (std::size_t i = 0; i < hs.size(); ++i)
        for (std::size_t j = i + 1; j < hs.size(); ++j) common[{hs[i], hs[j]}].push_back(n);
    constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    auto is_edge = [&](const SHex& h, std::uint32_t a, std::uint32_t b) {
      for (const auto& e : kEdges)
        if ((h[e[0]] == a && h[e[1]] == b) || (h[e[0]] == b && h[e[1]] == a)) return true;
      return false;
    };
    auto is_face = [&](const SHex& h, std::array<std::uint32_t, 4> k) {
      std::sort(k.begin(), k.end());
      for (const auto& f : kHexFaces)
        if (sorted4({h[f[0]], h[f[1]], h[f[2]], h[f[3]]}) == k) return true;
      return false;
    };
    for (const auto& [pair, ns] : common) {
      const SHex &a = hexes[pair.first], &b = hexes[pair.second];
      const std::string who = "hexes " + std::to_string(pair.first) + " and " + std::to_string(pair.second);
      if (rule == Rule::complex && ns.size() == 2 && !(is_edge(a, ns[0], ns[1]) && is_edge(b, ns[0], ns[1])))
        return who + " share two nodes that are not an edge of both";
      if (ns.size() == 3 || ns.size() > 4) return who + " share " + std::to_string(ns.size()) + " nodes";
      if (ns.size() == 4 && !(is_face(a, {ns[0], ns[1], ns[2], ns[3]}) && is_face(b, {ns[0], ns[1], ns[2], ns[3]})))
        return who + " share four nodes that are not a face of both";
    }
  }
  std::map<std::array<std::uint32_t, 4>, SQuad> by_key;
  for (const auto& b : boundary) by_key[sorted4(b)] = b;
  for (std::size_t i = 0; i < quads.size(); ++i) {
    auto it = by_key.find(sorted4(quads[i]));
    if (it == by_key.end()) return "quad " + std::to_string(i) + " of the surface is not a boundary face";
    if (!same_cycle(it->second, quads[i])) return "quad " + std::to_string(i) + " is a boundary face turned inside out";
  }
  return {};
}


// ---- the table of meshed surfaces ---------------------------------------------------------------------------

struct MeshTable::Impl {
  std::vector<State> states;                         // cavity orientation: each surface is its mesh's boundary reversed
  std::unordered_map<std::string, std::int32_t> by_code;
  bool complete = true;
  Rule rule = Rule::complex;
};

MeshTable::MeshTable() : impl_(std::make_unique<Impl>()) {}
MeshTable::MeshTable(MeshTable&&) noexcept = default;
MeshTable& MeshTable::operator=(MeshTable&&) noexcept = default;
MeshTable::~MeshTable() = default;

MeshTable MeshTable::build(const Options& opts) {
  MeshTable t;
  t.impl_->rule = opts.rule;
  auto& st = t.impl_->states;
  const auto t0 = std::chrono::steady_clock::now();
  {
    State root;
    for (const auto& f : hex_surface()) root.quads.push_back({f[0], f[3], f[2], f[1]});
    root.owner.assign(6, 0);
    root.hex = {0, 1, 3, 2, 4, 5, 7, 6};
    root.has_hex = true;
    root.depth = 1;
    root.next_node = 8;
    st.push_back(std::move(root));
    t.impl_->by_code.emplace(canonical_code(st[0].quads), 0);
  }
  for (std::size_t head = 0; head < st.size(); ++head) {
    if (st.size() >= opts.max_entries ||
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > opts.seconds) {
      t.impl_->complete = false;
      break;
    }
    expand(st, static_cast<std::int32_t>(head), opts.max_quads, opts.rule, 0, [&](State&& child, const std::vector<std::uint32_t>&) {
      if (child.quads.empty()) return true;
      std::string code = canonical_code(child.quads);
      if (t.impl_->by_code.count(code)) return true;
      t.impl_->by_code.emplace(std::move(code), static_cast<std::int32_t>(st.size()));
      st.push_back(std::move(child));
      return true;
    });
  }
  return t;
}

std::size_t MeshTable::size() const { return impl_->states.size(); }
bool MeshTable::complete() const { return impl_->complete; }

std::map<std::size_t, std::size_t> MeshTable::histogram() const {
  std::map<std::size_t, std::size_t> h;
  for (const auto& s : impl_->states) ++h[s.quads.size()];
  return h;
}

std::size_t MeshTable::max_hexes() const {
  std::size_t m = 0;
  for (const auto& s : impl_->states) m = std::max(m, static_cast<std::size_t>(s.depth));
  return m;
}

bool MeshTable::contains_code(const std::string& code) const { return impl_->by_code.count(code) != 0; }
Rule MeshTable::rule() const { return impl_->rule; }

std::optional<std::vector<SHex>> MeshTable::lookup(const std::vector<SQuad>& quads, std::uint32_t first_new_node,
                                                   std::uint32_t* new_nodes) const {
  std::vector<std::uint32_t> target_nodes;
  int target_dir = 0;
  const std::string code = detail::canonical(quads, true, &target_nodes, &target_dir);
  auto it = impl_->by_code.find(code);
  if (it == impl_->by_code.end()) return std::nullopt;
  const State& e = impl_->states[static_cast<std::size_t>(it->second)];
  std::vector<std::uint32_t> entry_nodes;
  int entry_dir = 0;
  detail::canonical(e.quads, true, &entry_nodes, &entry_dir);
  std::unordered_map<std::uint32_t, std::uint32_t> map;
  for (std::size_t l = 0; l < entry_nodes.size(); ++l) map[entry_nodes[l]] = target_nodes[l];
  std::uint32_t fresh = first_new_node;
  std::vector<SHex> out = path_hexes(impl_->states, it->second);
  // same reading direction: the target is the entry's surface, i.e. its mesh's boundary reversed: mirror the mesh
  const bool mirror = target_dir == entry_dir;
  for (auto& h : out) {
    for (auto& n : h) {
      auto [m, inserted] = map.try_emplace(n, fresh);
      if (inserted) ++fresh;
      n = m->second;
    }
    if (mirror) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  }
  if (new_nodes) *new_nodes = fresh - first_new_node;
  if (!check_mesh_of(out, quads, impl_->rule).empty()) return std::nullopt;
  return out;
}

}  // namespace hexloom::hexsearch
