// The finite-element commands of issue 14 (items 3 and 4 and the `dimension 2` export of item 2): sets and blocks on
// curves and vertices, element types given before the block has entities, duplicate block elements, higher-order
// elements (their node counts and where their nodes are), and 2-D files. Each test exports through the session and
// reads the file back with the project's reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "fixtures/exodus_checks.hpp"
#include "fixtures/outside_checkers.hpp"
#include "hexloom/core/error.hpp"
#include "hexloom/io/exodus.hpp"
#include "hexloom/journal/session.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "journal_test_util.hpp"

using namespace hexloom;
using namespace hexloom::journal;
using namespace hexloom::journal::test;
namespace fs = std::filesystem;

namespace {

fs::path out_dir() {
  fs::path d = fs::temp_directory_path() / ("hexloom_fe_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// Run the lines, export to `name` with `export_args`, read it back.
io::ExodusModel export_and_read(Session& s, const std::string& name, const std::string& export_args = "") {
  const fs::path f = out_dir() / name;
  s.execute_line("export mesh '" + f.string() + "' " + export_args + " overwrite");
  return io::read_exodus(f.string());
}

void run(Session& s, std::initializer_list<const char*> lines) {
  for (const char* l : lines) s.execute_line(l);
}

/// Unique node pairs of the hexes' edges, quads' edges, ...: the counts of a mesh's entities.
std::size_t count_unique(const std::vector<std::vector<std::uint32_t>>& keys) {
  std::set<std::vector<std::uint32_t>> u;
  for (auto k : keys) {
    std::sort(k.begin(), k.end());
    u.insert(k);
  }
  return u.size();
}

const io::ExodusBlock& block(const io::ExodusModel& m, int id) {
  for (const auto& b : m.blocks)
    if (b.id == id) return b;
  throw std::runtime_error("no block " + std::to_string(id));
}

}  // namespace

// ---- item 3: sets and blocks on curves and vertices ----

TEST(FeCommands, BlockOnCurvesWritesBar2AlongTheCurveMesh) {
  Quiet q;
  Session s;
  run(s, {"brick x 4 y 2 z 1", "volume 1 interval 2", "curve 1 interval 4", "mesh volume 1", "block 1 volume 1",
          "block 2 curve 1", "block 2 name 'edge'"});
  const std::size_t n = s.mesh.curve_nodes.at(1).size();
  ASSERT_GE(n, 3u);
  io::ExodusModel m = export_and_read(s, "bar2.e");
  const io::ExodusBlock& b = block(m, 2);
  EXPECT_EQ(b.elem_type, "BAR2");
  EXPECT_EQ(b.name, "edge");
  EXPECT_EQ(b.nodes_per_elem, 2);
  ASSERT_EQ(b.num_elems(), n - 1);
  // consecutive bars share their end node, and every bar node is a node of the hexes
  for (std::size_t k = 0; k + 1 < b.num_elems(); ++k) EXPECT_EQ(b.conn[2 * k + 1], b.conn[2 * k + 2]);
  const io::ExodusBlock& h = block(m, 1);
  std::set<std::int64_t> hex_nodes(h.conn.begin(), h.conn.end());
  for (std::int64_t v : b.conn) EXPECT_TRUE(hex_nodes.count(v)) << "bar node " << v << " is not shared with the hexes";
  EXPECT_EQ(m.coords.size(), hex_nodes.size());
}

TEST(FeCommands, NodesetsOnCurvesAndVertices) {
  Quiet q;
  Session s;
  run(s, {"brick x 2", "volume 1 interval 3", "mesh volume 1", "nodeset 1 curve 1 2", "nodeset 2 vertex 1 2 3",
          "nodeset 1 name 'two_edges'"});
  io::ExodusModel m = export_and_read(s, "ns.e");
  ASSERT_EQ(m.node_sets.size(), 2u);
  EXPECT_EQ(m.node_sets[0].name, "two_edges");
  // two curves of 3 intervals: 4 nodes each, sharing a vertex or not
  std::set<NodeId> want;
  for (int c : {1, 2})
    for (NodeId n : s.mesh.curve_nodes.at(c)) want.insert(n);
  EXPECT_EQ(m.node_sets[0].nodes.size(), want.size());
  EXPECT_EQ(m.node_sets[1].nodes.size(), 3u);
  for (std::int64_t n : m.node_sets[1].nodes) {
    bool at_vertex = false;
    for (int v : {1, 2, 3}) at_vertex = at_vertex || distance(m.coords[n - 1], s.model.vertex_position(v)) < 1e-12;
    EXPECT_TRUE(at_vertex);
  }
}

// Blocks of vertices and nodes: CUBIT's default element type for nodes is SPHERE (journal-syntax.md, 2.12), a point
// element of one node; each vertex's node, and each node given one by one, is one element, and shares its node with
// the hex block.
TEST(FeCommands, BlockOfVerticesAndNodesWritesSpherePointElementsOnTheirNodes) {
  Quiet q;
  Session s;
  run(s, {"brick x 2", "volume 1 interval 2", "mesh volume 1", "block 1 volume 1", "block 2 vertex 1 7",
          "block 2 name 'corners'"});
  // brick vertex 1 is (+1, -1, +1), vertex 7 (-1, -1, -1), vertex 5 (+1, +1, -1) (docs/ids.md)
  ASSERT_LT(distance(s.model.vertex_position(1), {1, -1, 1}), 1e-12);
  ASSERT_LT(distance(s.model.vertex_position(7), {-1, -1, -1}), 1e-12);
  ASSERT_LT(distance(s.model.vertex_position(5), {1, 1, -1}), 1e-12);
  // block 3: a node by its id (vertex 5's), the node of vertex 3 through a group (`node in vertex 3`), and the centre
  // node of the brick
  NodeId centre(NodeId::kInvalid);
  for (const Hex& h : s.mesh.volume_hexes.at(1))
    for (NodeId n : h)
      if (distance(s.mesh.position(n), {0, 0, 0}) < 1e-12) centre = n;
  ASSERT_TRUE(centre.valid());
  const std::uint32_t v5 = s.mesh.vertex_node.at(5).v + 1;
  run(s, {("block 3 node " + std::to_string(v5)).c_str(), "group \"pts\" add node in vertex 3", "block 3 add group pts",
          ("block 3 add node " + std::to_string(centre.v + 1) + " " + std::to_string(v5)).c_str()});
  const fs::path f = out_dir() / "points.e";
  s.execute_line("export mesh '" + f.string() + "' overwrite");
  hexloom::test::ExodusExpect want;
  want.blocks = 3;
  want.elems = 8 + 2 + 3;  // 8 hexes, 2 vertices, 3 nodes (vertex 5's node given twice is one element)
  want.nodes = 27;         // no node of its own: the points are hex nodes
  const io::ExodusModel m = hexloom::test::expect_valid_exodus(f, want).model;
  const io::ExodusBlock& b2 = block(m, 2);
  EXPECT_EQ(b2.elem_type, "SPHERE");
  EXPECT_EQ(b2.name, "corners");
  EXPECT_EQ(b2.nodes_per_elem, 1);
  ASSERT_EQ(b2.num_elems(), 2u);
  EXPECT_LT(distance(m.coords[b2.conn[0] - 1], {1, -1, 1}), 1e-12);
  EXPECT_LT(distance(m.coords[b2.conn[1] - 1], {-1, -1, -1}), 1e-12);
  const io::ExodusBlock& b3 = block(m, 3);
  EXPECT_EQ(b3.elem_type, "SPHERE");
  ASSERT_EQ(b3.num_elems(), 3u);
  EXPECT_LT(distance(m.coords[b3.conn[0] - 1], {1, 1, -1}), 1e-12);  // vertex 5, given first
  EXPECT_LT(distance(m.coords[b3.conn[1] - 1], s.model.vertex_position(3)), 1e-12);
  EXPECT_LT(distance(m.coords[b3.conn[2] - 1], {0, 0, 0}), 1e-12);
  const io::ExodusBlock& h = block(m, 1);
  const std::set<std::int64_t> hex_nodes(h.conn.begin(), h.conn.end());
  for (const io::ExodusBlock* b : {&b2, &b3})
    for (std::int64_t n : b->conn) EXPECT_TRUE(hex_nodes.count(n)) << "point node " << n << " is not a hex node";
  // the outside checkers read the SPHERE blocks too
  const std::string out = hexloom::test::outside_check("exo_check.py", f.string());
  if (!out.empty()) {
    EXPECT_NE(out.find("block id 2 name 'corners' type SPHERE elems 2 nodes/elem 1"), std::string::npos) << out;
    EXPECT_NE(out.find("block id 3 name '' type SPHERE elems 3 nodes/elem 1"), std::string::npos) << out;
    hexloom::test::outside_check_readers(f.string());
  }
  // removing a node takes its element out
  run(s, {("block 3 remove node " + std::to_string(centre.v + 1)).c_str()});
  EXPECT_EQ(block(export_and_read(s, "points2.e"), 3).num_elems(), 2u);
  EXPECT_TRUE(geom::check_valid(s.model).empty());
}

TEST(FeCommands, BlockOfVerticesOrNodesRefusalsNameTheBlockAndWhatIsWrong) {
  Quiet q;
  Session s;
  run(s, {"brick x 2", "volume 1 interval 2"});
  // a vertex without mesh: at export, naming the block and the vertex; nothing is written
  run(s, {"block 4 vertex 2"});
  const fs::path bad = out_dir() / "points_bad.e";
  EXPECT_NE(error_of(s, "export mesh '" + bad.string() + "' overwrite").find("block 4: vertex 2 is not meshed"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(bad));
  run(s, {"mesh volume 1", "block 1 volume 1"});
  // one kind of entity per block; element types of another dimension
  EXPECT_NE(error_of(s, "block 4 add curve 1").find("block 4: one block holds one kind of entity (it has "
                                                     "vertices/nodes), not curves"),
            std::string::npos);
  EXPECT_NE(error_of(s, "block 4 element type hex8").find("block 4: element type HEX8 is for volumes, the block "
                                                           "holds vertices"),
            std::string::npos);
  EXPECT_NE(error_of(s, "block 1 add vertex 3").find("block 1: one block holds one kind of entity (it has "
                                                      "volumes/hexes), not vertices"),
            std::string::npos);
  run(s, {"block 5 element type bar2"});
  EXPECT_NE(error_of(s, "block 5 node 1").find("block 5: its element type BAR2 is for curves; nodes cannot be added"),
            std::string::npos);
  EXPECT_NE(error_of(s, "block 6 node 99999").find("node 99999 does not exist"), std::string::npos);
  run(s, {"delete block 5"});
  // a node given one by one whose mesh was deleted and remeshed: the centre node of the 2x2x2 mesh is gone
  NodeId centre(NodeId::kInvalid);
  for (const Hex& h : s.mesh.volume_hexes.at(1))
    for (NodeId n : h)
      if (distance(s.mesh.position(n), {0, 0, 0}) < 1e-12) centre = n;
  ASSERT_TRUE(centre.valid());
  run(s, {("block 6 node " + std::to_string(centre.v + 1)).c_str(), "delete mesh volume 1 propagate",
          "volume 1 interval 3", "mesh volume 1"});
  const std::string e = error_of(s, "export mesh '" + bad.string() + "' overwrite");
  EXPECT_NE(e.find("block 6: node " + std::to_string(centre.v + 1) + " given one by one is no longer in the mesh"),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_TRUE(geom::check_valid(s.model).empty());
}

// `locate node|vertex <ids>`: each one's coordinates and owner, one line each (what CUBIT's locate says besides
// marking them in the graphics window).
TEST(MeshQueries, LocateNodeAndVertexPrintTheirPositionsAndOwners) {
  std::string said;
  const log::Sink old = log::set_sink([&](log::Level, std::string_view ch, std::string_view msg) {
    if (ch == "locate") said += std::string(msg) + "\n";
  });
  Session s;
  run(s, {"brick x 2", "volume 1 interval 2", "mesh volume 1"});
  // the brick's vertex 3 is (-1, +1, +1) (docs/ids.md); its node, and the centre node of the 2x2x2 mesh
  const std::uint32_t v3 = s.mesh.vertex_node.at(3).v + 1;
  NodeId centre(NodeId::kInvalid);
  for (const Hex& h : s.mesh.volume_hexes.at(1))
    for (NodeId n : h)
      if (distance(s.mesh.position(n), {0, 0, 0}) < 1e-12) centre = n;
  ASSERT_TRUE(centre.valid());
  // and the mid node of curve 1 (x = +1 on the top face, along y: its mid node at (1, 0, 1)) through `in` and `with`
  run(s, {("locate node " + std::to_string(v3) + " " + std::to_string(centre.v + 1)).c_str(), "locate vertex 3",
          "locate node in curve 1 with y_coord = 0"});
  log::set_sink(old);
  EXPECT_NE(said.find(" at 1 0 1 on curve 1"), std::string::npos) << said;
  EXPECT_NE(said.find("2 nodes\n  node " + std::to_string(v3) + " at -1 1 1 on vertex 3\n  node " +
                      std::to_string(centre.v + 1) + " at 0 0 0 on volume 1"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("1 vertex\n  vertex 3 at -1 1 1, volume 1"), std::string::npos) << said;
  Quiet q;
  EXPECT_NE(error_of(s, "locate node 99999").find("node 99999 does not exist"), std::string::npos);
  EXPECT_NE(error_of(s, "locate surface 1").find("locate: expected node or vertex, got 'surface'"), std::string::npos);
  EXPECT_TRUE(geom::check_valid(s.model).empty());
}

// `volume <ids> redistribute nodes on|off` (CUBIT's sweep option) is refused with its reason: its effect is not in
// the reference notes, and accepting it would mesh differently from CUBIT without saying so.
TEST(MeshQueries, RedistributeNodesIsRefusedWithItsReason) {
  Quiet q;
  Session s;
  run(s, {"brick x 2"});
  const std::string e = error_of(s, "volume 1 redistribute nodes off");
  EXPECT_NE(e.find("volume 1 redistribute nodes: not supported"), std::string::npos) << e;
  EXPECT_NE(e.find("not in hexloom's reference notes"), std::string::npos) << e;
  EXPECT_TRUE(geom::check_valid(s.model).empty());
}

TEST(FeCommands, SidesetOnACurveNextToHexesSaysEdgesAreNotSideSetsIn3D) {
  Quiet q;
  Session s;
  run(s, {"brick x 2", "volume 1 interval 2", "mesh volume 1", "block 1 volume 1", "sideset 1 curve 1"});
  const std::string e = error_of(s, "export mesh '" + (out_dir() / "bad.e").string() + "' overwrite");
  EXPECT_NE(e.find("sideset 1: curve 1 is next to hexes only: edges of hex faces are not side sets in 3-D"),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(out_dir() / "bad.e"));
}

TEST(FeCommands, SidesetOnCurvesOfASurfaceMeshGivesQuadEdgesWithTheirSideNumbers) {
  Quiet q;
  Session s;
  // the top face of a brick (z = 0.5, normal +z) meshed alone: a 2-D model in a z = constant plane
  run(s, {"brick x 4 y 2 z 1", "surface 1 size 0.5", "mesh surface 1", "block 1 surface 1"});
  std::vector<int> curves = s.model.surface_curves(1);
  ASSERT_EQ(curves.size(), 4u);
  s.execute_line("sideset 1 curve " + std::to_string(curves[0]) + " " + std::to_string(curves[1]));
  s.execute_line("sideset 1 name 'two_sides'");
  io::ExodusModel m = export_and_read(s, "ss2d.e", "dimension 2");
  EXPECT_EQ(m.dimension, 2);
  ASSERT_EQ(m.side_sets.size(), 1u);
  const io::ExodusSideSet& ss = m.side_sets[0];
  EXPECT_EQ(ss.name, "two_sides");
  std::size_t want = s.mesh.curve_nodes.at(curves[0]).size() - 1 + s.mesh.curve_nodes.at(curves[1]).size() - 1;
  ASSERT_EQ(ss.elems.size(), want);
  const io::ExodusBlock& b = block(m, 1);
  for (std::size_t i = 0; i < ss.elems.size(); ++i) {
    ASSERT_GE(ss.sides[i], 1);
    ASSERT_LE(ss.sides[i], 4);
    // QUAD4 side k is the edge from node k to node k+1: both on one of the two curves
    const std::int64_t* c = &b.conn[(ss.elems[i] - 1) * 4];
    for (int k : {static_cast<int>(ss.sides[i]) - 1, static_cast<int>(ss.sides[i]) % 4}) {
      Vec3 p = m.coords[c[k] - 1];
      p.z = 0.5;  // the 2-D file has no z
      double d = std::min(s.model.project_to_curve(curves[0], p).distance, s.model.project_to_curve(curves[1], p).distance);
      EXPECT_LT(d, 1e-9) << "side " << ss.sides[i] << " of element " << ss.elems[i];
    }
  }
}

TEST(FeCommands, ElementTypeGivenBeforeTheBlockHasEntitiesApplies) {
  Quiet q;
  Session s;
  run(s, {"block 1 element type hex20", "brick x 1", "volume 1 interval 1", "mesh volume 1", "block 1 volume 1"});
  EXPECT_EQ(block(export_and_read(s, "early.e"), 1).elem_type, "HEX20");
  // before any entity and with no other block: the default block of the same id takes it
  Session d;
  run(d, {"block 1 element type HEX27", "brick x 1", "volume 1 interval 1", "mesh volume 1"});
  const io::ExodusBlock& b = block(export_and_read(d, "default27.e"), 1);
  EXPECT_EQ(b.elem_type, "HEX27");
  EXPECT_EQ(b.nodes_per_elem, 27);
}

TEST(FeCommands, ElementTypeErrorsNameTheBlockAndTheTypes) {
  Quiet q;
  Session s;
  run(s, {"brick x 1", "block 1 volume 1", "block 2 surface 1"});
  EXPECT_NE(error_of(s, "block 1 element type hex21").find("'hex21' is not supported (volumes: HEX8, HEX20, HEX27"),
            std::string::npos)
      << error_of(s, "block 1 element type hex21");
  EXPECT_NE(error_of(s, "block 1 element type quad8").find("block 1: element type QUAD8 is for surfaces, the block "
                                                           "holds volumes"),
            std::string::npos)
      << error_of(s, "block 1 element type quad8");
  s.execute_line("block 3 element type bar3");
  EXPECT_NE(error_of(s, "block 3 surface 2").find("block 3: its element type BAR3 is for curves; surface 2 cannot be added"),
            std::string::npos)
      << error_of(s, "block 3 surface 2");
  EXPECT_NE(error_of(s, "block 7 1 element type quad8").find("block 1: element type QUAD8"), std::string::npos);
  EXPECT_EQ(s.fe.blocks.count(7), 0u) << "a failed command changes no block";
  EXPECT_EQ(s.fe.blocks.at(1).elem_type, "");  // unchanged by the failures
}

TEST(FeCommands, DuplicateBlockElementsOffMovesOnKeepsBoth) {
  Quiet q;
  Session s;
  run(s, {"brick x 1", "brick x 1", "volume 2 move x 2", "volume all interval 1", "mesh volume all",
          "block 1 volume 1 2", "block 2 volume 2"});
  EXPECT_EQ(s.fe.blocks.at(1).entities.size(), 1u);  // volume 2 left block 1
  io::ExodusModel m = export_and_read(s, "dup_off.e");
  EXPECT_EQ(m.num_elems(), 2u);
  EXPECT_EQ(block(m, 2).num_elems(), 1u);
  s.execute_line("set duplicate block elements on");
  s.execute_line("block 1 volume 2");
  EXPECT_EQ(s.fe.blocks.at(1).entities.size(), 2u);
  EXPECT_EQ(s.fe.blocks.at(2).entities.size(), 1u);
  io::ExodusModel d = export_and_read(s, "dup_on.e");
  EXPECT_EQ(d.num_elems(), 3u);  // volume 2's hex in both blocks
  EXPECT_EQ(d.coords.size(), 16u);  // sharing its nodes
  EXPECT_NE(error_of(s, "set duplicate block elements maybe").find("on|off"), std::string::npos);
}

// ---- item 4: higher-order elements ----

TEST(FeHigherOrder, Hex20BrickHasANodePerVertexAndEdgeAtTheEdgeMidpoints) {
  Quiet q;
  Session s;
  run(s, {"brick x 3 y 2 z 1", "volume 1 size 0.5", "mesh volume 1", "block 1 volume 1", "block 1 element type HEX20", "nodeset 1 surface 1",
          "sideset 2 surface 6"});
  io::ExodusModel m = export_and_read(s, "hex20.e");
  const io::ExodusBlock& b = block(m, 1);
  ASSERT_EQ(b.elem_type, "HEX20");
  ASSERT_EQ(b.nodes_per_elem, 20);
  const auto& hexes = s.mesh.volume_hexes.at(1);
  std::vector<std::vector<std::uint32_t>> edges;
  std::set<NodeId> vertices;
  for (const Hex& h : hexes) {
    for (NodeId n : h) vertices.insert(n);
    for (const auto& e : hexdesc::edge_nodes) edges.push_back({h[e[0]].v, h[e[1]].v});
  }
  const std::size_t E = count_unique(edges);
  EXPECT_EQ(m.coords.size(), vertices.size() + E);
  // every mid-edge node at the midpoint of its corners (a brick's edges are straight), within 1e-9 of the size
  const double tol = 1e-9 * s.model.model_bbox().diagonal();
  static const int pairs[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5},
                                   {2, 6}, {3, 7}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  for (std::size_t k = 0; k < b.num_elems(); ++k) {
    const std::int64_t* c = &b.conn[k * 20];
    for (int i = 0; i < 12; ++i)
      EXPECT_LT(distance(m.coords[c[8 + i] - 1], (m.coords[c[pairs[i][0]] - 1] + m.coords[c[pairs[i][1]] - 1]) / 2), tol)
          << "element " << k + 1 << " node " << 9 + i;
  }
  // the node set on the top face has its mid-edge nodes: vertices + edges of the face's quads
  std::vector<std::vector<std::uint32_t>> top_edges;
  std::set<NodeId> top_vertices;
  for (const Quad& qd : s.mesh.surface_quads.at(1))
    for (int e = 0; e < 4; ++e) {
      top_vertices.insert(qd[e]);
      top_edges.push_back({qd[e].v, qd[(e + 1) % 4].v});
    }
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), top_vertices.size() + count_unique(top_edges));
  for (std::int64_t n : m.node_sets[0].nodes) EXPECT_NEAR(m.coords[n - 1].z, 0.5, tol);
  EXPECT_EQ(m.side_sets.at(0).elems.size(), s.mesh.surface_quads.at(6).size());
}

TEST(FeHigherOrder, Quad8DiskHasItsMidEdgeNodesOnTheCircle) {
  Quiet q;
  Session s;
  // the top cap of a cylinder (a disk of radius 1.5 at z = 1), meshed alone
  run(s, {"cylinder height 2 radius 1.5", "surface 1 size 0.4", "surface 1 scheme circle", "mesh surface 1",
          "block 1 surface 1", "block 1 element type quad8", "nodeset 1 curve 1"});
  ASSERT_EQ(s.model.surface_curves(1).size(), 1u);
  io::ExodusModel m = export_and_read(s, "quad8.e");
  const io::ExodusBlock& b = block(m, 1);
  ASSERT_EQ(b.elem_type, "QUAD8");
  const auto& quads = s.mesh.surface_quads.at(1);
  std::vector<std::vector<std::uint32_t>> edges;
  std::set<NodeId> vertices;
  for (const Quad& qd : quads)
    for (int e = 0; e < 4; ++e) {
      vertices.insert(qd[e]);
      edges.push_back({qd[e].v, qd[(e + 1) % 4].v});
    }
  const std::size_t V = vertices.size(), E = count_unique(edges);
  EXPECT_EQ(V - E + quads.size(), 1u) << "a disk";
  EXPECT_EQ(m.coords.size(), V + E);
  const double tol = 1e-9 * s.model.model_bbox().diagonal();
  std::size_t on_circle = 0;
  for (std::size_t k = 0; k < b.num_elems(); ++k) {
    const std::int64_t* c = &b.conn[k * 8];
    for (int i = 0; i < 4; ++i) {
      const Vec3 a = m.coords[c[i] - 1], z = m.coords[c[(i + 1) % 4] - 1], p = m.coords[c[4 + i] - 1];
      EXPECT_NEAR(p.z, 1.0, tol);  // on the plane of the disk
      auto r = [](const Vec3& v) { return std::hypot(v.x, v.y); };
      if (std::abs(r(a) - 1.5) < tol && std::abs(r(z) - 1.5) < tol) {
        ++on_circle;
        EXPECT_NEAR(r(p), 1.5, tol) << "mid-edge node of a boundary edge off the circle";
      }
    }
  }
  const std::size_t boundary = s.mesh.curve_nodes.at(s.model.surface_curves(1)[0]).size() - 1;
  EXPECT_EQ(on_circle, boundary);
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 2 * boundary) << "the circle's nodes and its mid-edge nodes";
}

TEST(FeHigherOrder, Hex27CylinderHasNodesOnItsSurfacesAndSharedBetweenBlocks) {
  Quiet q;
  Session s;
  run(s, {"cylinder height 2 radius 1", "volume 1 size 0.5", "volume 1 scheme sweep", "mesh volume 1",
          "block 1 volume 1", "block 1 element type hex27", "block 2 surface 1", "block 2 element type shell9"});
  io::ExodusModel m = export_and_read(s, "hex27.e");
  const io::ExodusBlock& b = block(m, 1);
  ASSERT_EQ(b.elem_type, "HEX27");
  const auto& hexes = s.mesh.volume_hexes.at(1);
  std::vector<std::vector<std::uint32_t>> edges, faces;
  std::set<NodeId> vertices;
  for (const Hex& h : hexes) {
    for (NodeId n : h) vertices.insert(n);
    for (const auto& e : hexdesc::edge_nodes) edges.push_back({h[e[0]].v, h[e[1]].v});
    for (const auto& f : hexdesc::face_nodes) faces.push_back({h[f[0]].v, h[f[1]].v, h[f[2]].v, h[f[3]].v});
  }
  // V + E + F + C, and the shells on the top cap add no node: they share the hexes' edge and face nodes
  EXPECT_EQ(m.coords.size(), vertices.size() + count_unique(edges) + count_unique(faces) + hexes.size());
  EXPECT_EQ(block(m, 2).elem_type, "SHELL9");
  const double tol = 1e-9 * s.model.model_bbox().diagonal();
  auto r = [](const Vec3& v) { return std::hypot(v.x, v.y); };
  // mid-edge and face nodes of boundary faces: on the cylinder (r = 1) or on a cap (z = +-1)
  static const int face_centre[6] = {25, 24, 26, 23, 21, 22};  // Exodus HEX27 node (0-based) of hexdesc face f
  std::size_t checked = 0;
  for (std::size_t k = 0; k < b.num_elems(); ++k) {
    const std::int64_t* c = &b.conn[k * 27];
    for (int f = 0; f < 6; ++f) {
      const auto& fn = hexdesc::face_nodes[f];
      bool side = true, top = true, bottom = true;
      for (int i : fn) {
        const Vec3 p = m.coords[c[i] - 1];
        side = side && std::abs(r(p) - 1) < tol;
        top = top && std::abs(p.z - 1) < tol;
        bottom = bottom && std::abs(p.z + 1) < tol;
      }
      if (!side && !top && !bottom) continue;
      // the face's mid-edge nodes (Exodus HEX20 order) on the same surface
      static const int pairs[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5},
                                       {2, 6}, {3, 7}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
      for (int e = 0; e < 12; ++e) {
        const bool a_in = std::find(fn.begin(), fn.end(), pairs[e][0]) != fn.end();
        const bool b_in = std::find(fn.begin(), fn.end(), pairs[e][1]) != fn.end();
        if (!a_in || !b_in) continue;
        const Vec3 p = m.coords[c[8 + e] - 1];
        if (side) {
          EXPECT_NEAR(r(p), 1.0, tol) << "mid-edge node of a side face";
        } else {
          EXPECT_NEAR(std::abs(p.z), 1.0, tol) << "mid-edge node of a cap face";
        }
      }
      const Vec3 centre = m.coords[c[face_centre[f]] - 1];
      if (side) {
        EXPECT_NEAR(r(centre), 1.0, tol) << "face node of a side face";
      }
      if (top || bottom) {
        EXPECT_NEAR(std::abs(centre.z), 1.0, tol) << "face node of a cap face";
      }
      ++checked;
    }
    // the centre node inside the hex's corners' box
    BBox box;
    for (int i = 0; i < 8; ++i) box.add(m.coords[c[i] - 1]);
    const Vec3 ctr = m.coords[c[20] - 1];
    EXPECT_TRUE(ctr.x >= box.lo.x && ctr.x <= box.hi.x && ctr.z >= box.lo.z && ctr.z <= box.hi.z);
  }
  EXPECT_EQ(checked, s.mesh.surface_quads.at(1).size() + s.mesh.surface_quads.at(2).size() +
                         s.mesh.surface_quads.at(3).size());
}

TEST(FeHigherOrder, Quad9AndShellSidesOnCurvesIn3D) {
  Quiet q;
  Session s;
  // the top face of a brick as SHELL9 in a 3-D file: one centre node per quad, edge sides 3-6
  run(s, {"brick x 2 y 1 z 1", "surface 1 size 0.25", "mesh surface 1", "block 1 surface 1",
          "block 1 element type shell9", "sideset 1 curve 2"});
  io::ExodusModel m = export_and_read(s, "shell9.e");
  const io::ExodusBlock& b = block(m, 1);
  ASSERT_EQ(b.elem_type, "SHELL9");
  const std::size_t F = s.mesh.surface_quads.at(1).size();
  ASSERT_EQ(F, 32u);
  EXPECT_EQ(m.coords.size(), 9u * 5 + (8u * 5 + 9u * 4) + F);  // V + E + F
  for (std::size_t k = 0; k < b.num_elems(); ++k) {
    const std::int64_t* c = &b.conn[k * 9];
    Vec3 mean{};
    for (int i = 0; i < 4; ++i) mean += m.coords[c[i] - 1] / 4;
    EXPECT_LT(distance(m.coords[c[8] - 1], mean), 1e-12) << "centre node of a flat quad";
  }
  ASSERT_EQ(m.side_sets.size(), 1u);
  const io::ExodusSideSet& ss = m.side_sets[0];
  EXPECT_EQ(ss.elems.size(), s.mesh.curve_nodes.at(2).size() - 1);
  for (std::int64_t side : ss.sides) {
    EXPECT_GE(side, 3);
    EXPECT_LE(side, 6);
  }
  // a side set on the shells' surface: their front faces (side 1)
  s.execute_line("sideset 2 surface 1");
  io::ExodusModel sh = export_and_read(s, "shell9_front.e");
  ASSERT_EQ(sh.side_sets.size(), 2u);
  EXPECT_EQ(sh.side_sets[1].elems.size(), F);
  for (std::int64_t side : sh.side_sets[1].sides) EXPECT_EQ(side, 1);
  s.execute_line("delete sideset 2");
  // as QUAD9 the same edges are sides 1-4
  s.execute_line("block 1 element type quad9");
  io::ExodusModel q9 = export_and_read(s, "quad9.e");
  for (std::size_t i = 0; i < ss.sides.size(); ++i) EXPECT_EQ(q9.side_sets[0].sides[i], ss.sides[i] - 2);
}

TEST(FeCommands, ABlockWithoutEntitiesIsLeftOutWhenOthersHaveThem) {
  Quiet q;
  Session s;
  run(s, {"brick x 1", "volume 1 interval 1", "mesh volume 1", "block 1 volume 1", "block 5 element type hex20"});
  io::ExodusModel m = export_and_read(s, "empty_block.e");
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].id, 1);
  EXPECT_EQ(m.blocks[0].elem_type, "HEX8");
}

// ---- item 2: dimension 2 ----

TEST(FeDimension2, SurfaceMeshWritesQuad4WithTwoCoordinatesCounterClockwise) {
  Quiet q;
  Session s;
  // the bottom face of a brick (z = -0.5) faces -z: its quads are clockwise seen from +z and must be flipped
  run(s, {"brick x 2 y 1 z 1", "surface 2 size 0.5", "mesh surface 2"});
  io::ExodusModel m = export_and_read(s, "two_d.e", "dimension 2");
  EXPECT_EQ(m.dimension, 2);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].elem_type, "QUAD4");
  EXPECT_EQ(m.blocks[0].num_elems(), 8u);
  for (const Vec3& p : m.coords) EXPECT_EQ(p.z, 0.0);
  for (std::size_t k = 0; k < m.blocks[0].num_elems(); ++k) {
    double area = 0;
    for (int i = 0; i < 4; ++i) {
      const Vec3 a = m.coords[m.blocks[0].conn[k * 4 + i] - 1], b = m.coords[m.blocks[0].conn[k * 4 + (i + 1) % 4] - 1];
      area += (a.x * b.y - b.x * a.y) / 2;
    }
    EXPECT_NEAR(area, 0.25, 1e-12) << "element " << k + 1;
  }
}

TEST(FeDimension2, VolumesAndCurvedSurfacesAreRefused) {
  Quiet q;
  Session s;
  run(s, {"brick x 1", "volume 1 interval 1", "mesh volume 1", "block 1 volume 1"});
  EXPECT_NE(error_of(s, "export mesh '" + (out_dir() / "v2.e").string() + "' dimension 2 overwrite")
                .find("export dimension 2: block 1 holds volumes"),
            std::string::npos);
  Session c;
  run(c, {"brick x 1", "surface 1 2 interval 1", "mesh surface 1 2"});
  EXPECT_NE(error_of(c, "export mesh '" + (out_dir() / "c2.e").string() + "' dimension 2 overwrite")
                .find("not in a plane z = constant"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out_dir() / "v2.e"));
  EXPECT_FALSE(fs::exists(out_dir() / "c2.e"));
}

// ---- listing what an export would write ----

TEST(FeCommands, ListBlockNodesetSidesetAndTotalsCountWhatTheExportWrites) {
  std::string all;
  auto old = log::set_sink([&](log::Level, std::string_view, std::string_view msg) { all += std::string(msg) + "\n"; });
  Session s;
  // before any mesh: the definitions, and why nothing is counted
  run(s, {"brick x 2", "block 1 volume 1", "block 1 name 'solid'", "block 1 element type hex20",
          "nodeset 1 surface 1", "sideset 2 surface 1", "list block 1"});
  EXPECT_NE(all.find("block 1 'solid': volumes 1, element type hex20"), std::string::npos) << all;
  EXPECT_NE(all.find("(not counted: an export now would fail:"), std::string::npos) << all;
  all.clear();
  // a 2x2x2 brick: 27 vertices + 54 edge midpoints in HEX20; the top face has 9 + 12 nodes and 4 sides
  run(s, {"volume 1 interval 2", "mesh volume 1", "list block", "list nodeset all", "list sideset 2", "list totals"});
  log::set_sink(old);
  EXPECT_NE(all.find("1 block\n  block 1 'solid': volumes 1, 8 HEX20 elements, 81 nodes"), std::string::npos) << all;
  EXPECT_NE(all.find("nodeset 1: surfaces 1, 21 nodes"), std::string::npos) << all;
  EXPECT_NE(all.find("sideset 2: surfaces 1, 4 sides"), std::string::npos) << all;
  EXPECT_NE(all.find("totals: bodies 1, volumes 1, surfaces 6, curves 12, vertices 8\n"
                     "  mesh: nodes 27, hexes 8, tets 0, surface quads 24, surface triangles 0, curve edges 24\n"
                     "  blocks 1, nodesets 1, sidesets 1"),
            std::string::npos)
      << all;
  // a missing id is an error naming it
  EXPECT_NE(error_of(s, "list block 7").find("block 7 does not exist"), std::string::npos);
  EXPECT_NE(error_of(s, "list totals 3").find("3"), std::string::npos);
  // the file holds what the list said
  const io::ExodusModel m = export_and_read(s, "listed.e");
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].num_elems(), 8u);
  EXPECT_EQ(m.coords.size(), 81u);
  ASSERT_EQ(m.node_sets.size(), 1u);
  EXPECT_EQ(m.node_sets[0].nodes.size(), 21u);
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].elems.size(), 4u);
}

TEST(FeCommands, ListBlockWithoutBlocksShowsTheDefaultBlocksOfTheExport) {
  std::string all;
  auto old = log::set_sink([&](log::Level, std::string_view, std::string_view msg) { all += std::string(msg) + "\n"; });
  Session s;
  run(s, {"brick x 1", "brick x 1", "move volume 2 x 3", "volume all interval 1", "mesh volume all", "list block",
          "list nodeset"});
  log::set_sink(old);
  EXPECT_NE(all.find("no blocks\n  no blocks defined: export writes one per meshed entity:\n  block 1: 1 HEX8 elements\n"
                     "  block 2: 1 HEX8 elements"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("no nodesets"), std::string::npos) << all;
  const io::ExodusModel m = export_and_read(s, "defaults.e");
  EXPECT_EQ(m.blocks.size(), 2u);
}
