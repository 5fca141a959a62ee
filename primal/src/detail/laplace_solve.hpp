#pragma once
/// @file laplace_solve.hpp
/// Linear solves with the graph Laplacian of the placement (symmetric positive definite, an M-matrix): conjugate
/// gradients preconditioned by a smoothed-aggregation algebraic multigrid V-cycle (Vanek, Mandel & Brezina,
/// Computing 56, 1996), so that the iteration count stays nearly flat as the mesh grows (plain or Jacobi-
/// preconditioned CG needs O(n^(1/3)) iterations on a 3-D grid: 10x the time per node from 1e4 to 1e6 nodes).
/// Three right-hand sides (x, y, z) are solved together. Deterministic, and the same bit for bit for any thread
/// count (parallel loops over fixed blocks, reductions in block order: core/parallel.hpp).
#include <cstdint>
#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::primal::detail {

/// A sparse matrix in compressed rows.
struct Csr {
  std::size_t rows = 0, cols = 0;
  std::vector<std::uint32_t> off{0}, col;
  std::vector<double> val;
  [[nodiscard]] std::size_t nnz() const { return col.size(); }
};

struct SolveInfo {
  int iterations = 0;     ///< PCG iterations (the largest of the three columns)
  double residual = 0;    ///< final relative residual |b - A x| / |b| (largest column)
  int levels = 0;         ///< multigrid levels
  bool converged = false;
};

/// The relative residual of x: max over the three columns of |b - A x| / |b| (|b - A x| where b = 0).
double relative_residual(const Csr& A, const std::vector<Vec3>& b, const std::vector<Vec3>& x);
/// The same from the residual r = b - A x itself (computed by the caller without the matrix): the same sums in the
/// same order, so the same bits as relative_residual(A, b, x) when r holds the same values.
double relative_residual_of(const std::vector<Vec3>& r, const std::vector<Vec3>& b);

/// Solve A x = b for each of the three coordinates; `x` holds the initial guess on entry. Stops when every column's
/// relative residual is below `tol` or after `max_iter` iterations. A guess that already meets `tol` is returned
/// as it is, before the multigrid hierarchy is built (levels 0).
SolveInfo solve_spd(const Csr& A, const std::vector<Vec3>& b, std::vector<Vec3>& x, double tol, int max_iter = 500);

}  // namespace hexloom::primal::detail
