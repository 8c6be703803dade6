#include "legik/ik/joint_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "legik/error.hpp"

namespace legik {

JointLimits JointLimits::of(const Model& model, double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InvalidArgument("JointLimits: margin " + std::to_string(margin) + " must be finite and >= 0");
  const int n = model.jointCount();
  const double inf = std::numeric_limits<double>::infinity();
  JointLimits l{Eigen::VectorXd::Constant(n, -inf), Eigen::VectorXd::Constant(n, inf), Eigen::VectorXd::Constant(n, inf)};
  for (int b = 1; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    const int j = Model::jointOfBody(b);
    double lo = body.lower_limit, hi = body.upper_limit;
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double shrink = std::min(margin, 0.5 * (hi - lo));
      lo += shrink;
      hi -= shrink;
    } else {
      if (std::isfinite(lo)) lo += margin;
      if (std::isfinite(hi)) hi -= margin;
    }
    l.lower[j] = lo;
    l.upper[j] = hi;
    if (body.velocity_limit > 0.0) l.velocity[j] = body.velocity_limit;
  }
  return l;
}

namespace {

void requireSizes(const JointLimits& limits, Eigen::Index q, Eigen::Index qdot, double dt, const char* who) {
  if (q != limits.size() || qdot != limits.size() || !(dt > 0.0) || !std::isfinite(dt))
    throw InvalidArgument(std::string(who) + ": q and q̇ need " + std::to_string(limits.size()) +
                          " entries (got " + std::to_string(q) + ", " + std::to_string(qdot) + ") and dt > 0 (got " +
                          std::to_string(dt) + ")");
}

}  // namespace

void jointVelocityBounds(const JointLimits& limits, const Eigen::Ref<const Eigen::VectorXd>& q, double dt,
                         Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  requireSizes(limits, q.size(), q.size(), dt, "jointVelocityBounds");
  const int n = limits.size();
  lower.resize(n);
  upper.resize(n);
  for (int j = 0; j < n; ++j) {
    const double v = limits.velocity[j];
    double lo = std::max(-v, (limits.lower[j] - q[j]) / dt);
    double hi = std::min(v, (limits.upper[j] - q[j]) / dt);
    // Outside the range with too small a velocity limit to come back in one tick: back at it.
    if (lo > hi) lo = hi = q[j] > limits.upper[j] ? -v : v;
    lower[j] = lo;
    upper[j] = hi;
  }
}

void jointAccelerationBounds(const JointLimits& limits, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qdot, double dt, double brake,
                             Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  requireSizes(limits, q.size(), qdot.size(), dt, "jointAccelerationBounds");
  if (!(brake > 0.0) || !std::isfinite(brake))
    throw InvalidArgument("jointAccelerationBounds: the braking acceleration must be finite and > 0, got " +
                          std::to_string(brake));
  const int n = limits.size();
  lower.resize(n);
  upper.resize(n);
  for (int j = 0; j < n; ++j) {
    const double v = limits.velocity[j], w = qdot[j];
    // The fastest q̇ after this tick from which the joint can still stop at its limit.
    const double room_up = limits.upper[j] - q[j] - w * dt, room_down = q[j] + w * dt - limits.lower[j];
    const double stop_up = std::sqrt(2.0 * brake * std::max(room_up, 0.0));
    const double stop_down = std::sqrt(2.0 * brake * std::max(room_down, 0.0));
    // And q + dt (q̇ + a dt) inside the range after this tick (semi-implicit Euler, MuJoCo's).
    // Past the limit (room < 0: MuJoCo's limits are soft) only q̇ ≤ 0 is asked, not a return
    // within the tick, which would take an acceleration of room/dt².
    double hi = std::min({v - w, stop_up - w, std::max(room_up, 0.0) / dt}) / dt;
    double lo = std::max({-v - w, -stop_down - w, -std::max(room_down, 0.0) / dt}) / dt;
    // A range too narrow for the tick, or past both ways: the bounds cross; the upper wins.
    if (lo > hi) lo = hi;
    lower[j] = lo;
    upper[j] = hi;
  }
}

}  // namespace legik
