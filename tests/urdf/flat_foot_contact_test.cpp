// Flat feet (issue 21) in the controllers, on the bipedbot (two flat soles of four points): the
// 6-D stance rows are the foot frame's velocity and its link's angular velocity, the contact-point
// rows the sole points' velocities, and the acceleration-level targets −J̇v their drifts, each
// against central finite differences of forward kinematics along the integrated motion; a
// standing solve keeps every sole point still; the inverse dynamics puts pushing forces at the
// sole points with the centre of pressure inside each sole. Point feet are the other tests'.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>

#include "legik/error.hpp"
#include "legik/locomotion/locomotion_controller.hpp"
#include "legik/locomotion/locomotion_torque_controller.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/urdf/robot_description.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

const std::string kBiped = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/bipedbot.robot.json";

struct Biped {
  RobotDescription robot = RobotDescription::load(kBiped);
  Model model = robot.buildModel();
  std::vector<int> feet = robot.footFrames(model);
  std::vector<GroundContact> contacts = robot.groundContacts();
};

// The stance, moved and turned, with the joints a little off it (draws in a fixed order).
Configuration perturbed(const Biped& b, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration q = Configuration::neutral(b.model);
  q.joints = b.robot.stanceJoints(b.model);
  for (int j = 0; j < q.joints.size(); ++j) q.joints[j] += 0.1 * u(rng);
  const double x = u(rng), y = u(rng), z = u(rng);
  q.base_position = Eigen::Vector3d(x, y, 0.8 + 0.1 * z);
  const double a = u(rng), c = u(rng), d = u(rng);
  q.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * a, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(0.2 * c, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(0.2 * d, Eigen::Vector3d::UnitX()));
  return q;
}

Eigen::VectorXd randomVelocity(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(model.velocityCount());
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
  return v;
}

// Foot frame position, orientation and sole points in the world at q.
struct FootPose {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  std::vector<Eigen::Vector3d> sole;
};
FootPose footAt(const Biped& b, const Configuration& q, int leg) {
  Data d(b.model);
  forwardKinematics(b.model, d, q);
  FootPose f{d.frame_position[b.feet[leg]], d.frame_rotation[b.feet[leg]], {}};
  for (const Eigen::Vector3d& r : b.contacts[leg].sole) f.sole.push_back(f.p + f.R * r);
  return f;
}

TEST(FlatFootContact, TheBipedbotHasTwoFlatSolesOfFourPoints) {
  const Biped b;
  ASSERT_EQ(b.contacts.size(), 2u);
  for (const GroundContact& c : b.contacts) {
    EXPECT_TRUE(c.flat());
    EXPECT_EQ(c.sole.size(), 4);
    EXPECT_EQ(c.stanceRows(), 6);
  }
}

TEST(FlatFootContact, StanceAndContactPointRowsAreTheFootsMotionByFiniteDifferences) {
  const Biped b;
  std::mt19937 rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = perturbed(b, rng);
    const Eigen::VectorXd v = randomVelocity(b.model, rng);
    AccelerationGains gains;
    gains.stance_damping = 0.0;  // the stance target is then −J̇v exactly
    LocomotionController c(b.model, b.feet, b.contacts, BalanceConfig{}, gains);
    c.setState(q, v);
    c.solve(LocomotionReferences::standing(2));
    const Eigen::MatrixXd J = c.stanceJacobian();
    const Eigen::MatrixXd Jk = c.contactPointJacobian();
    ASSERT_EQ(J.rows(), 12);
    ASSERT_EQ(Jk.rows(), 24);
    ASSERT_EQ(c.contactPointCount(), 8);

    const double h = 1e-6;
    Configuration plus = q, minus = q;
    integrate(b.model, plus, v, h);
    integrate(b.model, minus, v, -h);
    // J̇v by differences of J v along the motion: a controller at q ± h v.
    LocomotionController cp(b.model, b.feet, b.contacts, BalanceConfig{}, gains), cm(b.model, b.feet, b.contacts, BalanceConfig{}, gains);
    cp.setState(plus, v);
    cm.setState(minus, v);
    cp.solve(LocomotionReferences::standing(2));
    cm.solve(LocomotionReferences::standing(2));
    const Eigen::VectorXd drift = (cp.stanceJacobian() * v - cm.stanceJacobian() * v) / (2 * h);
    EXPECT_LT((-c.stanceTarget() - drift).norm(), 1e-5 * (1.0 + drift.norm())) << "trial " << trial;

    for (int leg = 0; leg < 2; ++leg) {
      SCOPED_TRACE("trial " + std::to_string(trial) + ", leg " + std::to_string(leg));
      const FootPose a = footAt(b, plus, leg), m = footAt(b, minus, leg);
      const Eigen::Vector3d velocity = (a.p - m.p) / (2 * h);
      const Eigen::Vector3d omega = rotationLog(a.R * m.R.transpose()) / (2 * h);
      EXPECT_LT((J.middleRows<3>(6 * leg) * v - velocity).norm(), 1e-6 * (1.0 + velocity.norm()));
      EXPECT_LT((J.middleRows<3>(6 * leg + 3) * v - omega).norm(), 1e-6 * (1.0 + omega.norm()));
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(c.contactPointLeg(4 * leg + k), leg);
        const Eigen::Vector3d point = (a.sole[k] - m.sole[k]) / (2 * h);
        EXPECT_LT((Jk.middleRows<3>(3 * (4 * leg + k)) * v - point).norm(), 1e-6 * (1.0 + point.norm())) << "point " << k;
      }
    }
  }
}

TEST(FlatFootContact, AFlatSwingFootTracksItsOrientation) {
  const Biped b;
  std::mt19937 rng(22);
  const Configuration q = perturbed(b, rng);
  LocomotionController c(b.model, b.feet, b.contacts, BalanceConfig{}, AccelerationGains{});
  c.setState(q, Eigen::VectorXd::Zero(b.model.velocityCount()));
  LocomotionReferences refs = LocomotionReferences::standing(2);
  const FootPose foot = footAt(b, q, 1);
  SplinePoint3d at;
  at.position = foot.p;
  refs.setSwing(1, at);
  refs.swing_orientations[1] = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix() * foot.R;
  c.solve(refs);
  ASSERT_EQ(c.stanceJacobian().rows(), 6);
  ASSERT_EQ(c.swingTarget().size(), 6);
  // At rest, on its position: the angular target is K_p log(R_d Rᵀ) minus the (zero) drift.
  const double kp = AccelerationGains{}.swing.kp;
  EXPECT_LT(c.swingTarget().head<3>().norm(), 1e-9);
  EXPECT_LT((c.swingTarget().tail<3>() - kp * Eigen::Vector3d(0.1, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_EQ(c.contactPointCount(), 4);  // only the standing sole carries forces
}

TEST(FlatFootContact, StandingTheSolesStayStillAndCarryTheWeightInsideThem) {
  const Biped b;
  Configuration q = Configuration::neutral(b.model);
  q.joints = b.robot.stanceJoints(b.model);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(b.model.velocityCount());
  TorqueControlSettings settings;
  LocomotionTorqueController c(b.model, b.feet, b.contacts, settings);
  c.setState(q, v);
  LocomotionReferences refs = LocomotionReferences::standing(2);
  refs.cog.position = c.tasks().cog().head<2>();
  refs.cog_height = c.tasks().cog().z();
  Data d(b.model);
  forwardKinematics(b.model, d, q);
  refs.base_orientation = d.body_rotation[0];
  const std::vector<double> shares(2, 1.0);
  const ContactTorques& t = c.solve(refs, shares);
  // The 6-D stance holds every sole point: J_k a = 0 at rest (no drift at v = 0).
  EXPECT_LT((c.tasks().contactPointJacobian() * c.acceleration()).norm(), 1e-8);
  ASSERT_EQ(t.contact_count, 8);
  // The weight, carried by pushing forces, with each sole's centre of pressure inside it.
  const double weight = b.model.totalMass() * -kGravity.z();
  double fz = 0.0;
  for (int k = 0; k < 8; ++k) {
    EXPECT_GE(t.forces[3 * k + 2], -1e-9) << "point " << k;
    fz += t.forces[3 * k + 2];
  }
  EXPECT_NEAR(fz, weight, 1e-3 * weight);
  for (int leg = 0; leg < 2; ++leg) {
    const FootPose foot = footAt(b, q, leg);
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double f = t.forces[3 * (4 * leg + k) + 2];
      moment += f * foot.sole[k].head<2>();
      total += f;
    }
    ASSERT_GT(total, 0.0);
    const Eigen::Vector2d cop = moment / total;
    Eigen::Vector2d lo = foot.sole[0].head<2>(), hi = lo;
    for (const Eigen::Vector3d& p : foot.sole) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    EXPECT_TRUE((cop.array() >= lo.array()).all() && (cop.array() <= hi.array()).all()) << cop.transpose();
  }
}

TEST(FlatFootContact, ATickWithFlatFeetAllocatesNothing) {
  const Biped b;
  std::mt19937 rng(23);
  const Configuration q = perturbed(b, rng);
  const Eigen::VectorXd v = randomVelocity(b.model, rng);
  LocomotionTorqueController c(b.model, b.feet, b.contacts, TorqueControlSettings{});
  LocomotionReferences refs = LocomotionReferences::standing(2);
  const std::vector<double> shares(2, 1.0);
  c.setState(q, v);
  c.solve(refs, shares);  // warm
  SplinePoint3d at;
  at.position = Eigen::Vector3d(0.1, -0.1, 0.05);
  LocomotionReferences swinging = refs;
  swinging.setSwing(1, at);
  const std::size_t before = testing::allocationCount();
  for (int i = 0; i < 3; ++i) {
    c.setState(q, v);
    c.solve(i % 2 ? refs : swinging, shares);
  }
  EXPECT_EQ(testing::allocationCount(), before);
}

TEST(FlatFootContact, BadContactsAreRefused) {
  const Biped b;
  std::vector<GroundContact> one(1);
  EXPECT_THROW(LocomotionController(b.model, b.feet, one, BalanceConfig{}, AccelerationGains{}), InvalidArgument);
  std::vector<GroundContact> nan = b.contacts;
  nan[0].sole[0].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LocomotionController(b.model, b.feet, nan, BalanceConfig{}, AccelerationGains{}), InvalidArgument);
}

}  // namespace
}  // namespace legik
