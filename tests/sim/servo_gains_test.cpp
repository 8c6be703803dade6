// Per-joint-kind servo gains (the description's "servo": {..., "prismatic": {...}}) in the walk:
// the hexapod's telescopic legs stand on their own N/m gains in servo mode (MuJoCo's actuator
// force as the oracle of the law that acted), and torque mode's armature correction (the slides'
// own armature, which the torque controller's one-for-all armature lacks) against MuJoCo's
// inverse dynamics of the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "legik/control/contact_consistent_torques.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kHexapod = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/hexapod.robot.json";

// The hexapod with its slides' gains by describe's rules at its hand-written stance
// (docs/hexapod.md): N/m, N·s/m, kg.
RobotDescription hexapodWithSlideGains() {
  RobotDescription robot = RobotDescription::load(kHexapod);
  robot.servo.prismatic = ServoGains{10300.0, 165.0, 0.59};
  return robot;
}

std::vector<int> slides(const Model& m) {
  std::vector<int> out;
  for (int j = 0; j < m.jointCount(); ++j)
    if (m.body(Model::bodyOfJoint(j)).joint_type == JointType::Prismatic) out.push_back(j);
  return out;
}

struct Stood {
  Eigen::VectorXd q, v, force;  // joints: position, velocity, MuJoCo's actuator force
};

// The walk's servo-mode settling (settle(): the servos hold the stance for settle_time).
Stood standInServoMode(const RobotDescription& robot) {
  WalkOptions o;
  o.gait = "wave";
  o.out = "";
  o.figures = false;
  o.physics_floor = false;
  WalkSimulation sim(robot, makeSettings(robot, o, parseMethod("method3")));
  sim.settle();
  const int n = sim.model().jointCount();
  Configuration q = Configuration::neutral(sim.model());
  Eigen::VectorXd v(sim.model().velocityCount()), force(sim.model().velocityCount());
  sim.mujoco().readConfiguration(q);
  sim.mujoco().readVelocity(v);
  sim.mujoco().convertGeneralizedForce(sim.mujoco().mjDataPtr()->qfrc_actuator, force);
  return {q.joints, v.head(n), force.head(n)};
}

// The force MuJoCo applied to each slide at the end of the settling is the servo law of `gains`
// (τ = kp (q* − q) − kd q̇, clamped to the effort limit), the state measured a tick (2 ms) after
// the servo read it: to 2 % of the force, the robot nearly at rest.
void expectSlidesFollowTheLaw(const Model& model, const Eigen::VectorXd& stance, const Eigen::VectorXd& limits,
                              const Stood& s, const ServoGains& gains) {
  for (int j : slides(model)) {
    const double law = std::clamp(gains.kp * (stance[j] - s.q[j]) - gains.kd * s.v[j], -limits[j], limits[j]);
    EXPECT_NEAR(s.force[j], law, 0.02 * std::abs(s.force[j]) + 1e-3) << model.jointName(j) << " at " << s.q[j] << " m";
  }
}

TEST(ServoGains, HexapodSlidesStandOnTheirOwnGainsInServoMode) {
  const RobotDescription robot = hexapodWithSlideGains();
  const Model model = robot.buildModel();
  const Eigen::VectorXd stance = robot.stanceJoints(model), limits = robot.torqueLimits(model);
  const Stood with = standInServoMode(robot);
  expectSlidesFollowTheLaw(model, stance, limits, with, *robot.servo.prismatic);
  for (int j : slides(model)) {
    // The slides hold: they carry their legs' load, within a few mm of the stance (not on the
    // stop 30 mm below, where the top-level gains leave them; below).
    EXPECT_GT(with.force[j], 1.0) << model.jointName(j);
    EXPECT_LT(std::abs(stance[j] - with.q[j]), 0.01) << model.jointName(j);
  }
  // Without the block the slides read the revolute kp (20) and kd as N/m and N·s/m, as every
  // description did before the block: that law acts, and a slide carrying load sits on its stop.
  RobotDescription before = robot;
  before.servo.prismatic.reset();
  const Stood without = standInServoMode(before);
  expectSlidesFollowTheLaw(model, stance, limits, without, before.servo.of(JointType::Revolute));
  double lowest = 0.0;
  for (int j : slides(model)) lowest = std::min(lowest, without.q[j] - model.body(Model::bodyOfJoint(j)).lower_limit);
  EXPECT_LT(lowest, 1e-3) << "one slide on its stop";
}

// Torque mode: the torque controller adds one armature to every joint (the revolute joints');
// WalkSimulation adds the slides' remaining ΔA a to their torques. With M + ΔA, the same a and f
// and τ + ΔA a satisfy the equation of motion, since ΔA lies on joint rows only. Oracle:
// MuJoCo's inverse dynamics of the walk's scene (its armature per joint), constraints off, equals
// Sᵀ(τ + ΔA a) + J_cᵀ f.
TEST(ServoGains, SlidesArmatureAddedToTheTorquesRealizesThePlannedAcceleration) {
  const RobotDescription robot = hexapodWithSlideGains();
  ASSERT_NE(robot.servo.prismatic->armature, robot.servo.armature);
  const Model model = robot.buildModel();
  MujocoRobot mj(model, robot, generateMjcf(model, robot));
  mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  m->opt.disableflags |= mjDSBL_CONSTRAINT;  // no contact or limit forces: qfrc_inverse = M a + h
  const int n = model.jointCount(), nv = model.velocityCount(), legs = static_cast<int>(robot.legs.size());
  const std::vector<int> feet = robot.footFrames(model);
  const Eigen::VectorXd extra = robot.servo.perJoint(model).armature.array() - robot.servo.armature;

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration q = Configuration::neutral(model);
  q.joints = robot.stanceJoints(model);
  q.base_position.z() = 0.2;
  Eigen::VectorXd v(nv), a(nv);
  for (int k = 0; k < nv; ++k) {
    v[k] = 0.5 * u(rng);
    a[k] = 3.0 * u(rng);
  }
  Data data(model);
  Eigen::MatrixXd M(nv, nv), Jc(3 * legs, nv);
  Eigen::VectorXd h(nv);
  massMatrix(model, data, q, M);
  M.diagonal().head(n).array() += robot.servo.armature;  // as LocomotionTorqueController
  nonlinearEffects(model, data, q, v, h);
  forwardKinematics(model, data, q);
  for (int leg = 0; leg < legs; ++leg) {
    Matrix3X J(3, nv);
    framePositionJacobian(model, data, feet[leg], J);
    Jc.middleRows(3 * leg, 3) = J;
  }
  ContactConsistentTorques id(n, legs);
  const ContactTorques& r = id.solve(M, h, Jc, a);
  ASSERT_LT(r.residual, 1e-9 * h.norm());

  mj.writeConfiguration(q);
  mj.writeVelocity(v);
  mj.writeAcceleration(a);
  mj_inverse(m, d);
  Eigen::VectorXd inverse(nv);
  mj.convertGeneralizedForce(d->qfrc_inverse, inverse);

  Eigen::VectorXd corrected = Jc.transpose() * r.forces.head(3 * legs), plain = corrected;
  corrected.head(n) += r.tau + extra.cwiseProduct(a.head(n));
  plain.head(n) += r.tau;
  const double scale = inverse.cwiseAbs().maxCoeff();
  EXPECT_LT((corrected - inverse).cwiseAbs().maxCoeff(), 1e-9 * scale) << (corrected - inverse).transpose();
  // Without the correction the slides' rows miss ΔA a (so the check above could fail).
  for (int j : slides(model)) EXPECT_NEAR(inverse[j] - plain[j], extra[j] * a[j], 1e-9 * scale) << model.jointName(j);
  EXPECT_GT((plain - inverse).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

}  // namespace
}  // namespace legik::sim
