// What a walk records on every controller tick, and the metrics computed from it.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "legik/locomotion/legs.hpp"

namespace legik::sim {

template <class T>
using PerLeg = std::array<T, kMaxLegs>;

struct WalkSample {
  double t = 0.0;                                   // s, gait time
  Eigen::Vector3d cog_desired, cog;                 // world; desired z is the height reference
  Eigen::Vector2d zmp_reference = Eigen::Vector2d::Zero();  // the plan's reference (the static plan's COG)
  PerLeg<Eigen::Vector3d> foot_desired{}, foot{};   // world, foot centres
  LegSet stance;                                    // legs constrained on this tick
  LegSet swing;                                     // legs tracking a swing on this tick
  PerLeg<double> contact_force{};                   // N, normal force from the ground
  // The measured velocity (world) of each foot's contact point as a point of its link (the
  // stance rows' J_c v): in stance, the foot's sliding velocity over the ground.
  PerLeg<Eigen::Vector3d> contact_velocity{};
  int swing_leg = -1;                               // the first leg in `swing`, or −1
  bool lift_off = false;                            // a leg lifted off on this tick
  Eigen::VectorXd joint_qdot;                       // q̇_r commanded (n); torque mode: measured
  Eigen::VectorXd torque;                           // τ sent (n)
  bool saturated = false;                           // some |τ| hit its limit
  // Torque mode: the contact forces the inverse dynamics planned (world, N; 0 off stance), and
  // whether every one pushed and lay in the friction cone (servo mode: none planned, true).
  PerLeg<Eigen::Vector3d> planned_force{};
  bool forces_feasible = true;
  double cone_usage = 0.0;     // torque mode: ContactTorques::cone_usage of the planned forces
  bool cone_fallback = false;  // torque mode, --force-cone pyramid: the cones could not carry the wrench
  int joints_held = 0;                              // joints the solve held at a limit's bound
  // The measured joints against the URDF's ranges: how far the one furthest out was past its
  // stop (rad or m; 0 inside; MuJoCo's limits are soft, a pressed joint goes a little beyond).
  double stop_depth = 0.0;
  double norm_E2 = 0.0, norm_E3 = 0.0;              // ‖E_2‖_F, ‖E_3‖_F (swing ticks)
  double sigma_min_A = 0.0, sigma_min_B = 0.0, lambda = 0.0;
  double constraint_residual = 0.0;
  double stability_margin = 0.0;  // measured COG to the measured stance region (swing ticks)
  Eigen::Vector3d base_position, base_rpy;
  // The command (body frame: v_x, v_y, ω_z): its target, and the filtered one the gait follows;
  // the base's measured twist in its heading frame, and the heading reference (yaw).
  Eigen::Vector3d command_target = Eigen::Vector3d::Zero(), command = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_twist = Eigen::Vector3d::Zero();
  double heading_reference = 0.0;
};

// A constant command's stretch of a walk, and how well it was followed: the commanded and the
// achieved base twist (heading frame: v_x, v_y, ω_z) averaged over the stretch (after the
// command's blend time), and the rms of their difference tick by tick.
struct CommandSegment {
  double start = 0.0, end = 0.0;                    // s
  Eigen::Vector3d commanded = Eigen::Vector3d::Zero();
  Eigen::Vector3d achieved = Eigen::Vector3d::Zero();
  Eigen::Vector3d rms_error = Eigen::Vector3d::Zero();
};

struct WalkMetrics {
  std::string controller;
  std::string control = "servo";                  // servo | torque
  std::string gait = "crawl";                     // the gait pattern's name
  double lambda = 0.0;
  double duration = 0.0;           // s of gait simulated
  double distance = 0.0;           // m, base x travelled
  // The mean forward speed (m/s): the base's measured v_x in its heading frame, averaged over the
  // gait cycles after the first, up to the last with a leg in the air (the steady pace: the first
  // cycle starts from rest, the walk ends in a stand; with fewer than two cycles, over every tick
  // at t ≥ 0). And over
  // the gait (t ≥ 0, after the settling), the rms of the base's roll and pitch (rad).
  double speed = 0.0;
  double roll_rms = 0.0, pitch_rms = 0.0;
  double planned_distance = 0.0;   // m
  bool fell = false;
  double cog_rms = 0.0, cog_max = 0.0;              // m, COG xy tracking error
  double min_stability_margin = 0.0;                // m, over swings
  double lf_swing_z_rms = 0.0, lf_swing_z_max = 0.0;  // m, the first leg's (LittleDog: left-front) swing foot z error
  std::vector<double> switch_jumps;                 // rad/s: largest knee q̇ change at each lift-off
  double switch_jump_max = 0.0;                     // rad/s: the primary figure (absolute, Figs. 4–5)
  double median_knee_change = 0.0;                  // rad/s: median tick-to-tick change away from
                                                    // every contact switch (lift-offs and touch-downs)
  double switch_jump_ratio = 0.0;                   // switch_jump_max / median_knee_change (secondary)
  double mean_E = 0.0, max_E = 0.0;                 // ‖E‖_F of the method (E_2 for 2, E_3 for 3, 0 for 1)
  double peak_joint_qdot = 0.0;                     // rad/s
  // Torques and contact forces at the lift-offs, as the knee jump above: the largest
  // tick-to-tick change over the switch's ticks, of any joint's τ (N·m) and of any measured
  // normal force of a foot in stance on both ticks (N); and the median τ change elsewhere.
  double switch_torque_jump_max = 0.0;              // N·m
  double median_torque_change = 0.0;                // N·m
  double switch_force_jump_max = 0.0;               // N
  double peak_torque = 0.0;                         // N·m, max |τ| sent
  double infeasible_force_share = 0.0;              // torque mode: ticks with a pulling or
                                                    // out-of-cone planned contact force
  double saturated_share = 0.0;                     // of ticks
  // Joint limits in the solve (WalkSettings::joint_limits): the share of ticks on which it held
  // at least one joint at a limit's bound, and the most joints held on one tick.
  double joint_limit_share = 0.0;
  int joints_held_max = 0;
  // Whatever the solve holds: the share of ticks with a measured joint past its URDF range by
  // more than kStopTolerance (pressed into its stop), and the deepest excursion (rad or m).
  static constexpr double kStopTolerance = 1e-3;
  double joint_stop_share = 0.0;
  double max_stop_depth = 0.0;
  // Torque mode: the largest ContactTorques::cone_usage (‖f_xy‖ / (μ f_z)) of the planned forces
  // over the walk, and the share of ticks on which --force-cone pyramid had to relax the wrench.
  double cone_usage_max = 0.0;
  double cone_fallback_share = 0.0;
  double max_constraint_residual = 0.0;             // ‖J_stance q̇‖ of the command: 0 by construction
  // What "the stance feet held" means in the simulation: the largest horizontal distance a
  // foot's contact point slid over the ground during one stance (its sliding velocity
  // integrated over the stance ticks on which the foot carried at least the touch-down force;
  // a sphere that rolls does not slide, a foot in the air does not slip), and the largest
  // horizontal travel of a foot's centre in one stance (rolling included); and the share of
  // stance ticks whose foot carried less than the touch-down force.
  double stance_slip_max = 0.0;                     // m
  double stance_centre_travel_max = 0.0;            // m
  double stance_contact_lost = 0.0;                 // share of stance ticks
  // At the end of the walk: the largest horizontal offset of a foot from its nominal place in
  // the stance (relative to the feet's centroid, in the body's heading frame, against the first
  // tick's), and |base height − its height at the first tick|.
  double final_stance_error = 0.0;                  // m
  double final_height_error = 0.0;                  // m
  // What the gait had to give up while walking (Gait::degradation()), and how it ended.
  int gait_reduced_margins = 0;
  int gait_rejected_measurements = 0;
  double gait_smallest_margin = 0.0;                // m, smallest COG margin planned
  int clamped_commands = 0;                         // commands scaled to the gait's limits
  int deferred_commands = 0;                        // changes that waited for the end of the cycle under way
  double smallest_command_scale = 1.0;
  // Terrain: the smallest footClearance of a swing foot over the physics ground, actual and
  // planned, over the swing samples more than 2 cm (xy) from that swing's lift-off and
  // touch-down points (NaN on the flat floor), and the swings that landed early (contact before
  // the swing's end, in its second half).
  double min_swing_clearance = std::numeric_limits<double>::quiet_NaN();          // m
  double min_planned_swing_clearance = std::numeric_limits<double>::quiet_NaN();  // m
  int early_touchdowns = 0;
  int foothold_fallbacks = 0;
  // Commands (issue 17): each constant command's stretch; the heading error at the end and its
  // rms (measured yaw − the heading reference); a goal's distance and heading error at the end,
  // and when it was first reached (NaN: never).
  std::vector<CommandSegment> command_segments;
  double final_heading_error = 0.0, heading_error_rms = 0.0;  // rad
  double goal_distance = std::numeric_limits<double>::quiet_NaN();       // m
  double goal_heading_error = std::numeric_limits<double>::quiet_NaN();  // rad
  double goal_reached_time = std::numeric_limits<double>::quiet_NaN();   // s
  double base_drift = 0.0;          // m, base xy at the end against the start (turning in place)
  double turned = 0.0;              // rad, the base's yaw change over the walk (unwrapped)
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

// `legs`: the robot's leg count; `knee_joints`: joint indices of the knees (leg order, −1 for
// none); `method` 1, 2 or 3 selects which ‖E‖; `touchdown_force`: N, the contact force that
// counts as a foot carrying load; `blend_time`: s a command change takes (command segments are
// averaged after it); `period`: s of a gait cycle (> 0: a segment's achieved mean is taken over
// whole cycles, so that the body's sway within a cycle does not count as velocity).
WalkMetrics computeMetrics(const std::vector<WalkSample>& log, int legs, const std::vector<int>& knee_joints, int method,
                           double touchdown_force, double blend_time = 0.0, double period = 0.0);

}  // namespace legik::sim
