#include "legik/locomotion/support_polygon.hpp"

#include <Eigen/Geometry>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace legik {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d closestPointOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + u * ab;
}

// Edge i of a counter-clockwise polygon as the half-plane n·x ≤ b, n the unit outward normal.
struct HalfPlane {
  Eigen::Vector2d n;
  double b;
};

HalfPlane edgeHalfPlane(const SupportPolygon& poly, int i) {
  const Eigen::Vector2d& a = poly.vertex(i);
  const Eigen::Vector2d& c = poly.vertex((i + 1) % poly.size());
  const Eigen::Vector2d d = (c - a).normalized();
  const Eigen::Vector2d n(d.y(), -d.x());  // right of a→c: outward for a counter-clockwise polygon
  return {n, n.dot(a)};
}

// Squared-area tolerance below which three points count as collinear (m²): far below any foot
// spacing, far above round-off of metre-sized coordinates.
constexpr double kCollinear = 1e-18;
constexpr double kSamePoint = 1e-12;

}  // namespace

SupportPolygon SupportPolygon::hull(std::span<const Eigen::Vector2d> points) {
  std::array<Eigen::Vector2d, kMaxSupportVertices> sorted;
  int n = 0;
  for (const Eigen::Vector2d& p : points) {
    if (n == kMaxSupportVertices) break;
    sorted[n++] = p;
  }
  std::sort(sorted.begin(), sorted.begin() + n, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  int unique = 0;
  for (int i = 0; i < n; ++i)
    if (unique == 0 || (sorted[i] - sorted[unique - 1]).norm() > kSamePoint) sorted[unique++] = sorted[i];
  SupportPolygon out;
  if (unique <= 2) {
    for (int i = 0; i < unique; ++i) out.vertices_.push_back(sorted[i]);
    return out;
  }
  // Andrew's monotone chain: the lower hull left to right, then the upper hull right to left,
  // each keeping only left turns (counter-clockwise).
  std::array<Eigen::Vector2d, 2 * kMaxSupportVertices> chain;
  int k = 0;
  for (int i = 0; i < unique; ++i) {
    while (k >= 2 && cross(chain[k - 1] - chain[k - 2], sorted[i] - chain[k - 2]) <= kCollinear) --k;
    chain[k++] = sorted[i];
  }
  for (int i = unique - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(chain[k - 1] - chain[k - 2], sorted[i] - chain[k - 2]) <= kCollinear) --k;
    chain[k++] = sorted[i];
  }
  --k;  // the last point repeats the first
  if (k < 3) {  // collinear: the two extreme points
    out.vertices_.push_back(sorted[0]);
    out.vertices_.push_back(sorted[unique - 1]);
    return out;
  }
  for (int i = 0; i < k; ++i) out.vertices_.push_back(chain[i]);
  return out;
}

SupportPolygon SupportPolygon::ofFeet(const FootPositions& feet, LegSet legs) {
  static const SoleOutlines kPointFeet{};
  return ofFeet(feet, legs, kPointFeet, 0.0);
}

SoleOutlines soleOutlines(std::span<const GroundContact> contacts) {
  SoleOutlines out{};
  for (int leg = 0; leg < static_cast<int>(contacts.size()) && leg < kMaxLegs; ++leg)
    for (const Eigen::Vector3d& p : contacts[leg].sole) out[leg].push_back(p.head<2>());
  return out;
}

SupportPolygon SupportPolygon::ofFeet(const FootPositions& feet, LegSet legs, const SoleOutlines& soles, double yaw) {
  std::array<Eigen::Vector2d, kMaxSupportVertices> xy;
  const Eigen::Rotation2Dd turn(yaw);
  int n = 0;
  for (int leg = 0; leg < feet.size(); ++leg) {
    if (!legs.contains(leg)) continue;
    if (soles[leg].empty()) {
      if (n < kMaxSupportVertices) xy[n++] = feet[leg].head<2>();
      continue;
    }
    for (const Eigen::Vector2d& r : soles[leg])
      if (n < kMaxSupportVertices) xy[n++] = feet[leg].head<2>() + turn * r;
  }
  return hull(std::span<const Eigen::Vector2d>(xy.data(), n));
}

double SupportPolygon::twiceArea() const {
  double a = 0.0;
  for (int i = 0; i < size(); ++i) a += cross(vertices_[i], vertices_[(i + 1) % size()]);
  return hasArea() ? a : 0.0;
}

double SupportPolygon::margin(const Eigen::Vector2d& p) const {
  if (empty()) return -std::numeric_limits<double>::infinity();
  if (!hasArea()) return -(closestPoint(p) - p).norm();
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const HalfPlane h = edgeHalfPlane(*this, i);
    m = std::min(m, h.b - h.n.dot(p));
  }
  return m;
}

Eigen::Vector2d SupportPolygon::closestPoint(const Eigen::Vector2d& p) const {
  if (size() == 1) return vertices_[0];
  if (size() == 2) return closestPointOnSegment(vertices_[0], vertices_[1], p);
  if (margin(p) >= 0.0) return p;
  Eigen::Vector2d best = closestPointOnSegment(vertices_[0], vertices_[1], p);
  for (int i = 1; i < size(); ++i) {
    const Eigen::Vector2d q = closestPointOnSegment(vertices_[i], vertices_[(i + 1) % size()], p);
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

namespace {

// The largest inscribed circle of a polygon with area: the linear program max r subject to
// n_k·c + r ≤ b_k for every edge k, whose optimum lies where three constraints are tight;
// every triple of edges is tried (at most C(16, 3) = 560 3 × 3 solves, at re-plans only).
struct Inscribed {
  Eigen::Vector2d centre;
  double radius;
};

Inscribed largestInscribedCircle(const SupportPolygon& poly) {
  const int n = poly.size();
  std::array<HalfPlane, kMaxSupportVertices> h;
  for (int i = 0; i < n; ++i) h[i] = edgeHalfPlane(poly, i);
  Inscribed best{poly.vertex(0), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Eigen::Matrix3d A;
        A << h[i].n.transpose(), 1.0, h[j].n.transpose(), 1.0, h[k].n.transpose(), 1.0;
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
        if (!lu.isInvertible()) continue;  // two parallel edges and a third: not a vertex
        const Eigen::Vector3d x = lu.solve(Eigen::Vector3d(h[i].b, h[j].b, h[k].b));
        const Eigen::Vector2d c = x.head<2>();
        double r = x.z();
        for (int l = 0; l < n; ++l) r = std::min(r, h[l].b - h[l].n.dot(c));  // feasible part
        if (r > best.radius + 1e-15) best = {c, r};
      }
  return best;
}

}  // namespace

double SupportPolygon::inradius() const { return hasArea() ? std::max(largestInscribedCircle(*this).radius, 0.0) : 0.0; }

Eigen::Vector2d SupportPolygon::centre() const {
  if (size() == 1) return vertices_[0];
  if (size() == 2) return 0.5 * (vertices_[0] + vertices_[1]);
  return largestInscribedCircle(*this).centre;
}

SupportPolygon SupportPolygon::inset(double m) const {
  SupportPolygon out;
  if (size() <= 1) return *this;
  if (size() == 2) {
    const Eigen::Vector2d mid = 0.5 * (vertices_[0] + vertices_[1]);
    const Eigen::Vector2d half = 0.5 * (vertices_[1] - vertices_[0]);
    const double len = half.norm();
    const double keep = len > 0.0 ? std::max(len - m, 0.0) / len : 0.0;
    out.vertices_.push_back(mid - keep * half);
    if (keep > 0.0) out.vertices_.push_back(mid + keep * half);
    return out;
  }
  // Clip the polygon by each edge's half-plane moved inward by m (Sutherland–Hodgman); each
  // moved half-plane is parallel to an edge already there, so no step exceeds n vertices.
  std::array<Eigen::Vector2d, 2 * kMaxSupportVertices> a, b;
  int na = size();
  for (int i = 0; i < na; ++i) a[i] = vertices_[i];
  for (int e = 0; e < size() && na > 0; ++e) {
    const HalfPlane h = edgeHalfPlane(*this, e);
    const double bound = h.b - m;
    int nb = 0;
    for (int i = 0; i < na; ++i) {
      const Eigen::Vector2d& p = a[i];
      const Eigen::Vector2d& q = a[(i + 1) % na];
      const double dp = h.n.dot(p) - bound, dq = h.n.dot(q) - bound;
      if (dp <= 0.0) b[nb++] = p;
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) b[nb++] = p + (dp / (dp - dq)) * (q - p);
    }
    a = b;
    na = nb;
  }
  return hull(std::span<const Eigen::Vector2d>(a.data(), std::min(na, kMaxSupportVertices)));
}

Eigen::Vector2d holdPoint(const SupportPolygon& region, const Eigen::Vector2d& previous, double margin,
                          double centering) {
  const SupportPolygon safe = region.inset(margin);
  const Eigen::Vector2d nearest = safe.empty() ? region.centre() : safe.closestPoint(previous);
  return nearest + centering * (region.centre() - nearest);
}

}  // namespace legik
