// A volume's surface mesh is made even after its faces are meshed (issue 12 item 5): one quad of a paved face
// is collapsed along a diagonal (surfmesh/src/quad_collapse.cpp, make_volume_even in surface_mesher.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "detail/quad_collapse.hpp"
#include "hexloom/core/log.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

/// Every message of the surfmesh channel while it lives.
struct LogCapture {
  std::vector<std::pair<log::Level, std::string>> lines;
  log::Sink old;
  LogCapture()
      : old(log::set_sink([this](log::Level l, std::string_view ch, std::string_view msg) {
          if (ch == "surfmesh") lines.emplace_back(l, std::string(msg));
        })) {}
  ~LogCapture() { log::set_sink(old); }
  /// The messages of `level` containing every one of `parts`.
  [[nodiscard]] std::vector<std::string> find(log::Level level, const std::vector<std::string>& parts) const {
    std::vector<std::string> out;
    for (const auto& [l, m] : lines)
      if (l == level && std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return m.find(p) != std::string::npos; }))
        out.push_back(m);
    return out;
  }
};

std::size_t volume_quads(const geom::Model& m, const ModelMesh& mm, int v) {
  std::vector<NodeId> l2g;
  return volume_boundary_quads(m, mm, v, l2g).num_quads();
}

/// The L bracket with two holes of the journal (a brick with a hole along y, united with an upright
/// brick with a hole along x). @return the united volume.
int l_bracket(geom::Model& m) {
  const int a = m.brick(4, 1, 3);
  const int h1 = m.cylinder(2, 0.4);
  m.rotate({h1}, 90, geom::Axis::X);
  m.move({h1}, {1, 0, 0});
  m.subtract({h1}, {a});
  const int b = m.brick(1, 3, 3);
  m.move({b}, {-1.5, 2, 0});
  const int h2 = m.cylinder(2, 0.3);
  m.move({h2}, {-1.5, 2, 0});
  m.rotate({h2}, 90, geom::Axis::Y);
  m.subtract({h2}, {b});
  const std::vector<int> u = m.unite({a, b});
  EXPECT_EQ(u.size(), 1u);
  return u.front();
}

/// No quad repeats a node, no interior node of the face is in fewer than 3 quads, no two quads share two edges.
void expect_clean_face(const geom::Model& m, const ModelMesh& mm, int s) {
  const auto& quads = mm.surface_quads.at(s);
  std::map<std::uint32_t, int> valence;
  for (const Quad& q : quads) {
    const std::set<std::uint32_t> distinct{q[0].v, q[1].v, q[2].v, q[3].v};
    EXPECT_EQ(distinct.size(), 4u) << "a quad of surface " << s << " repeats a node";
    for (NodeId n : q) ++valence[n.v];
  }
  for (auto [n, k] : valence) {
    if (mm.node_owner(NodeId(n)) == GeomRef::surface(s)) {
      EXPECT_GE(k, 3) << "interior node " << n << " of surface " << s;
    }
  }
  auto edges = [](const Quad& q) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> e;
    for (int k = 0; k < 4; ++k) e.insert(std::minmax(q[k].v, q[(k + 1) % 4].v));
    return e;
  };
  for (std::size_t i = 0; i < quads.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const auto a = edges(quads[i]), b = edges(quads[j]);
      int shared = 0;
      for (const auto& e : a) shared += b.count(e) ? 1 : 0;
      EXPECT_LT(shared, 2) << "quads " << i << " and " << j << " of surface " << s << " share two edges";
    }
  EXPECT_EQ(surface_quality(m, mm, s).inverted, 0u) << "surface " << s;
}

TEST(SurfMeshParity, LBracketWithTwoHolesIsEvenFromIntervalMatchingWithItsSubmappedFaces) {
  // issue 12's L bracket came out odd (129 quads) because interval matching left its submapped faces out of
  // the volume parity; with their area parity in the program it is even with no collapse and no warning
  geom::Model m;
  const int v = l_bracket(m);
  MeshSpecs specs;
  specs.volumes[v].auto_factor = 5;  // volume all size auto factor 5
  ModelMesh mm;
  LogCapture log;
  const auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  EXPECT_TRUE(std::any_of(reports.begin(), reports.end(), [](const SurfaceMeshReport& r) { return r.scheme_used == Scheme::Submap; }))
      << "the bracket has submapped faces";
  EXPECT_TRUE(log.find(log::Level::Info, {"collapsed one quad"}).empty());
  EXPECT_TRUE(log.find(log::Level::Warning, {"odd quad count"}).empty());
  EXPECT_TRUE(log.find(log::Level::Warning, {"could not also make the quad count even"}).empty());
  EXPECT_EQ(volume_quads(m, mm, v) % 2, 0u);
  std::vector<NodeId> l2g;
  const QuadMesh qm = volume_boundary_quads(m, mm, v, l2g);
  const auto problems = check_valid(qm, true);
  EXPECT_TRUE(problems.empty()) << problems.front();
  test::expect_done_when(m, mm, v);
}

TEST(SurfMeshParity, OddBrickWithHardCountsIsMadeEvenByOneCollapse) {
  // 5 x 5 x 5 hard intervals and one paved face: 4 mapped faces of 25 and the paved face's parity (half its 20
  // boundary edges) leave the total odd whatever interval matching does, so one quad of the paved face goes
  geom::Model m;
  const int v = m.brick(4, 4, 4);
  MeshSpecs specs;
  for (int c : m.volume_curves(v)) specs.curves[c].intervals = 5, specs.curves[c].hard = true;
  specs.surfaces[m.volume_surfaces(v).front()].scheme = Scheme::Pave;
  ModelMesh mm;
  LogCapture log;
  const auto reports = mesh_volume_surfaces(m, mm, specs, {v});
  // the faces as meshed add up to an odd count; one quad of the paved face went
  std::size_t meshed = 0;
  for (const auto& r : reports) meshed += r.quads;
  const auto done = log.find(log::Level::Info, {fmt::format("volume {}: odd surface mesh (", v), "collapsed one quad of surface"});
  ASSERT_EQ(done.size(), 1u) << "no collapse was logged";
  EXPECT_TRUE(log.find(log::Level::Warning, {"odd quad count"}).empty());
  const std::size_t n = volume_quads(m, mm, v);
  EXPECT_EQ(n % 2, 0u);
  EXPECT_NE(done.front().find(fmt::format("(now {})", n)), std::string::npos) << done.front();
  EXPECT_NE(done.front().find(fmt::format("({} quads)", n + 1)), std::string::npos) << done.front();
  EXPECT_EQ(meshed, n) << "the reports follow the collapse";
  // closed, oriented, no quad repeating nodes
  std::vector<NodeId> l2g;
  const QuadMesh qm = volume_boundary_quads(m, mm, v, l2g);
  const auto problems = check_valid(qm, true);
  EXPECT_TRUE(problems.empty()) << problems.front();
  test::expect_done_when(m, mm, v);
  // the collapsed face: paved, still bounded by its curve meshes, clean
  const int s = std::stoi(done.front().substr(done.front().find("of surface ") + 11));
  const auto it = std::find_if(reports.begin(), reports.end(), [&](const SurfaceMeshReport& r) { return r.surface == s; });
  ASSERT_NE(it, reports.end());
  EXPECT_EQ(it->scheme_used, Scheme::Pave);
  test::expect_bounded_by_curves(mm, s, m.surface_curves(s), "collapsed face");
  expect_clean_face(m, mm, s);
}

TEST(SurfMeshParity, CollapseOnASmallPavedFaceRemovesOneQuadAndKeepsTheBoundary) {
  for (int face_kind = 0; face_kind < 2; ++face_kind) {
    SCOPED_TRACE(face_kind == 0 ? "brick face" : "cylinder cap");
    geom::Model m;
    const int v = face_kind == 0 ? m.brick(2, 1.5, 1) : m.cylinder(1, 1);
    const int s = test::plane_faces(m, v).front();
    ModelMesh mm;
    test::mesh_alone(m, mm, s, Scheme::Pave, 0.3);
    const std::vector<Quad> before = mm.surface_quads.at(s);
    std::map<std::uint32_t, Vec3> boundary;  // curve and vertex nodes, with their positions
    for (const Quad& q : before)
      for (NodeId n : q)
        if (mm.node_owner(n) != GeomRef::surface(s)) boundary[n.v] = mm.position(n);
    ASSERT_GT(before.size(), 10u);
    const auto c = detail::best_quad_collapse(m, mm, s);
    ASSERT_TRUE(c.has_value());
    EXPECT_GT(c->quality, 0.2);
    const Quad& Q = before[c->quad];
    const NodeId keep = Q[c->diagonal];
    const Vec3 mid = (mm.position(keep) + mm.position(Q[c->diagonal + 2])) * 0.5;
    detail::apply_quad_collapse(mm, *c);
    EXPECT_EQ(mm.surface_quads.at(s).size() + 1, before.size());
    std::map<std::uint32_t, Vec3> after;
    for (const Quad& q : mm.surface_quads.at(s))
      for (NodeId n : q)
        if (mm.node_owner(n) != GeomRef::surface(s)) after[n.v] = mm.position(n);
    EXPECT_EQ(after, boundary) << "the boundary nodes changed";
    test::expect_bounded_by_curves(mm, s, m.surface_curves(s), "collapsed face");
    expect_clean_face(m, mm, s);
    EXPECT_LT(surface_quality(m, mm, s).max_distance_to_surface, 1e-9);
    // the merged node is at the midpoint of the two (on a plane the projection keeps it)
    EXPECT_EQ(mm.position(keep), c->at);
    EXPECT_LT(distance(c->at, mid), 1e-9);
  }
}

TEST(SurfMeshParity, MappedFacesAndFacesWithoutTwoInteriorNodesOnADiagonalCannotCollapse) {
  geom::Model m;
  const int v = m.brick(1, 1, 1);
  const int s = test::plane_faces(m, v).front();
  ModelMesh mm;
  test::mesh_alone(m, mm, s, Scheme::Map, 0.5);  // 2 x 2: one interior node
  ASSERT_EQ(mm.surface_quads.at(s).size(), 4u);
  EXPECT_FALSE(detail::best_quad_collapse(m, mm, s).has_value());
}

TEST(SurfMeshParity, WithNoFaceToChangeTheWarningStaysAndNamesACurve) {
  // the user paves surface 1 at 3 x 3 intervals first (an even 3 x 3 paving); the other five faces are mapped
  // 3 x 3 (45 quads), so the volume is odd and no face meshed by mesh_volume_surfaces may change
  geom::Model m;
  const int v = m.brick(1, 1, 1);
  MeshSpecs specs;
  for (int c : m.volume_curves(v)) {
    specs.curves[c].intervals = 3;
    specs.curves[c].hard = true;
  }
  const int s = m.volume_surfaces(v).front();
  specs.surfaces[s].scheme = Scheme::Pave;
  ModelMesh mm;
  mesh_surfaces(m, mm, specs, {s});
  const std::vector<Quad> paved = mm.surface_quads.at(s);
  ASSERT_EQ(paved.size() % 2, 0u);
  LogCapture log;
  mesh_volume_surfaces(m, mm, specs, {v});
  const std::size_t n = volume_quads(m, mm, v);
  EXPECT_EQ(n, paved.size() + 45);
  EXPECT_EQ(n % 2, 1u);
  EXPECT_EQ(mm.surface_quads.at(s), paved) << "the face the user meshed was changed";
  EXPECT_TRUE(log.find(log::Level::Info, {"collapsed one quad"}).empty());
  const auto w = log.find(log::Level::Warning, {fmt::format("volume {}: the surface mesh has an odd quad count ({})", v, n),
                                                fmt::format("meshed before: surface {}", s), "map: surfaces ",
                                                "could take one more interval (it has 3)"});
  ASSERT_EQ(w.size(), 1u) << "the warning is missing or does not name the faces and a curve";
  // the curve it names is a curve of the face meshed before
  const std::size_t at = w.front().find("curve ");
  ASSERT_NE(at, std::string::npos);
  const int c = std::stoi(w.front().substr(at + 6));
  const auto curves = m.surface_curves(s);
  EXPECT_NE(std::find(curves.begin(), curves.end(), c), curves.end()) << w.front();
}

}  // namespace
}  // namespace hexloom::surfmesh
