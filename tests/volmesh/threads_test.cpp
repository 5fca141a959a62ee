// The same mesh for any thread count: a woven brick and a woven sphere (placement's multigrid solve, link check,
// smoothing, quality) meshed with 1 thread and with 2 are equal bit for bit, connectivity and positions. Each run must
// have used its threads (parallel::ThreadCensus): at 12^3 hexes and size 0.3 every loop was one block, so the
// "2-thread" runs were serial and the comparison could not fail.
#include <gtest/gtest.h>

#include <cstring>

#include "hexloom/core/parallel.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"

using namespace hexloom;

namespace {

struct Meshed {
  HexMesh hexes;
  primal::MeshSummary summary;
};

Meshed mesh_with(int threads, bool sphere) {
  parallel::set_threads(threads);
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  volmesh::Options opts;
  const int v = sphere ? model.sphere(1.0) : model.brick(2, 3, 4);
  if (sphere) specs.default_size = 0.12;
  else specs.volumes[v].intervals = 20;  // 8,000 hexes, 9,261 nodes: two blocks or more in the loops
  parallel::ThreadCensus census;  // the run must have used that many threads (also on one core), or the comparison proves nothing
  volmesh::Result r = volmesh::mesh_volumes(model, mesh, specs, {volmesh::VolumeRequest{v, volmesh::VolumeScheme::Weave}}, opts);
  // one thread exactly; with more, at least that many (another worker may take a slot over many loops)
  if (threads == 1) EXPECT_EQ(census.threads(), 1) << "threads that ran blocks";
  else EXPECT_GE(census.threads(), threads) << "threads that ran blocks";
  parallel::set_threads(0);
  EXPECT_TRUE(r.ok()) << r.volumes.back().report.error;
  return {std::move(r.volumes[0].hexes), r.volumes[0].report.summary};
}

void expect_same(const Meshed& a, const Meshed& b) {
  ASSERT_GT(a.hexes.num_hexes(), 0u);
  EXPECT_TRUE(check_valid(a.hexes).empty());
  EXPECT_EQ(a.summary.negative, 0u);
  ASSERT_EQ(a.hexes.num_hexes(), b.hexes.num_hexes());
  ASSERT_EQ(a.hexes.num_nodes(), b.hexes.num_nodes());
  for (std::size_t h = 0; h < a.hexes.num_hexes(); ++h)
    ASSERT_EQ(a.hexes.hexes().raw()[h], b.hexes.hexes().raw()[h]) << "hex " << h;
  const auto& pa = a.hexes.positions().raw();
  const auto& pb = b.hexes.positions().raw();
  // bit for bit, not within a tolerance
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(a.summary.min_sj, b.summary.min_sj);
  EXPECT_EQ(a.summary.avg_sj, b.summary.avg_sj);
}

}  // namespace

TEST(Threads, SettingTheCount) {
  parallel::set_threads(1);
  EXPECT_EQ(parallel::threads(), 1);
  parallel::set_threads(2);
  EXPECT_EQ(parallel::threads(), 2);
  parallel::set_threads(0);
  EXPECT_EQ(parallel::threads(), parallel::hardware_threads());
  // the block sums are added in block order whatever the thread count
  std::vector<double> v(100000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 / static_cast<double>(i + 1);
  auto sum = [&] {
    return parallel::sum_blocks(v.size(), 1000, [&](std::size_t b, std::size_t e) {
      double s = 0;
      for (std::size_t i = b; i < e; ++i) s += v[i];
      return s;
    });
  };
  parallel::set_threads(1);
  const double one = sum();
  parallel::set_threads(2);
  const double two = sum();
  parallel::set_threads(0);
  EXPECT_EQ(one, two);
  EXPECT_NEAR(one, 12.0901461298634, 1e-9);  // H(100000)
}

TEST(Threads, WovenBrickIsTheSameForOneAndTwoThreads) {
  const Meshed one = mesh_with(1, false), two = mesh_with(2, false);
  EXPECT_EQ(one.hexes.num_hexes(), 20u * 20 * 20);
  expect_same(one, two);
}

TEST(Threads, WovenSphereIsTheSameForOneAndTwoThreads) {
  const Meshed one = mesh_with(1, true), two = mesh_with(2, true);
  expect_same(one, two);
}
