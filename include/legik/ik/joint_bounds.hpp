// A model's joint limits as bounds on what the prioritized solve may command: the joint part of
// q̇ at the velocity level, of the acceleration a at the acceleration level. They enter the solve
// as BalanceTasks::joint_lower/upper, hard constraints above every task (balance_controller.hpp).
//
//   velocity level, over one tick dt from the joint position q the command integrates:
//     q̇_lo = max(−v̄, (q_lo − q)/dt),   q̇_hi = min(v̄, (q_hi − q)/dt)
//   so that q + dt q̇ stays in [q_lo, q_hi] and |q̇| ≤ v̄ (the URDF's velocity limit).
//   acceleration level, from the measured q and q̇: a keeps q̇ + dt a within ±v̄, and the joint
//   able to stop at its limit under a_brake (Del Prete 2018's viability bound, braking at most
//   a_brake): with d = q_hi − q − q̇ dt the room left after this tick,
//     a_hi = min((v̄ − q̇)/dt, (√(2 a_brake max(d, 0)) − q̇)/dt, max(d, 0)/dt²),  the mirror for a_lo,
//   the last term keeping q + dt (q̇ + a dt) ≤ q_hi after the tick (semi-implicit Euler, MuJoCo's).
// A joint already outside its range is sent back (velocity level: at once if the velocity limit
// allows, else at the limit rate) or stopped (acceleration level: q̇ after the tick not further
// out; MuJoCo's soft limits let a loaded joint sit slightly past its range, and asking it back
// within one tick would demand room/dt²). The bounds satisfy lo ≤ hi, finite wherever the model
// gives a limit (±∞ elsewhere: never held).
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/model/model.hpp"

namespace legik {

// Joint limits in the model's joint order (n entries each): position range and |velocity|.
struct JointLimits {
  Eigen::VectorXd lower, upper;  // −∞ / +∞ where the URDF gives none (continuous joints)
  Eigen::VectorXd velocity;      // > 0, +∞ where the URDF gives none

  // From the model's bodies (URDF <limit>), the range shrunk by `margin` at each end (rad or m;
  // a margin larger than half the range leaves its middle point). Throws InvalidArgument for a
  // margin that is negative or not finite.
  static JointLimits of(const Model& model, double margin = 0.0);
  int size() const { return static_cast<int>(lower.size()); }
};

// q̇ bounds at the velocity level (above), for joint positions q (n) and a tick dt > 0.
// lower and upper are resized to n (no allocation when already n). q must be finite.
void jointVelocityBounds(const JointLimits& limits, const Eigen::Ref<const Eigen::VectorXd>& q, double dt,
                         Eigen::VectorXd& lower, Eigen::VectorXd& upper);

// a bounds at the acceleration level (above), for measured q, q̇ (n), dt > 0 and a_brake > 0.
void jointAccelerationBounds(const JointLimits& limits, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qdot, double dt, double brake,
                             Eigen::VectorXd& lower, Eigen::VectorXd& upper);

}  // namespace legik
