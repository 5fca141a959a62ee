// User-style journals of issue 14 (tests/journal/fe/*.jou): 2-D contact patches with side sets on curves and QUAD8,
// a HEX20 brick pair, a HEX27 hollow-sphere octant, a slab with BAR2/BAR3 blocks on curves. Each runs unchanged
// through the CLI (in a scratch copy, so its relative export lands there); its Exodus file passes the in-project
// checks (fixtures/exodus_checks.hpp) and exo_check.py; the higher-order files have one node per vertex, edge
// [, face, hex] (shared by every element that uses it), and their mid-edge and face nodes on the geometry within
// 1e-9 of the model's size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "fixtures/cli_run.hpp"
#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"
#include "hexloom/io/exodus.hpp"

using namespace hexloom;
namespace fs = std::filesystem;

namespace {

using test::ExodusExpect;
using test::expect_valid_exodus;
using test::outside_check;

const io::ExodusBlock& block(const io::ExodusModel& m, int id) {
  for (const auto& b : m.blocks)
    if (b.id == id) return b;
  throw std::runtime_error("no block " + std::to_string(id));
}
const io::ExodusNodeSet& node_set(const io::ExodusModel& m, int id) {
  for (const auto& s : m.node_sets)
    if (s.id == id) return s;
  throw std::runtime_error("no node set " + std::to_string(id));
}
const io::ExodusSideSet& side_set(const io::ExodusModel& m, int id) {
  for (const auto& s : m.side_sets)
    if (s.id == id) return s;
  throw std::runtime_error("no side set " + std::to_string(id));
}

/// Corner count and mid-edge / mid-face / centre positions of an element type (Exodus order, 0-based).
struct Layout {
  int corners = 0;
  std::vector<std::array<int, 2>> edges;  ///< corner pair of each mid-edge node, in node order after the corners
  int centre = -1;                        ///< node index of the hex centre, -1 if none
  std::vector<std::array<int, 4>> faces;  ///< corners of each face node
  int first_face = -1;
};
Layout layout(const io::ExodusBlock& b) {
  Layout l;
  const std::string& t = b.elem_type;
  if (t.rfind("HEX", 0) == 0) {
    l.corners = 8;
    if (b.nodes_per_elem >= 20)
      l.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5}, {2, 6}, {3, 7}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
    if (b.nodes_per_elem == 27) {
      l.centre = 20;
      l.first_face = 21;
      l.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 3, 7, 4}, {1, 2, 6, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}};
    }
  } else if (t.rfind("QUAD", 0) == 0 || t.rfind("SHELL", 0) == 0) {
    l.corners = 4;
    if (b.nodes_per_elem >= 8) l.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    if (b.nodes_per_elem == 9) {
      l.first_face = 8;
      l.faces = {{0, 1, 2, 3}};
    }
  } else {
    l.corners = 2;
    if (b.nodes_per_elem == 3) l.edges = {{0, 1}};
  }
  return l;
}

struct HigherOrderCounts {
  std::size_t corners = 0, edges = 0, faces = 0, cells = 0;
};

/// One node per corner, per edge with a mid node, per face with a centre and per hex with a centre, the same node
/// for an edge or face wherever it is used. @return the counts.
HigherOrderCounts expect_shared_higher_order_nodes(const io::ExodusModel& m) {
  std::set<std::int64_t> corners;
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> edge_node;
  std::map<std::array<std::int64_t, 4>, std::int64_t> face_node;
  std::set<std::int64_t> cells;
  std::size_t inconsistent = 0;
  for (const io::ExodusBlock& b : m.blocks) {
    const Layout l = layout(b);
    for (std::size_t k = 0; k < b.num_elems(); ++k) {
      const std::int64_t* c = &b.conn[k * b.nodes_per_elem];
      for (int i = 0; i < l.corners; ++i) corners.insert(c[i]);
      for (std::size_t e = 0; e < l.edges.size(); ++e) {
        auto key = std::minmax(c[l.edges[e][0]], c[l.edges[e][1]]);
        auto [it, fresh] = edge_node.try_emplace(key, c[l.corners + e]);
        if (!fresh && it->second != c[l.corners + e]) ++inconsistent;
      }
      for (std::size_t f = 0; f < l.faces.size(); ++f) {
        std::array<std::int64_t, 4> key{};
        for (int i = 0; i < 4; ++i) key[i] = c[l.faces[f][i]];
        std::sort(key.begin(), key.end());
        auto [it, fresh] = face_node.try_emplace(key, c[l.first_face + f]);
        if (!fresh && it->second != c[l.first_face + f]) ++inconsistent;
      }
      if (l.centre >= 0) cells.insert(c[l.centre]);
    }
  }
  EXPECT_EQ(inconsistent, 0u) << "an edge or face has different higher-order nodes in different elements";
  HigherOrderCounts n{corners.size(), edge_node.size(), face_node.size(), cells.size()};
  EXPECT_EQ(m.coords.size(), n.corners + n.edges + n.faces + n.cells)
      << "nodes = vertices + edges + faces + cells (" << n.corners << " + " << n.edges << " + " << n.faces << " + "
      << n.cells << ")";
  return n;
}

/// Every mid-edge node at the midpoint of its corners (straight edges everywhere: bricks, planar patches).
void expect_straight_mid_edges(const io::ExodusModel& m, double tol) {
  std::size_t off = 0, checked = 0;
  for (const io::ExodusBlock& b : m.blocks) {
    const Layout l = layout(b);
    for (std::size_t k = 0; k < b.num_elems(); ++k) {
      const std::int64_t* c = &b.conn[k * b.nodes_per_elem];
      for (std::size_t e = 0; e < l.edges.size(); ++e, ++checked)
        if (distance(m.coords[c[l.corners + e] - 1], (m.coords[c[l.edges[e][0]] - 1] + m.coords[c[l.edges[e][1]] - 1]) / 2) >
            tol)
          ++off;
    }
  }
  EXPECT_GT(checked, 0u);
  EXPECT_EQ(off, 0u) << "mid-edge nodes away from the midpoint of a straight edge";
}

class FeJournals : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexloom_fe_journals_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Run tests/journal/fe/<name>.jou unchanged from a scratch copy; @return the path of <name>.e.
  fs::path run_journal(const std::string& name) {
    const fs::path src = fs::path(HEXLOOM_SOURCE_DIR) / "tests" / "journal" / "fe" / (name + ".jou");
    fs::copy_file(src, dir_ / src.filename(), fs::copy_options::overwrite_existing);
    const test::CliRun r =
        test::run_command("cd " + dir_.string() + " && " + std::string(HEXLOOM_EXE) + " " + src.filename().string());
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_EQ(r.out.find("error"), std::string::npos) << r.out;
    return dir_ / (name + ".e");
  }
  fs::path dir_;
};

}  // namespace

TEST_F(FeJournals, ContactPatches2DWithQuad8AndSideSetsOnCurves) {
  const fs::path f = run_journal("contact_patches_2d");
  ExodusExpect want;
  want.elems = 32 + 16;  // 2 x 1 and 1 x 1 at size 1/4
  want.blocks = 2;
  want.node_sets = 2;
  want.side_sets = 3;
  want.min_sj = 0.999;
  const test::ExodusFacts facts = expect_valid_exodus(f, want);
  const io::ExodusModel& m = facts.model;
  EXPECT_EQ(m.dimension, 2);
  EXPECT_EQ(block(m, 1).elem_type, "QUAD8");
  EXPECT_EQ(block(m, 2).name, "punch");
  // quads: V - E + F = 1 per patch; here the patches share no node
  const HigherOrderCounts n = expect_shared_higher_order_nodes(m);
  EXPECT_EQ(n.corners, 9u * 5 + 5u * 5);
  EXPECT_EQ(n.edges, (8u * 5 + 9u * 4) + (4u * 5 + 5u * 4));
  expect_straight_mid_edges(m, 1e-9 * 3);
  // each side: QUAD8 side k is corners k, k+1 and mid node 4+k; all three on the side set's line
  auto expect_side_set_on = [&](int id, std::size_t count, double y, double x0, double x1) {
    const io::ExodusSideSet& s = side_set(m, id);
    ASSERT_EQ(s.elems.size(), count) << "side set " << id;
    std::size_t first_of_block2 = block(m, 1).num_elems();
    for (std::size_t i = 0; i < s.elems.size(); ++i) {
      const bool in2 = static_cast<std::size_t>(s.elems[i]) > first_of_block2;
      const io::ExodusBlock& b = in2 ? block(m, 2) : block(m, 1);
      const std::size_t local = static_cast<std::size_t>(s.elems[i] - 1) - (in2 ? first_of_block2 : 0);
      const std::int64_t* c = &b.conn[local * 8];
      const int k = static_cast<int>(s.sides[i]) - 1;
      for (int node : {k, (k + 1) % 4, 4 + k}) {
        const Vec3& p = m.coords[c[node] - 1];
        EXPECT_NEAR(p.y, y, 1e-12) << "side set " << id << " side " << i;
        EXPECT_TRUE(p.x >= x0 - 1e-12 && p.x <= x1 + 1e-12) << "side set " << id << " x " << p.x;
      }
    }
  };
  expect_side_set_on(1, 8, 0.5, -1, 1);     // the foundation's top
  expect_side_set_on(2, 4, 0.5, -0.5, 0.5);  // the punch's bottom
  expect_side_set_on(3, 4, 1.5, -0.5, 0.5);  // the punch's top
  EXPECT_EQ(side_set(m, 1).name, "contact_foundation");
  // the fixed bottom: 9 corners and 8 mid-edge nodes at y = -1/2
  const io::ExodusNodeSet& fixed = node_set(m, 1);
  EXPECT_EQ(fixed.nodes.size(), 17u);
  for (std::int64_t v : fixed.nodes) EXPECT_NEAR(m.coords[v - 1].y, -0.5, 1e-12);
  EXPECT_EQ(node_set(m, 2).nodes.size(), 1u);
  // distribution factors: 3 per QUAD8 edge
  hexloom::test::outside_check_readers(f.string());
  const std::string out = outside_check("exo_check.py", f.string());
  if (!out.empty()) {
    EXPECT_NE(out.find("sides 8 df 24"), std::string::npos) << out;
  }
}

TEST_F(FeJournals, Hex20BrickPair) {
  const fs::path f = run_journal("hex20_brick_pair");
  ExodusExpect want;
  want.elems = 8u * 8 * 4 + 4u * 4 * 4;
  want.blocks = 2;
  want.node_sets = 2;
  want.side_sets = 2;
  want.min_sj = 0.999;
  want.volume = 2.0 * 2 * 1 + 1;
  const test::ExodusFacts facts = expect_valid_exodus(f, want);
  const io::ExodusModel& m = facts.model;
  EXPECT_EQ(block(m, 1).elem_type, "HEX20");
  EXPECT_EQ(block(m, 2).elem_type, "HEX20");
  // two structured grids: 8 x 8 x 4 and 4 x 4 x 4 hexes (not merged: no node shared)
  auto vertices = [](std::size_t a, std::size_t b, std::size_t c) { return (a + 1) * (b + 1) * (c + 1); };
  auto edges = [](std::size_t a, std::size_t b, std::size_t c) {
    return a * (b + 1) * (c + 1) + (a + 1) * b * (c + 1) + (a + 1) * (b + 1) * c;
  };
  const HigherOrderCounts n = expect_shared_higher_order_nodes(m);
  EXPECT_EQ(n.corners, vertices(8, 8, 4) + vertices(4, 4, 4));
  EXPECT_EQ(n.edges, edges(8, 8, 4) + edges(4, 4, 4));
  EXPECT_EQ(n.faces + n.cells, 0u);
  expect_straight_mid_edges(m, 1e-9 * 3);
  // contact faces: 64 and 16 HEX20 sides (8 DFs each), their 8 nodes at z = 1/2
  EXPECT_EQ(side_set(m, 1).elems.size(), 64u);
  EXPECT_EQ(side_set(m, 2).elems.size(), 16u);
  // node sets with the mid-edge nodes: a 8 x 8 face has 81 + 144 nodes, a 4 x 4 face 25 + 40
  EXPECT_EQ(node_set(m, 1).nodes.size(), 225u);
  EXPECT_EQ(node_set(m, 2).nodes.size(), 65u);
  for (std::int64_t v : node_set(m, 2).nodes) EXPECT_NEAR(m.coords[v - 1].z, 1.5, 1e-12);
  // distribution factors: one per side node (8 on a HEX20 face)
  hexloom::test::outside_check_readers(f.string());
  const std::string out = outside_check("exo_check.py", f.string() + " --min-sj 0.999");
  if (!out.empty()) {
    EXPECT_NE(out.find("sides 64 df 512"), std::string::npos) << out;
    EXPECT_NE(out.find("sides 16 df 128"), std::string::npos) << out;
  }
}

TEST_F(FeJournals, Hex27HollowSphereOctantHasItsNodesOnTheSpheresAndPlanes) {
  const fs::path f = run_journal("hex27_hollow_sphere_octant");
  ExodusExpect want;
  want.node_sets = 1;
  want.side_sets = 1;
  want.volume = 4.0 / 3 * 3.14159265358979 * (8 - 1) / 8;
  want.rel_tol = 0.05;  // the hexes' corners are on the spheres, their faces are chords
  const test::ExodusFacts facts = expect_valid_exodus(f, want);
  const io::ExodusModel& m = facts.model;
  const io::ExodusBlock& b = block(m, 1);
  ASSERT_EQ(b.elem_type, "HEX27");
  const HigherOrderCounts n = expect_shared_higher_order_nodes(m);
  EXPECT_EQ(n.cells, b.num_elems());
  EXPECT_GT(n.faces, 0u);
  // boundary faces (on a sphere or a symmetry plane): their mid-edge and face nodes on the same surface
  const double tol = 1e-9 * 2 * std::sqrt(3.0);
  auto on = [&](const Vec3& p, int s) {
    switch (s) {
      case 0: return std::abs(norm(p) - 1) < tol;
      case 1: return std::abs(norm(p) - 2) < tol;
      default: return std::abs(p[s - 2]) < tol;  // x = 0, y = 0, z = 0
    }
  };
  const Layout l = layout(b);
  std::size_t faces_checked = 0, off = 0;
  std::set<int> surfaces_seen;
  for (std::size_t k = 0; k < b.num_elems(); ++k) {
    const std::int64_t* c = &b.conn[k * 27];
    for (std::size_t f2 = 0; f2 < l.faces.size(); ++f2) {
      const auto& fc = l.faces[f2];
      for (int s = 0; s < 5; ++s) {
        if (!std::all_of(fc.begin(), fc.end(), [&](int i) { return on(m.coords[c[i] - 1], s); })) continue;
        ++faces_checked;
        surfaces_seen.insert(s);
        if (!on(m.coords[c[l.first_face + f2] - 1], s)) ++off;
        for (std::size_t e = 0; e < l.edges.size(); ++e) {
          const bool in = std::count(fc.begin(), fc.end(), l.edges[e][0]) && std::count(fc.begin(), fc.end(), l.edges[e][1]);
          if (in && !on(m.coords[c[8 + e] - 1], s)) ++off;
        }
      }
    }
  }
  EXPECT_EQ(surfaces_seen.size(), 5u) << "faces on both spheres and the three planes";
  EXPECT_GT(faces_checked, 0u);
  EXPECT_EQ(off, 0u) << "mid-edge or face nodes of boundary faces off their surface";
  // the inner side set: faces on r = 1, 9 DFs each; the symmetry node set at x = 0 with its higher-order nodes
  const io::ExodusSideSet& inner = side_set(m, 1);
  EXPECT_EQ(inner.name, "inner");
  EXPECT_GT(inner.elems.size(), 0u);
  for (std::int64_t v : node_set(m, 1).nodes) EXPECT_LT(std::abs(m.coords[v - 1].x), tol);
  outside_check("exo_check.py", f.string());
  hexloom::test::outside_check_readers(f.string());
}

TEST_F(FeJournals, SlabWithBarBlocksOnCurves) {
  const fs::path f = run_journal("bar2_frame");
  ExodusExpect want;
  want.blocks = 3;
  want.node_sets = 2;
  want.min_sj = 0.999;
  const test::ExodusFacts facts = expect_valid_exodus(f, want);
  const io::ExodusModel& m = facts.model;
  const io::ExodusBlock& slab = block(m, 1);
  const io::ExodusBlock& columns = block(m, 2);
  const io::ExodusBlock& beam = block(m, 3);
  EXPECT_EQ(slab.elem_type, "HEX8");
  EXPECT_EQ(slab.num_elems(), 16u * 8 * 2);
  EXPECT_EQ(columns.elem_type, "BAR2");
  EXPECT_EQ(columns.num_elems(), 4u * 2);  // four vertical edges of 0.5 at size 0.25
  EXPECT_EQ(beam.elem_type, "BAR3");       // its type was given before the block had a curve
  EXPECT_EQ(beam.num_elems(), 8u);
  // the bars use the slab's nodes; the BAR3 block adds one mid node per bar
  std::set<std::int64_t> slab_nodes(slab.conn.begin(), slab.conn.end());
  for (std::int64_t v : columns.conn) EXPECT_TRUE(slab_nodes.count(v));
  for (std::size_t k = 0; k < beam.num_elems(); ++k) {
    EXPECT_TRUE(slab_nodes.count(beam.conn[3 * k]) && slab_nodes.count(beam.conn[3 * k + 1]));
    EXPECT_FALSE(slab_nodes.count(beam.conn[3 * k + 2]));
  }
  EXPECT_EQ(m.coords.size(), 17u * 9 * 3 + 8);
  expect_shared_higher_order_nodes(m);
  expect_straight_mid_edges(m, 1e-9 * 5);
  // vertical columns: each bar along z
  for (std::size_t k = 0; k < columns.num_elems(); ++k) {
    const Vec3 a = m.coords[columns.conn[2 * k] - 1], z = m.coords[columns.conn[2 * k + 1] - 1];
    EXPECT_NEAR(std::abs(z.z - a.z), 0.25, 1e-12);
    EXPECT_NEAR(a.x, z.x, 1e-12);
  }
  EXPECT_EQ(node_set(m, 1).nodes.size(), 4u);
  EXPECT_EQ(node_set(m, 2).nodes.size(), 9u + 8u);  // the beam's curve: its nodes and mid nodes
  outside_check("exo_check.py", f.string());
  hexloom::test::outside_check_readers(f.string(), /*meshio=*/false);  // a BAR3 block: meshio 5.3 has no BAR3
}
