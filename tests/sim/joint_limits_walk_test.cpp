// Joint limits in the solve (WalkSettings::joint_limits), in a walk that reaches them: the
// hexapod testbot's servo-mode wave, whose stance leaves a tibia 0.5 rad from its limit and
// whose slides sag onto their stops (docs/hexapod.md). Without limits the integrated command q*
// runs past the joints' ranges (the positive control: this walk does reach them); with them it
// never leaves them, at every tick, and the walk reports the ticks it held a joint.
#include <gtest/gtest.h>

#include <string>

#include "legik/ik/joint_bounds.hpp"
#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik {
namespace {

// The largest distance of q* outside its range over the first `seconds` of the walk.
double worstExcursion(const char* joint_limits, double seconds, sim::WalkMetrics* metrics) {
  const RobotDescription robot =
      RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/hexapod.robot.json");
  sim::WalkOptions o;
  o.gait = "wave";
  o.controller = "method3";
  o.joint_limits = joint_limits;
  sim::WalkSettings settings = sim::makeSettings(robot, o, BalanceMethod::Method3);
  sim::WalkSimulation walk(robot, settings);
  walk.settle();
  const JointLimits limits = JointLimits::of(walk.model());
  double worst = 0.0;
  while (walk.time() < seconds && walk.tick()) {
    const Eigen::VectorXd& q = walk.commandedJoints();
    for (int j = 0; j < limits.size(); ++j)
      worst = std::max({worst, q[j] - limits.upper[j], limits.lower[j] - q[j]});
  }
  if (metrics) *metrics = walk.metrics();
  return worst;
}

TEST(JointLimitsInTheWalk, TheServoCommandStaysInsideTheJointRanges) {
  const double seconds = 3.0;
  sim::WalkMetrics off;
  EXPECT_GT(worstExcursion("off", seconds, &off), 0.05);  // without: q* leaves a range
  // ... and the servo presses the measured joint past its stop (docs/hexapod.md: a tibia at
  // 0.553 rad against its 0.5 rad limit), which the walk reports.
  EXPECT_GT(off.max_stop_depth, 0.01);
  EXPECT_GT(off.joint_stop_share, 0.0);
  sim::WalkMetrics m;
  EXPECT_LE(worstExcursion("position", seconds, &m), 1e-9);
  EXPECT_GT(m.joint_limit_share, 0.0);  // and the walk says it held joints
  EXPECT_GT(m.joints_held_max, 0);
}

}  // namespace
}  // namespace legik
