// The in-project checks of exported files (tests/fixtures/exodus_checks.hpp), which the end-to-end tests rely on
// when the outside checkers are absent: they accept a good file and report each kind of fault.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "fixtures/exodus_checks.hpp"
#include "fixtures/structured.hpp"
#include "hexloom/io/exodus.hpp"

using namespace hexloom;
namespace fs = std::filesystem;

namespace {

/// An a x b x c block of unit hexes, one block, nodes at x = 0 as node set 1, the +x faces as side set 2.
io::ExodusModel block_model(int a, int b, int c) {
  const HexMesh m = fixtures::structured_block(a, b, c);
  io::ExodusModel ex;
  for (const Vec3& p : m.positions()) ex.coords.push_back(p);
  io::ExodusBlock blk;
  blk.id = 1;
  blk.elem_type = "HEX8";
  for (const Hex& h : m.hexes())
    for (NodeId n : h) blk.conn.push_back(n.v + 1);
  ex.blocks.push_back(blk);
  io::ExodusNodeSet ns{1, "x0", {}};
  for (std::size_t i = 0; i < ex.coords.size(); ++i)
    if (ex.coords[i].x == 0) ns.nodes.push_back(static_cast<std::int64_t>(i) + 1);
  ex.node_sets.push_back(ns);
  io::ExodusSideSet ss{2, "x1", {}, {}};
  for (HexId h : id_range<HexId>(m.num_hexes()))
    if (m.position(m.hex(h)[1]).x == a) {
      ss.elems.push_back(static_cast<std::int64_t>(h.v) + 1);
      ss.sides.push_back(2);  // hexdesc face 1, +x
    }
  ex.side_sets.push_back(ss);
  return ex;
}

/// Hex `k` (0-based) mirrored: its bottom and top swapped, so it is inverted and its faces point inwards.
void mirror(io::ExodusModel& ex, std::size_t k) {
  auto* c = &ex.blocks[0].conn[k * 8];
  for (int i = 0; i < 4; ++i) std::swap(c[i], c[i + 4]);
}

class ExodusChecks : public ::testing::Test {
 protected:
  fs::path write(const io::ExodusModel& ex, const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("hexloom_exodus_checks_" + std::to_string(::getpid()));
    fs::create_directories(d);
    const fs::path f = d / name;
    io::write_exodus(ex, f.string(), true);
    files_.push_back(f);
    return f;
  }
  void TearDown() override {
    for (const fs::path& f : files_) fs::remove(f);
  }
  /// The failure messages of expect_valid_exodus(f, e) (intercepted, so they do not fail this test).
  static std::vector<std::string> failures(const fs::path& f, const test::ExodusExpect& e) {
    ::testing::TestPartResultArray r;
    {
      ::testing::ScopedFakeTestPartResultReporter rep(::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD,
                                                      &r);
      test::expect_valid_exodus(f, e);
    }
    std::vector<std::string> out;
    for (int i = 0; i < r.size(); ++i)
      if (r.GetTestPartResult(i).failed()) out.emplace_back(r.GetTestPartResult(i).message());
    return out;
  }
  static bool reported(const std::vector<std::string>& failures, const std::string& what) {
    return std::any_of(failures.begin(), failures.end(),
                       [&](const std::string& m) { return m.find(what) != std::string::npos; });
  }
  static std::string all(const std::vector<std::string>& failures) {
    std::string s;
    for (const std::string& m : failures) s += m + "\n";
    return s;
  }
  static test::ExodusExpect block_expect() {
    test::ExodusExpect e;
    e.elems = 8;
    e.nodes = 27;
    e.node_sets = e.side_sets = 1;
    e.min_sj = 0.999;
    e.volume = 8;
    e.rel_tol = 1e-12;
    return e;
  }
  std::vector<fs::path> files_;
};

}  // namespace

TEST_F(ExodusChecks, AGoodFilePassesAndItsFactsAreReturned) {
  const fs::path f = write(block_model(2, 2, 2), "good.e");
  EXPECT_TRUE(failures(f, block_expect()).empty()) << all(failures(f, block_expect()));
  const test::ExodusFacts got = test::expect_valid_exodus(f, block_expect());
  EXPECT_EQ(got.hexes.num_hexes(), 8u);
  EXPECT_NEAR(got.min_sj, 1.0, 1e-12);
  EXPECT_NEAR(got.volume, 8.0, 1e-12);
  EXPECT_EQ(got.side_faces, 4u);
}

TEST_F(ExodusChecks, WrongCountsAreReported) {
  const fs::path f = write(block_model(2, 2, 2), "counts.e");
  test::ExodusExpect e = block_expect();
  e.elems = 9;
  e.nodes = 28;
  e.blocks = 2;
  e.node_sets = 0;
  e.side_sets = 2;
  e.volume = 9;
  const std::vector<std::string> got = failures(f, e);
  EXPECT_EQ(got.size(), 6u) << all(got);
  for (const char* what : {"elements", "nodes", "blocks", "node sets", "side sets", "volume of the hexes"})
    EXPECT_TRUE(reported(got, what)) << what << "\n" << all(got);
}

TEST_F(ExodusChecks, AnInvertedHexAndItsInwardSideFaceAreReported) {
  io::ExodusModel ex = block_model(1, 1, 1);
  mirror(ex, 0);
  ex.side_sets[0].sides = {6};  // hexdesc face 5, now at the bottom with its normal up: into the hex
  const std::vector<std::string> got = failures(write(ex, "inverted.e"), block_expect());
  EXPECT_TRUE(reported(got, "min scaled Jacobian")) << all(got);
  EXPECT_TRUE(reported(got, "faces pointing into their element")) << all(got);
}

TEST_F(ExodusChecks, HexesSharingAFaceTheSameWayAreReportedByCheckValid) {
  io::ExodusModel ex = block_model(2, 1, 1);
  mirror(ex, 1);
  const std::vector<std::string> got = failures(write(ex, "same_way.e"), {});
  EXPECT_TRUE(reported(got, "check_valid of the hexes")) << all(got);
}

TEST_F(ExodusChecks, BadEntriesAndAnUnreadableFileAreReportedNotCrashedOn) {
  io::ExodusModel ex = block_model(1, 1, 1);
  ex.side_sets[0].sides = {7};
  const std::vector<std::string> side = failures(write(ex, "side7.e"), block_expect());
  EXPECT_TRUE(reported(side, "out of range")) << all(side);
  ex = block_model(1, 1, 1);
  ex.blocks[0].conn[3] = ex.blocks[0].conn[2];  // a repeated node
  const std::vector<std::string> rep = failures(write(ex, "repeat.e"), block_expect());
  EXPECT_TRUE(reported(rep, "block 1 element 1")) << all(rep);
  const fs::path junk = fs::temp_directory_path() / ("hexloom_exodus_checks_junk_" + std::to_string(::getpid()) + ".e");
  std::ofstream(junk) << "not an exodus file";
  files_.push_back(junk);
  EXPECT_TRUE(reported(failures(junk, {}), "cannot read"));
}

TEST_F(ExodusChecks, QuadsAreCheckedToo) {
  // two unit quads in z = 0, the second reversed: the surface's orientation is inconsistent
  io::ExodusModel ex;
  ex.coords = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  io::ExodusBlock b;
  b.id = 3;
  b.elem_type = "QUAD4";
  b.nodes_per_elem = 4;
  b.conn = {1, 2, 5, 4, 2, 3, 6, 5};
  ex.blocks.push_back(b);
  test::ExodusExpect e;
  e.elems = 2;
  e.nodes = 6;
  e.min_sj = 0.999;
  const fs::path good = write(ex, "quads.e");
  EXPECT_TRUE(failures(good, e).empty()) << all(failures(good, e));
  EXPECT_EQ(test::expect_valid_exodus(good, e).quads.num_quads(), 2u);
  ex.blocks[0].conn = {1, 2, 5, 4, 2, 5, 6, 3};
  const std::vector<std::string> got = failures(write(ex, "flipped.e"), e);
  EXPECT_TRUE(reported(got, "check_valid of the quads")) << all(got);
}
