// Planar geometry of a support region: the convex hull of the stance feet's xy projections (a
// polygon with three or more feet, a segment with two in line, a point with one), for the
// balance tests and plans of every gait: the COG (static plans) or the ZMP (dynamic plans) must
// lie inside it, at least a margin away from its boundary.
//
// Everything is in fixed-capacity storage (kMaxSupportVertices), so the control tick builds and
// queries support regions without allocating.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>
#include <span>

#include "legik/locomotion/legs.hpp"

namespace legik {

// Up to two flat feet of eight sole points, or eight point feet.
inline constexpr int kMaxSupportVertices = 16;

// Each leg's sole outline in its foot frame's xy (GroundContact::sole's), empty for a point foot.
using SoleOutlines = std::array<FixedVector<Eigen::Vector2d, GroundContact::kMaxSolePoints>, kMaxLegs>;
SoleOutlines soleOutlines(std::span<const GroundContact> contacts);

// A convex region of the floor plane (world x, y): the vertices of its boundary in
// counter-clockwise order without repeated or collinear vertices, or a segment (2 vertices),
// a point (1) or nothing (0).
class SupportPolygon {
 public:
  SupportPolygon() = default;
  // The convex hull of `points` (Andrew's monotone chain). Points closer than 1e-12 m and
  // vertices on a straight edge are dropped; up to kMaxSupportVertices points are read.
  static SupportPolygon hull(std::span<const Eigen::Vector2d> points);
  // The hull of the xy of the feet in `legs` (or of all `feet`).
  static SupportPolygon ofFeet(const FootPositions& feet, LegSet legs);
  static SupportPolygon ofFeet(const FootPositions& feet) { return ofFeet(feet, LegSet::all(feet.size())); }
  // With flat feet: each flat leg of `legs` gives its sole's points, turned by `yaw` about z
  // (level soles facing the heading) around its foot; a point foot its position.
  static SupportPolygon ofFeet(const FootPositions& feet, LegSet legs, const SoleOutlines& soles, double yaw);

  int size() const { return vertices_.size(); }
  bool empty() const { return vertices_.empty(); }
  // A polygon with area: three or more vertices.
  bool hasArea() const { return vertices_.size() >= 3; }
  const Eigen::Vector2d& vertex(int i) const { return vertices_[i]; }
  const FixedVector<Eigen::Vector2d, kMaxSupportVertices>& vertices() const { return vertices_; }

  // Twice the area (0 for a segment or a point).
  double twiceArea() const;
  // The stability margin of p: the signed distance from p to the boundary, positive inside
  // (for a polygon with area, min over the edges of the distance to the edge's line on its
  // inner side); for a segment or a point, minus the distance to it (nothing is strictly
  // inside); −infinity when empty.
  double margin(const Eigen::Vector2d& p) const;
  // The point of the region nearest p (p itself when inside). Precondition: not empty.
  Eigen::Vector2d closestPoint(const Eigen::Vector2d& p) const;
  // The largest margin a point of the region can have (the radius of the largest inscribed
  // circle, the inradius of a triangle) and a point that has it (for a triangle its incenter;
  // for a segment its midpoint, for a point itself, both with radius 0). Precondition: not empty.
  double inradius() const;
  Eigen::Vector2d centre() const;
  // The region { p : margin(p) ≥ m } for 0 ≤ m ≤ inradius() of a polygon with area (the edges
  // moved inward by m); a segment shortened by m at both ends (at most to its midpoint); a
  // point unchanged.
  SupportPolygon inset(double m) const;

 private:
  FixedVector<Eigen::Vector2d, kMaxSupportVertices> vertices_;
};

// The point where the COG (or ZMP) rests while the region supports the robot: the point of the
// margin-safe region (inset(margin)) nearest `previous`, moved toward the region's centre() by
// `centering` ∈ [0, 1]. Both lie in the convex safe region, so the result keeps the margin.
// Precondition: not empty, margin ≤ inradius() (a segment: margin ≤ half its length).
Eigen::Vector2d holdPoint(const SupportPolygon& region, const Eigen::Vector2d& previous, double margin,
                          double centering);

}  // namespace legik
