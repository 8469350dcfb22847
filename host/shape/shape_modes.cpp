#include "shape/shape_modes.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "core/tuning.h"

namespace sdm {

double ShapeMode::stdDev() const {
  return std::sqrt(variance);
}

ShapeModes principalModes(std::span<const std::vector<glm::dvec3>> shapes, std::span<const glm::dvec3> mean,
                          std::size_t count) {
  const std::size_t n = shapes.size();
  if (count > 0 && count >= n) throw std::invalid_argument("principalModes: more modes than inputs - 1");
  ShapeModes result;
  result.coefficients.assign(n, std::vector<double>(count, 0.0));
  if (n < 2) return result;
  const Eigen::Index coordinates = Eigen::Index(mean.size()) * 3;

  // One column per input: its displacement from the mean.
  Eigen::MatrixXd centred(coordinates, Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t v = 0; v < mean.size(); ++v) {
      const glm::dvec3 d = shapes[i][v] - mean[v];
      centred.block<3, 1>(Eigen::Index(3 * v), Eigen::Index(i)) = Eigen::Vector3d(d.x, d.y, d.z);
    }
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(n));
  gram.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
  gram.triangularView<Eigen::StrictlyUpper>() = gram.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  if (eigen.info() != Eigen::Success)
    throw std::runtime_error("principalModes: the eigensolver did not converge");

  const double total = gram.trace();
  result.totalVariance = total / double(n - 1);
  // The directions, one column each: D u / sqrt(eigenvalue) for each mode above the noise floor.
  Eigen::MatrixXd directions = Eigen::MatrixXd::Zero(coordinates, Eigen::Index(count));
  std::vector<double> eigenvalues(count, 0.0);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Index column = Eigen::Index(n - 1 - k);  // eigenvalues come in increasing order
    const double eigenvalue = eigen.eigenvalues()(column);
    if (!(total > 0.0) || !(eigenvalue > tuning::kMinModeVarianceShare * total)) continue;
    Eigen::VectorXd u = eigen.eigenvectors().col(column);
    Eigen::Index largest = 0;
    u.cwiseAbs().maxCoeff(&largest);
    if (u(largest) < 0.0) u = -u;  // an eigenvector's sign is arbitrary; this one is repeatable
    eigenvalues[k] = eigenvalue;
    directions.col(Eigen::Index(k)) = centred * u / std::sqrt(eigenvalue);
    // A small mode's direction carries the Gram matrix's rounding of the large ones (relative
    // error eps * largest / its eigenvalue): orthogonalizing against them removes it.
    for (std::size_t j = 0; j < k; ++j)
      if (eigenvalues[j] > 0.0)
        directions.col(Eigen::Index(k)) -=
            directions.col(Eigen::Index(j)).dot(directions.col(Eigen::Index(k))) *
            directions.col(Eigen::Index(j));
    directions.col(Eigen::Index(k)).normalize();
  }
  // Each input's coordinate along each direction.
  const Eigen::MatrixXd projections = centred.transpose() * directions;
  for (std::size_t k = 0; k < count; ++k) {
    ShapeMode mode;
    mode.direction.assign(mean.size(), glm::dvec3(0.0));
    if (eigenvalues[k] > 0.0) {
      const auto direction = directions.col(Eigen::Index(k));
      for (std::size_t v = 0; v < mean.size(); ++v)
        mode.direction[v] = {direction(Eigen::Index(3 * v)), direction(Eigen::Index(3 * v + 1)),
                             direction(Eigen::Index(3 * v + 2))};
      mode.variance = eigenvalues[k] / double(n - 1);
      mode.varianceShare = eigenvalues[k] / total;
      for (std::size_t i = 0; i < n; ++i)
        result.coefficients[i][k] = projections(Eigen::Index(i), Eigen::Index(k)) / mode.stdDev();
    }
    result.modes.push_back(std::move(mode));
  }
  return result;
}

}  // namespace sdm
