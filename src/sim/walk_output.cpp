#include "legik/sim/walk_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "legik/error.hpp"

namespace legik::sim {

namespace {
constexpr std::size_t kTableGap = 2;  // spaces between the results table's cells

std::ofstream openOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("cannot write " + path);
  return out;
}
}  // namespace

void writeCsv(const std::string& path, const std::vector<WalkSample>& log, const std::vector<std::string>& legs,
              const std::vector<std::string>& joints) {
  std::ofstream out = openOrThrow(path);
  const int n = static_cast<int>(legs.size());
  out << "t,cog_x_d,cog_y_d,cog_z_d,cog_x,cog_y,cog_z,zmp_ref_x,zmp_ref_y";
  for (const std::string& l : legs)
    out << "," << l << "_x_d," << l << "_y_d," << l << "_z_d," << l << "_x," << l << "_y," << l << "_z," << l
        << "_stance," << l << "_force," << l << "_slip_vx," << l << "_slip_vy";
  out << ",swing_leg,swing_count,lift_off";
  for (const std::string& j : joints) out << ",qdot_" << j;
  for (const std::string& j : joints) out << ",tau_" << j;
  for (const std::string& l : legs) out << "," << l << "_planned_fx," << l << "_planned_fy," << l << "_planned_fz";
  out << ",forces_feasible";
  out << ",saturated,E2,E3,sigma_min_A,sigma_min_B,lambda,constraint_residual,stability_margin,base_x,base_y,base_z,roll,pitch,yaw";
  out << ",cmd_vx_target,cmd_vy_target,cmd_wz_target,cmd_vx,cmd_vy,cmd_wz,base_vx,base_vy,base_wz,heading_ref\n";
  char buf[64];
  auto put = [&](double x) {
    std::snprintf(buf, sizeof buf, ",%.9g", x);
    out << buf;
  };
  for (const WalkSample& s : log) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    out << buf;
    for (int k = 0; k < 3; ++k) put(s.cog_desired[k]);
    for (int k = 0; k < 3; ++k) put(s.cog[k]);
    for (int k = 0; k < 2; ++k) put(s.zmp_reference[k]);
    for (int leg = 0; leg < n; ++leg) {
      for (int k = 0; k < 3; ++k) put(s.foot_desired[leg][k]);
      for (int k = 0; k < 3; ++k) put(s.foot[leg][k]);
      out << "," << (s.stance.contains(leg) ? 1 : 0);
      put(s.contact_force[leg]);
      // The contact point's sliding velocity, in stance only (else 0).
      for (int k = 0; k < 2; ++k) put(s.stance.contains(leg) ? s.contact_velocity[leg][k] : 0.0);
    }
    out << "," << s.swing_leg << "," << s.swing.count() << "," << (s.lift_off ? 1 : 0);
    for (int j = 0; j < s.joint_qdot.size(); ++j) put(s.joint_qdot[j]);
    for (int j = 0; j < s.torque.size(); ++j) put(s.torque[j]);
    for (int leg = 0; leg < n; ++leg)
      for (int k = 0; k < 3; ++k) put(s.planned_force[leg][k]);
    out << "," << (s.forces_feasible ? 1 : 0);
    out << "," << (s.saturated ? 1 : 0);
    for (double x : {s.norm_E2, s.norm_E3, s.sigma_min_A, s.sigma_min_B, s.lambda, s.constraint_residual, s.stability_margin})
      put(x);
    for (int k = 0; k < 3; ++k) put(s.base_position[k]);
    for (int k = 0; k < 3; ++k) put(s.base_rpy[k]);
    for (int k = 0; k < 3; ++k) put(s.command_target[k]);
    for (int k = 0; k < 3; ++k) put(s.command[k]);
    for (int k = 0; k < 3; ++k) put(s.base_twist[k]);
    put(s.heading_reference);
    out << "\n";
  }
}

namespace {
// JSON has no NaN: a missing number is null.
nlohmann::json nullable(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json segments(const WalkMetrics& m) {
  nlohmann::json out = nlohmann::json::array();
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  for (const CommandSegment& s : m.command_segments)
    out.push_back({{"start_s", s.start}, {"end_s", s.end}, {"commanded", vec(s.commanded)}, {"achieved", vec(s.achieved)},
                   {"rms_error", vec(s.rms_error)}});
  return out;
}
}  // namespace

void writeSummaryJson(const std::string& path, const std::vector<WalkMetrics>& runs) {
  nlohmann::json j = nlohmann::json::array();
  for (const WalkMetrics& m : runs) {
    j.push_back({{"controller", m.controller},
                 {"control", m.control},
                 {"lambda", m.lambda},
                 {"duration_s", m.duration},
                 {"distance_m", m.distance},
                 {"speed_m_s", m.speed},
                 {"roll_rms_rad", m.roll_rms},
                 {"pitch_rms_rad", m.pitch_rms},
                 {"planned_distance_m", m.planned_distance},
                 {"fell", m.fell},
                 {"cog_xy_rms_m", m.cog_rms},
                 {"cog_xy_max_m", m.cog_max},
                 {"min_stability_margin_m", m.min_stability_margin},
                 {"lf_swing_z_rms_m", m.lf_swing_z_rms},
                 {"lf_swing_z_max_m", m.lf_swing_z_max},
                 {"switch_knee_jumps_rad_s", m.switch_jumps},
                 {"switch_knee_jump_max_rad_s", m.switch_jump_max},
                 {"median_knee_change_rad_s", m.median_knee_change},
                 {"switch_jump_ratio", m.switch_jump_ratio},
                 {"mean_E_fro", m.mean_E},
                 {"max_E_fro", m.max_E},
                 {"peak_joint_qdot_rad_s", m.peak_joint_qdot},
                 {"switch_torque_jump_max_nm", m.switch_torque_jump_max},
                 {"median_torque_change_nm", m.median_torque_change},
                 {"switch_force_jump_max_n", m.switch_force_jump_max},
                 {"peak_torque_nm", m.peak_torque},
                 {"infeasible_force_share", m.infeasible_force_share},
                 {"saturated_tick_share", m.saturated_share},
                 {"max_constraint_residual", m.max_constraint_residual},
                 {"stance_slip_max", m.stance_slip_max},
                 {"stance_contact_lost", m.stance_contact_lost},
                 {"final_stance_error", m.final_stance_error},
                 {"final_height_error", m.final_height_error},
                 {"gait_reduced_margins", m.gait_reduced_margins},
                 {"gait_rejected_measurements", m.gait_rejected_measurements},
                 {"gait_smallest_margin_m", m.gait_smallest_margin},
                 {"min_swing_clearance_m", m.min_swing_clearance},
                 {"min_planned_swing_clearance_m", m.min_planned_swing_clearance},
                 {"early_touchdowns", m.early_touchdowns},
                 {"physics_warnings", m.physics_warnings},
                 {"gait", m.gait},
                 {"stance_centre_travel_max", m.stance_centre_travel_max},
                 {"clamped_commands", m.clamped_commands},
                 {"deferred_commands", m.deferred_commands},
                 {"joint_limit_tick_share", m.joint_limit_share},
                 {"joints_held_max", m.joints_held_max},
                 {"joint_stop_tick_share", m.joint_stop_share},
                 {"max_stop_depth", m.max_stop_depth},
                 {"cone_usage_max", m.cone_usage_max},
                 {"cone_fallback_tick_share", m.cone_fallback_share},
                 {"smallest_command_scale", m.smallest_command_scale},
                 {"foothold_fallbacks", m.foothold_fallbacks},
                 {"command_segments", segments(m)},
                 {"final_heading_error_rad", m.final_heading_error},
                 {"heading_error_rms_rad", m.heading_error_rms},
                 {"goal_distance_m", nullable(m.goal_distance)},
                 {"goal_heading_error_rad", nullable(m.goal_heading_error)},
                 {"goal_reached_time_s", nullable(m.goal_reached_time)},
                 {"base_drift_m", m.base_drift},
                 {"turned_rad", m.turned},
                 {"end", m.end},
                 {"legs", m.leg_names},
                 {"knee_joints", m.knee_joints},
                 {"wall_time_s", m.wall_time},
                 {"real_time_factor", m.real_time_factor},
                 {"physics_floor_s", m.physics_floor_time},
                 {"wall_over_physics_floor", m.floor_ratio}});
  }
  std::ofstream out = openOrThrow(path);
  out << j.dump(2) << "\n";
}

void printTable(std::ostream& out, const std::vector<WalkMetrics>& runs) {
  struct Row {
    const char* name;
    std::function<std::string(const WalkMetrics&)> value;
  };
  auto fixed = [](double x, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    return std::string(buf);
  };
  const std::vector<Row> rows = {
      {"control", [](const WalkMetrics& m) { return m.control; }},
      {"gait", [](const WalkMetrics& m) { return m.gait; }},
      {"lambda", [&](const WalkMetrics& m) { return fixed(m.lambda, 3); }},
      {"walked [m] / planned", [&](const WalkMetrics& m) { return fixed(m.distance, 3) + " / " + fixed(m.planned_distance, 2); }},
      {"fell", [](const WalkMetrics& m) { return m.fell ? m.end : std::string("no"); }},
      {"speed [m/s]", [&](const WalkMetrics& m) { return fixed(m.speed, 3); }},
      {"body roll / pitch rms [deg]", [&](const WalkMetrics& m) {
         return fixed(m.roll_rms * 180.0 / M_PI, 2) + " / " + fixed(m.pitch_rms * 180.0 / M_PI, 2);
       }},
      {"COG xy error rms / max [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.cog_rms, 2) + " / " + fixed(1e3 * m.cog_max, 2); }},
      {"min stability margin [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.min_stability_margin, 1); }},
      {"LF swing z error rms / max [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.lf_swing_z_rms, 2) + " / " + fixed(1e3 * m.lf_swing_z_max, 2); }},
      {"lift-off knee jump max [rad/s]", [&](const WalkMetrics& m) { return fixed(m.switch_jump_max, 4); }},
      {"  median change elsewhere [rad/s]", [&](const WalkMetrics& m) { return fixed(m.median_knee_change, 4); }},
      {"  jump / median", [&](const WalkMetrics& m) { return fixed(m.switch_jump_ratio, 1) + "x"; }},
      {"||E||_F mean / max (swings)", [&](const WalkMetrics& m) { return fixed(m.mean_E, 3) + " / " + fixed(m.max_E, 3); }},
      {"peak |qdot_r| [rad/s]", [&](const WalkMetrics& m) { return fixed(m.peak_joint_qdot, 2); }},
      {"peak |tau| [Nm]", [&](const WalkMetrics& m) { return fixed(m.peak_torque, 3); }},
      {"saturated ticks [%]", [&](const WalkMetrics& m) { return fixed(100 * m.saturated_share, 2); }},
      {"lift-off torque jump max [Nm]", [&](const WalkMetrics& m) { return fixed(m.switch_torque_jump_max, 3); }},
      {"  median change elsewhere [Nm]", [&](const WalkMetrics& m) { return fixed(m.median_torque_change, 4); }},
      {"lift-off contact force jump max [N]", [&](const WalkMetrics& m) { return fixed(m.switch_force_jump_max, 2); }},
      {"infeasible planned forces [%]", [&](const WalkMetrics& m) { return fixed(100 * m.infeasible_force_share, 2); }},
      {"stance foot slip max [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.stance_slip_max, 2); }},
      {"  centre travel (rolling) [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.stance_centre_travel_max, 2); }},
      {"stance ticks unloaded [%]", [&](const WalkMetrics& m) { return fixed(100 * m.stance_contact_lost, 2); }},
      {"final stance / height error [mm]", [&](const WalkMetrics& m) { return fixed(1e3 * m.final_stance_error, 1) + " / " + fixed(1e3 * m.final_height_error, 1); }},
      {"gait margin reductions / min [mm]", [&](const WalkMetrics& m) { return std::to_string(m.gait_reduced_margins) + " / " + fixed(1e3 * m.gait_smallest_margin, 1); }},
      {"min clearance real / plan [mm]", [&](const WalkMetrics& m) {
         return std::isnan(m.min_swing_clearance) ? std::string("-")
                                                  : fixed(1e3 * m.min_swing_clearance, 1) + " / " + fixed(1e3 * m.min_planned_swing_clearance, 1);
       }},
      {"early touch-downs", [](const WalkMetrics& m) { return std::to_string(m.early_touchdowns); }},
      {"heading error end / rms [deg]", [&](const WalkMetrics& m) {
         return fixed(m.final_heading_error * 180.0 / M_PI, 2) + " / " + fixed(m.heading_error_rms * 180.0 / M_PI, 2);
       }},
      {"turned [deg] / base drift [mm]", [&](const WalkMetrics& m) {
         return fixed(m.turned * 180.0 / M_PI, 1) + " / " + fixed(1e3 * m.base_drift, 1);
       }},
      {"goal distance [mm] / heading [deg]", [&](const WalkMetrics& m) {
         return std::isnan(m.goal_distance) ? std::string("-")
                                            : fixed(1e3 * m.goal_distance, 1) + " / " + fixed(m.goal_heading_error * 180.0 / M_PI, 2);
       }},
      {"commands clamped", [](const WalkMetrics& m) { return std::to_string(m.clamped_commands); }},
      {"commands deferred to the cycle end", [](const WalkMetrics& m) { return std::to_string(m.deferred_commands); }},
      {"ticks holding a joint limit [%] / most joints", [&](const WalkMetrics& m) {
         return fixed(100.0 * m.joint_limit_share, 1) + " / " + std::to_string(m.joints_held_max);
       }},
      {"ticks with a joint at its stop [%] / deepest [mrad]", [&](const WalkMetrics& m) {
         return fixed(100.0 * m.joint_stop_share, 1) + " / " + fixed(1e3 * m.max_stop_depth, 1);
       }},
      {"cone usage max / fallback ticks [%]", [&](const WalkMetrics& m) {
         return fixed(m.cone_usage_max, 3) + " / " + fixed(100.0 * m.cone_fallback_share, 1);
       }},
      {"MuJoCo warnings", [](const WalkMetrics& m) { return std::to_string(m.physics_warnings); }},
      {"real-time factor", [&](const WalkMetrics& m) { return fixed(m.real_time_factor, 1) + "x"; }},
      {"wall / physics floor", [&](const WalkMetrics& m) { return m.floor_ratio > 0 ? fixed(m.floor_ratio, 2) : std::string("-"); }},
  };
  // Every cell keeps kTableGap spaces from its neighbour; a text wider than its cell wraps onto
  // further lines of the same row (the header's controller names: method2_joint_columns).
  const std::size_t label = 38, col = 20;
  const auto printRow = [&](const std::string& name, const std::vector<std::string>& cells) {
    std::vector<std::vector<std::string>> wrapped = {wrapCell(name, label - kTableGap)};
    for (const std::string& c : cells) wrapped.push_back(wrapCell(c, col - kTableGap));
    std::size_t lines = 0;
    for (const auto& w : wrapped) lines = std::max(lines, w.size());
    for (std::size_t line = 0; line < lines; ++line) {
      std::string text;
      for (std::size_t k = 0; k < wrapped.size(); ++k) {
        const std::string piece = line < wrapped[k].size() ? wrapped[k][line] : std::string();
        text += k == 0 ? piece + std::string(label - piece.size(), ' ') : std::string(col - piece.size(), ' ') + piece;
      }
      out << text.substr(0, text.find_last_not_of(' ') + 1) << "\n";
    }
  };
  std::vector<std::string> names;
  for (const WalkMetrics& m : runs) names.push_back(m.controller);
  printRow("controller", names);
  out << std::string(label + col * runs.size(), '-') << "\n";
  for (const Row& r : rows) {
    std::vector<std::string> cells;
    for (const WalkMetrics& m : runs) cells.push_back(r.value(m));
    printRow(r.name, cells);
  }
}

std::vector<std::string> wrapCell(const std::string& text, std::size_t width) {
  if (width == 0) throw InvalidArgument("wrapCell: width must be > 0");
  std::vector<std::string> lines;
  std::string rest = text;
  while (rest.size() > width) {
    // The last break that fits: a space at 1..width (dropped), or after a '_', '-' or '/' at
    // 1..width-1; never at 0, so every line holds something.
    std::size_t cut = std::string::npos;
    bool at_space = false;
    for (std::size_t i = width; i > 0; --i) {
      if (rest[i] == ' ') {
        cut = i;
        at_space = true;
        break;
      }
      if (i < width && (rest[i] == '_' || rest[i] == '-' || rest[i] == '/')) {
        cut = i + 1;
        break;
      }
    }
    if (cut == std::string::npos) cut = width;  // one long word: cut it
    lines.push_back(rest.substr(0, cut));
    rest = rest.substr(at_space ? cut + 1 : cut);
  }
  lines.push_back(rest);
  return lines;
}

}  // namespace legik::sim
