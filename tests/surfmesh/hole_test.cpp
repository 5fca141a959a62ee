// Scheme hole (CUBIT's polar mapped mesh for faces bounded by an outer loop and one hole): counts N x R,
// the boundary, validity and quality on the face of a plate with a hole and on the annular caps of a
// tube (concentric rings at the geometric radii), the interval-matching constraints (equal loops, the
// volume parity of N x R faces), and the refusals (one loop, more than two loops, unequal fixed counts).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "hexloom/core/error.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/interval_matching.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

int loop_intervals(const ModelMesh& mm, const std::vector<geom::CurveUse>& loop) {
  int n = 0;
  for (const auto& cu : loop) n += curve_intervals(mm, cu.curve);
  return n;
}

/// The plate of the task: brick 10 x 10 x 2 minus a cylinder of radius 2 through it. @return the volume.
int plate_with_hole(geom::Model& m) {
  const int b = m.brick(10, 10, 2);
  const int c = m.cylinder(4, 2);
  return m.subtract({c}, {b}).front();
}

/// The tube of the task: cylinder radius 2 minus radius 1, height 2. @return the volume.
int tube(geom::Model& m) {
  const int a = m.cylinder(2, 2);
  const int b = m.cylinder(2, 1);
  return m.subtract({b}, {a}).front();
}

/// The planar faces of volume v with two loops.
std::vector<int> holed_faces(const geom::Model& m, int v) {
  std::vector<int> out;
  for (int s : test::plane_faces(m, v))
    if (m.surface_loops(s).size() == 2) out.push_back(s);
  return out;
}

/// A volume built by `make` (plate_with_hole or tube), its holed faces and its mesh.
struct HoledVolume {
  geom::Model m;
  int v;
  std::vector<int> faces;
  ModelMesh mm;
  explicit HoledVolume(int (*make)(geom::Model&)) : v(make(m)), faces(holed_faces(m, v)) {}
  /// Meshes the volume's surfaces with `specs`. @return the reports.
  std::vector<SurfaceMeshReport> mesh(const MeshSpecs& specs) { return mesh_volume_surfaces(m, mm, specs, {v}); }
};

/// Everything a hole mesh must satisfy: both loops carry N = spokes intervals, N x R quads, valid, its open
/// boundary is exactly the curve meshes of both loops, every interior node has valence 4, every node is
/// on the surface, and R is the distance between the loops (area over mean perimeter) over `size`.
void expect_hole_mesh(const geom::Model& m, const ModelMesh& mm, const SurfaceMeshReport& r, double size) {
  const int s = r.surface;
  SCOPED_TRACE("surface " + std::to_string(s));
  EXPECT_EQ(r.scheme_used, Scheme::Hole);
  const auto loops = m.surface_loops(s);
  ASSERT_EQ(loops.size(), 2u);
  const int N = loop_intervals(mm, loops[0]);
  EXPECT_EQ(loop_intervals(mm, loops[1]), N);
  EXPECT_EQ(r.hole_spokes, N);
  EXPECT_GE(N, 3);
  double l0 = 0, l1 = 0;
  for (const auto& cu : loops[0]) l0 += m.curve_length(cu.curve);
  for (const auto& cu : loops[1]) l1 += m.curve_length(cu.curve);
  const double dist = m.surface_area(s) / (0.5 * (l0 + l1));
  EXPECT_EQ(r.hole_rings, std::max(1, static_cast<int>(std::lround(dist / size))));
  EXPECT_EQ(r.quads, static_cast<std::size_t>(N * r.hole_rings));
  EXPECT_EQ(mm.surface_quads.at(s).size(), r.quads);
  std::vector<int> curves;
  for (const auto& loop : loops)
    for (const auto& cu : loop) curves.push_back(cu.curve);
  test::expect_bounded_by_curves(mm, s, curves, "hole mesh (both loops)");
  test::expect_on_surface_uninverted(m, mm, s, 0);  // a polar grid: every interior node on one spoke and one ring
}

MeshSpecs hole_specs(int v, const std::vector<int>& surfaces, double size) {
  return test::volume_specs(v, size, surfaces, Scheme::Hole);
}

TEST(SurfMeshHole, SchemeNameParses) { test::expect_scheme_name(Scheme::Hole, "hole"); }

// The top face of the plate with a hole alone, at sizes 1, 0.8, 0.6: N x R with R = round(3.33 / size)
// (area 87.4 over mean perimeter 26.3), measured 40 x 3, 48 x 4, 64 x 6, min scaled Jacobian 0.707 at
// every size: at each corner of the square the spoke halves the 90-degree corner, so the two quads there
// have a 45-degree angle (sin 45 = 0.707, the bound of any polar mesh on a square). Threshold 0.70.
TEST(SurfMeshHole, PlateWithHoleFaceIsAPolarGrid) {
  for (double size : {1.0, 0.8, 0.6}) {
    SCOPED_TRACE("size " + std::to_string(size));
    HoledVolume h(plate_with_hole);
    ASSERT_EQ(h.faces.size(), 2u);
    auto reports = mesh_surfaces(h.m, h.mm, hole_specs(h.v, {h.faces[0]}, size), {h.faces[0]});
    ASSERT_EQ(reports.size(), 1u);
    std::cout << "plate size " << size << ": " << to_string(reports[0]) << "\n";
    expect_hole_mesh(h.m, h.mm, reports[0], size);
    EXPECT_GE(reports[0].min_scaled_jacobian, 0.70);
    EXPECT_GE(reports[0].mean_scaled_jacobian, 0.85);
  }
}

// The whole plate (hole faces top and bottom, the rest auto): the closed surface is even and watertight,
// and top and bottom have the same layout.
TEST(SurfMeshHole, PlateWithHoleClosesEven) {
  for (double size : {1.0, 0.6}) {
    SCOPED_TRACE("size " + std::to_string(size));
    HoledVolume h(plate_with_hole);
    ASSERT_EQ(h.faces.size(), 2u);
    std::map<int, SurfaceMeshReport> by;
    for (const auto& r : h.mesh(hole_specs(h.v, h.faces, size))) by[r.surface] = r;
    for (int f : h.faces) expect_hole_mesh(h.m, h.mm, by.at(f), size);
    EXPECT_EQ(by.at(h.faces[0]).hole_spokes, by.at(h.faces[1]).hole_spokes);
    test::expect_done_when(h.m, h.mm, h.v);
  }
}

// The annular caps of the tube (radii 1 and 2) at sizes 0.5 and 0.35: measured 13 x 2 and 18 x 3, min
// scaled Jacobian 0.971 and 0.985 (threshold 0.95: concentric circles, radial spokes, the only loss is
// the chord of a 1/N turn). Both circles start at the seam vertex, so the spokes are radial and ring k
// lies at radius 2^(k/R) (the geometric grading with rho = 2).
TEST(SurfMeshHole, TubeCapsAreAnnuliWithGeometricRings) {
  for (double size : {0.5, 0.35}) {
    SCOPED_TRACE("size " + std::to_string(size));
    HoledVolume h(tube);
    const std::vector<int>& caps = h.faces;
    ASSERT_EQ(caps.size(), 2u);
    const ModelMesh& mm = h.mm;
    for (const auto& r : h.mesh(hole_specs(h.v, caps, size))) {
      std::cout << "tube size " << size << " " << to_string(r) << "\n";
      if (r.surface != caps[0] && r.surface != caps[1]) continue;
      expect_hole_mesh(h.m, mm, r, size);
      EXPECT_GE(r.min_scaled_jacobian, 0.95);
      const int R = r.hole_rings;
      std::set<NodeId> nodes;
      for (const Quad& q : mm.surface_quads.at(r.surface))
        for (NodeId n : q) nodes.insert(n);
      std::map<int, int> per_ring;
      for (NodeId n : nodes) {
        const Vec3 p = mm.position(n);
        const double rad = std::hypot(p.x, p.y);
        const double k = R * std::log2(rad);  // 0 on the hole .. R on the outer circle
        EXPECT_NEAR(k, std::round(k), 1e-6) << "node at radius " << rad;
        ++per_ring[static_cast<int>(std::lround(k))];
      }
      EXPECT_EQ(per_ring.size(), static_cast<std::size_t>(R + 1));
      for (auto [k, count] : per_ring) EXPECT_EQ(count, r.hole_spokes) << "ring " << k;
    }
    test::expect_done_when(h.m, mm, h.v);
  }
}

// Volume parity: a hole face has N x R quads, odd when R and N are odd. With the tube's other cap paved
// (quad parity of half each loop) and R = 3 (size 0.35) the matching must still make the volume even.
TEST(SurfMeshHole, VolumeParityWithOneHoleCapAndOnePavedCap) {
  for (double size : {0.5, 0.4, 0.35, 0.3}) {
    SCOPED_TRACE("size " + std::to_string(size));
    HoledVolume h(tube);
    ASSERT_EQ(h.faces.size(), 2u);
    MeshSpecs specs = hole_specs(h.v, {h.faces[0]}, size);
    specs.surfaces[h.faces[1]].scheme = Scheme::Pave;
    for (const auto& r : h.mesh(specs))
      if (r.surface == h.faces[0]) expect_hole_mesh(h.m, h.mm, r, size);
    test::expect_done_when(h.m, h.mm, h.v);
  }
}

// The solver's hole parity row alone: one face of N x 3 quads with N asked to be 13 and nothing else on
// the volume must move N to an even count; with 2 rings 13 stays.
TEST(SurfMeshHole, SolverHoleParityBit) {
  for (int rings : {3, 2}) {
    IntervalProblem P;
    P.curves[1] = CurveTarget{1, 13.0, false, 1};
    P.curves[2] = CurveTarget{2, 13.0, false, 1};
    P.equalities.push_back({7, {1}, {2}});
    IntervalProblem::VolumeParity vp;
    vp.volume = 1;
    vp.holes.push_back({7, {1}, rings});
    P.parities.push_back(vp);
    const auto n = solve_intervals(P);
    EXPECT_EQ(n.at(1), n.at(2));
    if (rings == 3) {
      EXPECT_EQ(n.at(1) % 2, 0) << n.at(1);
      EXPECT_EQ(std::abs(n.at(1) - 13), 1);
    } else {
      EXPECT_EQ(n.at(1), 13);
    }
  }
}

void expect_refused(const geom::Model& m, const MeshSpecs& specs, int s, const std::string& why) {
  test::expect_scheme_refused(m, specs, s, "hole", why);
}

TEST(SurfMeshHole, FacesWithOneLoopAreRefused) {
  geom::Model m;
  const int v = m.brick(4, 4, 4);
  for (int s : m.volume_surfaces(v)) {
    MeshSpecs specs;
    specs.surfaces[s].scheme = Scheme::Hole;
    expect_refused(m, specs, s, "single boundary loop (no hole)");
  }
  geom::Model c;
  const int cy = c.cylinder(2, 1);
  for (int s : c.volume_surfaces(cy)) {  // the disks and the periodic side (one loop through its seam)
    MeshSpecs specs;
    specs.surfaces[s].scheme = Scheme::Hole;
    expect_refused(c, specs, s, "single boundary loop");
  }
}

TEST(SurfMeshHole, FacesWithMoreThanTwoLoopsAreRefused) {
  geom::Model m;
  const int b = m.brick(20, 10, 2);
  const int c1 = m.cylinder(4, 2), c2 = m.cylinder(4, 2);
  m.move({c1}, {-5, 0, 0});
  m.move({c2}, {5, 0, 0});
  const int v = m.subtract({c1, c2}, {b}).front();
  int refused = 0;
  for (int s : m.volume_surfaces(v))
    if (m.surface_loops(s).size() == 3) {
      MeshSpecs specs;
      specs.surfaces[s].scheme = Scheme::Hole;
      expect_refused(m, specs, s, "3 boundary loops (2 holes)");
      ++refused;
    }
  EXPECT_EQ(refused, 2);
}

TEST(SurfMeshHole, UnequalFixedCountsAreRefused) {
  geom::Model m;
  const int v = tube(m);
  const int cap = holed_faces(m, v).front();
  const auto loops = m.surface_loops(cap);
  MeshSpecs specs;
  specs.surfaces[cap].scheme = Scheme::Hole;
  specs.curves[loops[0].front().curve].intervals = 12;
  specs.curves[loops[0].front().curve].hard = true;
  specs.curves[loops[1].front().curve].intervals = 10;
  specs.curves[loops[1].front().curve].hard = true;
  expect_refused(m, specs, cap, "fixed and differ");
  expect_refused(m, specs, cap, "has 12 intervals, 12 in all; inner loop: curve");
  expect_refused(m, specs, cap, "has 10 intervals, 10 in all)");
  // equal fixed counts are met
  specs.curves[loops[1].front().curve].intervals = 12;
  ModelMesh mm;
  auto reports = mesh_surfaces(m, mm, specs, {cap});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].hole_spokes, 12);
  std::vector<NodeId> l2g;
  auto problems = check_valid(mm.extract_quads({{cap, false}}, l2g), false);
  EXPECT_TRUE(problems.empty());
}

}  // namespace
}  // namespace hexloom::surfmesh
