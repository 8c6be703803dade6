// Support-triangle geometry: signed edge distances, incircle, inset region.
#include "legik/locomotion/support_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace legik {
namespace {

const Triangle2d kTri = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(4.0, 0.0), Eigen::Vector2d(0.5, 3.0)};

Triangle2d reversed(const Triangle2d& t) { return {t[2], t[1], t[0]}; }

TEST(SupportPolygon, MarginSignAndOrientationIndependence) {
  const Eigen::Vector2d inside(1.5, 1.0), outside(3.0, 3.0);
  EXPECT_GT(stabilityMargin(kTri, inside), 0.0);
  EXPECT_LT(stabilityMargin(kTri, outside), 0.0);
  EXPECT_NEAR(stabilityMargin(kTri, inside), stabilityMargin(reversed(kTri), inside), 1e-15);
  EXPECT_NEAR(stabilityMargin(kTri, Eigen::Vector2d(2.0, 0.0)), 0.0, 1e-15);  // on an edge
  // Distance to the x-axis edge is the y coordinate.
  EXPECT_NEAR(edgeDistance(kTri, 0, inside), 1.0, 1e-15);
}

TEST(SupportPolygon, IncenterIsEquidistantAtInradius) {
  const Eigen::Vector2d c = incenter(kTri);
  const double r = inradius(kTri);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(edgeDistance(kTri, i, c), r, 1e-12);
  // r = 2·area / perimeter for the 3-4-5 right triangle is 1.
  const Triangle2d right = {Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), Eigen::Vector2d(0, 3)};
  EXPECT_NEAR(inradius(right), 1.0, 1e-15);
  // No point beats the incenter.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  for (int k = 0; k < 1000; ++k) EXPECT_LE(stabilityMargin(kTri, Eigen::Vector2d(u(rng), u(rng))), r + 1e-12);
}

TEST(SupportPolygon, InsetTriangleIsTheMarginRegion) {
  const double m = 0.4;
  const Triangle2d safe = insetTriangle(kTri, m);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(stabilityMargin(kTri, safe[i]), m, 1e-12);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d p(u(rng), u(rng));
    // Inside the inset triangle ⇔ margin ≥ m.
    EXPECT_EQ(stabilityMargin(safe, p) >= 0.0, stabilityMargin(kTri, p) >= m - 1e-12) << p.transpose();
    const Eigen::Vector2d q = closestPointInTriangle(safe, p);
    EXPECT_GE(stabilityMargin(kTri, q), m - 1e-12);
    EXPECT_LE((q - p).norm(), (safe[k % 3] - p).norm() + 1e-12);  // no farther than a vertex
  }
}

TEST(SupportPolygon, DegenerateTriangleHasNoInterior) {
  const Triangle2d flat = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)};
  EXPECT_EQ(inradius(flat), 0.0);
  EXPECT_TRUE(std::isinf(stabilityMargin(flat, Eigen::Vector2d(1, 1))));
}

}  // namespace
}  // namespace legik
