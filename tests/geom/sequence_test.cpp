// A seeded random sequence of operations; the model must stay valid after every step. Seed 6 found merged
// curves whose alias runs opposite to the representative (loop use directions); 50 more seeds
// (with and without imprint/reflect/scale/intersect) were run once.
#include <gtest/gtest.h>

#include <random>

#include "geom_test_util.hpp"

using namespace hexloom;
using namespace hexloom::geom;
using namespace hexloom::geom::test;

class GeomSequence : public ::testing::TestWithParam<unsigned> {};

TEST_P(GeomSequence, RandomOperationsKeepTheModelValid) {
  std::mt19937 rng(GetParam());
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Model m;
  int ops = 0, errors = 0;
  for (int step = 0; step < 40; ++step) {
    auto vols = m.ids(EntityType::Volume);
    auto pick = [&] { return vols[std::uniform_int_distribution<size_t>(0, vols.size() - 1)(rng)]; };
    int op = vols.size() < 2 ? 0 : std::uniform_int_distribution<int>(0, 13)(rng);
    try {
      switch (op) {
        case 0: {
          int v = (step % 3 == 0) ? m.cylinder(uni(1, 3), uni(0.5, 1.5)) : m.brick(uni(1, 3), uni(1, 3), uni(1, 3));
          m.move({v}, {uni(-2, 2), uni(-2, 2), uni(-2, 2)});
          break;
        }
        case 1: m.rotate({pick()}, uni(-90, 90), Axis::Z); break;
        case 2: m.webcut({pick()}, Plane::axis_plane(Axis(step % 3), uni(-1, 1)), {.imprint = false, .merge = true}); break;
        case 3: {
          int a = pick(), b = pick();
          if (a != b) m.subtract({a}, {b});
          break;
        }
        case 4: {
          int a = pick(), b = pick();
          if (a != b) m.unite({a, b});
          break;
        }
        case 5: m.copy({pick()}); break;
        case 6: m.compress_ids(); break;
        case 7: m.merge_all(); break;
        case 8: m.delete_volumes({pick()}); break;
        case 9: m.move({pick()}, {uni(-1, 1), 0, 0}, {.copy = false, .include_merged = true}); break;
        case 10: m.imprint_all(); break;
        case 11: m.reflect({pick()}, {0, 1, 0}, {}, {.copy = step % 2 == 0, .include_merged = false}); break;
        case 12: m.scale({pick()}, uni(0.8, 1.2), {}); break;
        default: {
          int a = pick(), b = pick();
          if (a != b) m.intersect({a, b}, {.keep = true});
          break;
        }
      }
      ++ops;
    } catch (const GeometryError&) {
      ++errors;  // e.g. subtract removing everything: must leave the model unchanged
    }
    auto problems = check_valid(m);
    for (const auto& p : problems) ADD_FAILURE() << "step " << step << " op " << op << ": " << p;
    if (!problems.empty()) break;
    for (int v : m.ids(EntityType::Volume)) ASSERT_GT(m.volume_measure(v), 0);
  }
  EXPECT_GT(ops, 30);
  RecordProperty("errors", errors);
}
INSTANTIATE_TEST_SUITE_P(Seeds, GeomSequence, ::testing::Values(12345u, 6u, 7u, 201u));
