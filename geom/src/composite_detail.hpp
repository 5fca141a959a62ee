#pragma once
// Internal: evaluation of composite curves for the Model queries (composite.cpp).
#include <cstddef>
#include <vector>

#include "model_impl.hpp"

namespace hexloom::geom {

/// Loops of a real face as OCCT has them (no composite curve collapsed). model.cpp.
std::vector<std::vector<CurveUse>> raw_surface_loops(const Model::Impl& m, int s);

namespace detail {
/// The point of a composite curve at arc length s: member, its index in the chain, its own parameter, the point and
/// the unit tangent in the composite's direction.
struct CompositePoint {
  int member = 0;
  std::size_t index = 0;
  double t = 0;
  Vec3 point, tangent;
};
CompositePoint cc_locate(const Model::Impl& m, const CompositeCurve& cc, double s);
/// Closest point of a composite curve; u is the composite's arc-length parameter.
Projection cc_project(const Model& model, const CompositeCurve& cc, const Vec3& p);
}  // namespace detail

}  // namespace hexloom::geom
