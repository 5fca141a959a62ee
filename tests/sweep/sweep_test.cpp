// One-to-one translational sweep: plans found on extrusions and refused elsewhere; swept meshes valid, with the
// known counts (source quads x layers) and every swept node on its geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/geom/model.hpp"
#include "hexloom/mesh/hex_mesh.hpp"
#include "hexloom/quality/metrics.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/sweep/sweep.hpp"

using namespace hexloom;
using geom::EntityType;

namespace {
struct Quiet {
  Quiet() { log::set_level(log::Level::Error); }
  ~Quiet() { log::set_level(log::Level::Info); }
};

/// Sweep volume `vol` through `layers` layers; returns the hex mesh over the volume's boundary quads.
HexMesh swept(geom::Model& model, ModelMesh& mm, int vol, int layers, double size, QuadMesh& qm,
              sweep::SweepPlan& plan) {
  auto p = sweep::plan_sweep(model, vol);
  EXPECT_TRUE(p.has_value());
  plan = *p;
  surfmesh::MeshSpecs specs;
  specs.default_size = size;
  surfmesh::mesh_surfaces(model, mm, specs, {plan.source});
  sweep::SweptVolume sw = sweep::sweep_volume(model, mm, plan, layers);
  std::vector<NodeId> l2g;
  qm = surfmesh::volume_boundary_quads(model, mm, vol, l2g);
  return sweep::swept_hex_mesh(sw, qm, l2g);
}

quality::HexCoords coords(const HexMesh& m, HexId h) {
  quality::HexCoords c;
  for (int k = 0; k < 8; ++k) c[static_cast<std::size_t>(k)] = m.position(m.hex(h)[k]);
  return c;
}

double min_sj(const HexMesh& m) {
  double lo = 1;
  for (HexId h : id_range<HexId>(m.num_hexes())) lo = std::min(lo, quality::hex_scaled_jacobian(coords(m, h)));
  return lo;
}

/// Volume of a hex from six tetrahedra around its 0-6 diagonal.
double hex_volume(const HexMesh& m, HexId h) {
  const auto c = coords(m, h);
  static constexpr int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
  double v = 0;
  for (const auto& t : tets) v += dot(cross(c[t[0]] - c[0], c[t[1]] - c[0]), c[6] - c[0]) / 6.0;
  return v;
}
}  // namespace

TEST(Sweep, PlansAreFoundOnExtrusionsOnly) {
  Quiet q;
  geom::Model model;
  int cyl = model.cylinder(4.0, 2.0);
  auto p = sweep::plan_sweep(model, cyl);
  ASSERT_TRUE(p);
  EXPECT_NEAR(norm(p->delta), 4.0, 1e-9);
  EXPECT_EQ(p->linking_curves.size(), 1u);  // the seam of the side
  int sph = model.sphere(1.0);
  std::string why;
  EXPECT_FALSE(sweep::plan_sweep(model, sph, 0, 0, &why));
  EXPECT_FALSE(why.empty());
  int fr = model.frustum(2.0, 1.0, 0.5);  // caps of different size: no translation
  EXPECT_FALSE(sweep::plan_sweep(model, fr, 0, 0, &why));
  EXPECT_NE(why.find("area"), std::string::npos) << why;
}

TEST(Sweep, CylinderPrismAndPlateWithHoleSweepToValidMeshes) {
  Quiet q;
  for (int shape = 0; shape < 3; ++shape) {
    geom::Model model;
    int vol = 0;
    double expected_volume = 0;
    if (shape == 0) {
      vol = model.cylinder(4.0, 2.0);
      expected_volume = M_PI * 4.0 * 4.0;
    } else if (shape == 1) {
      vol = model.prism(2.0, 6, 2.0);
      expected_volume = 1.5 * std::sqrt(3.0) * 4.0 * 2.0;
    } else {
      int b = model.brick(10, 10, 2);
      int c = model.cylinder(4.0, 2.0);
      vol = model.subtract({c}, {b}).front();
      expected_volume = 200.0 - M_PI * 4.0 * 2.0;
    }
    ModelMesh mm;
    QuadMesh qm;
    sweep::SweepPlan plan;
    const int layers = 5;
    HexMesh hm = swept(model, mm, vol, layers, 0.6, qm, plan);
    const std::size_t source_quads = mm.surface_quads.at(plan.source).size();
    EXPECT_EQ(hm.num_hexes(), source_quads * layers) << "shape " << shape;
    EXPECT_EQ(mm.surface_quads.at(plan.target).size(), source_quads);
    auto bad = check_valid(hm, &qm);
    EXPECT_TRUE(bad.empty()) << "shape " << shape << ": " << (bad.empty() ? "" : bad.front());
    EXPECT_GT(min_sj(hm), 0.5) << "shape " << shape;
    double v = 0;
    for (HexId h : id_range<HexId>(hm.num_hexes())) v += hex_volume(hm, h);
    EXPECT_NEAR(v, expected_volume, 0.03 * expected_volume) << "shape " << shape;  // polygonal circles
    // every boundary node of the sweep is on the entity that owns it
    for (NodeId n : id_range<NodeId>(static_cast<std::uint32_t>(mm.num_nodes()))) {
      const GeomRef o = mm.node_owner(n);
      double d = 0;
      if (o.dim == 1) d = model.project_to_curve(o.id, mm.position(n)).distance;
      if (o.dim == 2) d = model.project_to_surface(o.id, mm.position(n)).distance;
      EXPECT_LT(d, 1e-6) << "node " << n.v << " of " << o;
    }
  }
}

TEST(Sweep, QuarterTorusIsARevolution) {
  Quiet q;
  geom::Model model;
  int vol = model.torus(2.0, 0.5);
  model.webcut({vol}, geom::Plane{{0, 0, 0}, {1, 0, 0}});
  model.webcut(model.ids(EntityType::Volume), geom::Plane{{0, 0, 0}, {0, 1, 0}});
  // keep the piece in the x > 0, y > 0 quadrant
  int quarter = 0;
  for (int v : model.ids(EntityType::Volume)) {
    BBox b = model.bbox(EntityType::Volume, v);
    if (b.lo.x > -1e-6 && b.lo.y > -1e-6) quarter = v;
  }
  ASSERT_NE(quarter, 0);
  auto plan = sweep::plan_sweep(model, quarter);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->rotation);
  EXPECT_NEAR(std::abs(plan->angle), M_PI / 2, 1e-9);
  EXPECT_NEAR(std::abs(plan->axis_dir.z), 1.0, 1e-9);
  EXPECT_NEAR(plan->path_length, 2.0 * M_PI / 2, 1e-6);  // the disk centre runs on the major circle
  ModelMesh mm;
  QuadMesh qm;
  sweep::SweepPlan p2;
  HexMesh hm = swept(model, mm, quarter, 12, 0.2, qm, p2);
  EXPECT_EQ(hm.num_hexes(), mm.surface_quads.at(p2.source).size() * 12);
  auto bad = check_valid(hm, &qm);
  EXPECT_TRUE(bad.empty()) << (bad.empty() ? "" : bad.front());
  EXPECT_GT(min_sj(hm), 0.6);
  double v = 0;
  for (HexId h : id_range<HexId>(hm.num_hexes())) v += hex_volume(hm, h);
  const double exact = 2 * M_PI * M_PI * 2.0 * 0.25 / 4;
  EXPECT_NEAR(v, exact, 0.04 * exact);
  for (NodeId n : id_range<NodeId>(static_cast<std::uint32_t>(mm.num_nodes()))) {
    const GeomRef o = mm.node_owner(n);
    if (o.dim == 2) {
      EXPECT_LT(model.project_to_surface(o.id, mm.position(n)).distance, 1e-6) << "node " << n.v;
    }
  }
}

TEST(Sweep, RefusesALinkingSurfaceMeshedDifferentlyAndLeavesTheMeshAlone) {
  Quiet q;
  geom::Model model;
  int vol = model.brick(1, 1, 3);
  auto plan = sweep::plan_sweep(model, vol);
  ASSERT_TRUE(plan);
  ModelMesh mm;
  surfmesh::MeshSpecs specs;
  specs.default_size = 0.5;
  int other = 0;
  for (int f : model.volume_surfaces(vol))
    if (f != plan->source && f != plan->target) other = f;
  surfmesh::mesh_surfaces(model, mm, specs, {plan->source, other});
  const std::size_t nodes = mm.num_nodes();
  try {
    sweep::sweep_volume(model, mm, *plan, 3);
    FAIL() << "sweeping over a linking surface meshed at another size must fail";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("surface " + std::to_string(other)), std::string::npos) << e.what();
  }
  EXPECT_EQ(mm.num_nodes(), nodes);
  EXPECT_FALSE(mm.surface_quads.count(plan->target));
}
