// computeMetrics on logs written here, against literal formulas: the mean speed counts the cycles
// after the first up to the final stand, the body's roll and pitch rms the ticks at t >= 0 (the
// settling before is not the gait).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "legik/sim/walk_log.hpp"

namespace legik::sim {
namespace {

WalkSample sampleAt(double t) {
  WalkSample s;
  s.t = t;
  s.cog = s.cog_desired = Eigen::Vector3d::Zero();
  for (auto* a : {&s.foot_desired, &s.foot, &s.contact_velocity, &s.planned_force}) a->fill(Eigen::Vector3d::Zero());
  s.base_position = Eigen::Vector3d(0.0, 0.0, 0.3);
  s.base_rpy = s.base_twist = Eigen::Vector3d::Zero();
  s.joint_qdot = Eigen::VectorXd::Zero(12);
  return s;
}

TEST(WalkMetrics, SpeedCountsTheSteadyCyclesAndAttitudeTheGait) {
  // 0.5 s of settling, badly tilted and moving back; then 4 cycles of 0.5 s: the first at half
  // the pace, the next three at 0.3 m/s, with a roll of amplitude 0.1 rad and a pitch of
  // -0.02 rad; then 0.25 s of standing still, level. Sampled at 1 kHz.
  std::vector<WalkSample> log;
  const double dt = 1e-3, roll = 0.1, pitch = -0.02, v = 0.3, period = 0.5;
  for (int i = -500; i < 2250; ++i) {
    WalkSample s = sampleAt(i * dt);
    if (i < 0) {
      s.base_rpy = Eigen::Vector3d(0.5, 0.5, 0.0);
      s.base_twist = Eigen::Vector3d(-1.0, 0.0, 0.0);
    } else if (i < 2000) {
      s.base_rpy = Eigen::Vector3d(roll * std::sin(2 * std::numbers::pi * s.t / period), pitch, 0.0);
      s.base_twist = Eigen::Vector3d(i < 500 ? 0.5 * v : v, 0.0, 0.0);
      s.swing.insert(i % 500 < 250 ? 0 : 1);  // a leg in the air until the stand
    }
    log.push_back(s);
  }
  const WalkMetrics m = computeMetrics(log, 4, {}, 3, 1.0, 0.0, period);
  EXPECT_NEAR(m.speed, v, 1e-12);
  // Over t >= 0: 2000 ticks of a sine over whole periods (Σ sin² = N/2) and 250 level ones.
  EXPECT_NEAR(m.roll_rms, std::sqrt(roll * roll * 1000.0 / 2250.0), 1e-9);
  EXPECT_NEAR(m.pitch_rms, std::abs(pitch) * std::sqrt(2000.0 / 2250.0), 1e-12);
  // Less than two cycles: the mean over every tick at t >= 0.
  std::vector<WalkSample> short_log(log.begin(), log.begin() + 500 + 400);
  EXPECT_NEAR(computeMetrics(short_log, 4, {}, 3, 1.0, 0.0, period).speed, 0.5 * v, 1e-12);
}

}  // namespace
}  // namespace legik::sim
