/// Interval assignment by integer programming (Tam & Armstrong 1993; Mitchell 1997) with GLPK.
#include "hexloom/surfmesh/interval_matching.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"

namespace hexloom::surfmesh {
namespace {

/// Seconds after which a GLPK search stops whatever its step limit (Lp::solve).
constexpr int kSearchSecondsBackstop = 60;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The limits are counts of steps of GLPK's search (IntervalWork), not time: a search stopped at its limit stops at the
/// same point in every run, whatever the load of the machine, so the counts chosen (and the mesh) are the same run after
/// run. (They were CPU-time limits: a parity trial that needed about its 40 ms was stopped in some runs and not in
/// others.) What the last program's search did, for the parity trials:
struct LastSearch {
  long steps = 0, nodes = 0;
  bool stopped = false;
};

/// One GLPK model; rows are added as sparse maps column -> coefficient.
class Mip {
 public:
  Mip() : lp_(glp_create_prob()) { glp_set_obj_dir(lp_, GLP_MIN); }
  ~Mip() { glp_delete_prob(lp_); }
  Mip(const Mip&) = delete;
  Mip& operator=(const Mip&) = delete;
  int col(int kind, double lo, double hi, double cost) {
    int j = glp_add_cols(lp_, 1);
    if (std::isinf(hi)) glp_set_col_bnds(lp_, j, GLP_LO, lo, 0);
    else if (hi == lo) glp_set_col_bnds(lp_, j, GLP_FX, lo, lo);
    else glp_set_col_bnds(lp_, j, GLP_DB, lo, hi);
    glp_set_col_kind(lp_, j, kind);
    glp_set_obj_coef(lp_, j, cost);
    return j;
  }
  void row(const std::map<int, double>& terms, int type, double lo, double hi) {
    int i = glp_add_rows(lp_, 1);
    glp_set_row_bnds(lp_, i, type, lo, hi);
    std::vector<int> ind{0};
    std::vector<double> val{0};
    for (auto [j, v] : terms)
      if (v != 0) ind.push_back(j), val.push_back(v);
    glp_set_mat_row(lp_, i, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
  }
  /// Branch and bound for at most `max_steps` steps of GLPK's search (Work). A search stopped by its limit with a
  /// point more than twice its bound counts as none (the heuristic's first point: counts tens of times the targets).
  /// `work` (optional): what the search did is added to it.
  bool solve(long max_steps, IntervalWork* work = nullptr, LastSearch* last = nullptr) {
    glp_iocp p;
    glp_init_iocp(&p);
    p.presolve = GLP_ON;
    p.msg_lev = GLP_MSG_OFF;
    p.fp_heur = GLP_ON;
    p.mip_gap = 0.02;
    // a wall-clock backstop far above any measured search (every traced program that found an assignment took at
    // most 261 steps, docs/surfmesh.md): the step limit counts callbacks, and time spent between them (a long LP
    // re-solve, the feasibility pump) would otherwise be unbounded. Said when it is hit.
    p.tm_lim = kSearchSecondsBackstop * 1000;
    struct Search {
      long max_steps;
      long steps = 0;
      int nodes = 0;
      double bound = -std::numeric_limits<double>::max();  ///< best lower bound of the search so far
    } search{max_steps};
    p.cb_info = &search;
    p.cb_func = [](glp_tree* tree, void* info) {
      auto* s = static_cast<Search*>(info);
      if (const int node = glp_ios_best_node(tree); node != 0) s->bound = glp_ios_node_bound(tree, node);
      glp_ios_tree_size(tree, nullptr, nullptr, &s->nodes);
      if (++s->steps >= s->max_steps) glp_ios_terminate(tree);
    };
    const int rc = glp_intopt(lp_, &p);
    if (rc == GLP_ETMLIM)
      log::warn("surfmesh", "interval matching: a search stopped at its time backstop of {} s after {} steps ({} nodes)",
                kSearchSecondsBackstop, search.steps, search.nodes);
    const bool stopped = rc == GLP_ESTOP || rc == GLP_ETMLIM;
    if (work) {
      ++work->programs;
      work->steps += search.steps;
      work->nodes += search.nodes;
      if (stopped) ++work->stopped;
    }
    if (last) *last = {search.steps, search.nodes, stopped};
    if (rc != 0 && rc != GLP_ESTOP && rc != GLP_EMIPGAP) return false;
    int st = glp_mip_status(lp_);
    if (st == GLP_FEAS && stopped && search.bound > -1e300) {
      const double obj = glp_mip_obj_val(lp_);
      if (obj - search.bound > std::max(1.0, std::abs(search.bound))) return false;
    }
    return st == GLP_OPT || st == GLP_FEAS;
  }
  double value(int j) const { return glp_mip_col_val(lp_, j); }
  double objective() const { return glp_mip_obj_val(lp_); }
  void fix(int j, double v) { glp_set_col_bnds(lp_, j, GLP_FX, v, v); }

 private:
  glp_prob* lp_;
};

struct Built {
  std::map<int, int> ncol;  // curve -> column
};

/// Build and solve with a subset of the constraints. @return true if feasible.
/// Parity bits (a, b) of the sides of mapped faces, fixed to keep the parity rows linear and easy.
using MapBits = std::map<int, std::pair<int, int>>;

/// `cutoff` (finite): only assignments of cost below it count (a row on the cost: a program that cannot beat it has an
/// infeasible LP, which GLPK sees at once); `max_steps`: the search's step limit; `work`: what it did is added there;
/// `last`: what it did.
bool build_and_solve(const IntervalProblem& P, const std::set<int>& surfaces, bool all, bool parities,
                     std::map<int, int>* out, const MapBits* bits_fixed, double* objective, long max_steps,
                     IntervalWork* work, bool even = false, double cutoff = kInf, LastSearch* last = nullptr) {
  Mip m;
  std::map<int, int> ncol;
  std::map<int, double> cost;  // column -> its cost
  for (const auto& [c, t] : P.curves) {
    double tgt = std::max(1.0, t.target);
    if (t.fixed) {
      ncol[c] = m.col(GLP_IV, std::round(tgt), std::round(tgt), 0);
      continue;
    }
    // cost |n - t| / t through its convex hull over the integers (z >= t - n, z >= n - t and, between
    // floor(t) and floor(t) + 1, the chord f + (1 - 2 f)(n - floor(t))): the LP relaxation then costs what
    // the integers cost, so branch and bound closes at once instead of searching a tree whose LP bound is 0
    const int lo = std::max({1, t.min, t.thin_min, t.chord_min});
    int n = m.col(GLP_IV, lo, kInf, 0);
    if (even) {  // n = 2 h: every loop's parity then rests on the fixed curves alone
      int h = m.col(GLP_IV, std::ceil(lo / 2.0), kInf, 0);
      m.row({{n, 1}, {h, -2}}, GLP_FX, 0, 0);
    }
    int z = m.col(GLP_CV, 0, kInf, 1.0 / tgt);
    cost[z] = 1.0 / tgt;
    const double base = std::floor(tgt), f = tgt - base;
    m.row({{z, 1}, {n, 1}}, GLP_LO, tgt, 0);
    m.row({{z, 1}, {n, -1}}, GLP_LO, -tgt, 0);
    m.row({{z, 1}, {n, -(1 - 2 * f)}}, GLP_LO, f - (1 - 2 * f) * base, 0);
    ncol[c] = n;
  }
  auto add = [&](std::map<int, double>& row, const std::vector<int>& cs, double s) {
    for (int c : cs) row[ncol.at(c)] += s;
  };
  auto on = [&](int s) { return all || surfaces.count(s) != 0; };
  for (const auto& e : P.equalities) {
    if (!on(e.surface)) continue;
    std::map<int, double> r;
    add(r, e.plus, 1);
    add(r, e.minus, -1);
    m.row(r, GLP_FX, 0, 0);
  }
  std::map<std::pair<int, int>, int> halfcol;
  for (const auto& e : P.even_loops) {
    if (!on(e.surface)) continue;
    int k = m.col(GLP_IV, std::ceil(e.min_sum / 2.0), kInf, 0);
    halfcol[{e.surface, e.loop}] = k;
    std::map<int, double> r;
    add(r, e.curves, 1);
    r[k] -= 2;
    m.row(r, GLP_FX, 0, 0);
    if (e.multiple > 2) {  // the half count a multiple of multiple / 2: k = (multiple / 2) w
      int w = m.col(GLP_IV, std::ceil(e.min_sum / static_cast<double>(e.multiple)), kInf, 0);
      m.row({{k, 1}, {w, -e.multiple / 2.0}}, GLP_FX, 0, 0);
    }
  }
  if (parities) {
    for (const auto& vp : P.parities) {
      std::map<int, double> total;
      for (const auto& f : vp.mapped) {
        if (!on(f.surface)) continue;
        int bits[2];
        const std::pair<int, int>* fixed_bits = nullptr;
        if (bits_fixed)
          if (auto it = bits_fixed->find(f.surface); it != bits_fixed->end()) fixed_bits = &it->second;
        for (int side = 0; side < 2; ++side) {
          int k = m.col(GLP_IV, 0, kInf, 0), p = m.col(GLP_BV, 0, 1, 0);
          if (fixed_bits) {
            double b = side == 0 ? fixed_bits->first : fixed_bits->second;
            m.fix(p, b);
          }
          std::map<int, double> r;
          add(r, side == 0 ? f.a : f.b, 1);
          r[k] -= 2;
          r[p] -= 1;
          m.row(r, GLP_FX, 0, 0);
          bits[side] = p;
        }
        int z = m.col(GLP_BV, 0, 1, 0);
        m.row({{z, 1}, {bits[0], -1}}, GLP_UP, 0, 0);
        m.row({{z, 1}, {bits[1], -1}}, GLP_UP, 0, 0);
        m.row({{z, 1}, {bits[0], -1}, {bits[1], -1}}, GLP_LO, -1, 0);
        total[z] += 1;
      }
      int nterms = static_cast<int>(total.size());
      for (auto key : vp.paved_loops)
        if (auto it = halfcol.find(key); it != halfcol.end()) {
          // parity bit of the half count: k = 2 q + r
          int q = m.col(GLP_IV, 0, kInf, 0), r = m.col(GLP_BV, 0, 1, 0);
          m.row({{it->second, 1}, {q, -2}, {r, -1}}, GLP_FX, 0, 0);
          total[r] += 1;
          ++nterms;
        }
      for (auto key : vp.circle_loops)
        if (auto it = halfcol.find(key); it != halfcol.end()) {
          // odd quad count iff the half count k = 2 mod 4: k = 4 q + 2 t + u, bit z = t and not u
          int q = m.col(GLP_IV, 0, kInf, 0), t = m.col(GLP_BV, 0, 1, 0), u = m.col(GLP_BV, 0, 1, 0);
          int z = m.col(GLP_BV, 0, 1, 0);
          m.row({{it->second, 1}, {q, -4}, {t, -2}, {u, -1}}, GLP_FX, 0, 0);
          m.row({{z, 1}, {t, -1}, {u, 1}}, GLP_LO, 0, 0);  // z >= t - u
          m.row({{z, 1}, {t, -1}}, GLP_UP, 0, 0);          // z <= t
          m.row({{z, 1}, {u, 1}}, GLP_UP, 1, 1);           // z <= 1 - u
          total[z] += 1;
          ++nterms;
        }
      for (const auto& h : vp.holes) {
        if (!on(h.surface) || h.rings % 2 == 0) continue;  // an even ring count gives an even face
        // parity bit of N: N = 2 q + r
        int q = m.col(GLP_IV, 0, kInf, 0), r = m.col(GLP_BV, 0, 1, 0);
        std::map<int, double> row;
        add(row, h.loop, 1);
        row[q] -= 2;
        row[r] -= 1;
        m.row(row, GLP_FX, 0, 0);
        total[r] += 1;
        ++nterms;
      }
      for (const auto& f : vp.submapped) {
        if (!on(f.surface)) continue;
        // the area's parity: pairs (i-use h before j-use e) with both counts odd, counted mod 2 per curve pair
        std::map<std::pair<int, int>, int> pairs;
        std::vector<int> seen_i;
        for (std::size_t k = 0; k < f.curves.size(); ++k) {
          if (f.dirs[k] % 2 == 0) {
            seen_i.push_back(f.curves[k]);
            continue;
          }
          for (int h : seen_i) pairs[{h, f.curves[k]}] ^= 1;
        }
        std::map<int, int> bit;  // curve -> its parity bit
        auto bit_of = [&](int c) {
          if (auto it = bit.find(c); it != bit.end()) return it->second;
          int q = m.col(GLP_IV, 0, kInf, 0), r = m.col(GLP_BV, 0, 1, 0);
          m.row({{ncol.at(c), 1}, {q, -2}, {r, -1}}, GLP_FX, 0, 0);
          return bit[c] = r;
        };
        for (auto [hc, odd] : pairs) {
          if (!odd) continue;
          const int a = bit_of(hc.first), b = bit_of(hc.second);
          int z = m.col(GLP_BV, 0, 1, 0);  // z = a and b
          m.row({{z, 1}, {a, -1}}, GLP_UP, 0, 0);
          m.row({{z, 1}, {b, -1}}, GLP_UP, 0, 0);
          m.row({{z, 1}, {a, -1}, {b, -1}}, GLP_LO, -1, 0);
          total[z] += 1;
          ++nterms;
        }
      }
      int mm = m.col(GLP_IV, 0, nterms + 1, 0);
      total[mm] -= 2;
      m.row(total, GLP_FX, -(vp.constant % 2), -(vp.constant % 2));
    }
  }
  if (std::isfinite(cutoff)) m.row(cost, GLP_UP, 0, cutoff - 1e-9 * std::max(1.0, std::abs(cutoff)));
  if (!m.solve(max_steps, work, last)) return false;
  if (objective) *objective = m.objective();
  if (out)
    for (auto [c, j] : ncol) (*out)[c] = static_cast<int>(std::lround(m.value(j)));
  return true;
}

std::string curve_list(const IntervalProblem& P, const std::vector<int>& cs) {
  std::set<int> u(cs.begin(), cs.end());
  std::string s;
  for (int c : u) {
    const CurveTarget& t = P.curves.at(c);
    if (!s.empty()) s += ", ";
    s += t.fixed ? fmt::format("{} hard {}", c, static_cast<int>(std::lround(t.target)))
                 : fmt::format("{} soft {:.3g}", c, t.target);
  }
  return s;
}

/// The outcome of one program: feasible at all, and with the volume parities met too.
struct Outcome {
  bool feasible = false;
  bool even = false;  ///< solved with every free count even (the fallback when branch and bound finds nothing)
  bool parity = true;
  std::map<int, int> n;
};

Outcome solve_once(const IntervalProblem& P, IntervalWork* work) {
  Outcome o;
  // GLPK's branch and bound can search for seconds without finding any point on parity-heavy programs (a cube
  // cut by a sphere and three cylinders: 6 s, nothing found, though every count even is a solution): after
  // kFirstSteps (about 2 s) the free counts are restricted to even numbers, which leaves the loops' parities to the
  // fixed curves
  if (!build_and_solve(P, {}, true, false, &o.n, nullptr, nullptr, kFirstSteps, work)) {
    if (!build_and_solve(P, {}, true, false, &o.n, nullptr, nullptr, kEvenSteps, work, true)) return o;
    o.even = true;
    log::info("surfmesh", "interval matching: no assignment found in {} search steps; every free curve gets an even count",
              kFirstSteps);
  }
  o.feasible = true;
  if (P.parities.empty()) return o;
  // Volume parity. The products a*b of mapped faces make the program hard for branch and bound, so
  // their side parities are fixed: first as in the solution without parity, then flipping one face
  // at a time; the cheapest feasible assignment wins.
  MapBits bits;
  std::vector<int> faces;
  for (const auto& vp : P.parities)
    for (const auto& f : vp.mapped) {
      int a = 0, b = 0;
      for (int c : f.a) a += o.n.at(c);
      for (int c : f.b) b += o.n.at(c);
      bits[f.surface] = {a % 2, b % 2};
      faces.push_back(f.surface);
    }
  std::map<int, int> best, trial;
  double best_obj = std::numeric_limits<double>::max(), obj = 0;
  bool found = false;  // (best may be empty and found: a volume with no curve, e.g. a whole sphere)
  // Each trial first gets kParityQuickSteps; one that its limit stops is tried again with kParityFullSteps after the
  // other trials of its round, under the cost of the best found by then as a cutoff. With the bits fixed, branch and
  // bound can search its whole limit without a point (the LP relaxation does not see parities, and the counts are
  // unbounded: GLPK's branching tightens a count's bound by one and solves the node again, round after round): the
  // paved pyramid of examples/shapes spent 3 x 0.5 s of each of its two runs so, 3 of its 4.0 s, while the trial that
  // succeeded took 1 ms; under the cutoff the LP of a trial that cannot beat the best is infeasible at once.
  std::vector<MapBits> pending;
  long trial_steps = 0;
  auto attempt = [&](const MapBits& b, long limit) {
    LastSearch last;
    const bool ok = build_and_solve(P, {}, true, true, &trial, &b, &obj, limit, work, o.even, found ? best_obj : kInf,
                                    &last);
    trial_steps += last.steps;
    if (work) work->trials.push_back({limit, last.steps, last.nodes, last.stopped, ok});
    if (last.stopped)
      log::debug("surfmesh", "interval matching: a parity trial stopped at its limit of {} search steps ({} nodes){}",
                 limit, last.nodes, limit < kParityFullSteps ? "; tried again later under the best cost" : "");
    if (last.stopped && limit < kParityFullSteps) {
      pending.push_back(b);
      return;
    }
    if (ok && obj < best_obj) best = trial, best_obj = obj, found = true;
  };
  auto retry_pending = [&] {
    std::vector<MapBits> again;
    again.swap(pending);
    for (const MapBits& b : again) attempt(b, kParityFullSteps);
  };
  attempt(bits, kParityQuickSteps);  // when the quick try does not settle it, the first face's flips are tried first
  // bounded: each trial may take its kParityFullSteps, so after kParityTrialsSteps (about 1.5 s) the parity is left
  // to the surface mesher's quad collapse (a bracket with bolt holes: 12 trials, 6 s, before)
  for (int f : faces) {
    if (found) break;
    if (trial_steps > kParityTrialsSteps) {
      log::debug("surfmesh", "interval matching: no even assignment within {} search steps of parity trials",
                 kParityTrialsSteps);
      break;
    }
    const auto keep = bits[f];
    for (std::pair<int, int> alt : {std::pair{0, 0}, std::pair{0, 1}, std::pair{1, 0}, std::pair{1, 1}}) {
      if (alt == keep) continue;
      bits[f] = alt;
      attempt(bits, kParityQuickSteps);
    }
    bits[f] = keep;
    retry_pending();
  }
  retry_pending();  // the first trial, when there was no face to flip
  if (found) o.n = std::move(best);
  else o.parity = false;
  return o;
}

/// The spread of a solution: sum over the free curves of (n - t)^2 / t^2 (the program minimises sum |n - t| / t).
double spread_cost(const CurveTarget& t, int n) {
  const double tgt = std::max(1.0, t.target), d = n - tgt;
  return d * d / (tgt * tgt);
}

/// The parity of volume vp's quad count under the counts n (the formulas of IntervalProblem::VolumeParity).
int volume_parity(const IntervalProblem& P, const IntervalProblem::VolumeParity& vp, const std::map<int, int>& n) {
  auto sum = [&](const std::vector<int>& cs) {
    long s = 0;
    for (int c : cs) s += n.at(c);
    return s;
  };
  auto loop_sum = [&](std::pair<int, int> key) -> long {
    for (const auto& e : P.even_loops)
      if (e.surface == key.first && e.loop == key.second) return sum(e.curves);
    return 0;
  };
  long parity = vp.constant;
  for (const auto& f : vp.mapped) parity += (sum(f.a) % 2) * (sum(f.b) % 2);
  for (auto key : vp.paved_loops) parity += (loop_sum(key) / 2) % 2;
  for (auto key : vp.circle_loops) parity += (loop_sum(key) / 2) % 4 == 2 ? 1 : 0;
  for (const auto& h : vp.holes) parity += h.rings % 2 == 1 ? sum(h.loop) % 2 : 0;
  for (const auto& f : vp.submapped) {
    long x = 0, area = 0;  // the cells enclosed in (i, j) space: sum over the j-uses of x dy
    for (std::size_t k = 0; k < f.curves.size(); ++k) {
      const int c = n.at(f.curves[k]);
      switch (f.dirs[k]) {
        case 0: x += c; break;
        case 2: x -= c; break;
        case 1: area += x * c; break;
        default: area -= x * c; break;
      }
    }
    parity += std::abs(area) % 2;
  }
  return static_cast<int>(parity % 2);
}

/// Spread what the program left piled up. Its cost |n - t| / t is the same for every split of a side's surplus
/// between curves of equal targets, and GLPK's vertex puts all of it on one curve: the outer side of a filleted L
/// bracket's mapped face got 8 + 3 + 15 intervals against 12 + 2 + 12 inside, and that leg's quads skewed to min SJ 0.2.
/// A square term in the program made branch and bound slow (its LP optimum is fractional: the parity trials of an L
/// bracket ran out of time), so the spread is a local search afterwards: move d = 1 or 2 intervals from one free curve
/// to another that shares a side of an equality or a loop with it, when every constraint still holds as it did (each
/// equality's difference the same, each loop's sum the same modulo 2 or 4 and not below its minimum, each volume's quad
/// count parity the same) and the sum of |n - t| / t does not grow, while the spread goes down.
void spread_counts(const IntervalProblem& P, std::map<int, int>& n) {
  // candidate pairs: curves on one side of an equality, or in one loop
  std::set<std::pair<int, int>> pairs;
  auto add_group = [&](const std::vector<int>& cs) {
    for (int a : cs)
      for (int b : cs)
        if (a != b && !P.curves.at(a).fixed && !P.curves.at(b).fixed) pairs.insert({a, b});
  };
  for (const auto& e : P.equalities) add_group(e.plus), add_group(e.minus);
  for (const auto& e : P.even_loops) add_group(e.curves);
  if (pairs.empty()) return;
  // the constraints each curve is in, so a move is checked against those only
  std::map<int, std::vector<std::size_t>> in_eq, in_loop, in_vol;
  for (std::size_t i = 0; i < P.equalities.size(); ++i) {
    for (int c : P.equalities[i].plus) in_eq[c].push_back(i);
    for (int c : P.equalities[i].minus) in_eq[c].push_back(i);
  }
  for (std::size_t i = 0; i < P.even_loops.size(); ++i)
    for (int c : P.even_loops[i].curves) in_loop[c].push_back(i);
  for (std::size_t i = 0; i < P.parities.size(); ++i) {
    const auto& vp = P.parities[i];
    std::set<int> cs;
    for (const auto& f : vp.mapped) cs.insert(f.a.begin(), f.a.end()), cs.insert(f.b.begin(), f.b.end());
    for (auto key : vp.paved_loops)
      for (const auto& e : P.even_loops)
        if (e.surface == key.first && e.loop == key.second) cs.insert(e.curves.begin(), e.curves.end());
    for (auto key : vp.circle_loops)
      for (const auto& e : P.even_loops)
        if (e.surface == key.first && e.loop == key.second) cs.insert(e.curves.begin(), e.curves.end());
    for (const auto& h : vp.holes) cs.insert(h.loop.begin(), h.loop.end());
    for (const auto& f : vp.submapped) cs.insert(f.curves.begin(), f.curves.end());
    for (int c : cs) in_vol[c].push_back(i);
  }
  auto eq_value = [&](std::size_t i) {
    long v = 0;
    for (int c : P.equalities[i].plus) v += n.at(c);
    for (int c : P.equalities[i].minus) v -= n.at(c);
    return v;
  };
  auto loop_value = [&](std::size_t i) {
    long v = 0;
    for (int c : P.even_loops[i].curves) v += n.at(c);
    return v;
  };
  auto l1 = [&](int c, int k) {
    const double tgt = std::max(1.0, P.curves.at(c).target);
    return std::abs(k - tgt) / tgt;
  };
  for (int round = 0; round < 1000; ++round) {
    double best_gain = 1e-12;
    std::pair<int, int> best{0, 0};
    int best_d = 0;
    for (auto [a, b] : pairs)
      for (int d : {1, 2}) {
        const CurveTarget &ta = P.curves.at(a), &tb = P.curves.at(b);
        const int na = n.at(a), nb = n.at(b);
        if (na - d < std::max({1, ta.min, ta.thin_min, ta.chord_min})) continue;
        const double dl1 = l1(a, na - d) + l1(b, nb + d) - l1(a, na) - l1(b, nb);
        if (dl1 > 1e-12) continue;  // the program's own cost may not grow
        const double gain = spread_cost(ta, na) + spread_cost(tb, nb) - spread_cost(ta, na - d) - spread_cost(tb, nb + d);
        if (gain <= best_gain) continue;
        // every constraint of a or b keeps its value
        std::vector<long> before_eq, before_loop;
        std::vector<int> before_vol;
        std::set<std::size_t> eqs, loops, vols;
        for (int c : {a, b}) {
          for (auto i : in_eq[c]) eqs.insert(i);
          for (auto i : in_loop[c]) loops.insert(i);
          for (auto i : in_vol[c]) vols.insert(i);
        }
        for (auto i : eqs) before_eq.push_back(eq_value(i));
        for (auto i : loops) before_loop.push_back(loop_value(i));
        for (auto i : vols) before_vol.push_back(volume_parity(P, P.parities[i], n));
        n[a] = na - d, n[b] = nb + d;
        bool same = true;
        std::size_t k = 0;
        for (auto i : eqs) same = same && eq_value(i) == before_eq[k++];
        k = 0;
        for (auto i : loops) {  // the same residue (even, or a multiple of 4) and still at least its minimum
          const long now = loop_value(i), was = before_loop[k++];
          same = same && (now - was) % P.even_loops[i].multiple == 0 && (now >= P.even_loops[i].min_sum || now >= was);
        }
        k = 0;
        for (auto i : vols) same = same && volume_parity(P, P.parities[i], n) == before_vol[k++];
        n[a] = na, n[b] = nb;
        if (same) best_gain = gain, best = {a, b}, best_d = d;
      }
    if (best_d == 0) return;
    n[best.first] -= best_d;
    n[best.second] += best_d;
  }
}

}  // namespace

std::map<int, int> solve_intervals(const IntervalProblem& problem, IntervalWork* work_out) {
  IntervalWork own;
  IntervalWork* work = work_out ? work_out : &own;
  const IntervalWork before = *work;
  struct Report {  // one debug line with the work of this solve, however it ends
    const IntervalWork &w, &b;
    ~Report() {
      log::debug("surfmesh", "interval matching: {} programs, {} search steps, {} nodes, {} stopped by their limit",
                 w.programs - b.programs, w.steps - b.steps, w.nodes - b.nodes, w.stopped - b.stopped);
    }
  } report{*work, before};
  Outcome o = solve_once(problem, work);
  // Circle loops that prefer a multiple of 4 give way when the rest cannot be met with them: all are
  // relaxed to even, then made multiples of 4 again one at a time while that keeps what the relaxed
  // program reached (feasible, and the volume parities if it met them).
  IntervalProblem P = problem;
  std::vector<std::size_t> quad;
  for (std::size_t i = 0; i < P.even_loops.size(); ++i)
    if (P.even_loops[i].multiple > 2) quad.push_back(i);
  if ((!o.feasible || !o.parity) && !quad.empty()) {
    for (std::size_t i : quad) P.even_loops[i].multiple = 2;
    Outcome r = solve_once(P, work);
    if (r.feasible && (!o.feasible || r.parity)) {
      for (std::size_t i : quad) {
        P.even_loops[i].multiple = problem.even_loops[i].multiple;
        Outcome t = solve_once(P, work);
        if (t.feasible && (t.parity || !r.parity)) r = std::move(t);
        else {
          P.even_loops[i].multiple = 2;
          log::debug("surfmesh", "interval matching: surface {} loop {} cannot have a multiple of {} intervals",
                     P.even_loops[i].surface, P.even_loops[i].loop, problem.even_loops[i].multiple);
        }
      }
      o = std::move(r);
    }
  }
  if (o.feasible) {
    spread_counts(P, o.n);
    if (!o.parity) {
      std::string vols;
      for (const auto& vp : P.parities) vols += (vols.empty() ? "" : ", ") + std::to_string(vp.volume);
      log::warn("surfmesh", "interval matching: could not also make the quad count even on volume {}", vols);
    }
    return o.n;
  }
  // Diagnose: add surfaces one at a time until the set becomes infeasible.
  std::vector<int> order;
  for (const auto& e : P.equalities) order.push_back(e.surface);
  for (const auto& e : P.even_loops) order.push_back(e.surface);
  std::set<int> seen, active;
  for (int s : order) {
    if (!seen.insert(s).second) continue;
    active.insert(s);
    if (!build_and_solve(P, active, false, false, nullptr, nullptr, nullptr, kDiagnosisSteps, work)) {
      std::vector<int> cs;
      for (const auto& e : P.equalities)
        if (e.surface == s) cs.insert(cs.end(), e.plus.begin(), e.plus.end()), cs.insert(cs.end(), e.minus.begin(), e.minus.end());
      for (const auto& e : P.even_loops)
        if (e.surface == s) cs.insert(cs.end(), e.curves.begin(), e.curves.end());
      throw IntervalMatchingError(
          fmt::format("interval matching: surface {} cannot be satisfied (curves {})", s, curve_list(P, cs)), s);
    }
  }
  std::string vols;
  for (const auto& vp : P.parities) vols += (vols.empty() ? "" : ", ") + std::to_string(vp.volume);
  throw IntervalMatchingError(
      fmt::format("interval matching: no interval assignment gives an even quad count on volume {}", vols), 0);
}

}  // namespace hexloom::surfmesh
