// KneeSingularityGuard on LittleDog. Oracles: the straight angle against the URDF's numbers
// written out here (thigh along −z, the foot at (±0.0265, 0, −0.0985) in the shank), against
// forward kinematics (the hip-pitch-to-foot distance is largest there, its derivative zero)
// and against the foot Jacobian (the leg's 3 × 3 block loses rank there); the barrier torque
// against its law written out literally.
#include "legik/control/knee_singularity_guard.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>

#include "legik/error.hpp"
#include "legik/model/kinematics.hpp"
#include "support/allocation_counter.hpp"
#include "legik/urdf/robot_description.hpp"
#include "support/littledog_fixture.hpp"

namespace legik {
namespace {

struct Dog : testing::LittleDogFixture {
  std::vector<int> knees, feet_list;
  Eigen::VectorXd stance = robot.stanceJoints(model);
  Dog() {
    for (int leg = 0; leg < 4; ++leg) {
      knees.push_back(model.jointIndex(robot.legs[leg].knee_joint));
      feet_list.push_back(feet[leg]);
    }
  }
};

const Dog& dog() {
  static const Dog d;
  return d;
}

// The hip-pitch joint's point (the knee body's parent origin) to the foot, world, at q.
double hipToFoot(const Dog& d, Data& data, const Configuration& q, int leg) {
  forwardKinematics(d.model, data, q);
  const int parent = d.model.body(Model::bodyOfJoint(d.knees[leg])).parent;
  return (data.frame_position[d.feet[leg]] - data.body_position[parent]).norm();
}

TEST(KneeSingularityGuard, StraightAngleIsLittleDogsShankOffsetAngle) {
  const Dog& d = dog();
  const KneeSingularityGuard guard(d.model, d.knees, d.feet_list, d.stance);
  // The shank's foot point (x, −0.0985) lines up with the thigh (−z) after a rotation about y
  // by θ with x cos θ − 0.0985 sin θ = 0... for the front legs x = −0.0265, the hind +0.0265.
  const double literal = std::atan2(0.0265, 0.0985);
  for (int leg = 0; leg < 4; ++leg) {
    const double expected = leg < 2 ? -literal : literal;
    EXPECT_NEAR(guard.straightAngle(leg), expected, 1e-12) << "leg " << leg;
    // The stance knees (front −1.55, hind +1.55) bend away from straight: front −, hind +.
    EXPECT_EQ(guard.branch(leg), leg < 2 ? -1 : 1) << "leg " << leg;
    EXPECT_NEAR(guard.clearance(leg, d.stance), 1.55 - literal, 1e-12);
  }
}

TEST(KneeSingularityGuard, StraightAngleIsWhereTheLegIsLongestAndItsJacobianSingular) {
  const Dog& d = dog();
  const KneeSingularityGuard guard(d.model, d.knees, d.feet_list, d.stance);
  Data data(d.model);
  Matrix3X J(3, d.model.velocityCount());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    Configuration q = d.configuration(rng);  // random hips and base: the angle is the knee's own
    for (int leg = 0; leg < 4; ++leg) {
      const int k = d.knees[leg];
      const double s = guard.straightAngle(leg);
      const auto at = [&](double angle) {
        q.joints[k] = angle;
        return hipToFoot(d, data, q, leg);
      };
      const double longest = at(s);
      for (double delta : {1e-3, 0.01, 0.1, 0.5, 1.5})
        for (double sign : {-1.0, 1.0}) EXPECT_LT(at(s + sign * delta), longest) << "leg " << leg << " δ " << delta;
      // d'(θ*) = 0: the central difference's truncation is h² d'''/6 ~ 1e-8 · 0.1 m and its
      // round-off 1e-16 · 0.2 m / h ~ 1e-13; at 0.1 rad off the slope is ~1e-2 m/rad.
      const double h = 1e-4;
      EXPECT_NEAR((at(s + h) - at(s - h)) / (2 * h), 0.0, 1e-8) << "leg " << leg;
      // The leg's own three columns (hip roll, hip pitch, knee: the joints k−2..k) lose rank.
      q.joints[k] = s;
      forwardKinematics(d.model, data, q);
      framePositionJacobian(d.model, data, d.feet[leg], J);
      const Eigen::Matrix3d leg_block = J.middleCols<3>(k - 2);
      const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(leg_block).singularValues();
      EXPECT_LT(sv[2], 1e-12 * sv[0]) << "leg " << leg;
      q.joints[k] = d.stance[k];
      forwardKinematics(d.model, data, q);
      framePositionJacobian(d.model, data, d.feet[leg], J);
      const Eigen::Matrix3d stance_block = J.middleCols<3>(k - 2);
      EXPECT_GT(Eigen::JacobiSVD<Eigen::Matrix3d>(stance_block).singularValues()[2], 0.01);
    }
  }
}

// A biped's knee, whose foot is beyond an ankle (the bipedbot: ankle pitch and roll below the
// knee): at θ* hip pitch, knee and ankle pitch joint points line up, by forward kinematics.
TEST(KneeSingularityGuard, StraightAngleOfAKneeAboveAnAnkleLinesUpHipKneeAndAnkle) {
  const RobotDescription biped = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/bipedbot.robot.json");
  const Model model = biped.buildModel();
  const std::vector<int> feet = biped.footFrames(model);
  for (std::size_t leg = 0; leg < biped.legs.size(); ++leg) {
    SCOPED_TRACE(biped.legs[leg].name);
    const int knee = model.jointIndex(biped.legs[leg].knee_joint);
    const int kb = Model::bodyOfJoint(knee);
    ASSERT_NE(model.frame(feet[leg]).body, kb);  // the foot is not on the knee's body
    Configuration q = Configuration::neutral(model);
    q.joints = biped.stanceJoints(model);
    q.joints[knee] = KneeSingularityGuard::straightAngle(model, knee, feet[leg]);
    Data d(model);
    forwardKinematics(model, d, q);
    int ankle = model.frame(feet[leg]).body;
    while (model.body(ankle).parent != kb) ankle = model.body(ankle).parent;
    const Eigen::Vector3d to_hip = d.body_position[model.body(kb).parent] - d.body_position[kb];
    const Eigen::Vector3d to_ankle = d.body_position[ankle] - d.body_position[kb];
    // In the plane normal to the knee's axis (the hip's own offset along it does not count).
    const Eigen::Vector3d a = d.joint_axis[kb].normalized();
    const Eigen::Vector3d h = to_hip - a.dot(to_hip) * a, k = to_ankle - a.dot(to_ankle) * a;
    EXPECT_NEAR(h.normalized().dot(k.normalized()), -1.0, 1e-9);
  }
}

TEST(KneeSingularityGuard, TorqueIsTheLiteralBarrierInsideTheMarginAndZeroOutside) {
  const Dog& d = dog();
  KneeGuardSettings settings;
  settings.margin = 0.3;
  settings.stiffness = 3.0;
  settings.damping = 0.05;
  const KneeSingularityGuard guard(d.model, d.knees, d.feet_list, d.stance, settings);
  const int n = d.model.jointCount();
  Eigen::VectorXd q = d.stance, qdot = Eigen::VectorXd::Zero(n), tau = Eigen::VectorXd::Constant(n, 0.25);
  {
    testing::AllocationScope scope;
    EXPECT_EQ(guard.addTorques(q, qdot, tau), 0);  // the stance: 1.29 rad from straight
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_EQ(tau, Eigen::VectorXd::Constant(n, 0.25));

  const double literal = std::atan2(0.0265, 0.0985);
  const int hind = d.knees[3], front = d.knees[0];
  // Hind knee 0.1 rad from straight on its branch, moving towards it at 2 rad/s; front knee
  // 0.1 rad past straight (flipped), moving away from it (back towards its branch).
  q[hind] = literal + 0.1;
  qdot[hind] = -2.0;
  q[front] = -literal + 0.1;
  qdot[front] = -1.0;
  tau.setZero();
  {
    testing::AllocationScope scope;
    EXPECT_EQ(guard.addTorques(q, qdot, tau), 2);
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_NEAR(tau[hind], 3.0 * 0.2 + 0.05 * (0.2 / 0.3) * 2.0, 1e-12);  // spring + damping of the approach
  EXPECT_NEAR(tau[front], -(3.0 * 0.4), 1e-12);                       // spring only: it moves away
  for (int j = 0; j < n; ++j) {
    if (j != hind && j != front) {
      EXPECT_EQ(tau[j], 0.0) << "joint " << j;
    }
  }

  // Continuous at the margin's edge, even approaching fast.
  q = d.stance;
  qdot.setZero();
  q[hind] = literal + 0.3 - 1e-9;
  qdot[hind] = -10.0;
  tau.setZero();
  guard.addTorques(q, qdot, tau);
  EXPECT_GT(tau[hind], 0.0);
  EXPECT_LT(tau[hind], 1e-8);

  // Margin 0: off.
  settings.margin = 0.0;
  const KneeSingularityGuard off(d.model, d.knees, d.feet_list, d.stance, settings);
  q[hind] = literal;
  tau.setZero();
  EXPECT_EQ(off.addTorques(q, qdot, tau), 0);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(n));
}

TEST(KneeSingularityGuard, BadInputIsRefusedInOneLine) {
  const Dog& d = dog();
  const auto message = [&](auto&& make) {
    try {
      make();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  KneeGuardSettings bad;
  bad.margin = -0.1;
  EXPECT_NE(message([&] { KneeSingularityGuard(d.model, d.knees, d.feet_list, d.stance, bad); }).find("margin must be finite and >= 0, got -0.1"),
            std::string::npos);
  bad = {};
  bad.stiffness = std::nan("");
  EXPECT_NE(message([&] { KneeSingularityGuard(d.model, d.knees, d.feet_list, d.stance, bad); }).find("stiffness"),
            std::string::npos);
  Eigen::VectorXd straight = d.stance;
  straight[d.knees[2]] = std::atan2(0.0265, 0.0985);
  EXPECT_NE(message([&] { KneeSingularityGuard(d.model, d.knees, d.feet_list, straight); }).find("hl_knee"),
            std::string::npos);
  std::vector<int> crossed = d.feet_list;
  std::swap(crossed[0], crossed[1]);  // fr_knee with the fl foot: not below it
  EXPECT_NE(message([&] { KneeSingularityGuard(d.model, d.knees, crossed, d.stance); }).find("is not below knee joint"),
            std::string::npos);
  EXPECT_NE(message([&] { KneeSingularityGuard(d.model, d.knees, {d.feet[0]}, d.stance); }).find("4 knees but 1 feet"),
            std::string::npos);
  const KneeSingularityGuard guard(d.model, d.knees, d.feet_list, d.stance);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(guard.addTorques(d.stance, d.stance, tau), InvalidArgument);
}

// The branch as a joint limit: each knee's range narrowed to its side of the straight angle
// (LittleDog's literal one, atan2(0.0265, 0.0985)), the margin away; the other joints untouched.
TEST(KneeSingularityGuard, BranchLimitsAreTheStraightAngleMovedByTheMarginOntoTheBranch) {
  const Dog& d = dog();
  const KneeSingularityGuard guard(d.model, d.knees, d.feet_list, d.stance);
  const JointLimits urdf = JointLimits::of(d.model);
  JointLimits limits = urdf;
  guard.narrowToBranches(0.1, d.stance, limits);
  const double literal = std::atan2(0.0265, 0.0985);
  for (int leg = 0; leg < 4; ++leg) {
    const int k = d.knees[leg];
    if (leg < 2) {  // front knees bend negative: the upper end moves to −θ* − 0.1
      EXPECT_NEAR(limits.upper[k], -literal - 0.1, 1e-12) << "leg " << leg;
      EXPECT_EQ(limits.lower[k], urdf.lower[k]);
    } else {
      EXPECT_NEAR(limits.lower[k], literal + 0.1, 1e-12) << "leg " << leg;
      EXPECT_EQ(limits.upper[k], urdf.upper[k]);
    }
    EXPECT_GT(d.stance[k], limits.lower[k]);  // the stance keeps room inside
    EXPECT_LT(d.stance[k], limits.upper[k]);
  }
  for (int j = 0; j < urdf.size(); ++j) {
    if (std::find(d.knees.begin(), d.knees.end(), j) != d.knees.end()) continue;
    EXPECT_EQ(limits.lower[j], urdf.lower[j]);
    EXPECT_EQ(limits.upper[j], urdf.upper[j]);
  }
  EXPECT_THROW(guard.narrowToBranches(0.0, d.stance, limits), InvalidArgument);
  // A margin wider than the stance's own clearance (1.55 − θ*) leaves the stance no room.
  try {
    guard.narrowToBranches(1.5, d.stance, limits);
    ADD_FAILURE() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("fl_knee"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace legik
