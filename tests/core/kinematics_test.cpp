#include "legik/model/kinematics.hpp"

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "support/kinematics_checks.hpp"
#include "support/random_robot.hpp"

namespace legik {
namespace {

using testing::numericAngularJacobian;
using testing::numericJacobian;
using testing::randomConfiguration;

constexpr double kTol = 1e-6;

class RandomRobotKinematics : public ::testing::TestWithParam<int> {};

TEST_P(RandomRobotKinematics, FrameJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(GetParam());
  const Model model = testing::randomRobot(rng);
  Data data(model);
  Matrix6X J(6, model.velocityCount());
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    forwardKinematics(model, data, q);
    for (int f = 0; f < model.frameCount(); ++f) {
      frameJacobian(model, data, f, J);
      const Matrix3X Jp = numericJacobian(model, q, [&](const Configuration& c) {
        return testing::framePosition(model, c, f);
      });
      const Matrix3X Jw = numericAngularJacobian(model, q, [&](const Configuration& c) {
        Data d(model);
        forwardKinematics(model, d, c);
        return d.frame_rotation[f];
      });
      EXPECT_LT((J.topRows<3>() - Jp).cwiseAbs().maxCoeff(), kTol) << model.frame(f).name;
      EXPECT_LT((J.bottomRows<3>() - Jw).cwiseAbs().maxCoeff(), kTol) << model.frame(f).name;
    }
  }
}

TEST_P(RandomRobotKinematics, CogJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(100 + GetParam());
  const Model model = testing::randomRobot(rng);
  Data data(model);
  Matrix3X J(3, model.velocityCount());
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    cogJacobian(model, data, J);
    const Matrix3X Jn = numericJacobian(model, q, [&](const Configuration& c) { return testing::cogPosition(model, c); });
    EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), kTol);
  }
}

TEST_P(RandomRobotKinematics, CogJacobianIsTheMassWeightedMeanOfLinkComJacobians) {
  std::mt19937 rng(200 + GetParam());
  const Model model = testing::randomRobot(rng);
  Data data(model);
  const Configuration q = randomConfiguration(model, rng);
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  Matrix3X J(3, model.velocityCount()), Jk(3, model.velocityCount());
  Matrix3X sum = Matrix3X::Zero(3, model.velocityCount());
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.bodyCount(); ++b) {
    pointJacobian(model, data, b, data.body_com[b], Jk);
    sum += model.body(b).mass / model.totalMass() * Jk;
    cog += model.body(b).mass / model.totalMass() * data.body_com[b];
  }
  cogJacobian(model, data, J);
  EXPECT_LT((J - sum).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((data.cog - cog).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomRobotKinematics, ::testing::Values(1, 2, 3, 4));

TEST(Kinematics, BaseJacobianSelectsTheBaseVelocity) {
  std::mt19937 rng(7);
  const Model model = testing::randomRobot(rng);
  Matrix6X J(6, model.velocityCount());
  baseJacobian(model, J);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(model.velocityCount());
  EXPECT_TRUE((J * v).isApprox(v.tail<6>()));
  // The base frame's own Jacobian is J_B.
  Data data(model);
  forwardKinematics(model, data, randomConfiguration(model, rng));
  Matrix6X Jf(6, model.velocityCount());
  frameJacobian(model, data, model.frameIndex(model.body(0).name), Jf);
  EXPECT_LT((Jf - J).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Kinematics, IntegrateIsTheExponentialOfTheWorldAngularVelocity) {
  std::mt19937 rng(8);
  const Model model = testing::randomRobot(rng);
  Configuration q = randomConfiguration(model, rng);
  const Eigen::Matrix3d R0 = q.base_orientation.toRotationMatrix();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.velocityCount());
  v.tail<3>() = Eigen::Vector3d(0.3, -0.2, 0.5);
  integrate(model, q, v, 0.5);
  const Eigen::Matrix3d R1 = q.base_orientation.toRotationMatrix();
  EXPECT_TRUE(rotationLog(R1 * R0.transpose()).isApprox(0.5 * v.tail<3>(), 1e-12));
}

TEST(Kinematics, UpdateAfterConstructionDoesNotAllocate) {
  std::mt19937 rng(9);
  const Model model = testing::randomRobot(rng);
  Data data(model);
  Matrix3X Jp(3, model.velocityCount()), Jc(3, model.velocityCount());
  Matrix6X Jf(6, model.velocityCount());
  Configuration q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(model.velocityCount());
  testing::AllocationScope scope;
  for (int i = 0; i < 10; ++i) {
    integrate(model, q, v, 1e-3);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    cogJacobian(model, data, Jc);
    pointJacobian(model, data, model.bodyCount() - 1, data.body_position.back(), Jp);
    frameJacobian(model, data, model.frameCount() - 1, Jf);
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace legik
