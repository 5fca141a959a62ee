// Scheme circle (CUBIT's O-grid for faces bounded by one loop): counts, the boundary, quality on a disk,
// closed even volume surfaces with circle caps (including the parity constraint of interval matching),
// loop counts moved to multiples of 4 (square centre patch) unless fixed counts forbid it (then a
// warning), a spherical cap, and the refusals (holes, periodic faces, odd fixed intervals).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numbers>
#include <set>
#include <string>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/surfmesh/curve_mesher.hpp"
#include "hexloom/surfmesh/interval_matching.hpp"
#include "hexloom/surfmesh/surface_mesher.hpp"
#include "hexloom/surfmesh/surface_quality.hpp"
#include "test_util.hpp"

namespace hexloom::surfmesh {
namespace {

/// Boundary intervals of a surface: the sum over its loop's curves (sphere seams are not boundaries).
int loop_intervals(const geom::Model& m, const ModelMesh& mm, int s) {
  int n = 0;
  const auto loops = m.surface_loops(s);
  for (const auto& cu : loops[0])
    if (!m.curve_is_seam(cu.curve)) n += curve_intervals(mm, cu.curve);
  return n;
}

/// Warnings logged while alive.
struct WarningCapture {
  std::vector<std::string> warnings;
  log::Sink old;
  WarningCapture()
      : old(log::set_sink([this](log::Level l, std::string_view, std::string_view msg) {
          if (l == log::Level::Warning) warnings.emplace_back(msg);
        })) {}
  ~WarningCapture() { log::set_sink(old); }
  /// Warnings containing every one of `parts`.
  std::size_t count(const std::vector<std::string>& parts) const {
    return std::count_if(warnings.begin(), warnings.end(), [&](const std::string& w) {
      return std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return w.find(p) != std::string::npos; });
    });
  }
};

/// Everything a circle mesh of surface s must satisfy whatever its size: the report's layout adds up,
/// the mesh is valid, its open boundary is exactly the curve mesh of its loop, the four patch corners
/// are its only irregular nodes and every node is on the surface. With `square` (counts not fixed by
/// the user) the loop count is a multiple of 4 and the centre patch is square.
void expect_circle_mesh(const geom::Model& m, const ModelMesh& mm, const SurfaceMeshReport& r, bool square = true) {
  const int s = r.surface;
  SCOPED_TRACE("surface " + std::to_string(s));
  EXPECT_EQ(r.scheme_used, Scheme::Circle);
  const int N = loop_intervals(m, mm, s);
  EXPECT_EQ(N % 2, 0);
  EXPECT_GE(N, 4);
  EXPECT_EQ(2 * (r.circle_a + r.circle_b), N);
  EXPECT_TRUE(r.circle_a == r.circle_b || r.circle_a == r.circle_b + 1) << r.circle_a << " x " << r.circle_b;
  if (square) {
    EXPECT_EQ(N % 4, 0) << "N " << N;
    EXPECT_EQ(r.circle_a, r.circle_b);
  }
  EXPECT_GE(r.circle_rings, 1);
  EXPECT_EQ(r.quads, static_cast<std::size_t>(r.circle_a * r.circle_b + N * r.circle_rings));
  EXPECT_EQ(mm.surface_quads.at(s).size(), r.quads);
  std::vector<int> curves;
  const auto loops = m.surface_loops(s);
  for (const auto& cu : loops[0])
    if (!m.curve_is_seam(cu.curve)) curves.push_back(cu.curve);
  test::expect_bounded_by_curves(mm, s, curves, "circle mesh");
  test::expect_on_surface_uninverted(m, mm, s, 4);  // irregular: the patch corners (valence 3)
}

MeshSpecs circle_specs(const std::vector<int>& surfaces, double size) {
  MeshSpecs specs = test::scheme_specs(surfaces, Scheme::Circle);
  specs.default_size = size;
  return specs;
}

TEST(SurfMeshCircle, SchemeNameParses) { test::expect_scheme_name(Scheme::Circle, "circle"); }

// A planar disk of radius 5 (the top of a cylinder) at sizes r/2.5, r/5, r/10: an O-grid with the
// counts above, and at r/5 min scaled Jacobian >= 0.5, mean >= 0.85.
TEST(SurfMeshCircle, PlanarDiskIsAnOGridOfGoodQuads) {
  const double r = 5;
  for (double size : {r / 2.5, r / 5, r / 10}) {
    SCOPED_TRACE("size " + std::to_string(size));
    geom::Model m;
    m.cylinder(2, r);
    ASSERT_EQ(m.surface_kind(1), geom::SurfaceKind::Plane);
    ModelMesh mm;
    auto reports = test::mesh_alone(m, mm, 1, Scheme::Circle, size);
    ASSERT_EQ(reports.size(), 1u);
    expect_circle_mesh(m, mm, reports[0]);
    SurfaceQuality q = surface_quality(m, mm, 1);
    std::cout << "disk r " << r << " size " << size << ": " << to_string(reports[0]) << ", min shape " << q.min_shape
              << "\n";
    EXPECT_GE(q.min_scaled_jacobian, 0.5);
    EXPECT_GE(q.mean_scaled_jacobian, 0.85);
    // the rings grow with the radial distance over the size
    if (size <= r / 10) {
      EXPECT_GE(reports[0].circle_rings, 2);
    }
  }
}

// Cylinder caps with circle and the side mapped (auto): the volume's surface closes, even, outward and
// watertight, with multiples of 4 on the caps (both residues mod 8 among the sizes: 3x3 odd patches
// and 4x4 even ones); sizes 0.9, 0.7 and 0.5 ask for N = 14, 18 and 26 (2 mod 4), which must move.
TEST(SurfMeshCircle, CylinderCapsCloseWithAMappedSide) {
  std::set<int> residues;
  for (double size : {1.0, 0.9, 0.75, 0.7, 0.6, 0.5}) {
    SCOPED_TRACE("size " + std::to_string(size));
    geom::Model m;
    const int v = m.cylinder(4, 2);
    const std::vector<int> caps = test::plane_faces(m, v);
    ASSERT_EQ(caps.size(), 2u);
    ModelMesh mm;
    auto reports = mesh_volume_surfaces(m, mm, test::volume_specs(v, size, caps, Scheme::Circle), {v});
    ASSERT_EQ(reports.size(), 3u);
    for (const auto& r : reports) {
      std::cout << "cylinder size " << size << " " << to_string(r) << "\n";
      if (std::find(caps.begin(), caps.end(), r.surface) != caps.end()) {
        expect_circle_mesh(m, mm, r);
        residues.insert(loop_intervals(m, mm, r.surface) % 8);
        // the nearest multiple of 4 to the size's count 4 pi / size
        EXPECT_LE(std::abs(loop_intervals(m, mm, r.surface) - 4 * std::numbers::pi / size), 2.0 + 1e-9);
      } else {
        EXPECT_EQ(r.scheme_used, Scheme::Map);
      }
    }
    test::expect_done_when(m, mm, v);
  }
  EXPECT_EQ(residues, (std::set<int>{0, 4}));
}

// One circle cap and one paved cap on a quarter torus: the mapped torus face gives both caps the same
// count N, and circle (odd iff N = 4 mod 8) plus pave (parity of N/2) is even only for N = 0 mod 8.
// Size 0.785 asks for N = 12 on the radius 1.5 circles; interval matching must move it.
TEST(SurfMeshCircle, IntervalMatchingKeepsTheVolumeEvenWithOneCircleCap) {
  geom::Model m;
  const int t = test::quarter_torus(m);
  const std::vector<int> caps = test::plane_faces(m, t);
  ASSERT_EQ(caps.size(), 2u);
  ModelMesh mm;
  MeshSpecs specs = test::volume_specs(t, 2 * std::numbers::pi * 1.5 / 12, {caps[0]}, Scheme::Circle);
  specs.surfaces[caps[1]].scheme = Scheme::Pave;
  auto reports = mesh_volume_surfaces(m, mm, specs, {t});
  for (const auto& r : reports) {
    std::cout << "quarter torus " << to_string(r) << "\n";
    if (r.surface == caps[0]) expect_circle_mesh(m, mm, r);
  }
  EXPECT_EQ(loop_intervals(m, mm, caps[0]) % 8, 0);
  EXPECT_EQ(loop_intervals(m, mm, caps[1]), loop_intervals(m, mm, caps[0]));
  test::expect_done_when(m, mm, t);
}

// Both caps of the quarter torus with circle (the shape of examples/shapes/quarter_torus_circle.jou).
TEST(SurfMeshCircle, QuarterTorusCapsWithCircleCloseEven) {
  for (double size : {0.75, 0.5}) {
    SCOPED_TRACE("size " + std::to_string(size));
    geom::Model m;
    const int t = test::quarter_torus(m);
    const std::vector<int> caps = test::plane_faces(m, t);
    ASSERT_EQ(caps.size(), 2u);
    ModelMesh mm;
    auto reports = mesh_volume_surfaces(m, mm, test::volume_specs(t, size, caps, Scheme::Circle), {t});
    for (const auto& r : reports) {
      std::cout << "quarter torus size " << size << " " << to_string(r) << "\n";
      if (std::find(caps.begin(), caps.end(), r.surface) != caps.end()) {
        expect_circle_mesh(m, mm, r);
        EXPECT_GE(r.min_scaled_jacobian, 0.5);
      }
    }
    test::expect_done_when(m, mm, t);
  }
}

// A spherical cap bounded by one circle (the dome of a hemisphere) takes scheme circle too; with the
// flat disk also circle the hemisphere closes even.
TEST(SurfMeshCircle, HemisphereDomeAndDiskWithCircle) {
  geom::Model m;
  geom::SphereOptions o;
  o.z = 1;
  const int v = m.sphere(3, o);
  std::vector<int> faces = m.volume_surfaces(v);
  ASSERT_EQ(faces.size(), 2u);
  ModelMesh mm;
  auto reports = mesh_volume_surfaces(m, mm, test::volume_specs(v, 0.6, faces, Scheme::Circle), {v});
  ASSERT_EQ(reports.size(), 2u);
  for (const auto& r : reports) {
    std::cout << "hemisphere " << (m.surface_kind(r.surface) == geom::SurfaceKind::Plane ? "disk " : "dome ")
              << to_string(r) << "\n";
    expect_circle_mesh(m, mm, r);
    EXPECT_GE(r.min_scaled_jacobian, 0.5);
  }
  test::expect_done_when(m, mm, v);
}

// Other single-loop faces: an elliptic cap (3:1) and the four-sided faces of a brick (patch corners at
// the face's corners). Valid O-grids with the same counts and nothing inverted; the square patch makes
// poor quads on elongated faces (measured: min scaled Jacobian 0.41 on the ellipse, 0.20 on a 10 x 2 face).
TEST(SurfMeshCircle, EllipticCapAndRectangularFaces) {
  {
    geom::Model m;
    const int v = m.cylinder(2, 3, 1);
    ModelMesh mm;
    auto reports = test::mesh_alone(m, mm, 1, Scheme::Circle, 0.3);
    ASSERT_EQ(reports.size(), 1u);
    expect_circle_mesh(m, mm, reports[0]);
    std::cout << "ellipse 3 x 1 " << to_string(reports[0]) << "\n";
    EXPECT_GT(reports[0].min_scaled_jacobian, 0.3);
    (void)v;
  }
  geom::Model m;
  const int v = m.brick(10, 4, 2);
  ModelMesh mm;
  auto reports = mesh_volume_surfaces(m, mm, test::volume_specs(v, 0.5, m.volume_surfaces(v), Scheme::Circle), {v});
  ASSERT_EQ(reports.size(), 6u);
  for (const auto& r : reports) {
    std::cout << "brick 10 x 4 x 2 " << to_string(r) << "\n";
    expect_circle_mesh(m, mm, r);  // valid, nothing inverted (a 5:1 face makes poor O-grid quads)
  }
  test::expect_done_when(m, mm, v);
}

// The solver's circle parity on its own: N = 12 gives a 3 x 3 patch, 9 + 12 rings quads, odd. With
// the volume's other quads even (constant 0) the target 12 must move to 10 or 14 (3 x 2 or 4 x 3 patch: even); with an odd constant 12 stays.
// (Loops with the default multiple 2; multiples of 4 below.)
TEST(SurfMeshCircle, SolverCircleParityBit) {
  for (int constant : {0, 1}) {
    IntervalProblem P;
    P.curves[1] = CurveTarget{1, 12.0, false, 1};
    P.even_loops.push_back({5, 0, {1}, 4});
    IntervalProblem::VolumeParity vp;
    vp.volume = 1;
    vp.circle_loops.push_back({5, 0});
    vp.constant = constant;
    P.parities.push_back(vp);
    const int n = solve_intervals(P).at(1);
    const int k = n / 2, a = (k + 1) / 2, b = k - a;
    EXPECT_EQ(n % 2, 0);
    EXPECT_EQ((a * b + constant) % 2, 0) << "N " << n;
    if (constant == 1) {
      EXPECT_EQ(n, 12);
    } else {
      EXPECT_EQ(std::abs(n - 12), 2);
    }
  }
}

// A loop that prefers a multiple of 4: a target of 10 goes to 8 (2 x 2 patch, even) or 12 (3 x 3, odd),
// whichever the volume parity allows; a target of 12 with an even rest must leave 12 for 8 or 16
// (the multiples of 4 with an even patch), not for 10 or 14.
TEST(SurfMeshCircle, SolverPrefersMultiplesOfFour) {
  struct Case { double target; int constant; std::set<int> allowed; };
  for (const Case& c : {Case{10, 0, {8}}, Case{10, 1, {12}}, Case{12, 0, {8, 16}}, Case{12, 1, {12}}, Case{13.6, 0, {16}}}) {
    SCOPED_TRACE("target " + std::to_string(c.target) + " constant " + std::to_string(c.constant));
    IntervalProblem P;
    P.curves[1] = CurveTarget{1, c.target, false, 1};
    IntervalProblem::EvenLoop e{5, 0, {1}, 4};
    e.multiple = 4;
    P.even_loops.push_back(e);
    IntervalProblem::VolumeParity vp;
    vp.volume = 1;
    vp.circle_loops.push_back({5, 0});
    vp.constant = c.constant;
    P.parities.push_back(vp);
    const int n = solve_intervals(P).at(1);
    EXPECT_TRUE(c.allowed.count(n)) << "N " << n;
    const int k = n / 2, a = (k + 1) / 2, b = k - a;
    EXPECT_EQ((a * b + c.constant) % 2, 0) << "N " << n;
  }
}

// Relaxation is per loop: loop A (curve 1 fixed at 14, all fixed: multiple 2) is matched to loop B
// (curve 2, soft), so B cannot reach a multiple of 4 and is relaxed; loop C (curve 3, soft 10, on
// its own) keeps its multiple of 4. With C fixed at an odd 9 no relaxation helps, and the error still
// names C's surface.
TEST(SurfMeshCircle, SolverRelaxesOnlyTheLoopsThatCannotBeMultiplesOfFour) {
  IntervalProblem P;
  P.curves[1] = CurveTarget{1, 14.0, true, 1};
  P.curves[2] = CurveTarget{2, 15.0, false, 1};
  P.curves[3] = CurveTarget{3, 10.3, false, 1};
  P.even_loops.push_back({5, 0, {1}, 4});
  IntervalProblem::EvenLoop b{6, 0, {2}, 4}, c{7, 0, {3}, 4};
  b.multiple = c.multiple = 4;
  P.even_loops.push_back(b);
  P.even_loops.push_back(c);
  P.equalities.push_back({8, {1}, {2}});
  const auto n = solve_intervals(P);
  EXPECT_EQ(n.at(1), 14);
  EXPECT_EQ(n.at(2), 14);
  EXPECT_EQ(n.at(3), 12);
  P.curves[3] = CurveTarget{3, 9.0, true, 1};
  try {
    solve_intervals(P);
    ADD_FAILURE() << "expected an IntervalMatchingError";
  } catch (const IntervalMatchingError& e) {
    EXPECT_EQ(e.surface, 7) << e.what();
  }
}

// Counts from sizes move to multiples of 4, a user's soft count too; a hard 14 (2 mod 4) on one
// cap's circle is kept, the other cap follows it through the mapped side, both still mesh (4 x 3
// patch) and a warning names each surface and the weave.
TEST(SurfMeshCircle, FixedTwoModFourCountMeshesAndWarns) {
  for (bool hard : {false, true}) {
    SCOPED_TRACE(hard ? "hard 14" : "soft 14");
    geom::Model m;
    const int v = m.cylinder(4, 2);
    const int curve = m.surface_loops(1)[0][0].curve;
    MeshSpecs specs = circle_specs({1, 2}, 0.5);
    specs.curves[curve].intervals = 14;
    specs.curves[curve].hard = hard;
    ModelMesh mm;
    WarningCapture w;
    auto reports = mesh_volume_surfaces(m, mm, specs, {v});
    for (const auto& r : reports) {
      if (r.scheme_used != Scheme::Circle) continue;
      const int N = loop_intervals(m, mm, r.surface);
      expect_circle_mesh(m, mm, r, !hard);
      const std::string s = "circle surface " + std::to_string(r.surface) + ":";
      if (hard) {
        EXPECT_EQ(N, 14);
        EXPECT_EQ(r.circle_a, 4);
        EXPECT_EQ(r.circle_b, 3);
        EXPECT_EQ(w.count({s, "whisker weave", "may stall", "multiple of 4"}), 1u) << (w.warnings.empty() ? "" : w.warnings[0]);
      } else {
        EXPECT_TRUE(N == 12 || N == 16) << N;
        EXPECT_EQ(w.count({s}), 0u);
      }
    }
    EXPECT_EQ(w.count({"circle surface 1:", "the interval counts of its curves are fixed"}), hard ? 1u : 0u);
    EXPECT_EQ(w.count({"circle surface 2:", "interval matching allow no multiple of 4"}), hard ? 1u : 0u);
    test::expect_done_when(m, mm, v);
  }
}

/// `scheme circle` on surface s is refused with a MeshError naming the surface and containing `why`;
/// nothing is meshed.
void expect_refused(const geom::Model& m, int s, const std::string& why) {
  test::expect_scheme_refused(m, circle_specs({s}, 1.0), s, "circle", why);
}

TEST(SurfMeshCircle, FacesWithHolesAndPeriodicFacesAreRefused) {
  geom::Model m;
  const int b = m.brick(10, 10, 4);
  const int c = m.cylinder(6, 2);
  const int v = m.subtract({c}, {b}).front();
  int holed = 0, side = 0;
  for (int s : m.volume_surfaces(v)) {
    if (m.surface_loops(s).size() > 1) {
      expect_refused(m, s, "2 boundary loops (holes)");
      ++holed;
    } else if (m.surface_kind(s) == geom::SurfaceKind::Cylinder) {
      expect_refused(m, s, "seam");
      ++side;
    }
  }
  EXPECT_EQ(holed, 2);
  EXPECT_EQ(side, 1);
  geom::Model ball;
  ball.sphere(3);
  expect_refused(ball, 1, "whole sphere");
}

// A hard odd (or too small) count on the circle of a cap: a MeshError naming the surface and the curve,
// from mesh surface and from mesh volume; an even hard count is kept.
TEST(SurfMeshCircle, FixedOddIntervalsAreRefusedNamingSurfaceAndCurve) {
  for (int n : {7, 2, 16}) {
    SCOPED_TRACE("interval " + std::to_string(n));
    geom::Model m;
    const int v = m.cylinder(4, 2);
    const int cap = 1;
    ASSERT_EQ(m.surface_kind(cap), geom::SurfaceKind::Plane);
    ASSERT_EQ(m.surface_loops(cap).size(), 1u);
    ASSERT_EQ(m.surface_loops(cap)[0].size(), 1u);
    const int curve = m.surface_loops(cap)[0][0].curve;
    MeshSpecs specs = circle_specs({cap}, 0.5);
    specs.curves[curve].intervals = n;
    specs.curves[curve].hard = true;
    for (bool volume : {false, true}) {
      ModelMesh mm;
      if (n % 2 == 0 && n >= 4) {
        auto reports = volume ? mesh_volume_surfaces(m, mm, specs, {v}) : mesh_surfaces(m, mm, specs, {cap});
        EXPECT_EQ(curve_intervals(mm, curve), n);
        for (const auto& r : reports)
          if (r.surface == cap) expect_circle_mesh(m, mm, r);
        if (volume) test::expect_done_when(m, mm, v);
        continue;
      }
      try {
        if (volume) mesh_volume_surfaces(m, mm, specs, {v});
        else mesh_surfaces(m, mm, specs, {cap});
        ADD_FAILURE() << "expected a MeshError";
      } catch (const MeshError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("circle surface " + std::to_string(cap) + ":"), std::string::npos) << w;
        EXPECT_NE(w.find("curve " + std::to_string(curve) + " has " + std::to_string(n) + " intervals"),
                  std::string::npos)
            << w;
        EXPECT_NE(w.find("even"), std::string::npos) << w;
      }
      EXPECT_TRUE(mm.surface_quads.empty());
    }
  }
}

// Auto does not pick circle: a disk stays paved.
TEST(SurfMeshCircle, AutoSchemeIsUnchanged) {
  geom::Model m;
  m.cylinder(2, 5);
  EXPECT_NE(auto_scheme(m, {}, 1), Scheme::Circle);
  ModelMesh mm;
  auto reports = test::mesh_alone(m, mm, 1, Scheme::Auto, 1.0);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NE(reports[0].scheme_used, Scheme::Circle);
  std::vector<NodeId> l2g;
  EXPECT_TRUE(check_valid(mm.extract_quads({{1, false}}, l2g), false).empty());
}

}  // namespace
}  // namespace hexloom::surfmesh
