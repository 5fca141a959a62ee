#pragma once
// Shared helpers of the geom tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hexloom/geom/model.hpp"

namespace hexloom::geom::test {

inline double total_area(const Model& m, int v) {
  double a = 0;
  for (int s : m.volume_surfaces(v)) a += m.surface_area(s);
  return a;
}

inline ::testing::AssertionResult rel_near(double got, double want, double rel = 1e-6) {
  if (std::abs(got - want) <= rel * (want == 0 ? 1.0 : std::abs(want))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got << " want " << want << " (rel err "
                                       << std::abs(got - want) / std::abs(want) << ")";
}

inline void expect_valid(const Model& m) {
  auto problems = hexloom::check_valid(m);
  for (const auto& p : problems) ADD_FAILURE() << p;
  EXPECT_TRUE(problems.empty());
}

/// Ellipse perimeter by composite Simpson (4000 panels; exact to ~1e-12 for smooth integrands).
inline double ellipse_perimeter(double a, double b) {
  const int n = 4000;
  auto f = [&](double t) { return std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t)); };
  double h = 2 * M_PI / n, s = f(0) + f(2 * M_PI);
  for (int i = 1; i < n; ++i) s += f(i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

inline std::string tmp_path(const std::string& name) {
  return (std::string(::testing::TempDir()) + "hexloom_geom_" + name);
}

}  // namespace hexloom::geom::test
