// What a walk records on every controller tick, and the metrics computed from it.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <limits>
#include <vector>

namespace legik::sim {

struct WalkSample {
  double t = 0.0;                                   // s, gait time
  Eigen::Vector3d cog_desired, cog;                 // world; desired z is the height reference
  std::array<Eigen::Vector3d, 4> foot_desired, foot;  // world
  std::array<bool, 4> stance{};                     // legs constrained on this tick
  std::array<double, 4> contact_force{};            // N, normal force from the floor
  int swing_leg = -1;
  bool lift_off = false;                            // a 4→3 switch happened on this tick
  Eigen::VectorXd joint_qdot;                       // q̇_r commanded (n); torque mode: measured
  Eigen::VectorXd torque;                           // τ sent (n)
  bool saturated = false;                           // some |τ| hit its limit
  // Torque mode: the contact forces the inverse dynamics planned (world, N; 0 off stance), and
  // whether every one pushed and lay in the friction cone (servo mode: none planned, true).
  std::array<Eigen::Vector3d, 4> planned_force{};
  bool forces_feasible = true;
  double norm_E2 = 0.0, norm_E3 = 0.0;              // ‖E_2‖_F, ‖E_3‖_F (swing ticks)
  double sigma_min_A = 0.0, sigma_min_B = 0.0, lambda = 0.0;
  double constraint_residual = 0.0;
  double stability_margin = 0.0;  // measured COG to the measured stance triangle (swing ticks)
  Eigen::Vector3d base_position, base_rpy;
};

struct WalkMetrics {
  std::string controller;
  std::string control = "servo";                  // servo | torque
  double lambda = 0.0;
  double duration = 0.0;           // s of gait simulated
  double distance = 0.0;           // m, base x travelled
  double planned_distance = 0.0;   // m
  bool fell = false;
  double cog_rms = 0.0, cog_max = 0.0;              // m, COG xy tracking error
  double min_stability_margin = 0.0;                // m, over swings
  double lf_swing_z_rms = 0.0, lf_swing_z_max = 0.0;  // m, left-front swing foot z error
  std::vector<double> switch_jumps;                 // rad/s: largest knee q̇ change at each 4→3 switch
  double switch_jump_max = 0.0;                     // rad/s: the primary figure (absolute, Figs. 4–5)
  double median_knee_change = 0.0;                  // rad/s: median tick-to-tick change away from
                                                    // every contact switch (4→3 and 3→4)
  double switch_jump_ratio = 0.0;                   // switch_jump_max / median_knee_change (secondary)
  double mean_E = 0.0, max_E = 0.0;                 // ‖E‖_F of the method (E_2 for 2, E_3 for 3, 0 for 1)
  double peak_joint_qdot = 0.0;                     // rad/s
  // Torques and contact forces at the 4→3 switches, as the knee jump above: the largest
  // tick-to-tick change over the switch's ticks, of any joint's τ (N·m) and of any measured
  // normal force of a foot in stance on both ticks (N); and the median τ change elsewhere.
  double switch_torque_jump_max = 0.0;              // N·m
  double median_torque_change = 0.0;                // N·m
  double switch_force_jump_max = 0.0;               // N
  double peak_torque = 0.0;                         // N·m, max |τ| sent
  double infeasible_force_share = 0.0;              // torque mode: ticks with a pulling or
                                                    // out-of-cone planned contact force
  double saturated_share = 0.0;                     // of ticks
  double max_constraint_residual = 0.0;             // ‖J_stance q̇‖ of the command: 0 by construction
  // What "the stance feet held" means in the simulation: the largest horizontal displacement of
  // any foot during one stance (from its first stance tick), and the share of stance ticks whose
  // foot carried less than the touch-down force.
  double stance_slip_max = 0.0;                     // m
  double stance_contact_lost = 0.0;                 // share of stance ticks
  // At the end of the walk: the largest horizontal offset of a foot from its nominal place in
  // the stance (relative to the feet's centroid, in the body's heading frame, against the first
  // tick's), and |base height − its height at the first tick|.
  double final_stance_error = 0.0;                  // m
  double final_height_error = 0.0;                  // m
  // What the gait had to give up while walking (CrawlGait::degradation()), and how it ended.
  int gait_reduced_margins = 0;
  int gait_rejected_measurements = 0;
  double gait_smallest_margin = 0.0;                // m, smallest COG margin planned
  // Terrain: the smallest footClearance of a swing foot over the physics ground, actual and
  // planned, over the swing samples more than 2 cm (xy) from that swing's lift-off and
  // touch-down points (NaN on the flat floor), and the swings that landed early (contact before
  // the swing's end, in its second half).
  double min_swing_clearance = std::numeric_limits<double>::quiet_NaN();          // m
  double min_planned_swing_clearance = std::numeric_limits<double>::quiet_NaN();  // m
  int early_touchdowns = 0;
  // Warnings MuJoCo raised during the run (a full contact or constraint buffer, an unstable
  // acceleration, ...): each means the physics itself degraded, so a nonzero count is reported.
  int physics_warnings = 0;
  std::string end = "finished";                     // "finished" or "fell at t = … s"
  // The run's own names (leg order), so that figures never assume LittleDog's.
  std::vector<std::string> leg_names, knee_joints;
  double wall_time = 0.0, real_time_factor = 0.0;
  double physics_floor_time = 0.0, floor_ratio = 0.0;  // MuJoCo alone replaying the torques
};

// The fall test of a walk: base below half its standing height, or rolled or pitched beyond
// 0.6 rad. `rpy` = (roll, pitch, yaw).
inline bool hasFallen(double base_height, const Eigen::Vector3d& rpy, double standing_height) {
  return base_height < 0.5 * standing_height || std::abs(rpy.x()) > 0.6 || std::abs(rpy.y()) > 0.6;
}

// `knee_joints`: joint indices of the knees (leg order); `method` 1, 2 or 3 selects which ‖E‖;
// `touchdown_force`: N, the contact force that counts as a foot carrying load.
WalkMetrics computeMetrics(const std::vector<WalkSample>& log, const std::array<int, 4>& knee_joints, int method,
                           double touchdown_force);

}  // namespace legik::sim
