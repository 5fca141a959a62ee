// Uniform 2x2x2 refinement of hex connectivity, and the .hxt template format (template.hpp).
#include "hexloom/hexsearch/template.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace hexloom::hexsearch {

namespace {

/// Lattice coordinates of the Exodus HEX8 corners.
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

struct Centres {
  std::map<std::vector<std::uint32_t>, std::uint32_t> ids;  // sorted parent nodes -> new node
  std::vector<std::vector<std::uint32_t>> parents;
  std::uint32_t next;
  std::uint32_t get(std::vector<std::uint32_t> key) {
    std::sort(key.begin(), key.end());
    if (key.size() == 1) return key[0];
    auto [it, inserted] = ids.try_emplace(key, next);
    if (inserted) {
      parents.push_back(key);
      ++next;
    }
    return it->second;
  }
  /// The midpoints of a quad's four edges, edge k from corner k to corner k + 1.
  std::array<std::uint32_t, 4> edge_midpoints(const SQuad& q) {
    std::array<std::uint32_t, 4> m{};
    for (int k = 0; k < 4; ++k) m[k] = get({q[k], q[(k + 1) & 3]});
    return m;
  }
};

/// The four quads of q split 2x2 at its edge midpoints m and its centre o, in q's orientation.
void push_split_quad(const SQuad& q, const std::array<std::uint32_t, 4>& m, std::uint32_t o, std::vector<SQuad>& out) {
  out.push_back({q[0], m[0], o, m[3]});
  out.push_back({m[0], q[1], m[1], o});
  out.push_back({o, m[1], q[2], m[2]});
  out.push_back({m[3], o, m[2], q[3]});
}

}  // namespace

Refinement refine_2x2x2(const std::vector<SHex>& hexes, const std::vector<SQuad>& quads) {
  Refinement r;
  std::uint32_t top = next_free_node(quads);
  for (const auto& h : hexes)
    for (auto n : h) top = std::max(top, n + 1);
  r.first_new_node = top;
  Centres c{{}, {}, top};
  std::vector<std::uint32_t> hex_centre(hexes.size());
  // edges and faces first (keyed by their nodes), then one centre per hex (keyed by the hex, not its node set)
  for (std::size_t hi = 0; hi < hexes.size(); ++hi) {
    const SHex& h = hexes[hi];
    // lattice point (i, j, k) in {0, 1, 2}^3 is the centre of the corners that agree with it where it is 0 or 2
    std::array<std::uint32_t, 27> lattice{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const int ones = (i == 1) + (j == 1) + (k == 1);
          std::uint32_t node;
          if (ones == 3) {
            node = 0;  // set below
          } else {
            std::vector<std::uint32_t> key;
            for (int v = 0; v < 8; ++v) {
              const int p[3] = {i, j, k};
              bool in = true;
              for (int a = 0; a < 3; ++a)
                if (p[a] != 1 && kCorner[v][a] * 2 != p[a]) in = false;
              if (in) key.push_back(h[v]);
            }
            node = c.get(key);
          }
          lattice[static_cast<std::size_t>(i * 9 + j * 3 + k)] = node;
        }
    hex_centre[hi] = c.next++;
    c.parents.push_back({h.begin(), h.end()});
    lattice[13] = hex_centre[hi];
    for (int s = 0; s < 8; ++s) {
      SHex sub{};
      for (int v = 0; v < 8; ++v) {
        const int i = kCorner[s][0] + kCorner[v][0], j = kCorner[s][1] + kCorner[v][1], k = kCorner[s][2] + kCorner[v][2];
        sub[v] = lattice[static_cast<std::size_t>(i * 9 + j * 3 + k)];
      }
      r.hexes.push_back(sub);
    }
  }
  for (std::size_t qi = 0; qi < quads.size(); ++qi) {
    const SQuad& q = quads[qi];
    std::vector<std::uint32_t> key{q.begin(), q.end()};
    std::sort(key.begin(), key.end());
    const auto face = c.ids.find(key);
    if (face == c.ids.end()) {
      r.error = "quad " + std::to_string(qi) + " is not a face of any hex";
      return r;
    }
    push_split_quad(q, c.edge_midpoints(q), face->second, r.quads);
  }
  r.parents = std::move(c.parents);
  r.node_count = c.next;
  return r;
}

std::vector<SQuad> refine_surface_2x2(const std::vector<SQuad>& quads) {
  Centres c{{}, {}, next_free_node(quads)};
  std::vector<SQuad> out;
  for (const SQuad& q : quads) {
    const std::array<std::uint32_t, 4> m = c.edge_midpoints(q);
    const std::uint32_t o = c.next++;
    c.parents.emplace_back();
    push_split_quad(q, m, o, out);
  }
  return out;
}

bool parse_template(const std::string& text, HexTemplate& out, std::string* error) {
  out = HexTemplate{};
  // tokens with their line numbers, comments stripped
  std::vector<std::pair<std::string, int>> tok;
  {
    std::istringstream in(text);
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
      std::istringstream ls(line);
      std::string w;
      while (ls >> w) tok.push_back({w, ln});
    }
  }
  std::size_t p = 0;
  auto fail = [&](const std::string& what) {
    if (error) {
      const int ln = p < tok.size() ? tok[p].second : (tok.empty() ? 0 : tok.back().second);
      *error = "line " + std::to_string(ln) + ": " + what;
    }
    return false;
  };
  auto word = [&](std::string& w) {
    if (p >= tok.size()) return false;
    w = tok[p++].first;
    return true;
  };
  auto number = [&](double& v) {
    if (p >= tok.size()) return false;
    try {
      std::size_t used = 0;
      v = std::stod(tok[p].first, &used);
      if (used != tok[p].first.size()) return false;
    } catch (...) {
      return false;
    }
    ++p;
    return true;
  };
  auto count = [&](std::uint64_t& v) {
    if (p >= tok.size() || tok[p].first.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::stoull(tok[p].first);
    ++p;
    return true;
  };
  std::string w;
  std::uint64_t n = 0;
  if (!word(w) || w != "hxt" || !count(n) || n != 1) return fail("expected 'hxt 1'");
  bool have_nodes = false, have_quads = false, have_hexes = false;
  while (p < tok.size()) {
    word(w);
    if (w == "name") {
      if (!word(out.name)) return fail("'name' without a name");
    } else if (w == "nodes") {
      if (!count(n)) return fail("'nodes' needs a count");
      out.nodes.resize(n);
      for (auto& x : out.nodes)
        for (auto& v : x)
          if (!number(v)) return fail("expected a coordinate");
      have_nodes = true;
    } else if (w == "quads" || w == "hexes") {
      const bool quads = w == "quads";
      if (!count(n)) return fail("'" + w + "' needs a count");
      for (std::uint64_t e = 0; e < n; ++e) {
        std::array<std::uint32_t, 8> ids{};
        for (int k = 0; k < (quads ? 4 : 8); ++k) {
          std::uint64_t id = 0;
          if (!count(id)) return fail("expected a node id in " + w.substr(0, 4) + " " + std::to_string(e));
          if (!have_nodes || id >= out.nodes.size())
            return (--p, fail("node id " + std::to_string(id) + " out of range (nodes must come first)"));
          ids[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(id);
        }
        if (quads)
          out.quads.push_back({ids[0], ids[1], ids[2], ids[3]});
        else
          out.hexes.push_back(ids);
      }
      (quads ? have_quads : have_hexes) = true;
    } else {
      --p;
      return fail("unknown keyword '" + w + "'");
    }
  }
  if (!have_nodes || !have_quads || !have_hexes) return fail("a template needs 'nodes', 'quads' and 'hexes'");
  return true;
}

bool load_template(const std::string& path, HexTemplate& out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = path + ": cannot be read";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string why;
  if (!parse_template(ss.str(), out, &why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  return true;
}

std::string format_template(const HexTemplate& t, const std::string& comment) {
  std::ostringstream o;
  std::istringstream c(comment);
  for (std::string line; std::getline(c, line);) o << "# " << line << "\n";
  o << "hxt 1\nname " << (t.name.empty() ? "unnamed" : t.name) << "\nnodes " << t.nodes.size() << "\n";
  o << std::setprecision(17);
  for (const auto& x : t.nodes) o << x[0] << " " << x[1] << " " << x[2] << "\n";
  o << "quads " << t.quads.size() << "\n";
  for (const auto& q : t.quads) o << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  o << "hexes " << t.hexes.size() << "\n";
  for (const auto& h : t.hexes) {
    for (int k = 0; k < 8; ++k) o << h[static_cast<std::size_t>(k)] << (k < 7 ? " " : "\n");
  }
  return o.str();
}

}  // namespace hexloom::hexsearch
