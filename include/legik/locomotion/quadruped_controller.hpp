// The paper's balance-and-locomotion tick for a quadruped (SPEC §5–§6): floating-base
// kinematics at the measured configuration, the task Jacobians of §5 (stance constraints,
// swing foot, COG xy, base orientation, COG height), desired task velocities by feedback
// law (24), and one of the three prioritized controllers. Allocation-free after construction;
// the contact set may change on every tick.
#pragma once

#include <array>
#include <vector>

#include "legik/ik/balance_controller.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/ik/swing_distortion.hpp"

namespace legik {

// Proportional gains K_p of law (24), ẋ = ẋ_d + K_p (x_d − x), in 1/s.
// Measured on LittleDog with 500 Hz PD servos (kp 25, kd 0.5): task gains near 8/s and above
// excite a rocking of the body on the servo compliance; these walk all controllers.
struct TaskGains {
  double cog_xy = 5.0;
  double swing = 40.0;
  double cog_height = 5.0;
  double orientation = 5.0;
};

// What the gait asks for on this tick.
struct QuadrupedReferences {
  std::array<bool, 4> stance = {true, true, true, true};  // legs in contact (constrained)
  int swing_leg = -1;                  // the leg tracking `swing`, or −1
  SplinePoint3d swing;                 // desired swing foot position and velocity, world
  SplinePoint2d cog;                   // desired COG xy position and velocity, world
  double cog_height = 0.0;             // desired COG z
  Eigen::Matrix3d base_orientation = Eigen::Matrix3d::Identity();  // desired R_b
};

class QuadrupedController {
 public:
  // `foot_frames`: the four feet's frame indices, in leg order.
  QuadrupedController(const Model& model, const std::array<int, 4>& foot_frames, const BalanceConfig& config = {},
                      const TaskGains& gains = {});

  void setConfig(const BalanceConfig& config) { solver_.setConfig(config); }
  const BalanceConfig& config() const { return solver_.config(); }
  // Also compute the swing distortion (25) on swing ticks (a diagnostic, ~2 extra inversions).
  void setComputeDistortion(bool on) { compute_distortion_ = on; }

  // One tick, in two stages: the kinematics at the measured configuration (after which the
  // feet and COG below are current, e.g. for the gait to re-plan from), then the solve.
  void setConfiguration(const Configuration& measured);
  const BalanceResult& solve(const QuadrupedReferences& refs);
  // Both stages.
  const BalanceResult& update(const Configuration& measured, const QuadrupedReferences& refs) {
    setConfiguration(measured);
    return solve(refs);
  }

  // Kinematics of the last update.
  const Data& data() const { return data_; }
  const Eigen::Vector3d& footPosition(int leg) const { return data_.frame_position[feet_[leg]]; }
  const Eigen::Vector3d& cog() const { return data_.cog; }
  const BalanceResult& result() const { return result_; }
  // Equation (25) of the last swing tick (zeros when the last tick had no swing leg).
  const SwingDistortionResult& distortion() const { return distortion_; }
  // Whether the last tick computed (25) (a swing tick with setComputeDistortion(true)).
  bool distortionComputed() const { return distortion_computed_; }

 private:
  void buildTasks(const QuadrupedReferences& refs);

  const Model& model_;
  std::array<int, 4> feet_;
  TaskGains gains_;
  Data data_;
  std::array<Matrix3X, 4> foot_jacobian_;
  Matrix3X cog_jacobian_;
  Eigen::MatrixXd stance_, swing_, cogxy_, posture_;  // at capacity; used as top rows
  Eigen::VectorXd swing_velocity_, cogxy_velocity_, posture_velocity_;
  int stance_rows_ = 0;
  BalanceController solver_;
  BalanceResult result_;
  bool compute_distortion_ = false;
  bool distortion_computed_ = false;
  SwingDistortion distortion_solver_;
  SwingDistortionResult distortion_;
};

}  // namespace legik
