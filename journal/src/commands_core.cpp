// Session commands: reset, playback, help, settings and the GUI commands journals carry.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "registry.hpp"

namespace hexloom::journal {

using geom::EntityType;

namespace detail {

namespace {
void ignored(Session&, Args& a, const EntityList*) {
  log::info("journal", "note: '{}' does not change the model; ignored", a.command());
}
}  // namespace

void register_core_commands(std::vector<CommandDef>& t) {
  t.push_back({{"reset"}, "reset [volume|surface|curve <ids>]",
               "Clear the model, mesh, meshing requests, blocks and sets (with entities: their meshing requests only).",
               [](Session& s, Args& a, const EntityList*) {
                 if (a.done()) { s.reset(); return; }
                 EntityList e = s.parse_entities(a, {EntityType::Volume, EntityType::Surface, EntityType::Curve});
                 a.finish();
                 for (int id : e.ids) {
                   if (e.type == EntityType::Volume) { s.specs.volumes.erase(id); s.volume_schemes.erase(id); }
                   if (e.type == EntityType::Surface) s.specs.surfaces.erase(id);
                   if (e.type == EntityType::Curve) s.specs.curves.erase(id);
                 }
               }});
  t.push_back({{"playback"}, "playback '<file>'",
               "Run another journal; a relative path is resolved against the calling journal's directory.",
               [](Session& s, Args& a, const EntityList*) {
                 std::string f = s.resolve_path(a.string("file name"));
                 a.finish();
                 if (!std::filesystem::is_regular_file(f)) throw JournalError(fmt::format("playback: cannot read '{}'", f));
                 s.run_file(f);
               }});
  t.push_back({{"help"}, "help [<command words>]", "List the commands, or the usage of those starting with the words.",
               [](Session&, Args& a, const EntityList*) {
                 std::vector<std::string> words;
                 while (!a.done()) words.push_back(a.next().lower());
                 int shown = 0;
                 for (const CommandDef& c : command_table()) {
                   bool ok = true;
                   for (std::size_t i = 0; i < words.size() && ok; ++i) {
                     if (i >= c.words.size()) { ok = false; break; }
                     const std::string& w = c.words[i];
                     ok = w == "<entities>" ? entity_word(Token{words[i], false}).has_value() : is_prefix(words[i], w);
                   }
                   if (!ok) continue;
                   log::info("help", "{}\n    {}", c.usage, c.help);
                   ++shown;
                 }
                 if (shown == 0) throw JournalError(fmt::format("help: no command starts with '{}'", fmt::join(words, " ")));
               }});
  t.push_back({{"stop"}, "stop", "End the playback of the current journal file.",
               [](Session& s, Args& a, const EntityList*) { a.finish(); s.stop_requested_ = true; }});
  for (const char* w : {"exit", "quit"})
    t.push_back({{w}, w, "End the session: stop every journal being played (the rest of the files are not run).",
                 [](Session& s, Args& a, const EntityList*) {
                   a.finish();
                   s.stop_requested_ = s.exit_requested_ = true;
                 }});
  t.push_back({{"title"}, "title '<text>'", "Set the Exodus title.", [](Session& s, Args& a, const EntityList*) {
                 s.title = a.string("title");
                 a.finish();
               }});
  t.push_back({{"set"}, "set <setting> ...",
               "Settings. `set echo on|off` echoes commands; `set auto size default <s>` sets the default size; "
               "`set auto size arc intervals <k>`: automatic sizes give a curve at least k intervals per quarter turn "
               "(default 2, 0 off); `set auto size volume tolerance <f>|off`: automatic sizes give a curved curve "
               "intervals enough that faceting the curved faces of its volumes at its chord error would change each "
               "volume by at most the fraction f (sagitta <= 1.5 f volume / curved area; default 0.01, 0 or off: off); "
               "`set auto size thin section <r>|off`: automatic sizes give a curve closer than the "
               "size to another loop of its faces (a bolt hole near a rim) that gap as its size when the gap is at "
               "least 1/r of the size (default 4); "
               "`set keep invalid mesh on|off` keeps volume meshes with inverted hexes (off: such a mesh is an error); "
               "`set fill on|off`: where the weave stalls, fill the whole volume by tet dicing (on, the default) or "
               "report the stall (off); `set fill keep size on|off`: the fill halves every surface edge, so it meshes "
               "the volume's surfaces again at twice the size asked for first (on, the default, where no other volume "
               "uses them) or keeps the surface meshes as they are (off); `set fill quality <sj>|off`: a fill whose "
               "min scaled Jacobian is below sj (0.2 by default) is made again with finer tets inside and, when its "
               "surfaces were meshed at twice the size, from the surfaces at the size asked for; the fill with the "
               "highest minimum is kept and the output says which (off: the first fill is kept); `set threads <n>` uses at most n threads in the parallel phases (0: every core, "
               "the default; the mesh is the same for any n); `set budget weave|closure|untangle|pave <factor>` scales the "
               "budget of the weave (its moves, and 20 s + 2 ms per surface quad), of the closure searches (blind-chord "
               "attempts, surfaces per cavity), of the untangler (10 s + 0.1 ms per hex) or of the advancing front "
               "per face (0.5 s + 3 ms per expected quad): 1 is the default; a volume phase that runs out stops with a "
               "message naming the volume and this setting, a face whose paving runs out is named in a warning and "
               "meshed by the indirect method (`set pave budget <f>` is an alias of `set budget pave <f>`); "
               "journal, info, graphics and other GUI settings are accepted and ignored.",
               [](Session& s, Args& a, const EntityList*) {
                 if (a.accept("echo")) {
                   int v = a.choose({"on", "off"});
                   if (v < 0) a.unexpected("on|off");
                   s.echo = v == 0;
                   return;
                 }
                 if (a.accept("keep")) {
                   a.expect("invalid");
                   a.expect("mesh");
                   int v = a.choose({"on", "off"});
                   if (v < 0) a.unexpected("on|off");
                   a.finish();
                   s.keep_invalid_mesh = v == 0;
                   return;
                 }
                 if (a.accept("threads")) {
                   const int n = a.integer("thread count");
                   a.finish();
                   if (n < 0 || n > 1024)
                     throw JournalError(fmt::format("set threads: {} is not a thread count (0 for every core, or 1 to 1024)", n));
                   parallel::set_threads(n);
                   log::info("journal", "using {} thread{}", parallel::threads(), parallel::threads() == 1 ? "" : "s");
                   return;
                 }
                 // `set budget pave <f>` and its older spelling `set pave budget <f>` are one setting
                 const auto set_pave_budget = [&](const char* spelling) {
                   const double f = a.number("budget factor");
                   a.finish();
                   if (!(f > 0) || f > 1000)
                     throw JournalError(fmt::format("{}: {} is not a budget factor (above 0, at most 1000; 1 is the "
                                                    "default)", spelling, f));
                   s.specs.pave_budget = f;
                 };
                 if (a.accept("budget")) {
                   const int which = a.choose({"weave", "closure", "untangle", "pave"});
                   if (which < 0) a.unexpected("weave|closure|untangle|pave");
                   if (which == 3) {
                     set_pave_budget("set budget pave");
                     return;
                   }
                   const double f = a.number("budget factor");
                   a.finish();
                   if (!(f > 0) || f > 1e6)
                     throw JournalError(fmt::format("set budget: {} is not a budget factor (above 0, at most 1e6; 1 is "
                                                    "the default)", f));
                   (which == 0 ? s.budget_weave : which == 1 ? s.budget_closure : s.budget_untangle) = f;
                   return;
                 }
                 if (a.accept("fill")) {
                   if (a.accept("quality")) {
                     double q = -std::numeric_limits<double>::infinity();  // off: no fill is below it
                     if (!a.accept("off")) {
                       q = a.number("scaled Jacobian");
                       if (!(q >= 0 && q <= 1))
                         throw JournalError(fmt::format("set fill quality: {} is not a scaled Jacobian (0 to 1, or off; "
                                                        "0.2 is the default)", q));
                     }
                     a.finish();
                     s.fill_quality = q;
                     return;
                   }
                   if (a.accept("keep")) {
                     a.expect("size");
                     const int k = a.choose({"on", "off"});
                     if (k < 0) a.unexpected("on|off");
                     a.finish();
                     s.fill_keep_size = k == 0;
                     return;
                   }
                   int v = a.choose({"on", "off"});
                   if (v < 0) a.unexpected("on|off");
                   a.finish();
                   s.fill_after_stall = v == 0;
                   return;
                 }
                 if (a.accept("pave")) {
                   a.expect("budget");
                   set_pave_budget("set pave budget");
                   return;
                 }
                 if (a.accept("auto")) {
                   a.expect("size");
                   if (a.accept("arc")) {
                     a.expect("intervals");
                     const int k = a.integer("intervals per quarter circle");
                     a.finish();
                     if (k < 0 || k > 64)
                       throw JournalError(fmt::format("set auto size arc intervals: {} is not a count per quarter circle "
                                                      "(0 turns curvature sizing off, else 1 to 64)", k));
                     s.specs.arc_intervals = k;
                     return;
                   }
                   if (a.accept("volume")) {
                     a.expect("tolerance");
                     if (a.accept("off")) {
                       a.finish();
                       s.specs.volume_tolerance = 0;
                       return;
                     }
                     const double f = a.number("volume fraction");
                     a.finish();
                     if (!(f >= 0) || !(f <= 0.5))
                       throw JournalError(fmt::format("set auto size volume tolerance: {} is not a fraction of the volume "
                                                      "(0 to 0.5, e.g. 0.01 for 1 %; 0 or off turns chord sizing off)", f));
                     s.specs.volume_tolerance = f;
                     return;
                   }
                   if (a.accept("thin")) {
                     a.expect("section");
                     if (a.accept("off")) {
                       a.finish();
                       s.specs.thin_section_refine = 1;
                       return;
                     }
                     const double r = a.number("refinement limit");
                     a.finish();
                     if (!(r >= 1) || r > 100)
                       throw JournalError(fmt::format("set auto size thin section: {} is not a refinement limit (1 to 100; "
                                                      "1 or off turns thin-section sizing off)", r));
                     s.specs.thin_section_refine = r;
                     return;
                   }
                   a.expect("default");
                   s.specs.default_size = a.number("default size");
                   a.finish();
                   return;
                 }
                 ignored(s, a, nullptr);
               }});
  for (const char* w : {"undo", "graphics", "display", "view", "journal", "record", "pause", "echo", "comment", "zoom",
                        "label", "highlight", "draw", "color"})
    t.push_back({{w}, fmt::format("{} ...", w), "Recorded GUI/session command: accepted and ignored in batch mode.",
                 [](Session& s, Args& a, const EntityList* e) {
                   while (!a.done()) a.next();
                   ignored(s, a, e);
                 }});
}

}  // namespace detail
}  // namespace hexloom::journal
