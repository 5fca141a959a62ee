#pragma once
/// @file mesh_volumes.hpp
/// The meshing strategy of `mesh volume`: for each volume, the scheme (sweep, map or weave), the surface meshes
/// (surfmesh, interval matching first), the hexes (sweep, primal's map or the weave with primal's placement and
/// pillow), what happens when the weave stalls (a retry with structured faces, or the stall reported), and the
/// checks before the hexes are kept in the ModelMesh. One call per set of volumes; it returns the hexes and a
/// report per volume, which the caller prints (the journal: `mesh volume`).
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexloom/core/log.hpp"
#include "hexloom/fill/fill.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/mesh/model_mesh.hpp"
#include "hexloom/mesh/quad_mesh.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/surfmesh/specs.hpp"
#include "hexloom/volmesh/volume_scheme.hpp"
#include "hexloom/weave/weave.hpp"

namespace hexloom::volmesh {

/// One volume to mesh and its own settings (sizes, intervals and surface schemes are in the MeshSpecs).
struct VolumeRequest {
  int volume = 0;
  VolumeScheme scheme = VolumeScheme::Auto;
  /// `scheme sweep source <s> target <t>`: the surfaces given (0 = found by the sweeper).
  int sweep_source = 0, sweep_target = 0;
  /// Options of the named schemes (`scheme sphere graded_interval <n> az_interval <m>`).
  SchemeOptions scheme_options{};
};

/// What is tried when a weave stalls, before the stall is reported.
struct RetryPolicy {
  /// Faces paved by `scheme auto` whose quads a surface loop crosses twice are remeshed with scheme circle (one
  /// boundary loop) or hole (two) and the volume is woven once more; if that fails too, the paved meshes and the
  /// auto schemes are restored and the first stall is reported. Never done when a surface was meshed before the
  /// call or another meshed volume shares a surface (docs/weave.md).
  bool structured_faces = true;
};

/// The guaranteed fill (docs/fill.md): where the weave stalls (after the RetryPolicy), or the surface mesh has an
/// odd number of quads, the whole volume is filled from its surface by tet dicing (Netgen's tets, four hexes each).
/// Its boundary is the volume's surface mesh with every quad split into two triangles and diced (six quads each):
/// the volume's surface and curve meshes are replaced by that refinement, so it is done only when no other meshed
/// volume shares them (otherwise the stall is reported, saying why). `VolumeScheme::Fill` forces it.
struct FillPolicy {
  bool after_stall = true;
  /// The fill halves every edge of the surface mesh (tet dicing): mesh the volume's surfaces at twice the size asked
  /// for first (half the interval counts), where this call meshes them and no other volume uses them, so that the
  /// result has the size asked for (`set fill keep size on|off`).
  bool keep_size = true;
  fill::FillOptions options;
};

/// Budgets of the long phases of a volume, as factors of their defaults (journal: `set budget weave|closure|untangle
/// <factor>`). Each scales with the input, and when one runs out its phase stops with a message naming the volume,
/// what ran out and this setting; the volume then goes on as after any stall or failed untangling (the fill, or
/// the error).
struct Budgets {
  /// The weave: moves (the runaway guard, WeaveOptions::max_moves) and seconds (20 s + 2 ms per surface quad,
  /// at least 1 s; WeaveOptions::max_seconds) for the moves, the closure searches and the constructive closure.
  double weave = 1.0;
  /// The closure searches: blind-chord attempts of a stalled front (WeaveOptions::closure_budget) and surfaces per
  /// cavity of the constructive closure (closure_cavity_budget); at least 1 each.
  double closure = 1.0;
  /// The untangler after placement: seconds (10 s + 0.1 ms per hex) and the global phase's work.
  double untangle = 1.0;
};

/// A line for the user, in the order it was made.
struct Message {
  log::Level level = log::Level::Info;
  std::string channel;  ///< "mesh" or "weave"
  std::string text;
};

/// Settings of one call.
struct Options {
  weave::WeaveOptions weave;
  RetryPolicy retry;
  FillPolicy fill;
  Budgets budgets;
  /// Keep a volume mesh with inverted hexes (reported as an error message) instead of failing the volume.
  bool keep_invalid_mesh = false;
  /// Fill VolumeResult::hexes, boundary and nodes (off: the hexes are only stored in the ModelMesh).
  bool return_meshes = true;
  /// Called with each message as it is made (so that it comes between the surface mesher's log lines, as the
  /// meshing goes); the report keeps every message either way. Empty: nothing is printed.
  std::function<void(const Message&)> on_message;
};

/// How the (last kept) weave of a volume ended.
enum class WeaveEnd { NotWoven, Complete, Stalled };
std::string_view to_string(WeaveEnd e);

/// What `list weave` and `draw sheet` show of a weave.
struct WeaveRecord {
  weave::WeaveStats stats;
  bool complete = false;
  std::string report;  ///< the stall report (the unwoven front)
  /// When the fill then meshed the volume: what it made and in what time (empty otherwise).
  std::string fill;

  /// The STC of the weave (`draw sheet`), built on first use from the woven hexes kept by keep_for_stc(): at 1e6
  /// hexes building it costs more than the weave's moves, and nothing else in `mesh volume` reads it.
  const weave::Stc& stc() const;
  /// Keep the woven hexes (before placement and pillowing, which change them) and the surface they were woven
  /// from, for stc().
  void keep_for_stc(const HexMesh& woven, const QuadMesh& surface);
  /// Use an STC the weave has built already.
  void set_stc(weave::Stc stc);

 private:
  mutable std::shared_ptr<const weave::Stc> stc_;
  mutable std::shared_ptr<const HexMesh> woven_;
  std::shared_ptr<const QuadMesh> surface_;
};

/// The report of one volume.
struct VolumeReport {
  int volume = 0;
  bool already_meshed = false;  ///< meshed before the call: skipped (hexes is its hex count)
  /// The scheme that made the hexes (Map, Weave or Sweep); Auto when the volume failed or was skipped.
  VolumeScheme scheme = VolumeScheme::Auto;
  /// What the summary line names in parentheses: "map 2x3x4", "weave", "sweep 1 -> 2, 8 layers".
  std::string method;
  std::size_t hexes = 0;
  primal::MeshSummary summary;  ///< the numbers of the summary line (when meshed)

  WeaveEnd weave_end = WeaveEnd::NotWoven;
  std::size_t weave_hexes = 0;  ///< hexes the weave made (before the pillow)
  std::size_t front_faces = 0;  ///< faces left on the front of the stall reported
  int retries = 0;              ///< retries tried after a stall (RetryPolicy), whatever their outcome
  /// Faces a retry remeshed and their scheme (they keep it when the retry meshed the volume).
  std::vector<std::pair<int, surfmesh::Scheme>> remeshed_surfaces;

  /// The guaranteed fill (FillPolicy), when it made the hexes: their count (all of the volume's: the fill replaces
  /// the stalled weave's partial hexes), the construction ("tet dicing"), its tets, the quads of the volume's surface
  /// before and after (6 per quad), its time, and the quality of its hexes.
  std::size_t fill_hexes = 0;
  std::string fill_construction;
  std::size_t fill_tets = 0, fill_surface_quads_before = 0, fill_surface_quads_after = 0;
  double fill_seconds = 0;
  double fill_min_scaled_jacobian = 0, fill_mean_scaled_jacobian = 0;

  double seconds = 0;  ///< the whole volume (the summary line's time)
  double surface_seconds = 0;    ///< surface meshing, remeshing and restoring
  double weave_seconds = 0;      ///< every weave of the volume
  double placement_seconds = 0;  ///< placement and pillow of the woven hexes

  std::vector<Message> messages;
  std::string error;  ///< what stopped this volume (empty when it was meshed)
};

/// One volume's hexes and report.
struct VolumeResult {
  VolumeReport report;
  /// With Options::return_meshes: the hexes kept (nodes 0..n-1 are `boundary`'s nodes, interior nodes follow), the
  /// volume's closed outward surface mesh, and the ModelMesh id of each node of `hexes`.
  HexMesh hexes;
  QuadMesh boundary;
  std::vector<NodeId> nodes;
  /// The weave `list weave` reports for this volume (also after a stall; null when the volume was not woven).
  std::shared_ptr<WeaveRecord> weave;
};

/// The outcome of mesh_volumes().
struct Result {
  /// One entry per volume, in request order, up to and including the volume that failed.
  std::vector<VolumeResult> volumes;
  /// The error that stopped the call (the volumes after it are not tried); null when every volume was meshed.
  std::exception_ptr error;
  [[nodiscard]] bool ok() const { return !error; }
  void rethrow_if_failed() const {
    if (error) std::rethrow_exception(error);
  }
};

/// Mesh the volumes in order, each with its request: the hexes of each go into `mesh.volume_hexes` (with the
/// surface and curve meshes they need) before the next volume starts, so that neighbours conform. Volumes already
/// meshed are skipped. A retry may change `specs` (the schemes of the faces it remeshed). Stops at the first volume
/// that fails (Result::error, typically a MeshError whose message names the volume; its hexes are not kept, its surface
/// meshes are).
Result mesh_volumes(const geom::Model& model, ModelMesh& mesh, surfmesh::MeshSpecs& specs,
                    const std::vector<VolumeRequest>& volumes, const Options& options = {});

}  // namespace hexloom::volmesh
