#include "geometry/best_rotation.h"

#include <Eigen/Dense>

namespace sdm {

glm::dmat3 bestRotation(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b, std::span<const double> w) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i)
    h += (w.empty() ? 1.0 : w[i]) * Eigen::Vector3d(a[i].x, a[i].y, a[i].z) * Eigen::Vector3d(b[i].x, b[i].y, b[i].z).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // A reflection would fit a mirrored set better; the sign keeps the rotation proper.
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  glm::dmat3 out;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) out[c][row] = r(row, c);  // glm is column-major
  return out;
}

}  // namespace sdm
