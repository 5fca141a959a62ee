// Weaving the surface meshes of the surface-meshing layer (geometry -> surfmesh -> weave).
#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <map>

#include "hexloom/core/log.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/numbering.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/weave/weave.hpp"
#include "mesh_checks.hpp"

using namespace hexloom;

namespace {
/// The closed surface mesh of volume `vol` as the surface mesher makes it for `specs`.
QuadMesh volume_surface(geom::Model& model, int vol, const surfmesh::MeshSpecs& specs) {
  ModelMesh mm;
  surfmesh::mesh_volume_surfaces(model, mm, specs, {vol});
  std::vector<NodeId> l2g;
  return surfmesh::volume_boundary_quads(model, mm, vol, l2g);
}

QuadMesh volume_surface(geom::Model& model, int vol, double size) {
  surfmesh::MeshSpecs specs;
  specs.default_size = size;
  return volume_surface(model, vol, specs);
}

/// The macaroni: a torus webcut by the x and y planes; the volume kept is the first one.
int quarter_torus(geom::Model& model, double major, double minor) {
  // the yplane first: it cuts along the torus's seam, so the xplane cut opens no periodic face (docs/ids.md) and the
  // faces are the ones of OCCT's torus
  int vol = model.torus(major, minor);
  model.webcut({vol}, geom::Plane{{0, 0, 0}, {0, 1, 0}});
  model.webcut({vol}, geom::Plane{{0, 0, 0}, {1, 0, 0}});
  return vol;
}
/// The macaroni of the seed's size ratio (quarter torus R 3, r 1) meshed at size 0.6.
QuadMesh macaroni_surface() {
  geom::Model model;
  int vol = quarter_torus(model, 3.0, 1.0);
  return volume_surface(model, vol, 0.6);
}
}  // namespace

TEST(SurfmeshWeave, SphereWeavesCompletely) {
  // No geometric corner at all: the first crossing relaxes Rule 1, then the weave closes.
  for (double size : {0.5, 0.35, 0.25}) {
    geom::Model model;
    int vol = model.sphere(1.0);
    QuadMesh q = volume_surface(model, vol, size);
    weave::WeaveResult r = weave::weave(q);
    ASSERT_TRUE(r.complete) << "size " << size << "\n" << r.report;
    EXPECT_GE(r.stats.rule1_relaxed_seeds, 1u);
    EXPECT_EQ(r.stats.knives, 0u);
    EXPECT_TRUE(check_valid(r.hexes, &q).empty());
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(SurfmeshWeave, CylinderAtCoarseSizeWeavesCompletely) {
  geom::Model model;
  int vol = model.cylinder(2.0, 1.0);
  QuadMesh q = volume_surface(model, vol, 0.5);
  weave::WeaveResult r = weave::weave(q);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.knives, 0u);
  EXPECT_TRUE(check_valid(r.hexes, &q).empty());
}

TEST(SurfmeshWeave, MacaroniWeavesOrStallsWithAReport) {
  log::set_level(log::Level::Error);
  QuadMesh q = macaroni_surface();
  weave::WeaveResult r = weave::weave(q);
  log::set_level(log::Level::Info);
  if (r.complete) {
    EXPECT_TRUE(check_valid(r.hexes, &q).empty());
  } else {
    EXPECT_NE(r.report.find("weave stalled"), std::string::npos);
    EXPECT_GT(r.front_faces, 0u);
    EXPECT_TRUE(check_valid(r.hexes).empty());
  }
}

namespace {
/// The surface of a 2x2x2 cube whose parallel edges alternate between n and m intervals, every face paved: each
/// face has a transition in both directions, hence irregular surface nodes of valence 3 and 5 (the seed's
/// "double fold" kind of input). `valence` gets the valences of the nodes inside the faces.
QuadMesh transition_cube(int n, int m, std::map<std::size_t, std::size_t>& valence) {
  geom::Model model;
  int vol = model.brick(2, 2, 2);
  surfmesh::MeshSpecs specs;
  for (int c : model.volume_curves(vol)) {
    auto [a, b] = model.curve_vertices(c);
    Vec3 pa = model.vertex_position(a), d = model.vertex_position(b) - pa;
    int axis = std::abs(d.x) > 0.5 ? 0 : std::abs(d.y) > 0.5 ? 1 : 2;
    double s1 = axis == 0 ? pa.y : pa.x, s2 = axis == 2 ? pa.y : pa.z;
    specs.curves[c].intervals = (s1 > 0) == (s2 > 0) ? n : m;
    specs.curves[c].hard = true;
  }
  for (int s : model.volume_surfaces(vol)) specs.surfaces[s].scheme = surfmesh::Scheme::Pave;
  QuadMesh q = volume_surface(model, vol, specs);
  valence.clear();
  for (NodeId v : id_range<NodeId>(q.num_nodes()))
    if (q.node_owner(v).dim == 2) ++valence[q.node_quads(v).size()];
  return q;
}
}  // namespace

TEST(SurfmeshWeave, TransitionCubesWeaveOrStallWithAReport) {
  // Known limit: with 4/6 and 6/8 intervals the moves stall on a 34- and a 42-quad front whose loops cross
  // themselves, and the closure finds no valid fill of them within its budget; the report says so.
  for (auto [n, m] : {std::pair{4, 6}, std::pair{6, 8}}) {
    log::set_level(log::Level::Error);
    std::map<std::size_t, std::size_t> valence;
    QuadMesh q = transition_cube(n, m, valence);
    weave::WeaveResult r = weave::weave(q);
    log::set_level(log::Level::Info);
    EXPECT_GT(valence[3], 0u);
    EXPECT_GT(valence[5], 0u);
    if (r.complete) {
      EXPECT_TRUE(check_valid(r.hexes, &q).empty()) << n << "/" << m;
      EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
      EXPECT_EQ(r.stats.knives, 0u);
    } else {
      EXPECT_NE(r.report.find("not closed"), std::string::npos) << r.report;
      EXPECT_GT(r.front_faces, 0u);
      EXPECT_TRUE(check_valid(r.hexes).empty());
    }
  }
}

TEST(SurfmeshWeave, CubeWithPavedFacesWeavesCompletely) {
  // A cube paved at sizes that do not divide its side: each face closes with two valence-3 nodes and one of
  // valence 6. The weave completes without closure or knives.
  for (double size : {0.4, 0.29, 0.15}) {
    log::set_level(log::Level::Error);
    geom::Model model;
    int vol = model.brick(2, 2, 2);
    surfmesh::MeshSpecs specs;
    specs.default_size = size;
    for (int s : model.volume_surfaces(vol)) specs.surfaces[s].scheme = surfmesh::Scheme::Pave;
    QuadMesh q = volume_surface(model, vol, specs);
    weave::WeaveResult r = weave::weave(q);
    log::set_level(log::Level::Info);
    std::size_t irregular = 0;
    for (NodeId v : id_range<NodeId>(q.num_nodes()))
      if (q.node_owner(v).dim == 2 && q.node_quads(v).size() != 4) ++irregular;
    EXPECT_GE(irregular, 6u) << "size " << size;
    ASSERT_TRUE(r.complete) << "size " << size << "\n" << r.report;
    EXPECT_EQ(r.stats.closed_cavities, 0u);
    EXPECT_EQ(r.stats.knives, 0u);
    EXPECT_TRUE(check_valid(r.hexes, &q).empty()) << "size " << size;
    EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  }
}

TEST(SurfmeshWeave, MovesWhoseHexesMeetImproperlyAreRejected) {
  // examples/shapes/quarter_torus.jou: without the contact check the moves complete a weave in which hexes share
  // a face and one more node (no placement makes both valid); with it every woven hex meets the others in a node,
  // an edge or a face, and this front stalls instead.
  // The front depends on the surface mesh (and so on the curve ids and directions, docs/ids.md): the first size
  // at which the loose weave completes is the case.
  log::set_level(log::Level::Error);
  geom::Model model;
  int vol = quarter_torus(model, 5.0, 1.5);
  weave::WeaveOptions off;
  off.check_hex_contacts = false;
  weave::WeaveResult loose, r;
  double used = 0;
  for (double size : {0.75, 0.7, 0.8, 0.65, 0.85, 0.9, 0.6}) {
    QuadMesh q = volume_surface(model, vol, size);
    loose = weave::weave(q, off);
    if (!loose.complete || hexloom::weave_test::improper_hex_pairs(loose.hexes) == 0) continue;
    r = weave::weave(q);
    used = size;
    break;
  }
  log::set_level(log::Level::Info);
  ASSERT_GT(used, 0) << "no size gives a loose weave with improper hex pairs: " << loose.report;
  EXPECT_GT(hexloom::weave_test::improper_hex_pairs(loose.hexes), 0u);
  EXPECT_EQ(hexloom::weave_test::improper_hex_pairs(r.hexes), 0u);
  EXPECT_TRUE(check_valid(r.hexes).empty());
  if (!r.complete) {
    EXPECT_NE(r.report.find("weave stalled"), std::string::npos);
  }
}

TEST(SurfmeshWeave, PrismFrontWhoseLoopsCrossThemselvesClosesWhenAsked) {
  // examples/shapes/prism.jou: the moves stall on a 16-quad front with 2 quads crossed twice by one loop. With the
  // self-crossing search on (and a larger budget) seams, glued hexes, contractions and a cavity pillow close it;
  // the fill passes every complex check (no improper contact, no two faces sharing two edges).
  log::set_level(log::Level::Error);
  geom::Model model;
  int vol = model.prism(2.0, 6, 2.0);
  QuadMesh q = volume_surface(model, vol, 0.75);
  weave::WeaveResult stalled = weave::weave(q);
  weave::WeaveOptions on;
  on.closure_self_crossing = true;
  on.closure_cavity_budget = 8000;
  weave::WeaveResult r = weave::weave(q, on);
  log::set_level(log::Level::Info);
  ASSERT_FALSE(stalled.complete);
  EXPECT_NE(stalled.report.find("crossed twice by one loop"), std::string::npos) << stalled.report;
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.closed_cavities, 1u);
  EXPECT_EQ(r.stats.knives, 0u);
  EXPECT_TRUE(check_valid(r.hexes, &q).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_EQ(hexloom::weave_test::improper_hex_pairs(r.hexes), 0u);
}

TEST(SurfmeshWeave, KnifeFormationLeavesKnivesOnTheMacaroni) {
  // The paper's knife formation (WeaveOptions::form_knives): on the macaroni at size 0.6 a seam would fold faces
  // whose chord crosses itself onto themselves. Off (the default), those moves are refused; on, the face is
  // collapsed and the hex behind it is left as a knife: a hex whose face has two opposite nodes identified.
  log::set_level(log::Level::Error);
  QuadMesh q = macaroni_surface();
  weave::WeaveResult off = weave::weave(q);
  weave::WeaveOptions on_opts;
  on_opts.form_knives = true;
  weave::WeaveResult on = weave::weave(q, on_opts);
  log::set_level(log::Level::Info);
  EXPECT_EQ(off.stats.knives, 0u);
  EXPECT_TRUE(off.knives.empty());
  EXPECT_GT(off.stats.knives_prevented, 0u);
  ASSERT_GE(on.stats.knives, 1u);
  EXPECT_EQ(on.knives.size(), on.stats.knives);
  EXPECT_LT(on.stats.knives_prevented, off.stats.knives_prevented);
  for (const auto& k : on.knives) {
    // exactly one pair of equal nodes, and they are opposite corners of one face of the hex
    int pairs = 0, diagonal = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (k[i] == k[j]) {
          ++pairs;
          for (const auto& fn : hexdesc::face_nodes)
            if ((fn[0] == i && fn[2] == j) || (fn[2] == i && fn[0] == j) || (fn[1] == i && fn[3] == j) ||
                (fn[3] == i && fn[1] == j))
              ++diagonal;
        }
    EXPECT_EQ(pairs, 1);
    EXPECT_EQ(diagonal, 1);
  }
  EXPECT_TRUE(check_valid(on.hexes).empty());  // the hexes other than the knives are a valid complex
  EXPECT_TRUE(check_valid(off.hexes).empty());
}

TEST(SurfmeshWeave, SquareTubeWeavesWithGeometricSheetMerges) {
  // A 4x4x2 brick minus a 2x2x2 one at size 0.5 (genus 1, mapped faces): every z-layer is an annulus whose two
  // surface loops (outer and inner side faces) must end up on one sheet. Without the geometric seams the
  // fronts from the outer and the inner faces meet but are never joined; with them the weave is structured.
  geom::Model model;
  int vol = model.brick(4, 4, 2);
  int hole = model.brick(2, 2, 2);
  model.subtract({hole}, {vol});
  QuadMesh q = volume_surface(model, vol, 0.5);
  ASSERT_EQ(q.num_quads(), 288u);
  weave::WeaveOptions no_merge;
  no_merge.geometric_sheet_merges = false;
  log::set_level(log::Level::Error);
  weave::WeaveResult off = weave::weave(q, no_merge);
  log::set_level(log::Level::Info);
  EXPECT_FALSE(off.complete);
  weave::WeaveResult r = weave::weave(q);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 192u);  // (8 x 8 - 4 x 4) x 4
  EXPECT_EQ(r.stats.merged_sheets, 4u);  // the four z-layers
  EXPECT_GE(r.stats.geometric_sheet_merges, 1u);
  auto nv = weave::node_valences(r.hexes, q.num_nodes());
  EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
  EXPECT_TRUE(check_valid(r.hexes, &q).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
}

TEST(SurfmeshWeave, PlateWithAHoleAndPolarFacesWeavesStructured) {
  // A 10x10x2 plate minus a cylinder r 2, top and bottom with scheme hole (a polar grid): every surface node lies
  // in four quads, so no crossing can start a front; a blind-chord hex starts each layer (kept on a front whose
  // nodes are all in four faces when the crossings it enables do not grow the front), geometric seams join the
  // annular layers. Known answer: the polar grid's N x R x layers hexes, all interior nodes regular.
  geom::Model model;
  int vol = model.brick(10, 10, 2);
  int tool = model.cylinder(4, 2);
  model.subtract({tool}, {vol});
  surfmesh::MeshSpecs specs;
  specs.default_size = 1.0;
  for (int s : model.volume_surfaces(vol))
    if (model.surface_loops(s).size() == 2) specs.surfaces[s].scheme = surfmesh::Scheme::Hole;
  QuadMesh q = volume_surface(model, vol, specs);
  weave::WeaveResult r = weave::weave(q);
  ASSERT_TRUE(r.complete) << r.report;
  EXPECT_EQ(r.stats.hexes, 240u);  // 40 spokes x 3 rings x 2 layers
  EXPECT_GE(r.stats.merged_sheets, 1u);
  EXPECT_EQ(r.stats.knives, 0u);
  auto nv = weave::node_valences(r.hexes, q.num_nodes());
  EXPECT_EQ(nv.regular_interior_nodes, nv.interior_nodes);
  EXPECT_TRUE(check_valid(r.hexes, &q).empty());
  EXPECT_EQ(hexloom::weave_test::faces_sharing_two_edges(r.hexes), 0u);
  EXPECT_EQ(hexloom::weave_test::improper_hex_pairs(r.hexes), 0u);
}

namespace {
/// The fully paved surface of a unit sphere or of a cylinder (radius 1, height 2) at `size`.
QuadMesh paved_surface(bool sphere, double size) {
  geom::Model model;
  int vol = sphere ? model.sphere(1.0) : model.cylinder(2.0, 1.0);
  surfmesh::MeshSpecs specs;
  specs.default_size = size;
  for (int s : model.volume_surfaces(vol)) specs.surfaces[s].scheme = surfmesh::Scheme::Pave;
  return volume_surface(model, vol, specs);
}
}  // namespace

TEST(WeaveLookaheadCache, SkipsLookaheadsAndWeavesTheSameMesh) {
  // Paved fronts stall and retry the same blind-chord edges pass after pass (docs/weave.md): the cache skips the
  // lookaheads whose outcome it knows. The weave must be the same one, bit for bit, with the cache, without it, and
  // with every skipped lookahead run anyway (no disagreement). The sphere completes through the constructive
  // closure; the cylinder stalls.
  for (bool sphere : {true, false}) {
    const double size = sphere ? 0.2 : 0.15;
    SCOPED_TRACE(sphere ? "sphere 0.2" : "cylinder 0.15");
    QuadMesh q = paved_surface(sphere, size);
    weave::WeaveOptions off, on, verify;
    off.cache_lookaheads = false;
    verify.verify_lookahead_cache = true;
    weave::WeaveResult a = weave::weave(q, off), b = weave::weave(q, on), c = weave::weave(q, verify);
    EXPECT_EQ(a.complete, sphere);
    EXPECT_EQ(a.stats.cached_lookaheads, 0u);
    EXPECT_GT(b.stats.cached_lookaheads, 100u);  // the cache is used
    EXPECT_EQ(c.stats.cached_lookaheads, b.stats.cached_lookaheads);
    EXPECT_EQ(c.stats.lookahead_cache_disagreements, 0u);
    for (const weave::WeaveResult* r : {&b, &c}) {
      EXPECT_EQ(r->complete, a.complete);
      EXPECT_EQ(r->stats.moves, a.stats.moves);
      EXPECT_EQ(r->stats.rejected_moves, a.stats.rejected_moves);
      EXPECT_EQ(r->stats.blind_chord_hexes, a.stats.blind_chord_hexes);
      EXPECT_EQ(r->stats.closure_hexes, a.stats.closure_hexes);
      ASSERT_EQ(r->hexes.num_hexes(), a.hexes.num_hexes());
      ASSERT_EQ(r->hexes.num_nodes(), a.hexes.num_nodes());
      for (HexId h : id_range<HexId>(a.hexes.num_hexes())) ASSERT_EQ(r->hexes.hex(h), a.hexes.hex(h));
      for (NodeId n : id_range<NodeId>(a.hexes.num_nodes())) {
        ASSERT_EQ(r->hexes.position(n).x, a.hexes.position(n).x);
        ASSERT_EQ(r->hexes.position(n).y, a.hexes.position(n).y);
        ASSERT_EQ(r->hexes.position(n).z, a.hexes.position(n).z);
      }
      EXPECT_EQ(r->report, a.report);
    }
    EXPECT_TRUE(check_valid(b.hexes).empty());
    if (sphere) EXPECT_TRUE(check_valid(b.hexes, &q).empty());
  }
}
