#pragma once
/// @file interval_matching.hpp
/// Interval assignment as an integer program (T. S. Tam, C. G. Armstrong, "Finite element mesh control
/// by integer programming", IJNME 36, 1993; S. A. Mitchell, "High fidelity interval assignment", 6th
/// IMR, 1997), solved with GLPK's branch and cut.
///
/// Unknowns: one integer interval count n_c >= 1 per curve. Objective: minimise sum |n_c - t_c| / t_c
/// (t_c the requested real count); then, among the moves of 1 or 2 intervals between curves of one side or loop that
/// keep every constraint and that cost, the ones that lower sum (n_c - t_c)^2 / t_c^2 are made (a side's surplus is
/// spread over its curves instead of piled on one). Constraints as below; fixed curves keep their count.
#include <map>
#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"

namespace hexloom::surfmesh {

struct IntervalProblem {
  std::map<int, CurveTarget> curves;
  /// sum(plus) == sum(minus) (mapping: opposite sides; submapping: +i vs -i, +j vs -j; hole: the outer
  /// loop vs the inner loop).
  /// A curve may appear several times (a seam used twice).
  struct Equality {
    int surface = 0;
    std::vector<int> plus, minus;
  };
  /// sum(curves) even and >= min_sum (paving: every loop).
  /// `multiple` 4 (circle faces whose loop is not all fixed): the sum should be a multiple of 4, so
  /// that the O-grid's centre patch is square; 4 or 8 on a thin ring's loops, so that the nodes of its two circles
  /// line up across the gap. This one is a preference: when the other constraints
  /// (fixed counts, matching, volume parity) leave no such multiple, solve_intervals relaxes it to 2
  /// for as few loops as it can (tried one loop at a time) and the caller warns (circles).
  struct EvenLoop {
    int surface = 0;
    int loop = 0;
    std::vector<int> curves;
    int min_sum = 2;
    int multiple = 2;
  };
  /// Even total quad count on a closed volume boundary:
  /// sum over mapped faces of (a*b) + sum over paved faces of (boundary/2) + sum over circle faces
  /// of [boundary = 4 mod 8] + sum over hole faces of (N * rings) + submapped areas + constant == even,
  /// where a, b are the sums over two adjacent sides and the paved contribution is the sum of the
  /// loops' half counts (the paver's quad count parity is that of half its boundary count). A circle
  /// face (O-grid: a centre patch a x b with a + b = N/2, a - b in {0, 1}, and N quads per ring) has
  /// a*b + N*rings quads, odd exactly when N/2 = 2 mod 4.
  struct VolumeParity {
    int volume = 0;
    struct MapFace { int surface; std::vector<int> a, b; };
    std::vector<MapFace> mapped;
    std::vector<std::pair<int, int>> paved_loops;  ///< (surface, loop) of EvenLoop entries
    std::vector<std::pair<int, int>> circle_loops; ///< (surface, loop) of EvenLoop entries of circle faces
    /// Hole faces (spokes x rings, the rings fixed by the geometry): N * rings quads, odd exactly when the
    /// rings are odd and the sum N over `loop` (one of its two loops) is odd.
    struct HoleFace { int surface; std::vector<int> loop; int rings; };
    std::vector<HoleFace> holes;
    /// Submapped faces: the quads are the cells enclosed by the loop walked in integer (i, j) space, whose
    /// area is sum over the j-uses e of x(e) dy(e), x(e) the sum of the i-uses before e; so the parity is
    /// that of the number of (i-use before j-use) pairs whose two counts are both odd. `curves` is loop 0
    /// in order, `dirs` the logical direction of each use (0 +i, 1 +j, 2 -i, 3 -j).
    struct SubmapFace { int surface; std::vector<int> curves; std::vector<int> dirs; };
    std::vector<SubmapFace> submapped;
    int constant = 0;                              ///< quads of faces already meshed
  };
  std::vector<Equality> equalities;
  std::vector<EvenLoop> even_loops;
  std::vector<VolumeParity> parities;
};

/// The interval constraints of one surface (or volume, when `surface` is 0) cannot be met.
struct IntervalMatchingError : MeshError {
  IntervalMatchingError(const std::string& what, int surface_id) : MeshError(what), surface(surface_id) {}
  int surface = 0;
};

/// What solve_intervals did: its GLPK programs and the work of their branch-and-bound searches, counted in steps (the
/// calls of GLPK's search callback, one per stage of every round of a node). Every search is limited by a count of
/// steps, never by time, so the same problem gives the same counts (and the same work) in every run.
struct IntervalWork {
  int programs = 0;  ///< programs solved
  long steps = 0;    ///< steps of their searches
  long nodes = 0;    ///< branch-and-bound nodes they made
  int stopped = 0;   ///< programs stopped by their step limit
  /// One volume-parity trial (a program with the side parities of the mapped faces fixed), in the order tried.
  struct Trial {
    long limit = 0;        ///< its step limit: kParityQuickSteps, or kParityFullSteps for a retry
    long steps = 0;        ///< steps its search made (the limit when the limit stopped it)
    long nodes = 0;        ///< nodes its search made
    bool stopped = false;  ///< the limit stopped it (a quick trial is then retried under the best cost found)
    bool found = false;    ///< it gave an assignment (the best so far when it is cheaper than the earlier ones)
  };
  std::vector<Trial> trials;
};

/// Step limits (IntervalWork) of the programs: the first, without the volume parities; the one with every free count
/// even when that finds nothing; a volume-parity trial on its first try and on its retry; all parity trials of one
/// solve together (after that the parity is left to the surface mesher's quad collapse); the diagnosis of an
/// infeasible set. A step took 5-8 us on the programs of examples/shapes and of the CAD corpus (40-80 columns).
inline constexpr long kFirstSteps = 300000, kEvenSteps = 450000, kParityQuickSteps = 5000, kParityFullSteps = 60000,
                      kParityTrialsSteps = 200000, kDiagnosisSteps = 750000;

/// Solve the program. @return the interval count of every curve of the problem.
/// @throw MeshError when no integer solution exists; the message names the first surface (or volume)
/// whose constraints make the set infeasible and the curves involved, e.g.
/// "interval matching: surface 3 cannot be satisfied (curves 1 hard 3, 3 hard 5)".
/// `work` (optional): what the searches did is added to it.
std::map<int, int> solve_intervals(const IntervalProblem& problem, IntervalWork* work = nullptr);

}  // namespace hexloom::surfmesh
