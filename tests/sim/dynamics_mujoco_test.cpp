// legik's dynamics against MuJoCo's on the same robots (LittleDog; the hexapod with prismatic
// joints and oblique axes; longdog), through MujocoRobot's convention conversion:
//   mj_rne with acceleration  ↔ inverseDynamics,    mj_rne without ↔ nonlinearEffects,
//   qfrc_bias (mj_forward)    ↔ nonlinearEffects,   mj_crb + mj_fullM ↔ massMatrix.
// MuJoCo needs mj_kinematics, mj_comPos (cinert, cdof) and mj_comVel (cvel, cdof_dot) first.
//
// Armature: the generated scenes give every joint an armature (reflected rotor inertia), which
// MuJoCo adds to qM's diagonal in mj_crb but not in mj_rne (measured here: mj_rne's result
// differs from legik's rigid-body τ by nothing, qM by exactly the armature on the joint
// diagonal). legik's model has no armature, so each robot is also compiled with armature 0,
// where everything is compared directly; on the armature scenes the test asserts exactly that
// difference.
//
// Inertia: MuJoCo keeps each body's inertia in its principal axes (body_iquat, body_inertia).
// Given a non-diagonal fullinertia it diagonalizes it at compile time with its own iterative
// eigen solver, measured here to leave 1.1e-7 relative error (6e-9 kg·m²) in the hexapod's torso
// (merged links, products of inertia); that alone put mj_crb 1.1e-9 (relative to the largest
// entry) away from legik. So generateMjcf writes non-diagonal inertias already in principal axes
// (Eigen's eigen solver, ~1e-16), and CompiledInertiasEqualLegiks checks what MuJoCo compiled.
// Measured worst relative differences since, over 20 random states per robot: 4.0e-16
// (LittleDog), 3.7e-16 (hexapod), 4.1e-16 (longdog), printed by the test. The tolerance,
// 1e-12 relative to the largest entry of the reference (stricter than the 1e-9 asked for), is
// round-off of O(n) accumulated products with three orders of margin.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "support/kinematics_checks.hpp"
#include "support/read_file.hpp"

namespace legik::sim {
namespace {

constexpr double kRelTol = 1e-12;
const std::string kRobots = std::string(LEGIK_SOURCE_DIR) + "/robots/";

using testing::readFile;

Eigen::VectorXd randomVector(int size, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = u(rng);
  return x;
}

template <class A, class B>
double relativeError(const A& value, const B& reference) {
  return (value - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

struct Case {
  std::string description;
  std::string mjcf;  // committed scene, or empty: generate
};

class MujocoDynamics : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    robot = RobotDescription::load(kRobots + GetParam().description);
    model = robot.buildModel();
    xml = GetParam().mjcf.empty() ? generateMjcf(model, robot) : readFile(kRobots + GetParam().mjcf);
    RobotDescription rigid = robot;
    rigid.servo.armature = 0.0;
    rigid.servo.prismatic.reset();
    rigid_xml = generateMjcf(model, rigid);
  }
  RobotDescription robot;
  Model model;
  std::string xml, rigid_xml;
};

// Sets MuJoCo's state to (q, v, a) and runs the stages mj_rne and mj_crb need.
void setState(const MujocoRobot& mj, const Configuration& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  mj.writeConfiguration(q);
  mj.writeVelocity(v);
  mj.writeAcceleration(a);
  mj_kinematics(mj.mjModelPtr(), mj.mjDataPtr());
  mj_comPos(mj.mjModelPtr(), mj.mjDataPtr());
  mj_comVel(mj.mjModelPtr(), mj.mjDataPtr());
}

TEST_P(MujocoDynamics, CompiledInertiasEqualLegiks) {
  MujocoRobot mj(model, robot, rigid_xml);
  const mjModel* m = mj.mjModelPtr();
  double worst = 0.0;
  for (int b = 0; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    if (body.mass == 0.0) continue;  // the scene gives massless bodies a negligible inertia
    const int id = mj_name2id(m, mjOBJ_BODY, body.name.c_str());
    const mjtNum* q = m->body_iquat + 4 * id;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Matrix3d I = R * Eigen::Vector3d(m->body_inertia + 3 * id).asDiagonal() * R.transpose();
    const double error = (I - body.inertia).norm() / body.inertia.norm();
    EXPECT_LT(error, 1e-14) << body.name;
    EXPECT_LT((Eigen::Vector3d(m->body_ipos + 3 * id) - body.com).norm(), 1e-15) << body.name;
    worst = std::max(worst, error);
  }
  std::cout << "[ measured ] worst relative inertia difference: " << worst << "\n";
}

TEST_P(MujocoDynamics, ConversionKeepsPowerAndEnergyAndHasNoVelocityDerivativeTerm) {
  MujocoRobot mj(model, robot, xml);
  const mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  const int nv = model.velocityCount();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration q = testing::randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng, 1.0);
    mj.writeConfiguration(q);
    mj.writeVelocity(v);
    Eigen::VectorXd back(nv);
    mj.readVelocity(back);
    EXPECT_LT((back - v).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::Map<const Eigen::VectorXd> qvel(d->qvel, m->nv);

    // τ = Tᵀ τ_mj keeps the power: τ_mjᵀ v_mj = τᵀ v.
    const Eigen::VectorXd force_mj = randomVector(m->nv, rng, 1.0);
    Eigen::VectorXd tau(nv);
    mj.convertGeneralizedForce(force_mj.data(), tau);
    EXPECT_NEAR(force_mj.dot(qvel), tau.dot(v), 1e-14);

    // M = Tᵀ M_mj T keeps the kinetic energy: v_mjᵀ M_mj v_mj = vᵀ M v (any M_mj; row-major).
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(m->nv, m->nv);
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Mmj = A * A.transpose();
    Eigen::MatrixXd M(nv, nv);
    mj.convertMassMatrix(Mmj.data(), M);
    EXPECT_NEAR(qvel.dot(Mmj * qvel), v.dot(M * v), 1e-12 * v.dot(M * v));

    // No Ṫv term: along q(t) = q ⊕ v t (a = 0) MuJoCo's velocity T(q(t)) v stays constant.
    const Eigen::VectorXd qvel0 = qvel;
    for (double t : {0.1, 0.7}) {
      Configuration qt = q;
      integrate(model, qt, v, t);
      mj.writeConfiguration(qt);
      mj.writeVelocity(v);
      EXPECT_LT((qvel - qvel0).cwiseAbs().maxCoeff(), 1e-14) << "t = " << t;
    }
  }
}

TEST_P(MujocoDynamics, InverseDynamicsMassMatrixAndBiasAgreeAtRandomStates) {
  // Compiled twice: the rigid scene (armature 0) is compared entry by entry; the walk's scene
  // differs from it by exactly its armature, on qM's joint diagonal only.
  MujocoRobot mj(model, robot, rigid_xml), mj_armature(model, robot, xml);
  const mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  const int nv = model.velocityCount(), n = model.jointCount();
  ASSERT_EQ(m->nv, nv);
  Data data(model);
  std::mt19937 rng(12);
  std::vector<mjtNum> result(nv), full(nv * nv);
  Eigen::VectorXd tau(nv), h(nv), tau_mj(nv);
  Eigen::MatrixXd M(nv, nv), M_mj(nv, nv);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Configuration q = testing::randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng, 2.0), a = randomVector(nv, rng, 5.0);
    setState(mj, q, v, a);

    mj_rne(m, d, 1, result.data());
    mj.convertGeneralizedForce(result.data(), tau_mj);
    inverseDynamics(model, data, q, v, a, tau);
    EXPECT_LT(relativeError(tau, tau_mj), kRelTol) << "mj_rne with acceleration, trial " << trial;
    worst = std::max(worst, relativeError(tau, tau_mj));

    mj_rne(m, d, 0, result.data());
    mj.convertGeneralizedForce(result.data(), tau_mj);
    nonlinearEffects(model, data, q, v, h);
    EXPECT_LT(relativeError(h, tau_mj), kRelTol) << "mj_rne without acceleration, trial " << trial;
    worst = std::max(worst, relativeError(h, tau_mj));

    mj_crb(m, d);
    mj_fullM(m, full.data(), d->qM);
    mj.convertMassMatrix(full.data(), M_mj);
    massMatrix(model, data, q, M);
    EXPECT_LT(relativeError(M, M_mj), kRelTol) << "mj_crb, trial " << trial;
    worst = std::max(worst, relativeError(M, M_mj));

    // qfrc_bias as the forward pipeline computes it (mj_fwdVelocity's mj_rne without qacc).
    mj_forward(m, d);
    mj.convertGeneralizedForce(d->qfrc_bias, tau_mj);
    EXPECT_LT(relativeError(h, tau_mj), kRelTol) << "qfrc_bias, trial " << trial;

    // The armature scene: mj_rne unchanged, qM = M + diag(armature) on the joints.
    const mjModel* ma = mj_armature.mjModelPtr();
    mjData* da = mj_armature.mjDataPtr();
    setState(mj_armature, q, v, a);
    mj_rne(ma, da, 1, result.data());
    mj_armature.convertGeneralizedForce(result.data(), tau_mj);
    inverseDynamics(model, data, q, v, a, tau);
    EXPECT_LT(relativeError(tau, tau_mj), kRelTol) << "mj_rne ignores armature";
    mj_crb(ma, da);
    mj_fullM(ma, full.data(), da->qM);
    mj_armature.convertMassMatrix(full.data(), M_mj);
    Eigen::MatrixXd with_armature = M;
    with_armature.diagonal().head(n) += robot.servo.perJoint(model).armature;  // the hexapod's slides have their own
    EXPECT_LT(relativeError(with_armature, M_mj), kRelTol) << "mj_crb adds armature to qM's joint diagonal";
    EXPECT_GT(relativeError(M, M_mj), 10 * kRelTol) << "the armature scene really has armature";
  }
  std::cout << "[ measured ] worst relative difference to MuJoCo: " << worst << "\n";
}

INSTANTIATE_TEST_SUITE_P(Robots, MujocoDynamics,
                         ::testing::Values(Case{"littledog/littledog.robot.json", "littledog/littledog.xml"},
                                           Case{"testbots/hexapod.robot.json", ""},
                                           Case{"testbots/longdog.robot.json", ""},
                                           Case{"testbots/trotbot.robot.json", ""},
                                           Case{"testbots/bipedbot.robot.json", ""}),
                         [](const auto& info) {
                           const std::string& d = info.param.description;
                           return d.substr(d.find('/') + 1, d.find('.') - d.find('/') - 1);
                         });

}  // namespace
}  // namespace legik::sim
