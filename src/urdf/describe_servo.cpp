// Servo gains, armature, torque limits and gait defaults of `legik describe`, scaled to the
// robot's mass and leg length (describe_rules; docs/describe.md derives them).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "describe_steps.hpp"
#include "legik/error.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"

namespace legik::urdf::detail {

namespace rules = describe_rules;

namespace {

// The double nearest to x's decimal of `digits` significant digits (which prints as that
// decimal: 0.015, not 0.015000000000000001).
double decimal(double x, int digits) {
  char s[40];
  std::snprintf(s, sizeof s, "%.*g", digits, x);
  return std::strtod(s, nullptr);
}
double unit(double x, int digits) { return std::pow(10.0, std::floor(std::log10(x)) - (digits - 1)); }

}  // namespace

double roundUp(double x, int digits) {
  if (!(x > 0)) return x;
  const double u = unit(x, digits);
  return decimal(std::ceil(x / u * (1 - 1e-12)) * u, digits);
}
double roundNearest(double x, int digits) {
  if (!(x > 0)) return x;
  const double u = unit(x, digits);
  return decimal(std::round(x / u) * u, digits);
}

namespace {

double weightShare(const Model& model, int legs) { return model.totalMass() * -kGravity.z() / std::max(legs - 1, 1); }
bool revolute(const Model& model, int j) { return model.body(Model::bodyOfJoint(j)).joint_type == JointType::Revolute; }

}  // namespace

namespace {

// One joint kind's gains by the rules (describe_rules), for the stiffest leg's vertical
// compliance `compliance` (Σ J_z² over that kind's joints) and the joint-space inertia M with the
// base held, restricted to `joints` (that kind's):
//  - kp: a stance foot carrying f = M g / (legs − 1) upward deflects the joints by δq = Jᵀf / kp,
//    which moves it vertically by f · compliance / kp ≤ max_static_sag;
//  - armature: the stiffest mode's ω = √(kp / (I_min + a)) kept to ω·dt ≤ max_omega_dt, i.e.
//    a ≥ kp (dt / bound)² − I_min, I_min the smallest eigenvalue of M on `joints`;
//  - kd: damping ratio ζ on that mode, kd = 2ζ √(kp (I_min + a)).
// Revolute joints: N·m/rad, kg·m²; prismatic: N/m, kg.
ServoGains kindGains(const Eigen::MatrixXd& M, const std::vector<int>& joints, double weight_share, double compliance,
                     DescribedGains& report) {
  ServoGains servo;
  servo.kp = roundUp(weight_share * compliance / rules::max_static_sag, 3);
  report.sag = servo.kp > 0 ? weight_share * compliance / servo.kp : 0.0;
  Eigen::MatrixXd Mk(joints.size(), joints.size());
  for (size_t a = 0; a < joints.size(); ++a)
    for (size_t b = 0; b < joints.size(); ++b) Mk(a, b) = M(joints[a], joints[b]);
  report.min_inertia = joints.empty() ? 0.0 : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mk, Eigen::EigenvaluesOnly).eigenvalues()[0];
  const double dt = rules::control_period;
  const double needed = servo.kp * std::pow(dt / rules::max_omega_dt, 2) - report.min_inertia;
  servo.armature = needed > 0 ? roundUp(needed, 3) : 0.0;
  const double stiffest = report.min_inertia + servo.armature;
  servo.kd = roundNearest(2 * rules::damping_ratio * std::sqrt(servo.kp * stiffest), 3);
  report.omega_dt = std::sqrt(servo.kp / stiffest) * dt;
  report.zeta_min = std::numeric_limits<double>::infinity();
  report.zeta_max = 0.0;
  for (int j : joints) {
    const double zeta = servo.kd / (2 * std::sqrt(servo.kp * (M(j, j) + servo.armature)));
    report.zeta_min = std::min(report.zeta_min, zeta);
    report.zeta_max = std::max(report.zeta_max, zeta);
  }
  return servo;
}

}  // namespace

ServoSettings servoGains(const Model& model, std::vector<FoundLeg>& legs, const Eigen::VectorXd& stance, DescribedServo& report,
                         const std::string& source) {
  const int n = model.jointCount();
  Configuration q = Configuration::neutral(model);
  q.joints = stance;
  Data data(model);
  forwardKinematics(model, data, q);

  // Each leg's vertical compliance per joint kind, |J_zᵀ|² over its revolute (m²) and over its
  // prismatic joints (dimensionless); the stiffest leg of each kind sets that kind's kp.
  report.weight_share = weightShare(model, static_cast<int>(legs.size()));
  Matrix3X J(3, model.velocityCount());
  double compliance = 0.0, slide_compliance = 0.0;
  for (FoundLeg& leg : legs) {
    pointJacobian(model, data, leg.foot_body, pointPosition(data, leg.foot_body, leg.foot_point), J);
    double c = 0.0, cp = 0.0;
    for (int j : leg.joints)
      (revolute(model, j) ? c : cp) += J(2, j) * J(2, j);
    leg.report.vertical_compliance = c;
    leg.report.prismatic_compliance = cp;
    compliance = std::max(compliance, c);
    slide_compliance = std::max(slide_compliance, cp);
  }

  // The joint-space inertia with the base held (a stance leg's body stays put).
  Eigen::MatrixXd M(model.velocityCount(), model.velocityCount());
  massMatrix(model, data, q, M);
  std::vector<int> rev, slides;
  for (int j = 0; j < n; ++j)
    if (revolute(model, j)) rev.push_back(j);
    else {
      slides.push_back(j);
      report.prismatic_joints.push_back(model.jointName(j));
    }
  DescribedGains revolute_report;
  const ServoGains g = kindGains(M, rev, report.weight_share, compliance, revolute_report);
  // The model's mass is positive (ModelBuilder), so only the joints can make the rule give 0.
  if (!(g.kp > 0))
    throw ModelError(source + ": the servo rule gives no stiffness: no revolute joint of a leg moves its foot vertically at the stance");
  report.sag = revolute_report.sag;
  report.min_inertia = revolute_report.min_inertia;
  report.omega_dt = revolute_report.omega_dt;
  report.zeta_min = revolute_report.zeta_min;
  report.zeta_max = revolute_report.zeta_max;
  ServoSettings servo;
  servo.kp = g.kp;
  servo.kd = g.kd;
  servo.armature = g.armature;
  // The same rules on the slides, in N/m and kg, when a slide moves a foot vertically; a leg with
  // both kinds then sags by the sum of the two (each within the rule's bound).
  if (slide_compliance > 0) {
    servo.prismatic = kindGains(M, slides, report.weight_share, slide_compliance, report.prismatic);
    for (const FoundLeg& leg : legs)
      report.leg_sag_max = std::max(report.leg_sag_max, report.weight_share * (leg.report.vertical_compliance / servo.kp +
                                                                               leg.report.prismatic_compliance / servo.prismatic->kp));
  } else {
    report.leg_sag_max = report.sag;
  }
  return servo;
}

double torqueFill(const Model& model, int leg_count, double leg_length, std::vector<std::string>& joints) {
  for (int j = 0; j < model.jointCount(); ++j)
    if (!std::isfinite(model.body(Model::bodyOfJoint(j)).effort_limit)) joints.push_back(model.jointName(j));
  return roundNearest(rules::torque_fill_factor * weightShare(model, leg_count) * leg_length, 3);
}

GaitDefaults scaledGait(double leg_length, const std::vector<FoundLeg>& legs) {
  // Equal Froude number v² / (g L) with v = stride / period: lengths ∝ L, period ∝ √L.
  const double s = leg_length / rules::reference_leg_length;
  GaitDefaults g;
  g.period = roundNearest(rules::reference_period * std::sqrt(s), 3);
  g.stride = roundNearest(rules::reference_stride * s, 3);
  g.lift = roundNearest(rules::reference_lift * s, 3);
  g.margin = roundNearest(rules::reference_margin * s, 3);
  // A crawl or wave: each side from hind to front, the right side (base −y) first; legs are
  // ordered front to back, so each side is walked backwards.
  for (bool right : {true, false})
    for (int i = static_cast<int>(legs.size()) - 1; i >= 0; --i)
      if ((legs[i].first_joint.y() <= 1e-9) == right) g.swing_order.push_back(i);
  return g;
}

}  // namespace legik::urdf::detail
