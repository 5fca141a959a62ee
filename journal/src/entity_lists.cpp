// Entity lists of CUBIT journals (journal-syntax.md §2.16): ids, ranges, `all`, `except`, names, `in <list>`
// (chained, also through groups and mesh entities), `with <filter>` (`not`, `and`, `or`, parentheses,
// comparisons), IDless references `(at x y z ordinal n [ordered])`, and the mesh entities node, edge, face, hex.
// Every command that takes an entity list goes through parse_kind_ids.
#include "entity_lists.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "hexloom/core/error.hpp"
#include "registry.hpp"

namespace hexloom::journal {

// ---- Selection ----

namespace {
using Key4 = std::array<std::uint32_t, 4>;
using Key8 = std::array<std::uint32_t, 8>;
template <std::size_t N, class A>
std::array<std::uint32_t, N> sorted_key(const A& nodes) {
  std::array<std::uint32_t, N> k;
  for (std::size_t i = 0; i < N; ++i) k[i] = nodes[i].v;
  std::sort(k.begin(), k.end());
  return k;
}
template <class T, class KeyFn>
void add_unique(std::vector<T>& to, const std::vector<T>& from, KeyFn key) {
  std::set<decltype(key(from.front()))> have;
  for (const T& t : to) have.insert(key(t));
  for (const T& t : from)
    if (have.insert(key(t)).second) to.push_back(t);
}
template <class T, class KeyFn>
void remove_all(std::vector<T>& from, const std::vector<T>& what, KeyFn key, bool keep_listed) {
  std::set<decltype(key(from.front()))> drop;
  for (const T& t : what) drop.insert(key(t));
  std::erase_if(from, [&](const T& t) { return (drop.count(key(t)) != 0) != keep_listed; });
}
auto geom_key = [](const std::pair<geom::EntityType, int>& g) { return std::pair<int, int>(static_cast<int>(g.first), g.second); };
auto int_key = [](int i) { return i; };
auto node_key = [](NodeId n) { return n.v; };
auto edge_key = [](const std::array<NodeId, 2>& e) { return std::pair(std::min(e[0].v, e[1].v), std::max(e[0].v, e[1].v)); };
auto face_key = [](const Quad& q) { return sorted_key<4>(q); };
auto hex_key = [](const Hex& h) { return sorted_key<8>(h); };
auto tri_key = [](const Tri& t) { return sorted_key<3>(t); };
}  // namespace

void Selection::add(const Selection& o) {
  add_unique(geometry, o.geometry, geom_key);
  add_unique(groups, o.groups, int_key);
  add_unique(nodes, o.nodes, node_key);
  add_unique(edges, o.edges, edge_key);
  add_unique(faces, o.faces, face_key);
  add_unique(hexes, o.hexes, hex_key);
  add_unique(tris, o.tris, tri_key);
}
void Selection::remove(const Selection& o) {
  remove_all(geometry, o.geometry, geom_key, false);
  remove_all(groups, o.groups, int_key, false);
  remove_all(nodes, o.nodes, node_key, false);
  remove_all(edges, o.edges, edge_key, false);
  remove_all(faces, o.faces, face_key, false);
  remove_all(hexes, o.hexes, hex_key, false);
  remove_all(tris, o.tris, tri_key, false);
}
void Selection::intersect(const Selection& o) {
  remove_all(geometry, o.geometry, geom_key, true);
  remove_all(groups, o.groups, int_key, true);
  remove_all(nodes, o.nodes, node_key, true);
  remove_all(edges, o.edges, edge_key, true);
  remove_all(faces, o.faces, face_key, true);
  remove_all(hexes, o.hexes, hex_key, true);
  remove_all(tris, o.tris, tri_key, true);
}

}  // namespace hexloom::journal

namespace hexloom::journal::detail {

using geom::EntityType;

std::optional<Kind> kind_word(const Token& t) {
  if (t.quoted || t.text.empty()) return std::nullopt;
  static const std::pair<const char*, Kind> words[] = {
      {"body", Kind::Body},   {"volume", Kind::Volume}, {"surface", Kind::Surface}, {"curve", Kind::Curve},
      {"vertex", Kind::Vertex}, {"group", Kind::Group}, {"node", Kind::Node},       {"edge", Kind::Edge},
      {"face", Kind::Face},   {"quad", Kind::Face},     {"tri", Kind::Tri},         {"hex", Kind::Hex}};
  std::optional<Kind> hit;
  int n = 0;
  for (auto& [w, k] : words) {
    if (t.text.size() == std::strlen(w) && is_prefix(t.text, w)) return k;
    if (is_prefix(t.text, w)) { hit = k; ++n; }
  }
  if (n == 1) return hit;
  return std::nullopt;
}

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::Group: return "group";
    case Kind::Node: return "node";
    case Kind::Edge: return "edge";
    case Kind::Face: return "face";
    case Kind::Tri: return "tri";
    case Kind::Hex: return "hex";
    default: return entity_name(to_geom(k));
  }
}

namespace {

/// The journal numbering of the mesh entities (selection.hpp), built when a list names them.
class MeshIndex {
 public:
  explicit MeshIndex(const ModelMesh& m) : m_(m) {
    for (auto& [s, quads] : m.surface_quads)
      for (std::size_t i = 0; i < quads.size(); ++i) faces_.push_back({s, quads[i]});
    for (auto& [v, hexes] : m.volume_hexes)
      for (std::size_t i = 0; i < hexes.size(); ++i) hexes_.push_back({v, hexes[i]});
    for (auto& [sf, tris] : m.surface_tris)
      for (const Tri& t : tris) tris_.push_back({sf, t});
    for (auto& [c, nodes] : m.curve_nodes)
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i) edges_.push_back({c, {nodes[i], nodes[i + 1]}});
    used_.assign(m.num_nodes(), 0);
    for (auto& [vx, n] : m.vertex_node) used_[n.idx()] = 1;
    for (auto& [c, nodes] : m.curve_nodes)
      for (NodeId n : nodes) used_[n.idx()] = 1;
    for (auto& f : faces_)
      for (NodeId n : f.second) used_[n.idx()] = 1;
    for (auto& h : hexes_)
      for (NodeId n : h.second) used_[n.idx()] = 1;
    for (auto& t : tris_)
      for (NodeId n : t.second) used_[n.idx()] = 1;
    for (auto& [v, tets] : m.volume_tets)
      for (const Tet& t : tets)
        for (NodeId n : t) used_[n.idx()] = 1;
  }
  [[nodiscard]] std::size_t count(Kind k) const {
    switch (k) {
      case Kind::Node: return m_.num_nodes();
      case Kind::Edge: return edges_.size();
      case Kind::Face: return faces_.size();
      case Kind::Hex: return hexes_.size();
      case Kind::Tri: return tris_.size();
      default: return 0;
    }
  }
  [[nodiscard]] bool exists(Kind k, int id) const {
    if (id < 1 || static_cast<std::size_t>(id) > count(k)) return false;
    return k != Kind::Node || used_[static_cast<std::size_t>(id - 1)];
  }
  [[nodiscard]] std::vector<int> all(Kind k) const {
    std::vector<int> out;
    for (std::size_t i = 1; i <= count(k); ++i)
      if (k != Kind::Node || used_[i - 1]) out.push_back(static_cast<int>(i));
    return out;
  }
  /// Nodes of a mesh entity.
  [[nodiscard]] std::vector<NodeId> nodes(Kind k, int id) const {
    auto i = static_cast<std::size_t>(id - 1);
    switch (k) {
      case Kind::Node: return {NodeId(static_cast<std::uint32_t>(i))};
      case Kind::Edge: return {edges_[i].second[0], edges_[i].second[1]};
      case Kind::Face: return {faces_[i].second.begin(), faces_[i].second.end()};
      case Kind::Hex: return {hexes_[i].second.begin(), hexes_[i].second.end()};
      case Kind::Tri: return {tris_[i].second.begin(), tris_[i].second.end()};
      default: return {};
    }
  }
  /// The geometry entity whose mesh holds it.
  [[nodiscard]] GeomRef owner(Kind k, int id) const {
    auto i = static_cast<std::size_t>(id - 1);
    switch (k) {
      case Kind::Node: return m_.node_owner(NodeId(static_cast<std::uint32_t>(i)));
      case Kind::Edge: return GeomRef::curve(edges_[i].first);
      case Kind::Face: return GeomRef::surface(faces_[i].first);
      case Kind::Hex: return GeomRef::volume(hexes_[i].first);
      case Kind::Tri: return GeomRef::surface(tris_[i].first);
      default: return {};
    }
  }
  [[nodiscard]] const Quad& face(int id) const { return faces_[static_cast<std::size_t>(id - 1)].second; }
  [[nodiscard]] const Hex& hex(int id) const { return hexes_[static_cast<std::size_t>(id - 1)].second; }
  [[nodiscard]] const Tri& tri(int id) const { return tris_[static_cast<std::size_t>(id - 1)].second; }
  [[nodiscard]] int tri_id(const Tri& t) const {
    if (tri_ids_.empty())
      for (std::size_t i = 0; i < tris_.size(); ++i) tri_ids_.emplace(sorted_key<3>(tris_[i].second), static_cast<int>(i + 1));
    auto it = tri_ids_.find(sorted_key<3>(t));
    return it == tri_ids_.end() ? 0 : it->second;
  }
  [[nodiscard]] const std::array<NodeId, 2>& edge(int id) const { return edges_[static_cast<std::size_t>(id - 1)].second; }
  [[nodiscard]] Vec3 centroid(Kind k, int id) const {
    auto ns = nodes(k, id);
    Vec3 c{};
    for (NodeId n : ns) c += m_.position(n);
    return ns.empty() ? c : c / static_cast<double>(ns.size());
  }
  /// Ids of the mesh entities of kind k whose nodes are the given ones (faces, hexes, edges by their node sets).
  [[nodiscard]] int face_id(const Quad& q) const {
    if (face_ids_.empty())
      for (std::size_t i = 0; i < faces_.size(); ++i) face_ids_.emplace(face_key(faces_[i].second), static_cast<int>(i + 1));
    auto it = face_ids_.find(face_key(q));
    return it == face_ids_.end() ? 0 : it->second;
  }
  [[nodiscard]] int hex_id(const Hex& h) const {
    if (hex_ids_.empty())
      for (std::size_t i = 0; i < hexes_.size(); ++i) hex_ids_.emplace(hex_key(hexes_[i].second), static_cast<int>(i + 1));
    auto it = hex_ids_.find(hex_key(h));
    return it == hex_ids_.end() ? 0 : it->second;
  }
  [[nodiscard]] int edge_id(const std::array<NodeId, 2>& e) const {
    if (edge_ids_.empty())
      for (std::size_t i = 0; i < edges_.size(); ++i) edge_ids_.emplace(edge_key(edges_[i].second), static_cast<int>(i + 1));
    auto it = edge_ids_.find(edge_key(e));
    return it == edge_ids_.end() ? 0 : it->second;
  }
  /// Mesh entities of kind k (edge, face, hex) with at least `min_hits` of their nodes among `in_set` (0: all).
  [[nodiscard]] std::vector<int> touching(Kind k, const std::vector<char>& in_set, std::size_t min_hits) const {
    std::vector<int> out;
    for (std::size_t i = 1; i <= count(k); ++i) {
      auto ns = nodes(k, static_cast<int>(i));
      std::size_t hits = 0;
      for (NodeId n : ns) hits += in_set[n.idx()] != 0;
      if (min_hits == 0 ? hits == ns.size() : hits >= min_hits) out.push_back(static_cast<int>(i));
    }
    return out;
  }
  [[nodiscard]] std::size_t num_nodes() const { return m_.num_nodes(); }

 private:
  struct ArrHash {
    template <class T>
    std::size_t operator()(const T& k) const noexcept {
      std::size_t h = 1469598103934665603ull;
      for (auto v : k) h = (h ^ v) * 1099511628211ull;
      return h;
    }
    std::size_t operator()(const std::pair<std::uint32_t, std::uint32_t>& p) const noexcept {
      return (static_cast<std::size_t>(p.first) << 32) ^ p.second;
    }
  };
  const ModelMesh& m_;
  std::vector<std::pair<int, Quad>> faces_;
  std::vector<std::pair<int, Hex>> hexes_;
  std::vector<std::pair<int, Tri>> tris_;
  std::vector<std::pair<int, std::array<NodeId, 2>>> edges_;
  std::vector<char> used_;
  mutable std::unordered_map<Key4, int, ArrHash> face_ids_;
  mutable std::unordered_map<Key8, int, ArrHash> hex_ids_;
  mutable std::unordered_map<std::array<std::uint32_t, 3>, int, ArrHash> tri_ids_;
  mutable std::unordered_map<std::pair<std::uint32_t, std::uint32_t>, int, ArrHash> edge_ids_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Case-insensitive match with `*` wildcards (`name "fault*"`).
bool name_matches(const std::string& name, const std::string& pattern) {
  std::string n = lower(name), p = lower(pattern);
  std::function<bool(std::size_t, std::size_t)> m = [&](std::size_t i, std::size_t j) -> bool {
    if (j == p.size()) return i == n.size();
    if (p[j] == '*') return m(i, j + 1) || (i < n.size() && m(i + 1, j));
    return i < n.size() && n[i] == p[j] && m(i + 1, j + 1);
  };
  return m(0, 0);
}

/// Lexemes of the tokens ahead (for `with` filters, whose operators may be glued: `x_coord<-0.199`).
struct Lexeme {
  std::string text;
  bool quoted = false;
  std::size_t token = 0;  ///< index of its token in Args
  bool ends_token = true;
};

std::vector<Lexeme> lexemes(const Args& a) {
  std::vector<Lexeme> out;
  const auto& toks = a.tokens();
  auto op_char = [](char c) { return c == '<' || c == '>' || c == '=' || c == '!'; };
  for (std::size_t t = a.position(); t < toks.size(); ++t) {
    const Token& tk = toks[t];
    if (tk.quoted) { out.push_back({tk.text, true, t, true}); continue; }
    const std::string& s = tk.text;
    std::size_t i = 0;
    while (i < s.size()) {
      std::size_t b = i;
      bool op = op_char(s[i]);
      while (i < s.size() && op_char(s[i]) == op) ++i;
      out.push_back({s.substr(b, i - b), false, t, i == s.size()});
    }
  }
  return out;
}

const std::set<std::string>& filter_attributes() {
  static const std::set<std::string> a = {"is_merged", "is_meshed", "x_coord", "y_coord", "z_coord", "name",
                                          "id",        "length",    "area",    "volume"};
  return a;
}

class Resolver {
 public:
  Resolver(Session& s, Args& a) : s_(s), a_(a) {}

  /// `nested`: the list follows `in` without parentheses; a `with` after its ids is then the outer list's
  /// (`surface in volume all with not is_merged` filters the surfaces).
  std::vector<int> ids(Kind k, bool nested = false);
  /// `[(] <type> <ids> [)]`; `inner` after `in`.
  std::pair<Kind, std::vector<int>> typed(bool inner = false);

 private:
  MeshIndex& mi() {
    if (!mi_) mi_.emplace(s_.mesh);
    return *mi_;
  }
  [[noreturn]] void fail(const std::string& m) const { throw JournalError(fmt::format("{}: {}", a_.command(), m)); }

  bool exists(Kind k, int id) {
    if (is_geometry(k)) return s_.model.exists(to_geom(k), id);
    if (k == Kind::Group) return s_.groups.count(id) != 0;
    return mi().exists(k, id);
  }
  std::vector<int> all(Kind k) {
    if (is_geometry(k)) return s_.model.ids(to_geom(k));
    if (k == Kind::Group) {
      std::vector<int> g;
      for (auto& [id, grp] : s_.groups) g.push_back(id);
      return g;
    }
    return mi().all(k);
  }
  std::optional<int> by_name(Kind k, const std::string& name) {
    if (is_geometry(k)) return s_.model.find_by_name(to_geom(k), name);
    if (k == Kind::Group)
      for (auto& [id, g] : s_.groups)
        if (lower(g.name) == lower(name)) return id;
    return std::nullopt;
  }

  std::vector<int> related(Kind k, Kind parent, const std::vector<int>& ids);
  std::vector<int> geom_related(EntityType t, EntityType parent, int id);
  std::vector<int> at_reference(Kind k);

  // filters
  using Pred = std::function<bool(int)>;
  Pred filter(Kind k);
  Pred filter_or(Kind k, const std::vector<Lexeme>& lx, std::size_t& i);
  Pred filter_and(Kind k, const std::vector<Lexeme>& lx, std::size_t& i);
  Pred filter_unary(Kind k, const std::vector<Lexeme>& lx, std::size_t& i);
  Pred predicate(Kind k, const std::vector<Lexeme>& lx, std::size_t& i);
  double number_attr(Kind k, const std::string& attr, int id);
  bool bool_attr(Kind k, const std::string& attr, int id);
  bool with_follows() {
    if (!a_.has(1)) return false;
    const Token& t = a_.peek(1);
    if (t.quoted) return false;
    if (t.text == "(" ) return true;
    std::string first = lower(t.text);
    auto cut = first.find_first_of("<>=!");
    bool glued_op = cut != std::string::npos;
    if (glued_op) first = first.substr(0, cut);
    if (first == "not" || first == "is_merged" || first == "is_meshed") return true;
    // `with volume 2` (imprint, unite) or `with plane` are command words: a measure or name needs its comparison
    // (a word followed by a comparison is a filter, so that an unknown attribute is reported as such)
    if (glued_op) return true;
    if (!a_.has(2)) return false;
    const Token& n = a_.peek(2);
    if (first == "name" && n.quoted) return true;
    return !n.quoted && !n.text.empty() && std::string("<>=!").find(n.text[0]) != std::string::npos;
  }
  bool in_follows() {
    if (!a_.has(1)) return false;
    const Token& t = a_.peek(1);
    return !t.quoted && (t.text == "(" || kind_word(t).has_value());
  }

  Session& s_;
  Args& a_;
  std::optional<MeshIndex> mi_;
};

std::pair<Kind, std::vector<int>> Resolver::typed(bool inner) {
  bool paren = !a_.done() && !a_.peek().quoted && a_.peek().text == "(";
  if (paren) {
    // `(at x y z ...)` is a reference, not a parenthesised list; the caller handles it after a type word
    a_.next();
  }
  if (a_.done()) fail("missing entity type");
  auto k = kind_word(a_.peek());
  if (!k) a_.unexpected("an entity type (body, volume, surface, curve, vertex, group, node, edge, face, tri, hex)");
  a_.next();
  std::vector<int> v = ids(*k, inner && !paren);
  if (paren) {
    if (a_.done() || a_.peek().text != ")") a_.unexpected("')'");
    a_.next();
  }
  return {*k, v};
}

std::vector<int> Resolver::ids(Kind k, bool nested) {
  const std::string kname = kind_name(k);
  std::vector<int> base;
  bool have_base = false, except = false, any = false, used_all = false;
  std::set<int> in_range, listed;
  std::vector<int> removed;
  std::vector<Pred> keep, drop;  // `with` / `in` constraints, and those after `except`
  std::optional<std::vector<int>> first_in;  // the first `in` result, used as the base when no ids are given
  auto target = [&]() -> std::vector<int>& {
    if (!except) have_base = true;
    return except ? removed : base;
  };
  while (!a_.done()) {
    const Token& tk = a_.peek();
    if (tk.is_number()) {
      int first = a_.integer(kname + " id");
      any = true;
      if (a_.accept("to")) {
        int last = a_.integer("range end");
        int step = 1;
        if (a_.choose({"by", "step"}) >= 0) step = a_.integer("range step");
        if (step <= 0) fail("range step must be positive");
        if (last - first > 50000000) fail("range too long");
        for (int i = first; i <= last; i += step) {
          target().push_back(i);
          if (!except) in_range.insert(i);
        }
      } else {
        target().push_back(first);
        if (!except) listed.insert(first);
      }
      continue;
    }
    if (tk.quoted) {
      if (auto id = by_name(k, tk.text)) {
        a_.next();
        target().push_back(*id);
        any = true;
        continue;
      }
      if (k == Kind::Group) fail(fmt::format("no group is named '{}'", tk.text));
      break;
    }
    std::string w = tk.lower();
    if (w == "all") {
      a_.next();
      any = true;
      if (!except) used_all = true;
      auto v = all(k);
      target().insert(target().end(), v.begin(), v.end());
      continue;
    }
    if (w == "except" && any) {
      a_.next();
      except = true;
      continue;
    }
    if (w == "in" && in_follows()) {
      a_.next();
      auto [pk, pids] = typed(true);
      std::vector<int> rel = related(k, pk, pids);
      std::set<int> rs(rel.begin(), rel.end());
      Pred p = [rs](int id) { return rs.count(id) != 0; };
      if (except) drop.push_back(p);
      else {
        if (!first_in) first_in = rel;
        keep.push_back(p);
      }
      any = true;
      continue;
    }
    if (w == "with" && with_follows()) {
      if (nested && any) break;
      a_.next();
      Pred p = filter(k);
      (except ? drop : keep).push_back(p);
      any = true;
      continue;
    }
    if (w == "at" || (w == "(" && a_.has(1) && !a_.peek(1).quoted && a_.peek(1).lower() == "at")) {
      auto v = at_reference(k);
      target().insert(target().end(), v.begin(), v.end());
      any = true;
      continue;
    }
    if (w == "(" || w == ")") break;
    // a name (a word that is not an entity type, or a name that happens to be one)
    if (!kind_word(tk) || by_name(k, tk.text)) {
      if (auto id = by_name(k, tk.text)) {
        a_.next();
        target().push_back(*id);
        any = true;
        continue;
      }
    }
    break;
  }
  if (!any) {
    if (a_.done()) fail(fmt::format("missing {} id", kname));
    fail(fmt::format("'{}' is not a {} id or name", a_.peek().text, kname));
  }
  std::vector<int> cand;
  if (have_base) cand = base;
  else if (first_in) { cand = *first_in; std::sort(cand.begin(), cand.end()); }
  else cand = all(k);
  std::set<int> rem(removed.begin(), removed.end());
  std::set<int> seen;
  std::vector<int> out;
  int skipped = 0;
  for (int i : cand) {
    if (rem.count(i) || seen.count(i)) continue;
    if (!exists(k, i)) {
      if (in_range.count(i) && !listed.count(i)) { ++skipped; continue; }
      if (k == Kind::Group) fail(fmt::format("group {} does not exist", i));
      fail(fmt::format("{} {} does not exist", kname, i));
    }
    seen.insert(i);
    bool ok = std::all_of(keep.begin(), keep.end(), [&](const Pred& p) { return p(i); }) &&
              std::none_of(drop.begin(), drop.end(), [&](const Pred& p) { return p(i); });
    if (ok) out.push_back(i);
  }
  if (out.empty()) {
    // a bare `all` of an empty model stays empty, as before (`delete mesh volume all` with nothing to delete)
    if (used_all && keep.empty() && drop.empty() && removed.empty() && listed.empty() && in_range.empty()) return out;
    if (skipped > 0 && keep.empty()) fail(fmt::format("no {} in the range exists", kname));
    if (have_base && keep.empty() && drop.empty() && rem.empty()) fail(fmt::format("there is no {}", kname));
    fail(fmt::format("the {} list is empty (no {} matches it)", kname, kname));
  }
  return out;
}

std::vector<int> Resolver::at_reference(Kind k) {
  bool paren = a_.peek().text == "(";
  if (paren) a_.next();
  a_.expect("at");
  Vec3 p;
  p.x = a_.number("x");
  p.y = a_.number("y");
  p.z = a_.number("z");
  int ordinal = 1;
  for (;;) {
    if (a_.accept("ordinal")) ordinal = a_.integer("ordinal");
    else if (a_.accept("ordered")) {}
    else break;
  }
  if (paren) {
    if (a_.done() || a_.peek().text != ")") a_.unexpected("')'");
    a_.next();
  }
  if (!is_geometry(k))
    fail(fmt::format("'at x y z' names geometry (body, volume, surface, curve, vertex), not {}s", kind_name(k)));
  BBox mb = s_.model.model_bbox();
  double diag = norm(mb.size());
  double tol = std::max(1e-3 * diag, 1e-9);
  std::vector<std::pair<double, int>> hits;
  EntityType t = k == Kind::Body ? EntityType::Volume : to_geom(k);
  for (int id : s_.model.ids(t)) {
    double d = 0;
    switch (t) {
      case EntityType::Vertex: d = norm(s_.model.vertex_position(id) - p); break;
      case EntityType::Curve: d = s_.model.project_to_curve(id, p).distance; break;
      case EntityType::Surface: d = s_.model.project_to_surface(id, p).distance; break;
      default: d = s_.model.classify_point(id, p, tol) == geom::PointClass::Out ? 1e300 : 0; break;
    }
    if (d <= tol) hits.push_back({d, id});
  }
  std::sort(hits.begin(), hits.end(), [](auto& x, auto& y) { return x.second < y.second; });
  if (k == Kind::Body) {
    std::vector<std::pair<double, int>> b;
    for (auto [d, v] : hits) {
      int body = s_.model.volume_body(v);
      if (std::none_of(b.begin(), b.end(), [&](auto& e) { return e.second == body; })) b.push_back({d, body});
    }
    hits = b;
  }
  if (hits.empty())
    fail(fmt::format("no {} at ({:g}, {:g}, {:g}) (within {:g})", kind_name(k), p.x, p.y, p.z, tol));
  if (ordinal < 1 || static_cast<std::size_t>(ordinal) > hits.size())
    fail(fmt::format("{} at ({:g}, {:g}, {:g}) ordinal {}: only {} {} there", kind_name(k), p.x, p.y, p.z, ordinal,
                     hits.size(), kind_name(k)));
  return {hits[static_cast<std::size_t>(ordinal - 1)].second};
}

std::vector<int> Resolver::geom_related(EntityType t, EntityType parent, int p) {
  const geom::Model& m = s_.model;
  if (t == parent) return {p};
  auto cat = [](std::vector<int>& to, const std::vector<int>& from) { to.insert(to.end(), from.begin(), from.end()); };
  std::vector<int> out;
  switch (parent) {
    case EntityType::Body:
      for (int v : m.body_volumes(p)) cat(out, geom_related(t, EntityType::Volume, v));
      break;
    case EntityType::Volume:
      if (t == EntityType::Surface) out = m.volume_surfaces(p);
      else if (t == EntityType::Curve) out = m.volume_curves(p);
      else if (t == EntityType::Vertex) out = m.volume_vertices(p);
      else if (t == EntityType::Body) out = {m.volume_body(p)};
      break;
    case EntityType::Surface:
      if (t == EntityType::Curve) out = m.surface_curves(p);
      else if (t == EntityType::Vertex) out = m.surface_vertices(p);
      else if (t == EntityType::Volume) out = m.surface_volumes(p);
      else if (t == EntityType::Body)
        for (int v : m.surface_volumes(p)) out.push_back(m.volume_body(v));
      break;
    case EntityType::Curve:
      if (t == EntityType::Vertex) { auto v = m.curve_vertices(p); out = {v[0], v[1]}; }
      else if (t == EntityType::Surface) out = m.curve_surfaces(p);
      else
        for (int f : m.curve_surfaces(p)) cat(out, geom_related(t, EntityType::Surface, f));
      break;
    case EntityType::Vertex:
      if (t == EntityType::Curve) out = m.vertex_curves(p);
      else
        for (int c : m.vertex_curves(p)) cat(out, geom_related(t, EntityType::Curve, c));
      break;
  }
  std::erase_if(out, [](int i) { return i <= 0; });  // hidden seam curves and their vertices
  return out;
}

std::vector<int> Resolver::related(Kind k, Kind parent, const std::vector<int>& ids) {
  std::vector<int> out;
  auto cat = [&](const std::vector<int>& v) { out.insert(out.end(), v.begin(), v.end()); };
  if (parent == Kind::Group) {
    // the members of kind k, and what is of kind k in the other members
    Selection members;
    for (int g : ids) {
      Selection one;
      one.groups = {g};
      members.add(expand_groups(s_, one));
    }
    if (k == Kind::Group) fail("'group in group' is not supported: name the groups by id or name");
    // downward only: `surface in group g` is g's surfaces and the surfaces of its volumes and bodies, not the
    // surfaces next to its curves; mesh entities come from the geometry and from bigger mesh entities
    auto dim = [](Kind x) {
      switch (x) {
        case Kind::Vertex: case Kind::Node: return 0;
        case Kind::Curve: case Kind::Edge: return 1;
        case Kind::Surface: case Kind::Face: case Kind::Tri: return 2;
        case Kind::Volume: case Kind::Hex: return 3;
        default: return 4;
      }
    };
    for (Kind pk : {Kind::Vertex, Kind::Curve, Kind::Surface, Kind::Volume, Kind::Body, Kind::Node, Kind::Edge,
                    Kind::Face, Kind::Tri, Kind::Hex}) {
      if (pk != k && (dim(pk) < dim(k) || (dim(pk) == dim(k) && is_geometry(pk) == is_geometry(k)))) continue;
      if (is_geometry(k) && !is_geometry(pk)) continue;
      std::vector<int> pids = selection_ids(s_, members, pk, a_.command());
      if (!pids.empty()) cat(related(k, pk, pids));
    }
  } else if (k == Kind::Group) {
    // groups holding any of the entities
    std::set<int> want(ids.begin(), ids.end());
    for (auto& [gid, g] : s_.groups) {
      auto mine = selection_ids(s_, expand_groups(s_, g.members), parent, a_.command());
      if (std::any_of(mine.begin(), mine.end(), [&](int i) { return want.count(i) != 0; })) out.push_back(gid);
    }
  } else if (is_geometry(k) && is_geometry(parent)) {
    for (int p : ids) cat(geom_related(to_geom(k), to_geom(parent), p));
  } else if (k == parent) {
    out = ids;
  } else if (is_geometry(k)) {
    // geometry in mesh entities: their owners, then the geometry related to those
    std::set<std::pair<int, int>> owners;
    for (int id : ids) {
      GeomRef g = mi().owner(parent, id);
      if (g.valid()) owners.insert({g.dim, g.id});
    }
    for (auto [dim, gid] : owners) cat(geom_related(to_geom(k), static_cast<EntityType>(dim), gid));
  } else {
    // mesh entities of kind k in `parent` entities: through the nodes
    std::vector<char> in_set(mi().num_nodes(), 0);
    std::vector<GeomRef> geoms;
    if (is_geometry(parent)) {
      std::vector<int> pids = ids;
      EntityType pt = to_geom(parent);
      if (pt == EntityType::Body) {
        pids = s_.model.bodies_volumes(ids);
        pt = EntityType::Volume;
      }
      for (int p : pids) {
        GeomRef g{static_cast<std::int8_t>(static_cast<int>(pt)), p};
        geoms.push_back(g);
        for (NodeId n : s_.mesh.nodes_of(g)) in_set[n.idx()] = 1;
      }
    } else {
      for (int id : ids)
        for (NodeId n : mi().nodes(parent, id)) in_set[n.idx()] = 1;
    }
    if (k == Kind::Node) {
      for (std::size_t i = 0; i < in_set.size(); ++i)
        if (in_set[i]) out.push_back(static_cast<int>(i + 1));
    } else if (is_geometry(parent)) {
      // a mesh entity is in a geometry entity when its owner is (faces of a surface, hexes of a volume, edges of a
      // curve), or, for lower-dimensional geometry, when all (faces, hexes: any) of its nodes lie in it
      int kdim = k == Kind::Edge ? 1 : (k == Kind::Face || k == Kind::Tri) ? 2 : 3;
      for (const GeomRef& g : geoms) {
        std::vector<int> pids{g.id};
        if (g.dim > kdim) {
          // children of dimension kdim: surfaces of a volume for faces, curves of a volume or surface for edges
          EntityType ct = static_cast<EntityType>(kdim);
          pids = geom_related(ct, static_cast<EntityType>(g.dim), g.id);
        }
        if (g.dim >= kdim) {
          std::set<int> owners(pids.begin(), pids.end());
          for (std::size_t i = 1; i <= mi().count(k); ++i) {
            GeomRef o = mi().owner(k, static_cast<int>(i));
            if (o.dim == kdim && owners.count(o.id)) out.push_back(static_cast<int>(i));
          }
        } else {
          // hexes with a face on a surface (4 nodes), faces and hexes along a curve (2), anything at a vertex (1)
          std::vector<char> one(mi().num_nodes(), 0);
          for (NodeId n : s_.mesh.nodes_of(g)) one[n.idx()] = 1;
          std::size_t min_hits = g.dim == 2 ? 4 : g.dim == 1 ? 2 : 1;
          cat(mi().touching(k, one, min_hits));
        }
      }
    } else {
      // faces of hexes, edges of faces (all their nodes in one parent); hexes on faces, at nodes (all the parent's
      // nodes in them)
      int kdim = k == Kind::Edge ? 1 : (k == Kind::Face || k == Kind::Tri) ? 2 : 3;
      int pdim = parent == Kind::Node ? 0 : parent == Kind::Edge ? 1 : (parent == Kind::Face || parent == Kind::Tri) ? 2 : 3;
      for (int id : mi().touching(k, in_set, 1)) {
        auto kn = mi().nodes(k, id);
        std::set<std::uint32_t> ks;
        for (NodeId n : kn) ks.insert(n.v);
        for (int p : ids) {
          auto pn = mi().nodes(parent, p);
          std::set<std::uint32_t> ps;
          for (NodeId n : pn) ps.insert(n.v);
          bool ok = pdim > kdim ? std::includes(ps.begin(), ps.end(), ks.begin(), ks.end())
                                : std::includes(ks.begin(), ks.end(), ps.begin(), ps.end());
          if (ok) { out.push_back(id); break; }
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- with filters ----

Resolver::Pred Resolver::filter(Kind k) {
  std::vector<Lexeme> lx = lexemes(a_);
  std::size_t i = 0;
  Pred p = filter_or(k, lx, i);
  // where the filter ended must be a token boundary
  if (i < lx.size() && i > 0 && !lx[i - 1].ends_token)
    fail(fmt::format("cannot read the filter at '{}'", lx[i].text));
  a_.seek(i < lx.size() ? lx[i].token : a_.tokens().size());
  return p;
}

Resolver::Pred Resolver::filter_or(Kind k, const std::vector<Lexeme>& lx, std::size_t& i) {
  Pred p = filter_and(k, lx, i);
  while (i < lx.size() && !lx[i].quoted && lower(lx[i].text) == "or") {
    ++i;
    Pred q = filter_and(k, lx, i);
    p = [p, q](int id) { return p(id) || q(id); };
  }
  return p;
}

Resolver::Pred Resolver::filter_and(Kind k, const std::vector<Lexeme>& lx, std::size_t& i) {
  Pred p = filter_unary(k, lx, i);
  while (i < lx.size() && !lx[i].quoted && lower(lx[i].text) == "and") {
    ++i;
    Pred q = filter_unary(k, lx, i);
    p = [p, q](int id) { return p(id) && q(id); };
  }
  return p;
}

Resolver::Pred Resolver::filter_unary(Kind k, const std::vector<Lexeme>& lx, std::size_t& i) {
  if (i >= lx.size()) fail("incomplete 'with' filter");
  std::string w = lx[i].quoted ? std::string() : lower(lx[i].text);
  if (w == "not") {
    ++i;
    Pred q = filter_unary(k, lx, i);
    return [q](int id) { return !q(id); };
  }
  if (w == "(") {
    ++i;
    Pred q = filter_or(k, lx, i);
    if (i >= lx.size() || lx[i].text != ")") fail("missing ')' in the 'with' filter");
    ++i;
    return q;
  }
  return predicate(k, lx, i);
}

Resolver::Pred Resolver::predicate(Kind k, const std::vector<Lexeme>& lx, std::size_t& i) {
  std::string attr = lx[i].quoted ? std::string() : lower(lx[i].text);
  if (!filter_attributes().count(attr)) {
    std::string known;
    for (auto& s : filter_attributes()) known += (known.empty() ? "" : ", ") + s;
    fail(fmt::format("unknown 'with' attribute '{}' (known: {})", lx[i].text, known));
  }
  ++i;
  static const std::set<std::string> ops = {"=", "==", "!=", "<>", "<", ">", "<=", ">="};
  std::string op;
  if (i < lx.size() && !lx[i].quoted && ops.count(lx[i].text)) op = lx[i++].text;
  else if (i + 1 < lx.size() && !lx[i].quoted && lx[i].text == "<" && lx[i + 1].text == ">") { op = "<>"; i += 2; }
  BBox mb = s_.model.model_bbox();
  const double tol = std::max(1e-6 * norm(mb.size()), 1e-12);
  if (attr == "name") {
    if (op.empty() && (i >= lx.size() || !lx[i].quoted)) fail("'with name' needs a name: with name \"top*\"");
    if (!op.empty() && op != "=" && op != "==" && op != "!=" && op != "<>") fail("'with name' compares with = or !=");
    if (i >= lx.size()) fail("'with name =' needs a name");
    std::string pattern = lx[i++].text;
    bool negate = op == "!=" || op == "<>";
    return [this, k, pattern, negate](int id) {
      std::string n;
      if (is_geometry(k)) n = s_.model.name(to_geom(k), id);
      else if (k == Kind::Group) n = s_.groups.at(id).name;
      return name_matches(n, pattern) != negate;
    };
  }
  if (attr == "is_merged" || attr == "is_meshed") {
    bool want = true;
    if (!op.empty()) {
      if (i >= lx.size()) fail(fmt::format("'{} {}' needs true or false", attr, op));
      std::string v = lower(lx[i++].text);
      if (v == "true" || v == "1" || v == "on" || v == "yes") want = true;
      else if (v == "false" || v == "0" || v == "off" || v == "no") want = false;
      else fail(fmt::format("'{} {}' needs true or false, got '{}'", attr, op, v));
      if (op == "!=" || op == "<>") want = !want;
      else if (op != "=" && op != "==") fail(fmt::format("'{}' compares with = or !=", attr));
    }
    if (attr == "is_merged" && !is_geometry(k)) fail(fmt::format("is_merged applies to geometry, not to {}s", kind_name(k)));
    return [this, k, attr, want](int id) { return bool_attr(k, attr, id) == want; };
  }
  if (op.empty()) fail(fmt::format("'with {}' needs a comparison, e.g. with {} > 0", attr, attr));
  if (i >= lx.size()) fail(fmt::format("'with {} {}' needs a number", attr, op));
  // the value: a number, maybe split from a glued sign (`< -0.199` is one lexeme)
  Token vt{lx[i].text, lx[i].quoted};
  if (!vt.is_number()) fail(fmt::format("'with {} {}' needs a number, got '{}'", attr, op, lx[i].text));
  double value = vt.number();
  ++i;
  if (attr == "length" && k != Kind::Curve) fail("'with length' applies to curves");
  if (attr == "area" && k != Kind::Surface) fail("'with area' applies to surfaces");
  if (attr == "volume" && k != Kind::Volume) fail("'with volume' applies to volumes");
  return [this, k, attr, op, value, tol](int id) {
    double x = number_attr(k, attr, id);
    double t = attr == "id" ? 0 : tol;
    if (op == "=" || op == "==") return std::abs(x - value) <= t;
    if (op == "!=" || op == "<>") return std::abs(x - value) > t;
    if (op == "<") return x < value - t;
    if (op == ">") return x > value + t;
    if (op == "<=") return x <= value + t;
    return x >= value - t;
  };
}

double Resolver::number_attr(Kind k, const std::string& attr, int id) {
  if (attr == "id") return id;
  if (attr == "length") return s_.model.curve_length(id);
  if (attr == "area") return s_.model.surface_area(id);
  if (attr == "volume") return s_.model.volume_measure(id);
  int axis = attr == "x_coord" ? 0 : attr == "y_coord" ? 1 : 2;
  Vec3 c;
  if (is_geometry(k)) {
    if (k == Kind::Vertex) c = s_.model.vertex_position(id);
    else {
      BBox b = s_.model.bbox(to_geom(k), id);
      c = (b.lo + b.hi) / 2;
    }
  } else if (k == Kind::Group) {
    fail("coordinates of a group are not defined");
  } else {
    c = mi().centroid(k, id);
  }
  return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
}

bool Resolver::bool_attr(Kind k, const std::string& attr, int id) {
  const geom::Model& m = s_.model;
  if (attr == "is_meshed") {
    if (!is_geometry(k)) return true;
    if (k == Kind::Body) {
      auto vols = m.body_volumes(id);
      return std::all_of(vols.begin(), vols.end(), [&](int v) { return s_.mesh.is_meshed(GeomRef::volume(v)); });
    }
    return s_.mesh.is_meshed(GeomRef{static_cast<std::int8_t>(static_cast<int>(k)), id});
  }
  // is_merged: the entity is shared by more than one volume
  auto volumes = [&](EntityType t, int i) {
    std::set<int> v;
    for (int x : geom_related(EntityType::Volume, t, i)) v.insert(x);
    return v.size();
  };
  switch (k) {
    case Kind::Surface: return m.surface_volumes(id).size() > 1;
    case Kind::Curve: return volumes(EntityType::Curve, id) > 1;
    case Kind::Vertex: return volumes(EntityType::Vertex, id) > 1;
    case Kind::Volume: {
      auto f = m.volume_surfaces(id);
      return std::any_of(f.begin(), f.end(), [&](int s) { return m.surface_volumes(s).size() > 1; });
    }
    case Kind::Body: {
      for (int v : m.body_volumes(id))
        if (bool_attr(Kind::Volume, attr, v)) return true;
      return false;
    }
    default: return false;
  }
}

}  // namespace

std::vector<int> parse_kind_ids(Session& s, Args& a, Kind k) {
  Resolver r(s, a);
  return r.ids(k);
}

Selection parse_typed_selection(Session& s, Args& a) {
  Resolver r(s, a);
  auto [k, ids] = r.typed();
  Selection sel;
  if (is_geometry(k)) {
    for (int id : ids) sel.geometry.push_back({to_geom(k), id});
  } else if (k == Kind::Group) {
    sel.groups = ids;
  } else {
    MeshIndex mi(s.mesh);
    for (int id : ids) {
      switch (k) {
        case Kind::Node: sel.nodes.push_back(NodeId(static_cast<std::uint32_t>(id - 1))); break;
        case Kind::Edge: sel.edges.push_back(mi.edge(id)); break;
        case Kind::Face: sel.faces.push_back(mi.face(id)); break;
        case Kind::Hex: sel.hexes.push_back(mi.hex(id)); break;
        case Kind::Tri: sel.tris.push_back(mi.tri(id)); break;
        default: break;
      }
    }
  }
  return sel;
}

Selection expand_groups(const Session& s, const Selection& sel) {
  Selection out = sel;
  out.groups.clear();
  std::set<int> done;
  std::vector<int> todo = sel.groups;
  while (!todo.empty()) {
    int g = todo.back();
    todo.pop_back();
    if (!done.insert(g).second) continue;
    auto it = s.groups.find(g);
    if (it == s.groups.end()) continue;
    Selection m = it->second.members;
    todo.insert(todo.end(), m.groups.begin(), m.groups.end());
    m.groups.clear();
    out.add(m);
  }
  return out;
}

std::vector<int> selection_ids(Session& s, const Selection& sel, Kind k, const std::string& cmd) {
  std::vector<int> out;
  if (is_geometry(k)) {
    for (auto& [t, id] : sel.geometry)
      if (t == to_geom(k) && s.model.exists(t, id)) out.push_back(id);
    return out;
  }
  if (k == Kind::Group) return sel.groups;
  std::optional<MeshIndex> mi;
  auto index = [&]() -> MeshIndex& {
    if (!mi) mi.emplace(s.mesh);
    return *mi;
  };
  auto stale = [&](const char* what) {
    throw JournalError(fmt::format("{}: a {} of the list is no longer in the mesh (its mesh was deleted or remeshed)",
                                   cmd, what));
  };
  switch (k) {
    case Kind::Node:
      for (NodeId n : sel.nodes) {
        if (!index().exists(Kind::Node, static_cast<int>(n.v) + 1)) stale("node");
        out.push_back(static_cast<int>(n.v) + 1);
      }
      break;
    case Kind::Edge:
      for (auto& e : sel.edges) {
        int id = index().edge_id(e);
        if (id == 0) stale("mesh edge");
        out.push_back(id);
      }
      break;
    case Kind::Face:
      for (auto& q : sel.faces) {
        int id = index().face_id(q);
        if (id == 0) stale("face");
        out.push_back(id);
      }
      break;
    case Kind::Hex:
      for (auto& h : sel.hexes) {
        int id = index().hex_id(h);
        if (id == 0) stale("hex");
        out.push_back(id);
      }
      break;
    case Kind::Tri:
      for (auto& t : sel.tris) {
        int id = index().tri_id(t);
        if (id == 0) stale("tri");
        out.push_back(id);
      }
      break;
    default: break;
  }
  return out;
}

}  // namespace hexloom::journal::detail
