#include "hexloom/primal/smooth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "detail/corner_energy.hpp"
#include "detail/smooth_run.hpp"
#include "detail/untangle_global.hpp"
#include "fixtures/structured.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/primal/quality_report.hpp"
#include "hexloom/primal/worst.hpp"

using namespace hexloom;
using namespace hexloom::primal;

namespace {
double min_sj(const HexMesh& m) { return hex_quality(m, quality::Metric::ScaledJacobian).min; }
std::vector<NodeId> boundary_nodes(const HexMesh& m) {
  std::vector<NodeId> b;
  const std::vector<bool> on = fixtures::boundary_nodes(m);
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (on[n.idx()]) b.push_back(n);
  return b;
}
/// The node at `p` (invalid when none).
NodeId node_at(const HexMesh& m, const Vec3& p) {
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (distance(m.position(n), p) < 1e-12) return n;
  return {};
}
std::vector<Vec3> positions_of(const HexMesh& m, const std::vector<NodeId>& ns) {
  std::vector<Vec3> p;
  for (NodeId n : ns) p.push_back(m.position(n));
  return p;
}
}  // namespace

TEST(CornerEnergy, AnalyticGradientMatchesFiniteDifferences) {
  // a valid corner and an inverted one (the regularised chi has a separate branch for det < 0)
  for (double flip : {1.0, -1.0}) {
  Vec3 a[3] = {{1.1, 0.2, -0.1}, {0.3, 0.8, 0.2}, {-0.2, 0.1, 1.3 * flip}};
  ASSERT_EQ(dot(a[0], cross(a[1], a[2])) > 0, flip > 0);
  for (auto kind : {ShapeEnergy::MeanRatio, ShapeEnergy::ConditionNumber})
    for (double theta : {0.0, 0.5})
      for (double eps : {1e-3, 0.5}) {
        detail::EnergyParams p{kind, theta, eps};
        Vec3 g[3];
        detail::corner_energy(a, 0.9, 1.1, p, g);
        for (int k = 0; k < 3; ++k)
          for (int d = 0; d < 3; ++d) {
            Vec3 ap[3] = {a[0], a[1], a[2]}, am[3] = {a[0], a[1], a[2]};
            ap[k][d] += 1e-6;
            am[k][d] -= 1e-6;
            double fd = (detail::corner_energy(ap, 0.9, 1.1, p, nullptr) - detail::corner_energy(am, 0.9, 1.1, p, nullptr)) / 2e-6;
            EXPECT_NEAR(g[k][d], fd, 1e-5 * std::max(1.0, std::abs(fd))) << k << " " << d << " flip " << flip;
          }
      }
  }
}

// The global untangler's x^(-1/3): within 4 ulp of 1 / std::cbrt over the whole normal range, exact on cubes.
TEST(CornerEnergy, InverseCubeRootIsExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300, 300);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::pow(10.0, exponent(rng)), ref = 1.0 / std::cbrt(x);
    worst = std::max(worst, std::abs(detail::inv_cbrt(x) - ref) / ref);
  }
  EXPECT_LT(worst, 4 * 2.3e-16);
  EXPECT_NEAR(detail::inv_cbrt(8.0), 0.5, 1e-16);
  EXPECT_NEAR(detail::inv_cbrt(1e-12), 1e4, 1e-11);
  EXPECT_NEAR(detail::inv_cbrt(2.0), 0.7937005259840998, 1e-15);
}

TEST(CornerEnergy, NodeHessianMatchesFiniteDifferencesOfGradient) {
  const Vec3 a0[3] = {{1.1, 0.2, -0.1}, {0.3, 0.8, 0.2}, {-0.2, 0.1, 1.3}};
  for (auto kind : {ShapeEnergy::MeanRatio, ShapeEnergy::ConditionNumber})
    for (double theta : {0.0, 0.5})
      for (double eps : {1e-3, 0.5})
        for (int role = -1; role < 3; ++role) {
          detail::EnergyParams p{kind, theta, eps};
          auto moved = [&](const Vec3& d, Vec3& g, detail::Sym3& H) {
            Vec3 a[3] = {a0[0], a0[1], a0[2]};
            for (int k = 0; k < 3; ++k)
              if (role < 0) a[k] -= d;
              else if (k == role) a[k] += d;
            return detail::corner_energy_node(a, role, 0.9, 1.1, p, g, H);
          };
          Vec3 g;
          detail::Sym3 H;
          const double e = moved({}, g, H);
          Vec3 a[3] = {a0[0], a0[1], a0[2]};
          EXPECT_NEAR(e, detail::corner_energy(a, 0.9, 1.1, p, nullptr), 1e-12 * std::max(1.0, e));
          for (int d = 0; d < 3; ++d) {
            Vec3 dp{}, dm{};
            dp[d] = 1e-6;
            dm[d] = -1e-6;
            Vec3 gp, gm;
            detail::Sym3 Hp, Hm;
            double ep = moved(dp, gp, Hp), em = moved(dm, gm, Hm);
            EXPECT_NEAR(g[d], (ep - em) / 2e-6, 1e-5 * std::max(1.0, std::abs(g[d]))) << role << " " << d;
            for (int r = 0; r < 3; ++r)
              EXPECT_NEAR(H.m[r][d], (gp[r] - gm[r]) / 2e-6, 1e-4 * std::max(1.0, std::abs(H.m[r][d])))
                  << "kind " << int(kind) << " theta " << theta << " eps " << eps << " role " << role << " H" << r << d;
          }
        }
}

TEST(CornerEnergy, CubeCornerIsMinimalForMeanRatio) {
  Vec3 a[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  detail::EnergyParams p{ShapeEnergy::MeanRatio, 0.0, 1e-12};
  EXPECT_NEAR(detail::corner_energy(a, 1, 1, p, nullptr), 3.0, 1e-9);
  p.kind = ShapeEnergy::ConditionNumber;
  EXPECT_NEAR(detail::corner_energy(a, 1, 1, p, nullptr), 1.0, 1e-9);
}

TEST(Untangle, RecoversInvertedInteriorOfStructuredMesh) {
  HexMesh m = fixtures::structured_grid(6, 6, 6);
  auto bnodes = boundary_nodes(m);
  fixtures::perturb_interior(m, 1.2 * 1.0 / 6, 42);  // large enough to fold many hexes
  auto before = count_inverted(m);
  ASSERT_GT(before.inverted, 10u) << "the perturbation must invert elements";
  auto bpos = positions_of(m, bnodes);
  auto r = untangle(m);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.inverted_after, 0u);
  EXPECT_GT(min_sj(m), 0.0);
  EXPECT_EQ(positions_of(m, bnodes), bpos) << "boundary must stay fixed";
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(SmoothShape, ConditionNumberImprovesPerturbedMeshAndKeepsItValid) {
  for (auto energy : {ShapeEnergy::ConditionNumber, ShapeEnergy::MeanRatio}) {
    HexMesh m = fixtures::structured_grid(5, 5, 5);
    fixtures::perturb_interior(m, 0.3 * 0.2, 3);
    double q0 = min_sj(m);
    ASSERT_GT(q0, 0.0);
    SmoothOptions o;
    o.energy = energy;
    auto r = smooth_shape(m, o);
    EXPECT_TRUE(r.success);
    EXPECT_LT(r.energy_after, r.energy_before);
    EXPECT_GT(min_sj(m), q0);
    EXPECT_GT(min_sj(m), 0.9);  // a perturbed grid goes back close to the mapped one
    EXPECT_TRUE(check_valid(m).empty());
  }
}

TEST(SmoothShape, UntanglesFirstWhenInverted) {
  HexMesh m = fixtures::structured_grid(5, 5, 5);
  fixtures::perturb_interior(m, 1.2 * 0.2, 11);
  ASSERT_GT(count_inverted(m).inverted, 0u);
  auto r = smooth_shape(m);
  EXPECT_TRUE(r.success);
  EXPECT_GT(min_sj(m), 0.5);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(SmoothLaplacian, SmartLaplacianNeverLowersMinimum) {
  HexMesh m = fixtures::structured_grid(5, 5, 5);
  fixtures::perturb_interior(m, 0.3 * 0.2, 5);
  double q0 = min_sj(m);
  auto r = smooth_laplacian(m);
  EXPECT_GE(min_sj(m), q0);
  EXPECT_GT(r.moved_nodes, 0u);
  EXPECT_TRUE(check_valid(m).empty());
}

TEST(SmoothShape, SlidingBoundaryStaysOnTheBoxFaces) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  // Shear the nodes of the z=0 face inside the face plane: sliding must be able to fix them.
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    if (p.z < 1e-12 && p.x > 1e-12 && p.x < 1 - 1e-12 && p.y > 1e-12 && p.y < 1 - 1e-12)
      m.set_position(n, {p.x + 0.15 * std::sin(M_PI * p.x) * std::sin(M_PI * p.y), p.y, 0});
  }
  double q0 = min_sj(m);
  // Projector onto the plane z = 0 for nodes strictly inside that face; everything else fixed.
  SmoothOptions o;
  o.boundary.mode = BoundaryMode::Slide;
  o.boundary.projector = [&](NodeId n, const Vec3& c) -> std::optional<Vec3> {
    Vec3 p = m.position(n);
    if (p.z > 1e-12 || p.x < 1e-12 || p.x > 1 - 1e-12 || p.y < 1e-12 || p.y > 1 - 1e-12) return std::nullopt;
    return Vec3{c.x, c.y, 0};
  };
  auto fixed_o = o;
  fixed_o.boundary = {};
  HexMesh fixed = m;
  smooth_shape(fixed, fixed_o);
  smooth_shape(m, o);
  EXPECT_GT(min_sj(m), q0);
  EXPECT_GT(min_sj(m), min_sj(fixed) + 0.02) << "sliding must beat fixed boundary here";
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    if (m.position(n).z < 1e-9) { EXPECT_EQ(m.position(n).z, 0.0); }
  }
  EXPECT_TRUE(check_valid(m).empty());
  EXPECT_TRUE(check_valid(fixed).empty());
}

TEST(Untangle, RecoversCollapsedMirroredAndRandomInteriors) {
  for (int c = 0; c < 3; ++c) {
    HexMesh m = fixtures::structured_grid(8, 8, 8);
    auto bnodes = boundary_nodes(m);
    std::vector<std::uint8_t> fixed(m.num_nodes(), 0);
    for (NodeId n : bnodes) fixed[n.idx()] = 1;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    for (NodeId n : id_range<NodeId>(m.num_nodes())) {
      if (fixed[n.idx()]) continue;
      Vec3 p = m.position(n);
      if (c == 0) m.set_position(n, {0.5, 0.5, 0.5});          // all interior nodes on one point
      if (c == 1) m.set_position(n, {1 - p.x, 1 - p.y, p.z});  // interior mirrored through the axis
      if (c == 2) m.set_position(n, {u(rng), u(rng), u(rng)}); // interior scattered at random
    }
    ASSERT_GT(count_inverted(m).inverted, 100u) << "case " << c;
    auto r = untangle(m);
    EXPECT_TRUE(r.success) << "case " << c;
    EXPECT_GT(min_sj(m), 0.0) << "case " << c;
    EXPECT_TRUE(check_valid(m).empty());
  }
}

TEST(Untangle, GlobalPhaseAloneUntanglesAMirroredInterior) {
  // The L-BFGS phase (Garanzha et al.'s eps schedule) without any node-by-node pass.
  HexMesh m = fixtures::structured_grid(6, 6, 6);
  for (NodeId n : id_range<NodeId>(m.num_nodes())) {
    Vec3 p = m.position(n);
    if (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1) m.set_position(n, {1 - p.x, 1 - p.y, p.z});
  }
  ASSERT_GT(count_inverted(m).inverted, 50u);
  MeshAdjacency adj(m);
  auto mob = detail::node_mobility(m, adj, BoundaryOptions{});
  auto t = detail::hex_targets(m);
  auto g = detail::untangle_global(m, adj, mob, t, detail::GlobalUntangleOptions{});
  EXPECT_LT(g.dmin_before, 0.0);
  EXPECT_GT(g.dmin_after, 0.0);
  EXPECT_EQ(count_inverted(m).inverted, 0u);
  EXPECT_TRUE(check_valid(m).empty());
}

// The global phase's energy runs in parallel blocks of 64 hexes (a 7^3 grid: 343 hexes, 6 blocks) and gathers each
// node's gradient in a fixed order: the same positions, bit for bit, with 1 and 2 threads. The 2-thread run must have
// run blocks on two threads (counted), also on a one-core machine, or the test fails.
TEST(Untangle, GlobalPhaseIsTheSameForOneAndTwoThreads) {
  HexMesh start = fixtures::structured_grid(7, 7, 7);
  for (NodeId n : id_range<NodeId>(start.num_nodes())) {
    Vec3 p = start.position(n);
    if (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1) start.set_position(n, {1 - p.x, 1 - p.y, p.z});
  }
  ASSERT_GT(count_inverted(start).inverted, 100u);
  detail::GlobalUntangleResult g[2];
  HexMesh out[2] = {start, start};
  int used[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    parallel::set_threads(k + 1);  // 2 threads even on a one-core machine (an arena of 2 slots)
    parallel::ThreadCensus census;
    MeshAdjacency adj(out[k]);
    auto mob = detail::node_mobility(out[k], adj, BoundaryOptions{});
    g[k] = detail::untangle_global(out[k], adj, mob, detail::hex_targets(out[k]), detail::GlobalUntangleOptions{});
    used[k] = census.threads();
  }
  parallel::set_threads(0);
  EXPECT_EQ(used[0], 1);
  // at least 2: over many loops another worker may take the arena's second slot on a machine with more cores
  ASSERT_GE(used[1], 2) << "the 2-thread run used one thread: the comparison below would prove nothing";
  EXPECT_GT(g[0].hexes, 4 * 64u);
  EXPECT_GT(g[0].dmin_after, 0.0);
  EXPECT_EQ(g[0].iterations, g[1].iterations);
  EXPECT_EQ(g[0].outer, g[1].outer);
  EXPECT_EQ(g[0].dmin_after, g[1].dmin_after);
  const auto& pa = out[0].positions().raw();
  const auto& pb = out[1].positions().raw();
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(count_inverted(out[0]).inverted, 0u);
  EXPECT_TRUE(check_valid(out[0]).empty());
}

TEST(Untangle, GlobalFallbackKeepsTheBetterState) {
  // untangle() with the global fallback never ends worse than without it.
  for (unsigned seed : {3u, 4u}) {
    HexMesh a = fixtures::structured_grid(6, 6, 6);
    fixtures::perturb_interior(a, 1.5, seed);
    HexMesh b = a;
    UntangleOptions off;
    off.global = false;
    off.max_passes = 5;  // few passes: leave something for the fallback
    UntangleOptions on = off;
    on.global = true;
    auto ra = untangle(a, off), rb = untangle(b, on);
    EXPECT_LE(rb.inverted_after, ra.inverted_after) << seed;
    EXPECT_TRUE(check_valid(b).empty());
  }
}

// When the node-by-node passes untangle the mesh, the global run from the start is a try for a better state on a small
// budget: without a budget it is skipped (the passes' result, bit for bit), with one the result is never worse.
TEST(Untangle, TryFromTheStartAfterSuccessfulPassesNeverEndsWorse) {
  HexMesh start = fixtures::structured_grid(6, 6, 6);
  fixtures::perturb_interior(start, 0.9 / 6, 11);
  ASSERT_GT(count_inverted(start).inverted, 5u);
  UntangleOptions off;
  off.global = false;
  UntangleOptions none;
  none.global_try_budget = 0;
  HexMesh a = start, b = start, c = start;
  const SmoothResult ra = untangle(a, off), rb = untangle(b, none), rc = untangle(c);
  ASSERT_EQ(ra.inverted_after, 0u) << "the passes alone must untangle this case";
  const auto& pa = a.positions().raw();
  const auto& pb = b.positions().raw();
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(rb.min_sj_after, ra.min_sj_after);
  EXPECT_EQ(rc.inverted_after, 0u);
  EXPECT_GT(rc.min_sj_after, ra.min_sj_after);  // here the try wins: min SJ 0.97 against the passes' 0.70
  EXPECT_TRUE(check_valid(c).empty());
}

// A hex with an inverted corner whose four nodes are fixed (a grid corner pushed inside the mesh; its three edge
// neighbours are on the boundary too) stays inverted whatever the free nodes do: the untangler counts it, says so,
// untangles every other hex and stops there instead of running all its passes.
TEST(Untangle, HexWithAnInvertedCornerOfFixedNodesIsReportedAndLeftAlone) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  fixtures::perturb_interior(m, 0.9 / 4, 3);
  const NodeId corner = node_at(m, {0, 0, 0});
  ASSERT_TRUE(corner.valid());
  m.set_position(corner, {0.4, 0.4, 0.4});  // past the plane of its neighbours (0.25, 0, 0), (0, 0.25, 0), (0, 0, 0.25)
  ASSERT_GT(count_inverted(m).inverted, 3u);
  std::vector<std::string> lines;
  auto old = log::set_sink([&](log::Level, std::string_view, std::string_view text) { lines.emplace_back(text); });
  const SmoothResult r = untangle(m);
  log::set_sink(old);
  EXPECT_EQ(r.frozen_inverted, 1u);
  EXPECT_EQ(r.inverted_after, 1u);  // only that hex
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.passes, UntangleOptions{}.max_passes);
  bool said = false;
  for (const auto& l : lines) said = said || l.find("1 hexes with an inverted corner of fixed nodes only stay inverted") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_TRUE(check_valid(m).empty());
}

namespace {
/// Smooth (or untangle) a copy of `start` with `threads` threads; the run must have used that many (also on a one-core
/// machine: set_threads gives the loops an arena of that many slots), or a comparison of 1 and 2 threads proves nothing.
HexMesh smoothed_with(const HexMesh& start, int threads, bool untangle_only, SmoothResult& r) {
  parallel::set_threads(threads);
  HexMesh m = start;
  {
    parallel::ThreadCensus census;
    r = untangle_only ? untangle(m) : smooth_shape(m);
    // one thread exactly; with more, at least that many (another worker may take a slot over many loops)
    if (threads == 1) EXPECT_EQ(census.threads(), 1) << "threads that ran blocks";
    else EXPECT_GE(census.threads(), threads) << "threads that ran blocks";
  }
  parallel::set_threads(0);
  return m;
}
void expect_same_mesh(const HexMesh& a, const HexMesh& b) {
  ASSERT_EQ(a.num_hexes(), b.num_hexes());
  for (std::size_t h = 0; h < a.num_hexes(); ++h) ASSERT_EQ(a.hexes().raw()[h], b.hexes().raw()[h]) << "hex " << h;
  const auto& pa = a.positions().raw();
  const auto& pb = b.positions().raw();
  ASSERT_EQ(pa.size(), pb.size());
  // bit for bit, not within a tolerance
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)), 0);
}
}  // namespace

// The sweeps move the nodes of one colour (no two in a hex) in parallel blocks of 256: a 24^3 grid has about
// 1,500 free nodes per colour, so both threads take part; the result must not depend on their number.
TEST(SmoothShape, OneAndTwoThreadsGiveTheSameMesh) {
  HexMesh start = fixtures::structured_grid(24, 24, 24);
  fixtures::perturb_interior(start, 0.15 / 24, 5);
  ASSERT_GT(min_sj(start), 0.0);
  SmoothResult r1, r2;
  const HexMesh one = smoothed_with(start, 1, false, r1), two = smoothed_with(start, 2, false, r2);
  EXPECT_GT(r1.moved_nodes, 10000u);
  EXPECT_GT(r1.passes, 1);
  EXPECT_GT(min_sj(one), min_sj(start));
  EXPECT_LT(r1.energy_after, r1.energy_before);
  EXPECT_EQ(r1.moved_nodes, r2.moved_nodes);
  EXPECT_EQ(r1.passes, r2.passes);
  EXPECT_EQ(r1.energy_after, r2.energy_after);
  expect_same_mesh(one, two);
  EXPECT_TRUE(check_valid(one).empty());
}

TEST(Untangle, OneAndTwoThreadsGiveTheSameMesh) {
  HexMesh start = fixtures::structured_grid(24, 24, 24);
  fixtures::perturb_interior(start, 1.2 / 24, 17);
  ASSERT_GT(count_inverted(start).inverted, 100u) << "the perturbation must invert elements";
  SmoothResult r1, r2;
  const HexMesh one = smoothed_with(start, 1, true, r1), two = smoothed_with(start, 2, true, r2);
  EXPECT_EQ(r1.inverted_after, 0u);
  EXPECT_EQ(r1.moved_nodes, r2.moved_nodes);
  EXPECT_EQ(r1.inverted_after, r2.inverted_after);
  expect_same_mesh(one, two);
  EXPECT_TRUE(check_valid(one).empty());
  EXPECT_EQ(count_inverted(one).inverted, 0u);
}

// Every movable node has a colour: one displaced node in a perfect grid (the only imperfect hexes are its own) is
// swept and goes most of the way back to its grid point.
TEST(SmoothShape, ASingleDisplacedNodeGoesBackTowardsTheGridPoint) {
  HexMesh m = fixtures::structured_grid(6, 6, 6);
  const NodeId mid = node_at(m, {0.5, 0.5, 0.5});
  ASSERT_TRUE(mid.valid());
  const Vec3 d{0.03, -0.02, 0.01};
  m.positions().raw()[mid.idx()] += d;
  auto r = smooth_shape(m);
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.moved_nodes, 0u);
  EXPECT_LT(distance(m.position(mid), Vec3{0.5, 0.5, 0.5}), 0.1 * norm(d));
  EXPECT_TRUE(check_valid(m).empty());
}

// A single interior node pulled towards a corner of its cell, the only node free to move: its eight hexes are the
// worst, the optimum is the grid point (every hex a cube, scaled Jacobian 1); the pass gets there, nothing else
// moves. With every interior node free the minimum rises too.
TEST(ImproveWorst, ADisplacedNodeReturnsToTheGridPointAndTheMinimumRises) {
  HexMesh m = fixtures::structured_grid(4, 4, 4);
  const NodeId mid = node_at(m, {0.5, 0.5, 0.5});
  ASSERT_TRUE(mid.valid());
  const HexMesh start = [&] {
    HexMesh s = m;
    s.positions().raw()[mid.idx()] += Vec3{0.09, 0.07, -0.06};
    return s;
  }();
  m = start;
  const double q0 = min_sj(m);
  ASSERT_GT(q0, 0.0);
  ASSERT_LT(q0, 0.5);
  WorstOptions o;
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (n != mid) o.boundary.fixed_nodes.push_back(n);
  const SmoothResult r = improve_worst(m, o);
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.moved_nodes, 0u);
  EXPECT_GT(min_sj(m), 0.99);
  EXPECT_LT(distance(m.position(mid), Vec3{0.5, 0.5, 0.5}), 0.01);
  for (NodeId n : id_range<NodeId>(m.num_nodes()))
    if (n != mid) {
      EXPECT_EQ(m.position(n), start.position(n)) << n.v;
    }
  EXPECT_TRUE(check_valid(m).empty());
  HexMesh all = start;
  improve_worst(all);
  EXPECT_GT(min_sj(all), q0 + 0.2);
  for (NodeId n : boundary_nodes(all)) EXPECT_EQ(all.position(n), start.position(n));
  EXPECT_TRUE(check_valid(all).empty());
}

// On a randomly perturbed grid the minimum never drops, the mean stays close, and an inverted mesh is refused.
TEST(ImproveWorst, NeverLowersTheMinimumAndLeavesInvertedMeshesAlone) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    HexMesh m = fixtures::structured_grid(5, 5, 5);
    fixtures::perturb_interior(m, 0.3 * 0.2, seed);
    const double q0 = min_sj(m);
    const double mean0 = hex_quality(m, quality::Metric::ScaledJacobian).average;
    improve_worst(m);
    EXPECT_GT(min_sj(m), q0 + 0.05) << seed;
    EXPECT_GT(hex_quality(m, quality::Metric::ScaledJacobian).average, mean0 - 0.02) << seed;
    EXPECT_TRUE(check_valid(m).empty());
  }
  HexMesh bad = fixtures::structured_grid(4, 4, 4);
  const NodeId mid = node_at(bad, {0.5, 0.5, 0.5});
  ASSERT_TRUE(mid.valid());
  bad.positions().raw()[mid.idx()] = Vec3{1.4, 0.5, 0.5};  // outside: inverted hexes
  const HexMesh before = bad;
  const SmoothResult r = improve_worst(bad);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(bad.position(mid), before.position(mid));
}

// The worst hexes' nodes move colour by colour (no two nodes of a colour in one hex), the free ones of a colour in
// parallel blocks of 64: a perturbed 20^3 grid has hundreds of such nodes per colour, so both threads take part; the
// result must not depend on their number.
TEST(ImproveWorst, OneAndTwoThreadsGiveTheSameMesh) {
  HexMesh start = fixtures::structured_grid(20, 20, 20);
  fixtures::perturb_interior(start, 0.2 / 20, 11);
  const double q0 = min_sj(start);
  ASSERT_GT(q0, 0.0);
  WorstOptions o;
  o.target = 0.8;  // most hexes: thousands of nodes
  auto run = [&](int threads, SmoothResult& r) {
    parallel::set_threads(threads);
    HexMesh m = start;
    {
      parallel::ThreadCensus census;
      r = improve_worst(m, o);
      // one thread exactly; with more, at least that many (another worker may take a slot over many loops)
      if (threads == 1) EXPECT_EQ(census.threads(), 1) << "threads that ran blocks";
      else EXPECT_GE(census.threads(), threads) << "threads that ran blocks";
    }
    parallel::set_threads(0);
    return m;
  };
  SmoothResult r1, r2;
  const HexMesh one = run(1, r1), two = run(2, r2);
  EXPECT_GT(r1.moved_nodes, 1000u);
  EXPECT_GT(min_sj(one), q0 + 0.1);
  EXPECT_EQ(r1.moved_nodes, r2.moved_nodes);
  EXPECT_EQ(r1.passes, r2.passes);
  expect_same_mesh(one, two);
  EXPECT_TRUE(check_valid(one).empty());
  EXPECT_EQ(count_inverted(one).inverted, 0u);
}
