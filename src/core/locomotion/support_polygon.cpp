#include "legik/locomotion/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace legik {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d closestPointOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + u * ab;
}

}  // namespace

double twiceSignedArea(const Triangle2d& tri) { return cross(tri[1] - tri[0], tri[2] - tri[0]); }

double edgeDistance(const Triangle2d& tri, int i, const Eigen::Vector2d& p) {
  const Eigen::Vector2d& a = tri[i];
  const Eigen::Vector2d& b = tri[(i + 1) % 3];
  // cross(b − a, p − a) / |b − a| is the distance to the left of a→b; the interior is on the left
  // for a counter-clockwise triangle, on the right otherwise.
  const double orientation = twiceSignedArea(tri) >= 0.0 ? 1.0 : -1.0;
  return orientation * cross(b - a, p - a) / (b - a).norm();
}

double stabilityMargin(const Triangle2d& tri, const Eigen::Vector2d& p) {
  if (twiceSignedArea(tri) == 0.0) return -std::numeric_limits<double>::infinity();
  return std::min({edgeDistance(tri, 0, p), edgeDistance(tri, 1, p), edgeDistance(tri, 2, p)});
}

double inradius(const Triangle2d& tri) {
  const double perimeter =
      (tri[1] - tri[0]).norm() + (tri[2] - tri[1]).norm() + (tri[0] - tri[2]).norm();
  if (perimeter == 0.0) return 0.0;
  return std::abs(twiceSignedArea(tri)) / perimeter;
}

Eigen::Vector2d incenter(const Triangle2d& tri) {
  // Side lengths opposite each vertex weight that vertex.
  const double a = (tri[2] - tri[1]).norm();
  const double b = (tri[0] - tri[2]).norm();
  const double c = (tri[1] - tri[0]).norm();
  return (a * tri[0] + b * tri[1] + c * tri[2]) / (a + b + c);
}

Triangle2d insetTriangle(const Triangle2d& tri, double margin) {
  // Each edge moves inward by `margin` and the inscribed circle shrinks by the same amount, so
  // the inset triangle is the homothety of ratio (r − margin)/r centred at the incenter.
  const Eigen::Vector2d center = incenter(tri);
  const double scale = 1.0 - margin / inradius(tri);
  Triangle2d out;
  for (int i = 0; i < 3; ++i) out[i] = center + scale * (tri[i] - center);
  return out;
}

Eigen::Vector2d closestPointInTriangle(const Triangle2d& tri, const Eigen::Vector2d& p) {
  if (stabilityMargin(tri, p) >= 0.0) return p;
  Eigen::Vector2d best = closestPointOnSegment(tri[0], tri[1], p);
  for (int i = 1; i < 3; ++i) {
    const Eigen::Vector2d q = closestPointOnSegment(tri[i], tri[(i + 1) % 3], p);
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

}  // namespace legik
