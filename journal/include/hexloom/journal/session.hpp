#pragma once
/// @file session.hpp
/// A journal session: the model, its mesh, the meshing requests, the FE definitions and the
/// APREPRO variables, plus the interpreter that runs commands, lines and files against them.
#include <functional>
#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hexloom/geom/model.hpp"
#include "hexloom/io/fe_model.hpp"
#include "hexloom/journal/aprepro.hpp"
#include "hexloom/journal/selection.hpp"
#include "hexloom/journal/tokens.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/surfmesh/specs.hpp"
#include "hexloom/volmesh/volume_scheme.hpp"

namespace hexloom::volmesh {
struct WeaveRecord;
}

namespace hexloom::journal {

/// An error that has already been printed with its FILE:LINE location (the CLI exits non-zero).
struct ReportedError : JournalError { using JournalError::JournalError; };

/// Volume meshing schemes (hexloom/volmesh/volume_scheme.hpp).
using VolumeScheme = volmesh::VolumeScheme;

/// Parsed entity list (`volume 1 2 4 to 6`, `surface all except 3`, `curve in volume 2`).
struct EntityList {
  geom::EntityType type = geom::EntityType::Volume;
  std::vector<int> ids;
};

class Session {
 public:
  Session();
  ~Session();

  /// Run one journal line (APREPRO substitution, comment removal, dispatch). Throws JournalError
  /// (or another hexloom::Error) without any location prefix.
  void execute_line(const std::string& line);

  /// Run a file line by line. Errors are reported as `FILE:LINE: error: ...`; returns the number of
  /// failed commands (stops at the first unless continue_on_error). Nested playback is relative to the file.
  int run_file(const std::string& path);
  /// Run text (the `-c` option or stdin) with `label` standing for the file name.
  int run_text(const std::string& text, const std::string& label);

  bool continue_on_error = false;
  bool echo = false;  ///< print each command before running it
  bool fill_after_stall = true;    ///< `set fill on|off`: the guaranteed fill where the weave stalls (volmesh::FillPolicy)
  bool fill_keep_size = true;      ///< `set fill keep size on|off` (volmesh::FillPolicy::keep_size)
  double fill_quality = 0.2;       ///< `set fill quality <sj>|off` (fill::FillOptions::retry_below; off: -infinity)
  bool keep_invalid_mesh = false;  ///< `set keep invalid mesh on`: keep volume meshes with inverted hexes
  bool composite_auto = true;      ///< `set composite auto on|off`: the automatic composite pass before surface meshing
  double composite_fraction = 0.25;  ///< `set composite fraction f`: what is small, relative to the local size
  std::set<std::pair<int, int>> composite_warned;  ///< (dimension, id) of members already warned about their settings
  /// `set budget weave|closure|untangle <factor>`: the budgets of those phases, as factors of their defaults
  /// (volmesh::Budgets).
  double budget_weave = 1.0, budget_closure = 1.0, budget_untangle = 1.0;

  // ---- state ----
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  std::map<int, VolumeScheme> volume_schemes;
  /// `volume <v> scheme sweep source <s> target <t>`: the surfaces given (0 = found by the sweeper).
  std::map<int, std::array<int, 2>> sweep_surfaces;
  /// `volume <v> scheme sphere graded_interval <n> az_interval <m> ...`: the options of the named schemes.
  std::map<int, volmesh::SchemeOptions> scheme_options;
  /// `surface <ids> scheme trimesh`: surfaces meshed with triangles (volmesh::trimesh_surfaces).
  std::set<int> trimesh_surfaces;
  io::FeModel fe;
  Aprepro aprepro;
  std::string title = "hexloom";

  /// Weave results kept for `list weave` and `draw sheet` (hexloom/volmesh/mesh_volumes.hpp).
  using WeaveRecord = volmesh::WeaveRecord;
  std::map<int, std::shared_ptr<WeaveRecord>> weaves;
  /// Smoothing scheme per volume (`volume 1 smooth scheme condition number`).
  std::map<int, std::string> smooth_schemes;
  /// Groups by id (`group "bc" add node in surface 6`); ids are never reused within a session.
  std::map<int, Group> groups;
  int next_group_id = 1;

  /// Set by the `stop` command: ends the current journal file.
  bool stop_requested_ = false;
  /// Set by `exit`/`quit`: ends every journal being played, and the session.
  bool exit_requested_ = false;

  /// Clear the whole session (the `reset` command).
  void reset();
  /// Directory of the journal being played (for relative playback and file names).
  [[nodiscard]] std::string current_dir() const;
  /// Parse an entity list of a known type from the cursor; checks existence.
  EntityList parse_ids(Args& a, geom::EntityType t);
  /// Parse `volume|surface|curve|vertex|body <ids>` (type word first).
  EntityList parse_entities(Args& a, std::initializer_list<geom::EntityType> allowed);
  /// Parse one or more lists of any kind (`surface 1 2`, `node in surface 6`, `group bc`, `hex all in volume 1`,
  /// `face in (surface with not is_merged)`) up to the first word that is no entity type; at least one.
  Selection parse_selection(Args& a);
  /// After the word `group` where a command takes `<entities>` (`mesh group 2`, `group walls size 2`): the geometry
  /// of the groups, which must all be of one type.
  EntityList group_entities(Args& a);
  /// Resolve a relative path against the current journal's directory.
  [[nodiscard]] std::string resolve_path(const std::string& p) const;

 private:
  int run_stream(std::istream& in, const std::string& label);
  /// Run lines [begin, end) with APREPRO loops and conditionals; true when `stop` ended the journal.
  bool run_lines(const std::vector<std::string>& lines, std::size_t begin, std::size_t end, const std::string& label,
                 int& failures);
  std::vector<std::string> dir_stack_;
  int depth_ = 0;             ///< journals being run (1 at the top level, more inside playback/include)
  int nested_failures_ = 0;   ///< failed commands of nested journals, not yet counted by the calling line
};

/// The command table: one declaration per command (words, usage, help, handler). It drives
/// parsing, `help <command>` and docs/journal.md.
struct CommandDef {
  std::vector<std::string> words;  ///< "<entities>" stands for `{body|volume|surface|curve|vertex} <ids>`
  std::string usage;
  std::string help;
  std::function<void(Session&, Args&, const EntityList*)> run;
};
const std::vector<CommandDef>& command_table();
/// Markdown reference of every command (docs/journal.md is this text).
std::string command_reference_markdown();

}  // namespace hexloom::journal
