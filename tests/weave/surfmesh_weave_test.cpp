// Weaving the surface meshes of the surface-meshing layer (geometry -> surfmesh -> weave).
#include <gtest/gtest.h>

#include "hexloom/core/log.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/weave/weave.hpp"
#include "mesh_checks.hpp"

using namespace hexloom;

namespace {
QuadMesh volume_surface(geom::Model& model, int vol, double size) {
  ModelMesh mm;
  surfmesh::MeshSpecs specs;
  specs.default_size = size;
  surfmesh::mesh_volume_surfaces(model, mm, specs, {vol});
  std::vector<NodeId> l2g;
  return surfmesh::volume_boundary_quads(model, mm, vol, l2g);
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
  geom::Model model;
  int vol = model.torus(3.0, 1.0);
  model.webcut({vol}, geom::Plane{{0, 0, 0}, {1, 0, 0}});
  model.webcut({vol}, geom::Plane{{0, 0, 0}, {0, 1, 0}});
  QuadMesh q = volume_surface(model, vol, 0.6);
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
