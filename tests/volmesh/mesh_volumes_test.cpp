// volmesh::mesh_volumes directly (no journal): a mapped brick, a woven sphere, a stalled weave retried with
// structured faces (meshed, or reported and restored), a stall reported without retry.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/primal/smooth.hpp"
#include "hexloom/volmesh/mesh_volumes.hpp"
#include "hexloom/volmesh/model_hexes.hpp"

using namespace hexloom;
using volmesh::VolumeScheme;
using volmesh::WeaveEnd;

namespace {

/// A model, its mesh and the meshing requests of one test.
struct Case {
  geom::Model model;
  ModelMesh mesh;
  surfmesh::MeshSpecs specs;
  volmesh::Options opts;
  Case() {
    opts.on_message = [this](const volmesh::Message& m) { streamed.push_back(m.text); };
  }
  std::vector<std::string> streamed;  ///< every message, as on_message received it

  volmesh::Result mesh_volume(int v, VolumeScheme scheme) {
    return volmesh::mesh_volumes(model, mesh, specs, {volmesh::VolumeRequest{v, scheme}}, opts);
  }
};

/// The volume was meshed: its hexes are valid and bounded by exactly its surface mesh, the ModelMesh holds them,
/// and the report's summary line is its last message.
void expect_meshed(const Case& s, const volmesh::VolumeResult& r, bool filled = false) {
  SCOPED_TRACE("volume " + std::to_string(r.report.volume));
  EXPECT_TRUE(r.report.error.empty()) << r.report.error;
  ASSERT_GT(r.hexes.num_hexes(), 0u);
  EXPECT_EQ(r.report.hexes, r.hexes.num_hexes());
  EXPECT_EQ(r.report.summary.hexes, r.hexes.num_hexes());
  const std::vector<std::string> errs = check_valid(r.hexes, &r.boundary);
  EXPECT_TRUE(errs.empty()) << errs.front();
  ASSERT_EQ(r.nodes.size(), r.hexes.num_nodes());
  ASSERT_EQ(s.mesh.volume_hexes.at(r.report.volume).size(), r.hexes.num_hexes());
  for (NodeId n : id_range<NodeId>(r.hexes.num_nodes())) EXPECT_EQ(s.mesh.position(r.nodes[n.idx()]), r.hexes.position(n));
  ASSERT_FALSE(r.report.messages.empty());
  EXPECT_EQ(r.report.messages.back().text.rfind("Volume " + std::to_string(r.report.volume) + " meshed: ", 0), 0u)
      << r.report.messages.back().text;
  EXPECT_NE(r.report.messages.back().text.find("(" + r.report.method + ")"), std::string::npos);
  EXPECT_GT(r.report.seconds, 0);
  if (!filled) {
    EXPECT_EQ(r.report.fill_hexes, 0u);
    EXPECT_TRUE(r.report.fill_construction.empty());
    return;
  }
  // the fill made every hex, the boundary is the diced surface (six quads per quad), stored in the ModelMesh
  EXPECT_EQ(r.report.scheme, VolumeScheme::Fill);
  EXPECT_EQ(r.report.fill_hexes, r.hexes.num_hexes());
  EXPECT_EQ(r.report.fill_construction, "tet dicing");
  EXPECT_EQ(r.report.fill_hexes, 4 * r.report.fill_tets);
  EXPECT_EQ(r.report.fill_surface_quads_after, 6 * r.report.fill_surface_quads_before);
  EXPECT_EQ(r.boundary.num_quads(), r.report.fill_surface_quads_after);
  EXPECT_GT(r.report.fill_min_scaled_jacobian, 0.0);
  std::size_t stored = 0;
  for (int f : s.model.volume_surfaces(r.report.volume)) stored += s.mesh.surface_quads.at(f).size();
  EXPECT_EQ(stored, r.boundary.num_quads());
  std::vector<NodeId> l2g;
  const QuadMesh again = surfmesh::volume_boundary_quads(s.model, s.mesh, r.report.volume, l2g);
  EXPECT_TRUE(check_valid(again, true).empty());
  EXPECT_EQ(again.num_quads(), r.boundary.num_quads());
}

/// Every message of the report was streamed, in order.
void expect_streamed(const Case& s, const volmesh::Result& r) {
  std::vector<std::string> all;
  for (const auto& v : r.volumes)
    for (const auto& m : v.report.messages) all.push_back(m.text);
  EXPECT_EQ(all, s.streamed);
}

int plate_with_hole(geom::Model& m) {
  const int plate = m.brick(10, 10, 2);
  const int hole = m.cylinder(4, 2);
  m.subtract({hole}, {plate});
  return plate;
}

}  // namespace

TEST(Volmesh, BrickIsMappedAndASecondCallSkipsIt) {
  Case s;
  const int v = s.model.brick(2, 3, 4);
  s.specs.default_size = 1;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Auto);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  ASSERT_EQ(r.volumes.size(), 1u);
  const volmesh::VolumeReport& rep = r.volumes[0].report;
  EXPECT_EQ(rep.scheme, VolumeScheme::Map);
  EXPECT_EQ(rep.method, "map 2x3x4");
  EXPECT_EQ(rep.hexes, 24u);
  EXPECT_EQ(rep.weave_end, WeaveEnd::NotWoven);
  EXPECT_EQ(rep.retries, 0);
  EXPECT_FALSE(r.volumes[0].weave);
  expect_meshed(s, r.volumes[0]);
  expect_streamed(s, r);

  s.streamed.clear();
  volmesh::Result again = s.mesh_volume(v, VolumeScheme::Auto);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again.volumes[0].report.already_meshed);
  EXPECT_EQ(again.volumes[0].report.hexes, 24u);
  EXPECT_EQ(s.streamed, std::vector<std::string>{"volume 1 is already meshed"});
}

TEST(Volmesh, SphereIsWoven) {
  Case s;
  const int v = s.model.sphere(1.0);
  s.specs.default_size = 0.5;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Weave);  // (auto maps its cubed-sphere surface)
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.scheme, VolumeScheme::Weave);
  EXPECT_EQ(vr.report.method, "weave");
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::Complete);
  EXPECT_GT(vr.report.weave_hexes, 0u);
  EXPECT_EQ(vr.report.retries, 0);
  EXPECT_GT(vr.report.weave_seconds, 0);
  ASSERT_TRUE(vr.weave);
  EXPECT_TRUE(vr.weave->complete);
  EXPECT_EQ(vr.weave->stats.hexes, vr.report.weave_hexes);
  // the STC is built on first use (draw sheet), from the woven hexes (before placement and pillowing)
  const weave::Stc& stc = vr.weave->stc();
  EXPECT_EQ(stc.vertices.size(), vr.weave->stats.hexes);
  EXPECT_EQ(stc.sheets.size(), vr.weave->stats.sheets);
  EXPECT_EQ(stc.chords.size(), vr.weave->stats.chords);
  EXPECT_TRUE(stc.whiskers.empty());
  EXPECT_EQ(&vr.weave->stc(), &stc);  // built once
  EXPECT_EQ(vr.report.messages.front().text.rfind("volume 1: weave complete: ", 0), 0u) << vr.report.messages.front().text;
  expect_meshed(s, vr);
  expect_streamed(s, r);
}

TEST(Volmesh, StalledWeaveIsReportedWithoutRetry) {
  // the cylinder at size 0.7, caps paved by scheme auto: the weave stalls on the caps' self-crossing loops
  Case s;
  const int v = s.model.cylinder(4, 2);
  s.specs.volumes[v].size = 0.7;
  s.opts.retry.structured_faces = false;
  s.opts.fill.after_stall = false;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Weave);
  ASSERT_FALSE(r.ok());
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::Stalled);
  EXPECT_GT(vr.report.front_faces, 0u);
  EXPECT_NE(vr.report.error.find(fmt::format("stalled with {} faces left", vr.report.front_faces)), std::string::npos);
  EXPECT_EQ(vr.report.retries, 0);
  EXPECT_EQ(vr.report.scheme, VolumeScheme::Auto);
  EXPECT_NE(vr.report.error.find("volume 1: whisker weaving stalled with "), std::string::npos) << vr.report.error;
  EXPECT_NE(vr.report.error.find("'surface 1 2 scheme circle'"), std::string::npos) << vr.report.error;
  ASSERT_TRUE(vr.weave);
  EXPECT_FALSE(vr.weave->complete);
  EXPECT_FALSE(s.mesh.volume_hexes.count(v));
  EXPECT_THROW(r.rethrow_if_failed(), MeshError);
  // what is left is the volume's closed surface mesh, as the call made it
  std::vector<NodeId> l2g;
  QuadMesh surface = surfmesh::volume_boundary_quads(s.model, s.mesh, v, l2g);
  EXPECT_TRUE(check_valid(surface, true).empty());
}

TEST(Volmesh, StalledWeaveIsRetriedWithCircleCaps) {
  // the same cylinder with the retry: the caps are remeshed with scheme circle and the second weave closes
  Case s;
  const int v = s.model.cylinder(4, 2);
  s.specs.volumes[v].size = 0.7;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Weave);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.retries, 1);
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::Complete);
  using RS = std::vector<std::pair<int, surfmesh::Scheme>>;
  EXPECT_EQ(vr.report.remeshed_surfaces, (RS{{1, surfmesh::Scheme::Circle}, {2, surfmesh::Scheme::Circle}}));
  for (int cap : {1, 2}) EXPECT_EQ(s.specs.surfaces.at(cap).scheme, surfmesh::Scheme::Circle);
  const auto& msgs = vr.report.messages;
  EXPECT_TRUE(std::any_of(msgs.begin(), msgs.end(), [](const volmesh::Message& m) {
    return m.text == "volume 1: the weave stalled on paved faces whose surface loops cross themselves; meshing surface 1 "
                     "(circle) 2 (circle) and weaving again";
  }));
  expect_meshed(s, vr);
  expect_streamed(s, r);
}

TEST(Volmesh, FailedRetryIsReportedAndTheSurfacesRestored) {
  // the plate with a hole at size 0.75: the paved faces stall the weave, and so do the retry's polar faces (at
  // 0.8, the size this test had, interval matching's optimum now gives a weave that closes)
  Case s;
  const int v = plate_with_hole(s.model);
  s.specs.volumes[v].size = 0.75;
  s.opts.fill.after_stall = false;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Weave);
  ASSERT_FALSE(r.ok());
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.retries, 1);
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::Stalled);
  EXPECT_TRUE(vr.report.remeshed_surfaces.empty());
  EXPECT_NE(vr.report.error.find("tried with 11 (hole) 12 (hole): volume 1: whisker weaving stalled"), std::string::npos)
      << vr.report.error;
  ASSERT_TRUE(vr.weave);  // the first stall's record
  EXPECT_FALSE(vr.weave->complete);
  EXPECT_NE(vr.report.error.find(fmt::format("stalled with {} faces left", vr.report.front_faces)), std::string::npos);
  EXPECT_FALSE(s.mesh.volume_hexes.count(v));
  for (int f : s.model.volume_surfaces(v)) {
    EXPECT_TRUE(s.mesh.is_meshed(GeomRef::surface(f))) << "surface " << f;
    EXPECT_FALSE(s.specs.surfaces.count(f) && s.specs.surfaces.at(f).scheme == surfmesh::Scheme::Hole) << f;
  }
  const auto& msgs = vr.report.messages;
  EXPECT_EQ(msgs.back().text.rfind("volume 1: the weave with the remeshed faces failed too (volume 1: whisker weaving "
                                   "stalled with ", 0),
            0u)
      << msgs.back().text;
  std::vector<NodeId> l2g;
  QuadMesh surface = surfmesh::volume_boundary_quads(s.model, s.mesh, v, l2g);
  EXPECT_TRUE(check_valid(surface, true).empty());
  expect_streamed(s, r);
}

TEST(Volmesh, StalledWeaveIsFilledByTetDicing) {
  // the cylinder at size 0.7 without the structured retry: the weave stalls and the fill meshes the whole volume
  Case s;
  const int v = s.model.cylinder(4, 2);
  s.specs.volumes[v].size = 0.7;
  s.opts.retry.structured_faces = false;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Weave);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::Stalled);
  EXPECT_GT(vr.report.weave_hexes, 0u);
  EXPECT_EQ(vr.report.method, "weave stalled, fill: tet dicing");
  ASSERT_TRUE(vr.weave);  // `list weave` still shows the stalled weave, and what the fill made
  EXPECT_FALSE(vr.weave->complete);
  EXPECT_EQ(vr.weave->fill.rfind(fmt::format("filled by tet dicing: {} tets -> {} hexes in ", vr.report.fill_tets,
                                             vr.report.fill_hexes), 0),
            0u)
      << vr.weave->fill;
  const auto& msgs = vr.report.messages;
  EXPECT_TRUE(std::any_of(msgs.begin(), msgs.end(), [](const volmesh::Message& m) {
    return m.text.find("the weave stalled with ") != std::string::npos &&
           m.text.find("filling the whole volume from its surface by tet dicing") != std::string::npos;
  }));
  expect_meshed(s, vr, true);
  expect_streamed(s, r);
}

TEST(Volmesh, SchemeFillMeshesABrickByTetDicing) {
  Case s;
  const int v = s.model.brick(2, 3, 1);
  s.specs.volumes[v].size = 0.5;
  volmesh::Result r = s.mesh_volume(v, VolumeScheme::Fill);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  const volmesh::VolumeResult& vr = r.volumes[0];
  EXPECT_EQ(vr.report.weave_end, WeaveEnd::NotWoven);
  EXPECT_EQ(vr.report.method, "fill: tet dicing");
  expect_meshed(s, vr, true);
  // every curve mesh was refined with the surfaces: 2x its intervals
  for (int c : s.model.volume_curves(v)) EXPECT_EQ(s.mesh.curve_nodes.at(c).size() % 2, 1u) << "curve " << c;
}

/// A unit brick and a brick `length` long beside it along x, imprinted and merged, size 0.5: their ids.
std::pair<int, int> two_merged_bricks(Case& s, double length) {
  const int a = s.model.brick(1, 1, 1);
  const int b = s.model.brick(length, 1, 1);
  s.model.move({b}, {0.5 + length / 2, 0, 0});
  s.model.imprint_all();
  s.model.merge_all();
  s.specs.default_size = 0.5;
  return {a, b};
}

TEST(Volmesh, AMeshedNeighbourIsFilledWithTheVolumeItShares) {
  // two merged bricks: the first is mapped, the second is forced to the fill, which changes their common face: the
  // first is filled with it (its hexes replaced) and the two conform
  Case s;
  const auto [a, b] = two_merged_bricks(s, 1);
  ASSERT_TRUE(s.mesh_volume(a, VolumeScheme::Map).ok());
  const std::size_t mapped = s.mesh.volume_hexes.at(a).size();
  volmesh::Result r = s.mesh_volume(b, VolumeScheme::Fill);
  ASSERT_TRUE(r.ok()) << r.volumes.back().report.error;
  expect_meshed(s, r.volumes[0], true);
  bool said = false;
  for (const auto& m : r.volumes[0].report.messages)
    said = said || m.text.find("(the hexes of volume " + std::to_string(a) + " are replaced)") != std::string::npos;
  EXPECT_TRUE(said);
  ASSERT_TRUE(s.mesh.volume_hexes.count(a));
  EXPECT_GT(s.mesh.volume_hexes.at(a).size(), mapped);  // diced: 4 hexes per tet
  std::vector<NodeId> l2g;
  const HexMesh both = volmesh::volumes_hex_mesh(s.mesh, {a, b}, l2g);
  const QuadMesh outer = boundary_quads(both);
  EXPECT_TRUE(check_valid(outer, true).empty());
  EXPECT_TRUE(check_valid(both, &outer).empty());
  // the common face x = 0.5 is inside: no boundary quad lies on it
  std::size_t on_common = 0;
  for (const Quad& q : outer.quads()) {
    bool all = true;
    for (NodeId n : q) all = all && std::abs(outer.position(n).x - 0.5) < 1e-9;
    on_common += all;
  }
  EXPECT_EQ(on_common, 0u);
  EXPECT_EQ(primal::count_inverted(both).inverted, 0u);
}

TEST(Volmesh, AVolumeFilledWithAnotherOfTheSameCallHasItsOwnFillReport) {
  // two merged bricks meshed by one call, the second forced to the fill: the first is filled with it, and its report
  // says so with its own figures (its own hexes, tets, surface quads, time and quality), not the second's
  Case s;
  const auto [a, b] = two_merged_bricks(s, 2);
  const volmesh::Result r = volmesh::mesh_volumes(
      s.model, s.mesh, s.specs, {volmesh::VolumeRequest{b, VolumeScheme::Fill}, volmesh::VolumeRequest{a, VolumeScheme::Map}},
      s.opts);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.volumes.size(), 2u);
  const volmesh::VolumeReport& rb = r.volumes[0].report;
  const volmesh::VolumeReport& ra = r.volumes[1].report;
  ASSERT_EQ(ra.volume, a);
  EXPECT_EQ(ra.scheme, VolumeScheme::Fill);
  EXPECT_EQ(ra.fill_hexes, s.mesh.volume_hexes.at(a).size());
  EXPECT_EQ(rb.fill_hexes, s.mesh.volume_hexes.at(b).size());
  EXPECT_LT(ra.fill_hexes, rb.fill_hexes);  // the first brick is half the second
  EXPECT_EQ(ra.fill_hexes, 4 * ra.fill_tets);
  EXPECT_GT(ra.fill_seconds, 0.0);
  EXPECT_GT(ra.fill_surface_quads_before, 0u);
  EXPECT_EQ(ra.fill_surface_quads_after, 6 * ra.fill_surface_quads_before);
  EXPECT_GT(ra.fill_min_scaled_jacobian, 0.0);
  EXPECT_GE(ra.fill_mean_scaled_jacobian, ra.fill_min_scaled_jacobian);
  std::vector<NodeId> l2g;
  const HexMesh both = volmesh::volumes_hex_mesh(s.mesh, {a, b}, l2g);
  const QuadMesh outer = boundary_quads(both);
  EXPECT_TRUE(check_valid(both, &outer).empty());
  EXPECT_EQ(primal::count_inverted(both).inverted, 0u);
}
