#pragma once
// Principal modes of a set of aligned shapes around their mean (PCA over the 3V coordinates),
// computed from the n x n Gram matrix of the centred shapes: n inputs cost n^2 dot products of
// length 3V and an n x n eigenproblem, never a 3V x 3V covariance.
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace sdm {

struct ShapeMode {
  std::vector<glm::dvec3> direction;  // one per vertex; unit length over all 3V coordinates
  double variance = 0.0;              // of the inputs' coefficients along it (divided by n - 1)
  double varianceShare = 0.0;         // variance / total variance
  double stdDev() const;              // sqrt(variance)
};

struct ShapeModes {
  std::vector<ShapeMode> modes;                   // largest variance first
  std::vector<std::vector<double>> coefficients;  // [input][mode], in units of the mode's std dev
  double totalVariance = 0.0;                     // sum of the squared distances to the mean / (n - 1)
};

/// The first `count` modes (count <= shapes - 1). Input i is mean + sum over k of
/// coefficients[i][k] * stdDev_k * direction_k, exactly when count = shapes - 1. A mode below
/// tuning::kMinModeVarianceShare of the total has a zero direction, variance 0 and coefficients 0.
ShapeModes principalModes(std::span<const std::vector<glm::dvec3>> shapes, std::span<const glm::dvec3> mean,
                          std::size_t count);

}  // namespace sdm
