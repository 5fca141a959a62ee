#pragma once
/// @file paver.hpp
/// Internal: unstructured all-quad meshing of a face with holes (the Pave scheme): advancing-front
/// paving (detail/pave_front.hpp), with the indirect triangulation-split method as the fallback.
#include <vector>

#include "detail/boundary.hpp"
#include "detail/pave_front.hpp"

namespace hexloom::surfmesh::detail {

/// Which method produced a paved face.
enum class PaveMethod { None, AdvancingFront, Indirect };
const char* to_string(PaveMethod m);

struct PaveOptions {
  bool advancing_front = true;  ///< false: the indirect method only (comparisons)
  /// An advancing-front mesh whose minimum 2-D scaled Jacobian is below `compare_below` or whose mean is
  /// below `compare_mean_below` (the 0.3 and 0.8) is compared with the indirect method's: the
  /// indirect mesh is used if it meets both, or if both are poor and its minimum is higher.
  double compare_below = 0.3;
  double compare_mean_below = 0.8;
  /// CPU time budget of the advancing front on one face (all its variants): budget_seconds + budget_per_quad x
  /// the expected quad count; past it the indirect method meshes the face.
  double budget_seconds = 0.5;
  double budget_per_quad = 3e-3;
  /// Scales the budget (`set budget pave <f>`); past it a warning names the surface and the indirect method meshes it.
  double budget_factor = 1.0;
  PaveFrontOptions front;
};

/// Fill the region bounded by `loops` (outer first, material on the left, every loop with an even
/// node count >= 6) with quads. Boundary nodes are kept; new nodes are added to `mesh` on the surface.
/// Advancing-front paving first; if it fails, or its quality is poor and the indirect method's better
/// (PaveOptions::compare_below), a warning names the surface and the reason and the indirect method is
/// used. The quad count parity is that of half the boundary count either way.
/// @param target_size desired edge length in the 2-D domain.
/// @param[out] used the method that produced the quads (may be null).
/// @throw MeshError naming the surface on failure.
std::vector<Quad> pave_loops(const SurfaceDomain& dom, ModelMesh& mesh, const std::vector<BoundaryLoop>& loops,
                             double target_size);
std::vector<Quad> pave_loops(const SurfaceDomain& dom, ModelMesh& mesh, const std::vector<BoundaryLoop>& loops,
                             double target_size, const PaveOptions& opt, PaveMethod* used);

/// Options used by the 4-argument pave_loops (the `scheme pave` path); tests may change them.
PaveOptions& default_pave_options();

/// The method that paved `surface` most recently in this process (None if never paved).
PaveMethod last_pave_method(int surface);
/// Record the method for `surface` (callers that pave a face in several parts, e.g. a whole sphere).
void record_pave_method(int surface, PaveMethod m);

}  // namespace hexloom::surfmesh::detail
