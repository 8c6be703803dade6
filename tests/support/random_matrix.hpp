// Random dense matrices with standard-normal entries, filled column by column in a fixed
// order so that a seed always gives the same matrix.
#pragma once

#include <Eigen/Core>
#include <random>

namespace legik::testing {

inline Eigen::MatrixXd randomMatrix(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

}  // namespace legik::testing
