#include <algorithm>
#include <cmath>
#include <numbers>

#include "legik/sim/walk_log.hpp"

namespace legik::sim {

namespace {
double median(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
  return xs[xs.size() / 2];
}

double wrap(double a) {
  a = std::fmod(a, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  return a;
}

// Heading (yaw) frame coordinates of each foot relative to the feet's centroid.
PerLeg<Eigen::Vector2d> stanceShape(const WalkSample& s, int legs) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (int leg = 0; leg < legs; ++leg) centroid += s.foot[leg].head<2>() / legs;
  const double c = std::cos(s.base_rpy.z()), sn = std::sin(s.base_rpy.z());
  PerLeg<Eigen::Vector2d> shape{};
  for (int leg = 0; leg < legs; ++leg) {
    const Eigen::Vector2d d = s.foot[leg].head<2>() - centroid;
    shape[leg] = {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
  }
  return shape;
}

// Each stretch of a constant command target over gait time (the settling before t = 0 is no
// part of one): the mean commanded and achieved twist after the blend, over the last whole
// number of gait cycles of it when it holds one (the crawl sways the body ~2 cm sideways each
// cycle: over a part of a cycle that sway is mistaken for velocity), and the rms of the achieved
// against the filtered command, tick by tick.
std::vector<CommandSegment> commandSegments(const std::vector<WalkSample>& log, double blend_time, double period) {
  std::vector<CommandSegment> out;
  std::size_t a = 0;
  while (a < log.size() && log[a].t < 0.0) ++a;
  for (std::size_t i = a + 1; i <= log.size(); ++i) {
    if (i < log.size() && log[i].command_target == log[a].command_target) continue;
    CommandSegment seg;
    seg.start = log[a].t;
    seg.end = log[i - 1].t;
    seg.commanded = log[a].command_target;
    double from = seg.start + blend_time;
    if (period > 0.0 && seg.end - from >= period) from = seg.end - period * std::floor((seg.end - from) / period);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t k = a; k < i; ++k) {
      if (log[k].t < from) continue;
      sum += log[k].base_twist;
      sq += (log[k].base_twist - log[k].command).cwiseAbs2();
      ++n;
    }
    if (n > 0) {
      seg.achieved = sum / n;
      seg.rms_error = (sq / n).cwiseSqrt();
    }
    out.push_back(seg);
    a = i;
  }
  return out;
}

// The mean of v_x over the whole cycles after the first, [T, N T] with N the cycles up to the
// last tick with a leg in the air (the walk's final stand is not its pace); over t >= 0 when
// that leaves less than one cycle.
double meanSpeed(const std::vector<WalkSample>& log, double period) {
  double last_swing = 0.0;
  for (const WalkSample& s : log)
    if (!s.swing.empty()) last_swing = s.t;
  const double cycles = period > 0.0 ? std::ceil(last_swing / period - 1e-6) : 0.0;
  double steady = 0.0, all = 0.0;
  long steady_n = 0, all_n = 0;
  for (const WalkSample& s : log) {
    if (s.t < 0.0) continue;
    all += s.base_twist.x();
    ++all_n;
    if (cycles >= 2.0 && s.t >= period && s.t < cycles * period) {
      steady += s.base_twist.x();
      ++steady_n;
    }
  }
  return steady_n > 0 ? steady / steady_n : all_n > 0 ? all / all_n : 0.0;
}

}  // namespace

WalkMetrics computeMetrics(const std::vector<WalkSample>& log, int legs, const std::vector<int>& knees, int method,
                           double touchdown_force, double blend_time, double period) {
  WalkMetrics m;
  if (log.empty()) return m;
  m.duration = log.back().t - log.front().t;
  m.distance = log.back().base_position.x() - log.front().base_position.x();
  m.base_drift = (log.back().base_position.head<2>() - log.front().base_position.head<2>()).norm();
  double cog_sq = 0.0, lf_sq = 0.0, e_sum = 0.0, heading_sq = 0.0;
  int lf_n = 0, e_n = 0, saturated = 0, held = 0, at_stop = 0;
  m.min_stability_margin = std::numeric_limits<double>::infinity();
  std::vector<double> knee_changes, torque_changes;
  long infeasible = 0, cone_fallbacks = 0;
  // Ticks within ±2 of a contact switch (a lift-off or a touch-down: the swinging legs change)
  // belong to that switch; the rest are "elsewhere".
  std::vector<bool> near_switch(log.size(), false);
  for (size_t i = 0; i < log.size(); ++i)
    if (log[i].lift_off || (i > 0 && log[i].swing != log[i - 1].swing))
      for (size_t k = (i >= 2 ? i - 2 : 0); k <= std::min(log.size() - 1, i + 2); ++k) near_switch[k] = true;
  // Stance slip: each contact point's sliding since its current stance began (its sliding
  // velocity integrated), and each centre's travel from where that stance began.
  PerLeg<Eigen::Vector2d> anchor{}, slid{};
  PerLeg<bool> in_stance{};
  long stance_ticks = 0, unloaded_ticks = 0;
  double yaw_unwrapped = 0.0;
  double roll_sq = 0.0, pitch_sq = 0.0;
  long gait_ticks = 0;

  for (size_t i = 0; i < log.size(); ++i) {
    const WalkSample& s = log[i];
    const double dt = i > 0 ? s.t - log[i - 1].t : 0.0;
    const double e = (s.cog_desired.head<2>() - s.cog.head<2>()).norm();
    cog_sq += e * e;
    m.cog_max = std::max(m.cog_max, e);
    if (s.t >= 0.0) {
      ++gait_ticks;
      roll_sq += s.base_rpy.x() * s.base_rpy.x();
      pitch_sq += s.base_rpy.y() * s.base_rpy.y();
    }
    const double heading_error = wrap(s.base_rpy.z() - s.heading_reference);
    heading_sq += heading_error * heading_error;
    if (i > 0) yaw_unwrapped += wrap(s.base_rpy.z() - log[i - 1].base_rpy.z());
    if (!s.swing.empty()) {
      m.min_stability_margin = std::min(m.min_stability_margin, s.stability_margin);
      const double E = method == 1 ? 0.0 : method == 2 ? s.norm_E2 : s.norm_E3;
      if (!std::isnan(E)) {  // NaN: not sampled on this tick
        e_sum += E;
        ++e_n;
        m.max_E = std::max(m.max_E, E);
      }
    }
    if (s.swing.contains(0)) {
      const double ez = std::abs(s.foot_desired[0].z() - s.foot[0].z());
      lf_sq += ez * ez;
      ++lf_n;
      m.lf_swing_z_max = std::max(m.lf_swing_z_max, ez);
    }
    m.peak_joint_qdot = std::max(m.peak_joint_qdot, s.joint_qdot.cwiseAbs().maxCoeff());
    if (s.torque.size() > 0) m.peak_torque = std::max(m.peak_torque, s.torque.cwiseAbs().maxCoeff());
    infeasible += s.forces_feasible ? 0 : 1;
    m.cone_usage_max = std::max(m.cone_usage_max, s.cone_usage);
    cone_fallbacks += s.cone_fallback;
    saturated += s.saturated ? 1 : 0;
    held += s.joints_held > 0 ? 1 : 0;
    at_stop += s.stop_depth > WalkMetrics::kStopTolerance ? 1 : 0;
    m.max_stop_depth = std::max(m.max_stop_depth, s.stop_depth);
    m.joints_held_max = std::max(m.joints_held_max, s.joints_held);
    m.max_constraint_residual = std::max(m.max_constraint_residual, s.constraint_residual);
    if (i > 0) {
      double change = 0.0;
      for (int knee : knees)
        if (knee >= 0) change = std::max(change, std::abs(s.joint_qdot[knee] - log[i - 1].joint_qdot[knee]));
      if (s.lift_off) {
        // The switch's jump: the largest knee change over the ticks around the switch.
        double jump = 0.0;
        for (size_t k = i; k <= std::min(log.size() - 1, i + 2); ++k)
          for (int knee : knees)
            if (knee >= 0) jump = std::max(jump, std::abs(log[k].joint_qdot[knee] - log[k - 1].joint_qdot[knee]));
        m.switch_jumps.push_back(jump);
        m.switch_jump_max = std::max(m.switch_jump_max, jump);
        // The same ticks' torque and (measured normal) contact-force changes.
        for (size_t k = i; k <= std::min(log.size() - 1, i + 2); ++k) {
          if (log[k].torque.size() == log[k - 1].torque.size() && log[k].torque.size() > 0)
            m.switch_torque_jump_max =
                std::max(m.switch_torque_jump_max, (log[k].torque - log[k - 1].torque).cwiseAbs().maxCoeff());
          for (int leg = 0; leg < legs; ++leg)
            if (log[k].stance.contains(leg) && log[k - 1].stance.contains(leg))
              m.switch_force_jump_max = std::max(m.switch_force_jump_max,
                                                 std::abs(log[k].contact_force[leg] - log[k - 1].contact_force[leg]));
        }
      } else if (!near_switch[i]) {
        knee_changes.push_back(change);
        if (s.torque.size() > 0 && s.torque.size() == log[i - 1].torque.size())
          torque_changes.push_back((s.torque - log[i - 1].torque).cwiseAbs().maxCoeff());
      }
    }
    if (hasFallen(s.base_position.z(), s.base_rpy, log.front().base_position.z())) m.fell = true;
    for (int leg = 0; leg < legs; ++leg) {
      if (!s.stance.contains(leg)) {
        in_stance[leg] = false;
        continue;
      }
      if (!in_stance[leg]) {
        anchor[leg] = s.foot[leg].head<2>();
        slid[leg].setZero();
      } else if (s.contact_force[leg] >= touchdown_force) {
        // Sliding is the contact point moving while the foot touches the ground (a stance foot
        // that has not found the ground yet moves in the air; that is not slip).
        slid[leg] += dt * s.contact_velocity[leg].head<2>();
      }
      in_stance[leg] = true;
      m.stance_slip_max = std::max(m.stance_slip_max, slid[leg].norm());
      m.stance_centre_travel_max = std::max(m.stance_centre_travel_max, (s.foot[leg].head<2>() - anchor[leg]).norm());
      ++stance_ticks;
      if (s.contact_force[leg] < touchdown_force) ++unloaded_ticks;
    }
  }
  m.stance_contact_lost = stance_ticks ? static_cast<double>(unloaded_ticks) / stance_ticks : 0.0;
  const PerLeg<Eigen::Vector2d> first = stanceShape(log.front(), legs), last = stanceShape(log.back(), legs);
  for (int leg = 0; leg < legs; ++leg) m.final_stance_error = std::max(m.final_stance_error, (last[leg] - first[leg]).norm());
  m.final_height_error = std::abs(log.back().base_position.z() - log.front().base_position.z());
  m.cog_rms = std::sqrt(cog_sq / log.size());
  m.lf_swing_z_rms = lf_n ? std::sqrt(lf_sq / lf_n) : 0.0;
  m.mean_E = e_n ? e_sum / e_n : 0.0;
  if (!std::isfinite(m.min_stability_margin)) m.min_stability_margin = 0.0;
  m.saturated_share = static_cast<double>(saturated) / log.size();
  m.joint_limit_share = static_cast<double>(held) / log.size();
  m.joint_stop_share = static_cast<double>(at_stop) / log.size();
  m.median_knee_change = median(knee_changes);
  m.median_torque_change = median(torque_changes);
  m.infeasible_force_share = static_cast<double>(infeasible) / log.size();
  m.cone_fallback_share = static_cast<double>(cone_fallbacks) / log.size();
  m.switch_jump_ratio = m.median_knee_change > 0 ? m.switch_jump_max / m.median_knee_change : 0.0;
  m.command_segments = commandSegments(log, blend_time, period);
  m.final_heading_error = wrap(log.back().base_rpy.z() - log.back().heading_reference);
  m.heading_error_rms = std::sqrt(heading_sq / log.size());
  m.turned = yaw_unwrapped;
  m.speed = meanSpeed(log, period);
  if (gait_ticks > 0) {
    m.roll_rms = std::sqrt(roll_sq / gait_ticks);
    m.pitch_rms = std::sqrt(pitch_sq / gait_ticks);
  }
  return m;
}

}  // namespace legik::sim
