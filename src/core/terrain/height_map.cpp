#include "legik/terrain/height_map.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "legik/error.hpp"

namespace legik {

HeightMap::HeightMap(double resolution, const Eigen::Vector2d& origin, int rows, int cols, std::vector<double> heights)
    : resolution_(resolution), origin_(origin), rows_(rows), cols_(cols), heights_(std::move(heights)) {
  std::ostringstream os;
  if (!std::isfinite(resolution) || !(resolution > 0.0)) {
    os << "terrain: resolution must be finite and > 0, got " << resolution;
    throw InvalidArgument(os.str());
  }
  if (!origin.allFinite()) {
    os << "terrain: origin must be finite, got (" << origin.x() << ", " << origin.y() << ")";
    throw InvalidArgument(os.str());
  }
  // Two points per axis at least: a bilinear surface needs a cell.
  if (rows < 2 || cols < 2 || heights_.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols)) {
    os << "terrain: a grid of " << rows << " x " << cols << " needs at least 2 x 2 heights and exactly rows*cols of them, got "
       << heights_.size();
    throw InvalidArgument(os.str());
  }
  for (size_t k = 0; k < heights_.size(); ++k)
    if (!std::isfinite(heights_[k])) {
      os << "terrain: height [" << k / cols << "][" << k % cols << "] must be finite, got " << heights_[k];
      throw InvalidArgument(os.str());
    }
}

double HeightMap::minHeight() const { return empty() ? 0.0 : *std::min_element(heights_.begin(), heights_.end()); }
double HeightMap::maxHeight() const { return empty() ? 0.0 : *std::max_element(heights_.begin(), heights_.end()); }

double HeightMap::height(double x, double y) const {
  if (empty()) return 0.0;
  const double u = (x - origin_.x()) / resolution_, v = (y - origin_.y()) / resolution_;
  if (!(u >= 0.0) || !(v >= 0.0) || u > cols_ - 1 || v > rows_ - 1) return 0.0;  // also NaN
  const int j = std::min(static_cast<int>(u), cols_ - 2), i = std::min(static_cast<int>(v), rows_ - 2);
  const double a = u - j, b = v - i;
  return (1 - b) * ((1 - a) * at(i, j) + a * at(i, j + 1)) + b * ((1 - a) * at(i + 1, j) + a * at(i + 1, j + 1));
}

Eigen::Vector2d HeightMap::gradient(const Eigen::Vector2d& p) const {
  const double d = 0.5 * resolution_;
  return {(height(p.x() + d, p.y()) - height(p.x() - d, p.y())) / (2 * d),
          (height(p.x(), p.y() + d) - height(p.x(), p.y() - d)) / (2 * d)};
}

Eigen::Vector3d HeightMap::normal(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = gradient(p);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

double HeightMap::maxHeightWithin(const Eigen::Vector2d& p, double radius) const {
  double best = height(p);
  if (empty() || !(radius > 0.0)) return best;
  constexpr int kDirections = 16;
  // At most 64 rings: a grid finer than radius/32 is sampled more coarsely than its cells.
  const int rings = static_cast<int>(std::clamp(std::ceil(radius / (0.5 * resolution_)), 1.0, 64.0));
  for (int r = 1; r <= rings; ++r) {
    const double rho = radius * r / rings;
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2.0 * M_PI * k / kDirections;
      best = std::max(best, height(p.x() + rho * std::cos(a), p.y() + rho * std::sin(a)));
    }
  }
  return best;
}

}  // namespace legik
