#pragma once
// Front offset of a surface node (smoothing-notes.md §5, "front offset"): the step t that puts the new
// node at distance h from every incident face plane, by least squares on n_f . t = h with a ridge
// term lambda |t - h n_avg|^2 for flat or two-face configurations.
#include <Eigen/Dense>

#include <vector>

#include "hexloom/core/vec3.hpp"

namespace hexloom::primal::detail {

/// @param normals  unit inward normals of the faces around the node, with area weights `w`.
/// @param h  target distance. @return the offset vector (h * averaged normal when degenerate).
inline Vec3 front_offset(const std::vector<Vec3>& normals, const std::vector<double>& w, double h) {
  Vec3 avg{};
  double wsum = 0;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    avg += normals[i] * w[i];
    wsum += w[i];
  }
  avg = normalized(avg);
  if (!(wsum > 0) || norm(avg) == 0) return {};
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < normals.size(); ++i) {
    Eigen::Vector3d n(normals[i].x, normals[i].y, normals[i].z);
    double wi = w[i] / wsum;
    A += wi * n * n.transpose();
    b += wi * h * n;
  }
  const double lambda = 1e-3;
  Eigen::Vector3d na(avg.x, avg.y, avg.z);
  A += lambda * Eigen::Matrix3d::Identity();
  b += lambda * h * na;
  Eigen::Vector3d t = A.ldlt().solve(b);
  Vec3 r{t[0], t[1], t[2]};
  // Never step more than 2 h (nearly opposite faces make the system stiff) nor backwards.
  double len = norm(r);
  if (!(len > 0) || dot(r, avg) <= 0) return avg * h;
  if (len > 2 * h) r *= 2 * h / len;
  return r;
}

}  // namespace hexloom::primal::detail
