// Smoothed-aggregation AMG-preconditioned conjugate gradients for the placement's Laplacian (laplace_solve.hpp).
#include "detail/laplace_solve.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/timer.hpp"

namespace hexloom::primal::detail {

namespace {

constexpr std::size_t kGrain = 4096;       // rows per parallel block
constexpr std::size_t kCoarsest = 400;      // rows solved directly
constexpr int kMaxLevels = 25;
constexpr double kStrength = 0.08;          // |a_ij| >= theta sqrt(a_ii a_jj): strong; theta = kStrength / 2^level

Vec3 mul(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

/// y = A x.
void spmv(const Csr& A, const std::vector<Vec3>& x, std::vector<Vec3>& y) {
  y.resize(A.rows);
  parallel::for_blocks(A.rows, kGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      Vec3 s;
      for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k) s += A.val[k] * x[A.col[k]];
      y[i] = s;
    }
  });
}

/// Componentwise dot products of two blocks of vectors, added in block order.
Vec3 dot3(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t n = a.size(), nb = (n + kGrain - 1) / kGrain;
  std::vector<Vec3> part(nb);
  parallel::for_each(nb, 1, [&](std::size_t blk) {
    Vec3 s;
    for (std::size_t i = blk * kGrain; i < std::min(n, (blk + 1) * kGrain); ++i) s += mul(a[i], b[i]);
    part[blk] = s;
  });
  Vec3 s;
  for (const Vec3& p : part) s += p;
  return s;
}

Csr transpose(const Csr& A) {
  Csr T;
  T.rows = A.cols;
  T.cols = A.rows;
  T.off.assign(T.rows + 1, 0);
  for (std::uint32_t c : A.col) ++T.off[c + 1];
  for (std::size_t i = 0; i < T.rows; ++i) T.off[i + 1] += T.off[i];
  T.col.resize(A.nnz());
  T.val.resize(A.nnz());
  std::vector<std::uint32_t> fill(T.off.begin(), T.off.end() - 1);
  for (std::size_t i = 0; i < A.rows; ++i)
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k) {
      const std::uint32_t p = fill[A.col[k]]++;
      T.col[p] = static_cast<std::uint32_t>(i);
      T.val[p] = A.val[k];
    }
  return T;
}

/// C = X Y (Gustavson, row by row in parallel blocks; the order of the terms is fixed).
Csr multiply(const Csr& X, const Csr& Y) {
  Csr C;
  C.rows = X.rows;
  C.cols = Y.cols;
  const std::size_t grain = std::max<std::size_t>(kGrain, X.rows / 8 + 1);
  const std::size_t nb = (X.rows + grain - 1) / grain;
  std::vector<std::vector<std::uint32_t>> bcol(nb), brow(nb);
  std::vector<std::vector<double>> bval(nb);
  parallel::for_each(nb, 1, [&](std::size_t blk) {
    std::vector<std::int64_t> where(Y.cols, -1);
    auto& cc = bcol[blk];
    auto& cv = bval[blk];
    auto& rn = brow[blk];
    for (std::size_t i = blk * grain; i < std::min(X.rows, (blk + 1) * grain); ++i) {
      const std::size_t start = cc.size();
      for (std::uint32_t k = X.off[i]; k < X.off[i + 1]; ++k) {
        const std::uint32_t j = X.col[k];
        const double xv = X.val[k];
        for (std::uint32_t l = Y.off[j]; l < Y.off[j + 1]; ++l) {
          const std::uint32_t c = Y.col[l];
          if (where[c] < static_cast<std::int64_t>(start)) {
            where[c] = static_cast<std::int64_t>(cc.size());
            cc.push_back(c);
            cv.push_back(xv * Y.val[l]);
          } else {
            cv[static_cast<std::size_t>(where[c])] += xv * Y.val[l];
          }
        }
      }
      rn.push_back(static_cast<std::uint32_t>(cc.size() - start));
    }
  });
  C.off.assign(1, 0);
  C.off.reserve(X.rows + 1);
  for (std::size_t blk = 0; blk < nb; ++blk) {
    for (std::uint32_t r : brow[blk]) C.off.push_back(C.off.back() + r);
    C.col.insert(C.col.end(), bcol[blk].begin(), bcol[blk].end());
    C.val.insert(C.val.end(), bval[blk].begin(), bval[blk].end());
  }
  return C;
}

/// Aggregates of strongly connected rows (the three passes of Vanek et al.). @return aggregate of each row.
std::vector<std::uint32_t> aggregate(const Csr& A, const std::vector<double>& diag, double theta, std::uint32_t& count) {
  constexpr std::uint32_t kFree = 0xffffffffu;
  const std::size_t n = A.rows;
  auto strong = [&](std::size_t i, std::uint32_t k) {
    const std::uint32_t j = A.col[k];
    return j != i && std::abs(A.val[k]) >= theta * std::sqrt(diag[i] * diag[j]);
  };
  std::vector<std::uint32_t> agg(n, kFree);
  count = 0;
  // 1: a free row whose strong neighbours are all free starts an aggregate with them
  for (std::size_t i = 0; i < n; ++i) {
    if (agg[i] != kFree) continue;
    bool free = true, any = false;
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1] && free; ++k)
      if (strong(i, k)) {
        any = true;
        free = agg[A.col[k]] == kFree;
      }
    if (!free || !any) continue;
    agg[i] = count;
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k)
      if (strong(i, k)) agg[A.col[k]] = count;
    ++count;
  }
  // 2: a free row joins the aggregate of its strongest aggregated neighbour
  std::vector<std::uint32_t> first = agg;
  for (std::size_t i = 0; i < n; ++i) {
    if (first[i] != kFree) continue;
    double best = 0;
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k)
      if (strong(i, k) && first[A.col[k]] != kFree && std::abs(A.val[k]) > best) {
        best = std::abs(A.val[k]);
        agg[i] = first[A.col[k]];
      }
  }
  // 3: what is left forms aggregates with its free strong neighbours (or alone)
  for (std::size_t i = 0; i < n; ++i) {
    if (agg[i] != kFree) continue;
    agg[i] = count;
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k)
      if (strong(i, k) && agg[A.col[k]] == kFree) agg[A.col[k]] = count;
    ++count;
  }
  return agg;
}

struct Level {
  Csr A, P, R;
  std::vector<double> inv_diag;
  double omega = 2.0 / 3.0;  // Jacobi damping: 4 / (3 rho(D^-1 A)), rho bounded by Gershgorin
};

struct Hierarchy {
  std::vector<Level> levels;
  Eigen::LLT<Eigen::MatrixXd> coarse;
  std::vector<Vec3> r_tmp;
};

void diag_of(Level& L, std::vector<double>& diag) {
  const Csr& A = L.A;
  diag.assign(A.rows, 0);
  double rho = 0;
  for (std::size_t i = 0; i < A.rows; ++i) {
    double off = 0;
    for (std::uint32_t k = A.off[i]; k < A.off[i + 1]; ++k) {
      if (A.col[k] == i) diag[i] += A.val[k];
      off += std::abs(A.val[k]);
    }
    if (diag[i] > 0) rho = std::max(rho, off / diag[i]);
  }
  L.inv_diag.resize(A.rows);
  for (std::size_t i = 0; i < A.rows; ++i) L.inv_diag[i] = diag[i] > 0 ? 1.0 / diag[i] : 0.0;
  L.omega = rho > 0 ? 4.0 / (3.0 * rho) : 2.0 / 3.0;
}

std::unique_ptr<Hierarchy> build(const Csr& A0) {
  auto H = std::make_unique<Hierarchy>();
  H->levels.emplace_back().A = A0;
  std::vector<double> diag;
  for (int l = 0;; ++l) {
    Level& L = H->levels[static_cast<std::size_t>(l)];
    diag_of(L, diag);
    if (L.A.rows <= kCoarsest || l + 1 >= kMaxLevels) break;
    std::uint32_t nc = 0;
    const std::vector<std::uint32_t> agg = aggregate(L.A, diag, kStrength * std::pow(0.5, l), nc);
    log::debug("primal", "multigrid level {}: {} rows, {} aggregates", l, L.A.rows, nc);
    if (nc == 0 || nc >= L.A.rows * 9 / 10) break;  // no real coarsening: solve here
    // smoothed prolongation P = (I - omega D^-1 A) P0, P0 the aggregates' indicator
    Csr& P = L.P;
    P.rows = L.A.rows;
    P.cols = nc;
    P.off.assign(1, 0);
    std::vector<std::pair<std::uint32_t, double>> row;
    for (std::size_t i = 0; i < L.A.rows; ++i) {
      row.clear();
      row.emplace_back(agg[i], 1.0);
      for (std::uint32_t k = L.A.off[i]; k < L.A.off[i + 1]; ++k) {
        const std::uint32_t J = agg[L.A.col[k]];
        const double v = -L.omega * L.inv_diag[i] * L.A.val[k];
        auto it = std::find_if(row.begin(), row.end(), [&](const auto& e) { return e.first == J; });
        if (it == row.end()) row.emplace_back(J, v);
        else it->second += v;
      }
      for (const auto& [J, v] : row)
        if (v != 0) {
          P.col.push_back(J);
          P.val.push_back(v);
        }
      P.off.push_back(static_cast<std::uint32_t>(P.col.size()));
    }
    L.R = transpose(P);
    Csr Ac = multiply(L.R, multiply(L.A, P));
    H->levels.emplace_back().A = std::move(Ac);
  }
  const Csr& C = H->levels.back().A;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(C.rows), static_cast<Eigen::Index>(C.rows));
  for (std::size_t i = 0; i < C.rows; ++i)
    for (std::uint32_t k = C.off[i]; k < C.off[i + 1]; ++k)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(C.col[k])) += C.val[k];
  H->coarse.compute(M);
  return H;
}

/// x = V-cycle(b) at level l (x starts at zero): one damped Jacobi sweep before and after the coarse correction.
void vcycle(Hierarchy& H, std::size_t l, const std::vector<Vec3>& b, std::vector<Vec3>& x) {
  Level& L = H.levels[l];
  const std::size_t n = L.A.rows;
  x.resize(n);
  if (l + 1 == H.levels.size()) {
    Eigen::MatrixXd B(static_cast<Eigen::Index>(n), 3);
    for (std::size_t i = 0; i < n; ++i) B.row(static_cast<Eigen::Index>(i)) << b[i].x, b[i].y, b[i].z;
    Eigen::MatrixXd X = H.coarse.solve(B);
    for (std::size_t i = 0; i < n; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      x[i] = {X(r, 0), X(r, 1), X(r, 2)};
    }
    return;
  }
  parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
    for (std::size_t i = s; i < e; ++i) x[i] = (L.omega * L.inv_diag[i]) * b[i];
  });
  // residual, restricted
  std::vector<Vec3> r(n);
  parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
    for (std::size_t i = s; i < e; ++i) {
      Vec3 ax;
      for (std::uint32_t k = L.A.off[i]; k < L.A.off[i + 1]; ++k) ax += L.A.val[k] * x[L.A.col[k]];
      r[i] = b[i] - ax;
    }
  });
  std::vector<Vec3> bc, xc;
  spmv(L.R, r, bc);
  vcycle(H, l + 1, bc, xc);
  parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
    for (std::size_t i = s; i < e; ++i) {
      Vec3 c;
      for (std::uint32_t k = L.P.off[i]; k < L.P.off[i + 1]; ++k) c += L.P.val[k] * xc[L.P.col[k]];
      x[i] += c;
    }
  });
  // post-smoothing: x += omega D^-1 (b - A x)
  parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
    for (std::size_t i = s; i < e; ++i) {
      Vec3 ax;
      for (std::uint32_t k = L.A.off[i]; k < L.A.off[i + 1]; ++k) ax += L.A.val[k] * x[L.A.col[k]];
      r[i] = (L.omega * L.inv_diag[i]) * (b[i] - ax);
    }
  });
  for (std::size_t i = 0; i < n; ++i) x[i] += r[i];
}

}  // namespace

namespace {
double relative(const Vec3& rr, const Vec3& bb) {
  double worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, bb[c] > 0 ? std::sqrt(rr[c] / bb[c]) : std::sqrt(rr[c]));
  return worst;
}
}  // namespace

double relative_residual(const Csr& A, const std::vector<Vec3>& b, const std::vector<Vec3>& x) {
  std::vector<Vec3> r;
  spmv(A, x, r);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - r[i];
  return relative_residual_of(r, b);
}

double relative_residual_of(const std::vector<Vec3>& r, const std::vector<Vec3>& b) {
  return relative(dot3(r, r), dot3(b, b));
}

SolveInfo solve_spd(const Csr& A, const std::vector<Vec3>& b, std::vector<Vec3>& x, double tol, int max_iter) {
  SolveInfo info;
  const std::size_t n = A.rows;
  x.resize(n);
  if (n == 0) {
    info.converged = true;
    return info;
  }
  // a guess that is already a solution needs no hierarchy (the same test as after the setup below)
  if (const double r0 = relative_residual(A, b, x); r0 <= tol) {
    info.residual = r0;
    info.converged = true;
    return info;
  }
  Timer setup;
  std::unique_ptr<Hierarchy> H = build(A);
  info.levels = static_cast<int>(H->levels.size());
  if (log::level() <= log::Level::Debug) {
    std::string sizes;
    for (const Level& L : H->levels) sizes += fmt::format(" {}/{}", L.A.rows, L.A.nnz());
    log::debug("primal", "multigrid rows/nonzeros per level:{}; setup {:.3f} s", sizes, setup.seconds());
  }
  std::vector<Vec3> r(n), z, p, q;
  spmv(A, x, q);
  for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - q[i];
  const Vec3 bb = dot3(b, b);
  auto rel = [&](const Vec3& rr) {
    double worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, bb[c] > 0 ? std::sqrt(rr[c] / bb[c]) : std::sqrt(rr[c]));
    return worst;
  };
  Vec3 rr = dot3(r, r);
  info.residual = rel(rr);
  if (info.residual <= tol) {
    info.converged = true;
    return info;
  }
  vcycle(*H, 0, r, z);
  p = z;
  Vec3 rz = dot3(r, z);
  for (int it = 1; it <= max_iter; ++it) {
    spmv(A, p, q);
    const Vec3 pq = dot3(p, q);
    Vec3 alpha;
    for (int c = 0; c < 3; ++c) alpha[c] = pq[c] != 0 ? rz[c] / pq[c] : 0.0;
    parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
      for (std::size_t i = s; i < e; ++i) {
        x[i] += mul(alpha, p[i]);
        r[i] -= mul(alpha, q[i]);
      }
    });
    info.iterations = it;
    rr = dot3(r, r);
    info.residual = rel(rr);
    if (info.residual <= tol) {
      info.converged = true;
      break;
    }
    vcycle(*H, 0, r, z);
    const Vec3 rz_new = dot3(r, z);
    Vec3 beta;
    for (int c = 0; c < 3; ++c) beta[c] = rz[c] != 0 ? rz_new[c] / rz[c] : 0.0;
    rz = rz_new;
    parallel::for_blocks(n, kGrain, [&](std::size_t s, std::size_t e) {
      for (std::size_t i = s; i < e; ++i) p[i] = z[i] + mul(beta, p[i]);
    });
  }
  return info;
}

}  // namespace hexloom::primal::detail
