// Planar geometry of a support triangle (the xy projection of three stance feet), for the
// static-stability test of the crawl: the COG projection must lie inside the triangle, at
// least a margin away from every edge.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>

namespace legik {

// Three points in the floor plane (world x, y), in any orientation (clockwise or not).
using Triangle2d = std::array<Eigen::Vector2d, 3>;

// Twice the signed area (positive when the vertices run counter-clockwise).
double twiceSignedArea(const Triangle2d& tri);

// Signed distance from p to the line of edge (i, i+1 mod 3): positive on the triangle's inner
// side. Precondition: the triangle is not degenerate (twiceSignedArea ≠ 0).
double edgeDistance(const Triangle2d& tri, int i, const Eigen::Vector2d& p);

// The stability margin of p: min over the three edges of edgeDistance; positive inside, zero
// on the boundary, negative outside. −infinity for a degenerate triangle (no interior).
double stabilityMargin(const Triangle2d& tri, const Eigen::Vector2d& p);

// Radius of the inscribed circle, 2·area / perimeter: the largest stability margin any point
// of the triangle can have (0 for a degenerate triangle).
double inradius(const Triangle2d& tri);

// Centre of the inscribed circle, (a·A + b·B + c·C) / (a + b + c) with a = |BC| etc.: the point
// that reaches the inradius. Precondition: the triangle has a positive perimeter.
Eigen::Vector2d incenter(const Triangle2d& tri);

// The region { p : stabilityMargin(p) ≥ margin } is the triangle shrunk about its incenter by
// (1 − margin / inradius); returns it. Precondition: 0 ≤ margin ≤ inradius(tri), inradius > 0.
Triangle2d insetTriangle(const Triangle2d& tri, double margin);

// The point of the (closed, non-degenerate) triangle closest to p: p itself when inside.
Eigen::Vector2d closestPointInTriangle(const Triangle2d& tri, const Eigen::Vector2d& p);

}  // namespace legik
