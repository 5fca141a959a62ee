#include "hexloom/journal/session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <utility>
#include <sstream>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "entity_lists.hpp"
#include "registry.hpp"

namespace hexloom::journal {

namespace fs = std::filesystem;
using geom::EntityType;



namespace detail {
std::optional<EntityType> entity_word(const Token& t) {
  if (t.quoted || t.text.empty()) return std::nullopt;
  static const std::pair<const char*, EntityType> words[] = {{"body", EntityType::Body},
                                                             {"volume", EntityType::Volume},
                                                             {"surface", EntityType::Surface},
                                                             {"curve", EntityType::Curve},
                                                             {"vertex", EntityType::Vertex}};
  std::optional<EntityType> hit;
  int n = 0;
  for (auto& [w, e] : words) {
    if (t.text.size() == std::strlen(w) && is_prefix(t.text, w)) return e;
    if (is_prefix(t.text, w)) { hit = e; ++n; }
  }
  if (n == 1) return hit;
  return std::nullopt;
}
std::string entity_name(EntityType t) { return geom::to_string(t); }
}  // namespace detail

const std::vector<CommandDef>& command_table() {
  static const std::vector<CommandDef> table = [] {
    std::vector<CommandDef> t;
    detail::register_core_commands(t);
    detail::register_geometry_commands(t);
    detail::register_mesh_commands(t);
    detail::register_fe_commands(t);
    detail::register_construct_commands(t);
    detail::register_group_commands(t);
    detail::register_tweak_commands(t);
    detail::register_composite_commands(t);
    detail::register_cut_commands(t);
    return t;
  }();
  return table;
}

std::string command_reference_markdown() {
  std::string out =
      "# Journal command reference\n\n"
      "Generated from the command table (`hexloom --list-commands`); a test checks that this file matches it.\n"
      "Keywords are case-insensitive and may be abbreviated to any unambiguous prefix; `create` is optional;\n"
      "`<entities>` is `{body|volume|surface|curve|vertex} <ids>` where ids are numbers, `a to b [by s]`,\n"
      "`all`, `except ...`, names, `in <list>` (chained: `curve in surface in volume 2`, `surface in group g`),\n"
      "`with <filter>` (`is_merged`, `is_meshed`, `x_coord|y_coord|z_coord|length|area|volume|id <op> <v>`,\n"
      "`name \"a*\"`, with `not`, `and`, `or`, parentheses) and IDless `(at x y z [ordinal n] [ordered])`; absent ids\n"
      "inside `a to b` ranges are skipped. Blocks, node sets, side sets and groups also take `group <g>` and the mesh\n"
      "entities `node`, `edge`, `face`, `tri`, `hex` (`hex all in volume 1`, `face in (surface with not is_merged)`,\n"
      "`node in tri in group 2`): a node's id is its Exodus node id; faces, tris, hexes and edges are numbered over the\n"
      "surfaces, volumes and curves in id order (tris: those of trimeshed and tetmeshed surfaces).\n\n"
      "APREPRO: `{expr}` is substituted inline; a line of only `{...}` blocks (`{x = 2}`, `#{x = 2}`) just defines.\n"
      "Line directives (with or without a leading `#`): `{loop(n)}` ... `{endloop}`, `{Ifdef(v)}` / `{Ifndef(v)}` /\n"
      "`{If(expr)}` ... `{Else}` ... `{Endif}`, `{include(\"f.jou\")}` and `{cinclude(\"f.jou\")}` (skipped when missing).\n"
      "APREPRO units: `Units('si'|'cgs'|'cgs-ev'|'shock'|'ft-lbf-s'|'ft-lbm-s'|'in-lbf-s')` ('in-lbf' = 'in-lbf-s')\n"
      "defines m, cm, mm, km, in, ft, mi, s, ms, us, kg, g, lbm, slug, N, lbf, Pa, MPa, GPa, psi, J, W, ... as their\n"
      "size in the system's units; `0.125~in` is `0.125*in`. A unit used before `Units(...)` is an undefined variable\n"
      "(an error, as every undefined variable).\n"
      "Not supported, with a one-line error: inline Python (`#!python`).\n\n";
  for (const CommandDef& c : command_table()) out += fmt::format("- `{}`\n  {}\n", c.usage, c.help);
  return out;
}

Session::Session() {
  aprepro.define_function("Id", [this](const std::vector<Value>& a) -> Value {
    if (a.size() != 1 || a[0].index() != 1) throw JournalError("aprepro: Id() takes one string, e.g. Id(\"volume\")");
    Token t{std::get<std::string>(a[0]), false};
    auto k = detail::kind_word(t);
    if (!k || *k == detail::Kind::Tri) throw JournalError(fmt::format("aprepro: Id(\"{}\"): unknown entity type", t.text));
    if (detail::is_geometry(*k)) return static_cast<double>(model.last_id(detail::to_geom(*k)));
    if (*k == detail::Kind::Group) return groups.empty() ? 0.0 : static_cast<double>(groups.rbegin()->first);
    // mesh entities: the highest id (selection.hpp's numbering)
    std::size_t n = 0;
    if (*k == detail::Kind::Node) n = mesh.num_nodes();
    else if (*k == detail::Kind::Hex) for (auto& [v, h] : mesh.volume_hexes) n += h.size();
    else if (*k == detail::Kind::Face) for (auto& [f, q] : mesh.surface_quads) n += q.size();
    else for (auto& [c, nodes] : mesh.curve_nodes) n += nodes.empty() ? 0 : nodes.size() - 1;
    return static_cast<double>(n);
  });
  aprepro.define_function("NumGroups", [this](const std::vector<Value>&) -> Value {
    return static_cast<double>(groups.size());
  });
  auto count = [this](EntityType e) {
    return [this, e](const std::vector<Value>&) -> Value { return static_cast<double>(model.count(e)); };
  };
  aprepro.define_function("NumVolumes", count(EntityType::Volume));
  aprepro.define_function("NumBodies", count(EntityType::Body));
  aprepro.define_function("NumSurfaces", count(EntityType::Surface));
  aprepro.define_function("NumCurves", count(EntityType::Curve));
  aprepro.define_function("NumVertices", count(EntityType::Vertex));
}
Session::~Session() = default;

void Session::reset() {
  model.reset();
  mesh.clear();
  specs = {};
  volume_schemes.clear();
  scheme_options.clear();
  trimesh_surfaces.clear();
  smooth_schemes.clear();
  fe.clear();
  weaves.clear();
  groups.clear();
  next_group_id = 1;
  title = "hexloom";
}

std::string Session::current_dir() const { return dir_stack_.empty() ? std::string(".") : dir_stack_.back(); }

std::string Session::resolve_path(const std::string& p) const {
  fs::path path(p);
  if (path.is_absolute() || dir_stack_.empty()) return p;
  return (fs::path(dir_stack_.back()) / path).lexically_normal().string();
}

EntityList Session::parse_ids(Args& a, EntityType t) {
  return {t, detail::parse_kind_ids(*this, a, detail::to_kind(t))};
}

EntityList Session::group_entities(Args& a) {
  Selection sel;
  sel.groups = detail::parse_kind_ids(*this, a, detail::Kind::Group);
  Selection all = detail::expand_groups(*this, sel);
  EntityList out;
  std::set<EntityType> types;
  for (auto& [t, id] : all.geometry)
    if (model.exists(t, id)) {
      types.insert(t);
      out.type = t;
      if (std::find(out.ids.begin(), out.ids.end(), id) == out.ids.end()) out.ids.push_back(id);
    }
  if (types.empty())
    throw JournalError(fmt::format("{}: the group holds no geometry (a group of mesh entities goes in blocks and "
                                   "sets: 'nodeset 1 group g')", a.command()));
  if (types.size() > 1) {
    std::string list;
    for (EntityType t : types) { if (!list.empty()) list += ", "; list += detail::entity_name(t) + "s"; }
    throw JournalError(fmt::format("{}: the group holds {}; name one type ('volume in group g')", a.command(), list));
  }
  return out;
}

Selection Session::parse_selection(Args& a) {
  Selection out;
  do {
    out.add(detail::parse_typed_selection(*this, a));
  } while (!a.done() && (a.peek().text == "(" || detail::kind_word(a.peek()).has_value()));
  return out;
}

EntityList Session::parse_entities(Args& a, std::initializer_list<EntityType> allowed) {
  if (a.done()) throw JournalError(fmt::format("{}: missing entity type", a.command()));
  auto e = detail::entity_word(a.peek());
  if (!e || std::find(allowed.begin(), allowed.end(), *e) == allowed.end()) {
    std::string list;
    for (EntityType t : allowed) { if (!list.empty()) list += "|"; list += detail::entity_name(t); }
    a.unexpected(list);
  }
  a.next();
  return parse_ids(a, *e);
}


namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// An APREPRO line directive: `{loop(n)}`, `{endloop}`, `#{Ifdef(v)}`, `#{Ifndef(v)}`, `#{If(expr)}`,
/// `#{Else}`, `#{Endif}` (with or without the leading '#'), alone on its line.
struct Directive {
  std::string name;     ///< lower case: loop, endloop, ifdef, ifndef, if, else, endif
  std::string written;  ///< as written in the journal, for messages
  std::string arg;      ///< text between the parentheses
};

std::optional<Directive> directive(const std::string& raw) {
  std::string t = trim(raw);
  if (!t.empty() && t[0] == '#') t = trim(std::string_view(t).substr(1));
  if (t.size() < 3 || t.front() != '{') return std::nullopt;
  std::size_t close = t.find('}');
  if (close == std::string::npos) return std::nullopt;
  std::string after = trim(std::string_view(t).substr(close + 1));
  if (!after.empty() && after[0] != '#') return std::nullopt;  // only a trailing comment may follow
  std::string in = trim(std::string_view(t).substr(1, close - 1));
  std::size_t i = 0;
  while (i < in.size() && std::isalpha(static_cast<unsigned char>(in[i]))) ++i;
  Directive d{lower(in.substr(0, i)), in.substr(0, i), ""};
  static const std::set<std::string> names = {"loop", "endloop", "ifdef", "ifndef", "if", "else", "endif",
                                              "include", "cinclude"};
  if (!names.count(d.name)) return std::nullopt;
  std::string rest = trim(std::string_view(in).substr(i));
  bool takes_arg = d.name != "endloop" && d.name != "else" && d.name != "endif";
  if (takes_arg) {
    if (rest.size() < 2 || rest.front() != '(' || rest.back() != ')') return std::nullopt;
    d.arg = trim(std::string_view(rest).substr(1, rest.size() - 2));
  } else if (!rest.empty()) {
    return std::nullopt;
  }
  return d;
}

/// True when a line holds nothing but APREPRO blocks (`{x = 2}`, `${Units('si')}`) and maybe a comment;
/// `inner` receives the text of each block.
bool only_aprepro_blocks(const std::string& raw, std::vector<std::string>& inner) {
  std::size_t i = 0, blocks = 0;
  while (i < raw.size()) {
    char c = raw[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '#') break;
    std::size_t start = i;
    if (c == '$' && i + 1 < raw.size() && raw[i + 1] == '{') ++i;
    else if (c != '{') return false;
    int depth = 0;
    char quote = 0;
    for (; i < raw.size(); ++i) {
      char d = raw[i];
      if (quote) { if (d == quote) quote = 0; continue; }
      if (d == '"' || d == '\'') quote = d;
      else if (d == '{') ++depth;
      else if (d == '}' && --depth == 0) break;
    }
    if (i >= raw.size()) return false;  // unbalanced: let substitute() report it
    std::size_t open = raw.find('{', start);
    inner.push_back(raw.substr(open + 1, i - open - 1));
    ++i;
    ++blocks;
  }
  return blocks > 0;
}

bool inline_python(const std::string& raw, bool& python) {
  std::string t = lower(trim(raw));
  if (t.rfind("#!python", 0) == 0) { python = true; return true; }
  if (t.rfind("#!cubit", 0) == 0) { python = false; return true; }
  return false;
}

}  // namespace

void Session::execute_line(const std::string& raw) {
  bool python = false;
  if (inline_python(raw, python)) {
    if (python)
      throw JournalError("inline Python ('#!python' regions) is not supported; write the journal in Cubit commands");
    return;  // '#!cubit': already in Cubit mode
  }
  if (auto d = directive(raw)) {
    if (d->name == "include" || d->name == "cinclude") {
      // `{include("file")}`: play the file here; `cinclude` only warns when it is missing
      Value v = aprepro.evaluate(d->arg);
      if (!std::holds_alternative<std::string>(v))
        throw JournalError(fmt::format("{{{}(...)}}: give the file name as a string", d->written));
      std::string f = resolve_path(std::get<std::string>(v));
      if (!fs::is_regular_file(f)) {
        if (d->name == "cinclude") { log::warn("journal", "{}: '{}' not found; skipped", d->written, f); return; }
        throw JournalError(fmt::format("{}: cannot read '{}'", d->written, f));
      }
      run_file(f);
      return;
    }
    if (d->name == "loop")
      throw JournalError(fmt::format("{{{}(...)}} spans lines up to {{endloop}}: it only works in a journal file",
                                     d->written));
    if (d->name == "endloop") throw JournalError(fmt::format("{{{}}} without a matching {{loop(...)}}", d->written));
    if (d->name == "else" || d->name == "endif")
      throw JournalError(fmt::format("#{{{}}} without a matching #{{Ifdef(...)}}, #{{Ifndef(...)}} or #{{If(...)}}",
                                     d->written));
    throw JournalError(fmt::format("#{{{}(...)}} spans lines up to #{{Endif}}: it only works in a journal file",
                                   d->written));
  }
  std::string line;
  if (std::vector<std::string> blocks; only_aprepro_blocks(raw, blocks)) {
    // `{x = 2}`, `{s = "a"}`, `{Units(...)}`: evaluated for their effect, not run as a command "2" or "a";
    // a block that yields a command (`{cmd}` with cmd = "brick x 1") is run
    line = aprepro.substitute(raw);
    auto assignment = [](const std::string& b) {
      std::size_t k = 0;
      while (k < b.size() && std::isspace(static_cast<unsigned char>(b[k]))) ++k;
      if (k >= b.size() || !(std::isalpha(static_cast<unsigned char>(b[k])) || b[k] == '_')) return false;
      while (k < b.size() && (std::isalnum(static_cast<unsigned char>(b[k])) || b[k] == '_')) ++k;
      while (k < b.size() && std::isspace(static_cast<unsigned char>(b[k]))) ++k;
      return k + 1 < b.size() && b[k] == '=' && b[k + 1] != '=';
    };
    bool defines = std::all_of(blocks.begin(), blocks.end(), assignment);
    std::vector<Token> vt = tokenize(strip_comment(line));
    bool numbers = std::all_of(vt.begin(), vt.end(), [](const Token& t) { return t.is_number(); });
    if (defines || numbers) return;
  } else {
    line = aprepro.substitute(raw);
  }
  std::string cmd = strip_comment(line);
  std::vector<Token> toks = tokenize(cmd);
  if (toks.empty()) return;
  if (echo) log::info("journal", "{}", cmd);
  // optional 'create'
  // (`create vertex|curve|surface|volume ...`, `create planar ...`, `create midsurface`: the bottom-up commands
  // of commands_construct.cpp keep their `create`)
  if (!toks[0].quoted && toks.size() > 1 && toks[0].text.size() >= 3 && is_prefix(toks[0].text, "create") &&
      !detail::entity_word(toks[1]) && !(toks[1].text.size() >= 2 && (is_prefix(toks[1].text, "planar") ||
                                                                      is_prefix(toks[1].text, "midsurface"))))
    toks.erase(toks.begin());

  const auto& table = command_table();
  // candidates by word position
  std::vector<const CommandDef*> cands;
  for (const CommandDef& c : table) cands.push_back(&c);
  std::size_t pos = 0;
  std::string matched;
  std::optional<EntityList> ents;
  std::size_t level = 0;
  Args args(toks, "");
  for (;; ++level) {
    // words available at this level
    std::vector<std::string> words;
    bool entity_slot = false;
    for (auto* c : cands)
      if (c->words.size() > level) {
        if (c->words[level] == "<entities>") entity_slot = true;
        else if (std::find(words.begin(), words.end(), c->words[level]) == words.end()) words.push_back(c->words[level]);
      }
    const CommandDef* leaf = nullptr;
    for (auto* c : cands)
      if (c->words.size() == level) leaf = c;
    if (pos >= toks.size()) {
      if (leaf) break;
      std::string list;
      for (auto& w : words) { if (!list.empty()) list += ", "; list += w; }
      if (entity_slot) list += std::string(list.empty() ? "" : ", ") + "<entity type>";
      throw JournalError(fmt::format("{}: incomplete command, expected one of: {}", matched, list));
    }
    const Token& t = toks[pos];
    // fixed word?
    std::vector<std::string> hits;
    std::string exact;
    if (!t.quoted)
      for (auto& w : words) {
        if (is_prefix(t.text, w)) hits.push_back(w);
        if (t.text.size() == w.size() && is_prefix(t.text, w)) exact = w;
      }
    // an entity type word competes with the fixed words: "s" is ambiguous (surface, set, sideset, ...)
    bool entity_hit = entity_slot && exact.empty() && detail::entity_word(t).has_value();
    if (entity_hit && !hits.empty()) {
      hits.push_back(detail::entity_name(*detail::entity_word(t)));
      entity_hit = false;
    }
    if (!exact.empty() || hits.size() == 1) {
      std::string w = exact.empty() ? hits[0] : exact;
      std::vector<const CommandDef*> next;
      for (auto* c : cands)
        if (c->words.size() > level && c->words[level] == w) next.push_back(c);
      cands = next;
      { if (!matched.empty()) matched += " "; matched += w; }
      ++pos;
      continue;
    }
    // `mesh group 2`, `delete mesh group walls`: the group's geometry, all of one type
    bool group_hit = entity_slot && exact.empty() && hits.empty() && !entity_hit &&
                     detail::kind_word(t) == detail::Kind::Group;
    if (entity_hit || group_hit) {
      Args ea(std::vector<Token>(toks.begin() + pos, toks.end()),
              matched.empty() ? (group_hit ? std::string("group") : detail::entity_name(*detail::entity_word(t)))
                              : matched);
      ea.next();
      std::optional<EntityType> e;
      if (group_hit) {
        ents = group_entities(ea);
        e = ents->type;
      } else {
        e = detail::entity_word(t);
        ents = parse_ids(ea, *e);
      }
      pos += ea.position();
      std::vector<const CommandDef*> next;
      for (auto* c : cands)
        if (c->words.size() > level && c->words[level] == "<entities>") next.push_back(c);
      cands = next;
      { if (!matched.empty()) matched += " "; matched += detail::entity_name(*e) + " <ids>"; }
      continue;
    }
    if (hits.size() > 1) {
      std::string list;
      for (auto& w : hits) { if (!list.empty()) list += ", "; list += w; }
      throw JournalError(fmt::format("'{}' is ambiguous{} ({})", t.text,
                                     matched.empty() ? std::string() : " after '" + matched + "'", list));
    }
    if (leaf) break;
    if (level == 0) {
      // nearest known commands
      std::vector<std::pair<std::size_t, std::string>> d;
      for (auto& w : words) d.push_back({edit_distance(t.lower(), w), w});
      if (entity_slot)
        for (const char* w : {"body", "volume", "surface", "curve", "vertex"}) d.push_back({edit_distance(t.lower(), w), w});
      std::sort(d.begin(), d.end());
      std::string near;
      for (std::size_t i = 0; i < d.size() && i < 3; ++i) near += (i ? ", " : "") + d[i].second;
      throw JournalError(fmt::format("unknown command '{}' (nearest: {})", t.text, near));
    }
    std::string list;
    for (auto& w : words) { if (!list.empty()) list += ", "; list += w; }
    if (entity_slot) list += std::string(list.empty() ? "" : ", ") + "body|volume|surface|curve|vertex <ids>";
    throw JournalError(fmt::format("{}: unexpected '{}', expected one of: {}", matched, t.text, list));
  }
  const CommandDef* def = nullptr;
  for (auto* c : cands)
    if (c->words.size() == level) def = c;
  if (!def) throw JournalError(fmt::format("{}: incomplete command", matched));
  Args rest(std::vector<Token>(toks.begin() + pos, toks.end()), matched);
  def->run(*this, rest, ents ? &*ents : nullptr);
}

int Session::run_stream(std::istream& in, const std::string& label) {
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lines.empty() && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte order mark
    lines.push_back(line);
  }
  int failures = 0;
  bool nested = depth_ > 0;
  ++depth_;
  struct Depth { int& d; ~Depth() { --d; } } depth{depth_};
  run_lines(lines, 0, lines.size(), label, failures);
  stop_requested_ = exit_requested_;  // `stop` ends this file only; `exit` ends the callers too
  // a file played from a line of another one (playback, include): the calling line counts its failures too, so
  // that --continue-on-error still ends with exit code 1
  if (nested) nested_failures_ += failures;
  return failures;
}

bool Session::run_lines(const std::vector<std::string>& lines, std::size_t begin, std::size_t end,
                        const std::string& label, int& failures) {
  // one entry per open conditional: is its current branch active, has a branch been taken
  struct Cond { bool outer; bool active; bool taken; std::size_t line; std::string written; };
  std::vector<Cond> conds;
  auto active = [&] { return conds.empty() || conds.back().active; };
  bool python = false;
  std::size_t i = begin;
  // run `f` for journal line `i`, reporting errors as FILE:LINE (lines are numbered from 1)
  auto guarded = [&](std::size_t at, auto&& f) {
    try {
      f();
      failures += std::exchange(nested_failures_, 0);  // errors in a playback or include run by this line
    } catch (const ReportedError&) {
      nested_failures_ = 0;
      ++failures;
      if (!continue_on_error) throw;
    } catch (const std::exception& e) {
      nested_failures_ = 0;
      std::string msg = fmt::format("{}:{}: error: {}", label, at + 1, e.what());
      log::error("journal", "{}", msg);
      ++failures;
      if (!continue_on_error) throw ReportedError(msg);
    }
  };
  auto truthy = [&](const Value& v) {
    if (auto* d = std::get_if<double>(&v)) return *d != 0;
    return !std::get<std::string>(v).empty();
  };
  while (i < end) {
    const std::string& raw = lines[i];
    std::size_t at = i++;
    bool was_python = python;
    if (inline_python(raw, python)) {
      if (!active()) { python = was_python; continue; }
      guarded(at, [&] { execute_line(raw); });  // '#!python' raises the error
      continue;
    }
    if (python) continue;  // the rest of a '#!python' region (already reported)
    auto d = directive(raw);
    if (!d) {
      if (active()) guarded(at, [&] { execute_line(raw); });
      if (stop_requested_) return true;
      continue;
    }
    if (d->name == "ifdef" || d->name == "ifndef" || d->name == "if") {
      bool outer = active();
      bool cond = false;
      if (outer)
        guarded(at, [&] {
          if (d->name == "if") { cond = truthy(aprepro.evaluate(d->arg)); return; }
          const Value* v = aprepro.find(d->arg);
          // APREPRO: defined, and not a numeric zero (a string variable counts as defined)
          bool defined = v && (std::holds_alternative<std::string>(*v) || std::get<double>(*v) != 0);
          cond = d->name == "ifdef" ? defined : !defined;
        });
      conds.push_back({outer, outer && cond, outer && cond, at, d->written});
      continue;
    }
    if (d->name == "else" || d->name == "endif") {
      if (conds.empty()) { guarded(at, [&] { execute_line(raw); }); continue; }
      if (d->name == "endif") { conds.pop_back(); continue; }
      Cond& c = conds.back();
      c.active = c.outer && !c.taken;
      c.taken = true;
      continue;
    }
    if (!active()) continue;  // loop lines in a skipped branch
    if (d->name == "include" || d->name == "cinclude") {
      guarded(at, [&] { execute_line(raw); });
      if (stop_requested_) return true;
      continue;
    }
    if (d->name == "endloop") { guarded(at, [&] { execute_line(raw); }); continue; }
    // loop: find the matching endloop
    std::size_t depth = 1, j = i;
    for (; j < end; ++j) {
      auto dj = directive(lines[j]);
      if (!dj) continue;
      if (dj->name == "loop") ++depth;
      if (dj->name == "endloop" && --depth == 0) break;
    }
    if (j >= end) {
      guarded(at, [&] { throw JournalError(fmt::format("{{{}({})}} has no matching {{endloop}}", d->written, d->arg)); });
      return false;
    }
    double n = 0;
    guarded(at, [&] {
      Value v = aprepro.evaluate(d->arg);
      if (!std::holds_alternative<double>(v) || std::get<double>(v) < 0 || std::get<double>(v) > 1e6)
        throw JournalError(fmt::format("{{{}({})}}: the count must be a number from 0 to 1e6", d->written, d->arg));
      n = std::floor(std::get<double>(v));
    });
    for (int k = 0; k < static_cast<int>(n); ++k)
      if (run_lines(lines, i, j, label, failures)) return true;
    i = j + 1;
  }
  if (!conds.empty()) {
    const Cond& c = conds.back();
    guarded(c.line, [&] { throw JournalError(fmt::format("#{{{}(...)}} has no matching #{{Endif}}", c.written)); });
  }
  return false;
}

int Session::run_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw JournalError(fmt::format("cannot read journal file '{}'", path));
  fs::path p(path);
  dir_stack_.push_back(p.has_parent_path() ? p.parent_path().string() : std::string("."));
  struct Pop { std::vector<std::string>& s; ~Pop() { s.pop_back(); } } pop{dir_stack_};
  return run_stream(in, path);
}

int Session::run_text(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  return run_stream(in, label);
}

}  // namespace hexloom::journal
