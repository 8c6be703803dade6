#include <algorithm>
#include <cmath>
#include <limits>

#include "legik/sim/walk_log.hpp"

namespace legik::sim {

namespace {
double median(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
  return xs[xs.size() / 2];
}

// Heading (yaw) frame coordinates of each foot relative to the feet's centroid.
std::array<Eigen::Vector2d, 4> stanceShape(const WalkSample& s) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : s.foot) centroid += 0.25 * f.head<2>();
  const double c = std::cos(s.base_rpy.z()), sn = std::sin(s.base_rpy.z());
  std::array<Eigen::Vector2d, 4> shape;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector2d d = s.foot[leg].head<2>() - centroid;
    shape[leg] = {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
  }
  return shape;
}

}  // namespace

WalkMetrics computeMetrics(const std::vector<WalkSample>& log, const std::array<int, 4>& knees, int method,
                           double touchdown_force) {
  WalkMetrics m;
  if (log.empty()) return m;
  m.duration = log.back().t - log.front().t;
  m.distance = log.back().base_position.x() - log.front().base_position.x();
  double cog_sq = 0.0, lf_sq = 0.0, e_sum = 0.0;
  int lf_n = 0, e_n = 0, saturated = 0;
  m.min_stability_margin = std::numeric_limits<double>::infinity();
  std::vector<double> knee_changes, torque_changes;
  long infeasible = 0;
  // Ticks within ±2 of a contact switch (a lift-off 4→3 or a touch-down 3→4: the swing leg
  // changes) belong to that switch; the rest are "elsewhere".
  std::vector<bool> near_switch(log.size(), false);
  for (size_t i = 0; i < log.size(); ++i)
    if (log[i].lift_off || (i > 0 && log[i].swing_leg != log[i - 1].swing_leg))
      for (size_t k = (i >= 2 ? i - 2 : 0); k <= std::min(log.size() - 1, i + 2); ++k) near_switch[k] = true;
  // Stance slip: each foot's displacement from where its current stance began.
  std::array<Eigen::Vector2d, 4> anchor;
  anchor.fill(Eigen::Vector2d::Zero());
  std::array<bool, 4> in_stance{};
  long stance_ticks = 0, unloaded_ticks = 0;

  for (size_t i = 0; i < log.size(); ++i) {
    const WalkSample& s = log[i];
    const double e = (s.cog_desired.head<2>() - s.cog.head<2>()).norm();
    cog_sq += e * e;
    m.cog_max = std::max(m.cog_max, e);
    if (s.swing_leg >= 0) {
      m.min_stability_margin = std::min(m.min_stability_margin, s.stability_margin);
      const double E = method == 1 ? 0.0 : method == 2 ? s.norm_E2 : s.norm_E3;
      if (!std::isnan(E)) {  // NaN: not sampled on this tick
        e_sum += E;
        ++e_n;
        m.max_E = std::max(m.max_E, E);
      }
    }
    if (s.swing_leg == 0) {
      const double ez = std::abs(s.foot_desired[0].z() - s.foot[0].z());
      lf_sq += ez * ez;
      ++lf_n;
      m.lf_swing_z_max = std::max(m.lf_swing_z_max, ez);
    }
    m.peak_joint_qdot = std::max(m.peak_joint_qdot, s.joint_qdot.cwiseAbs().maxCoeff());
    if (s.torque.size() > 0) m.peak_torque = std::max(m.peak_torque, s.torque.cwiseAbs().maxCoeff());
    infeasible += s.forces_feasible ? 0 : 1;
    saturated += s.saturated ? 1 : 0;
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
          for (int leg = 0; leg < 4; ++leg)
            if (log[k].stance[leg] && log[k - 1].stance[leg])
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
    for (int leg = 0; leg < 4; ++leg) {
      if (!s.stance[leg]) {
        in_stance[leg] = false;
        continue;
      }
      if (!in_stance[leg]) anchor[leg] = s.foot[leg].head<2>();
      in_stance[leg] = true;
      m.stance_slip_max = std::max(m.stance_slip_max, (s.foot[leg].head<2>() - anchor[leg]).norm());
      ++stance_ticks;
      if (s.contact_force[leg] < touchdown_force) ++unloaded_ticks;
    }
  }
  m.stance_contact_lost = stance_ticks ? static_cast<double>(unloaded_ticks) / stance_ticks : 0.0;
  const std::array<Eigen::Vector2d, 4> first = stanceShape(log.front()), last = stanceShape(log.back());
  for (int leg = 0; leg < 4; ++leg) m.final_stance_error = std::max(m.final_stance_error, (last[leg] - first[leg]).norm());
  m.final_height_error = std::abs(log.back().base_position.z() - log.front().base_position.z());
  m.cog_rms = std::sqrt(cog_sq / log.size());
  m.lf_swing_z_rms = lf_n ? std::sqrt(lf_sq / lf_n) : 0.0;
  m.mean_E = e_n ? e_sum / e_n : 0.0;
  if (!std::isfinite(m.min_stability_margin)) m.min_stability_margin = 0.0;
  m.saturated_share = static_cast<double>(saturated) / log.size();
  m.median_knee_change = median(knee_changes);
  m.median_torque_change = median(torque_changes);
  m.infeasible_force_share = static_cast<double>(infeasible) / log.size();
  m.switch_jump_ratio = m.median_knee_change > 0 ? m.switch_jump_max / m.median_knee_change : 0.0;
  return m;
}

}  // namespace legik::sim
