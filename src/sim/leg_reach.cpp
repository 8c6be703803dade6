#include "legik/sim/leg_reach.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "legik/error.hpp"
#include "legik/model/kinematics.hpp"

namespace legik::sim {

namespace {

// Each leg's swing apex above its stance position, relative to its hip, and its reach.
struct LegApex {
  Eigen::Vector3d apex;
  double reach;
};

std::vector<LegApex> apexes(const RobotDescription& robot, const Model& model, double lift_height) {
  Configuration q = Configuration::neutral(model);
  q.joints = robot.stanceJoints(model);
  Data data(model);
  forwardKinematics(model, data, q);
  const std::vector<int> feet = robot.footFrames(model);
  std::vector<LegApex> out;
  for (int f : feet) {
    const Frame& foot = model.frame(f);
    double reach = foot.translation.norm();
    int hip = foot.body;
    for (; hip > 0 && model.body(hip).parent > 0; hip = model.body(hip).parent) reach += model.body(hip).origin_translation.norm();
    out.push_back({data.frame_position[f] + lift_height * Eigen::Vector3d::UnitZ() - data.body_position[hip], reach});
  }
  return out;
}

}  // namespace

void requireSwingWithinReach(const RobotDescription& robot, const Model& model, double stride, double lift_height) {
  const std::vector<LegApex> legs = apexes(robot, model, lift_height);
  const Eigen::Vector3d step = 0.75 * stride * Eigen::Vector3d::UnitX();
  for (size_t leg = 0; leg < legs.size(); ++leg) {
    const double d = std::max((legs[leg].apex + step).stableNorm(), (legs[leg].apex - step).stableNorm());
    if (d > legs[leg].reach) {
      char m[256];
      std::snprintf(m, sizeof m,
                    "impossible gait: a lift of %g m with a stride of %g m takes leg '%s' to %g m from its hip, "
                    "beyond its reach of %.3g m",
                    lift_height, stride, robot.legs[leg].name.c_str(), d, legs[leg].reach);
      throw InvalidArgument(m);
    }
  }
}

double maxStride(const RobotDescription& robot, const Model& model, double lift_height) {
  // The apex within 90 % of the leg's length: a leg stretched straight is at its knee's
  // singularity. Measured (LittleDog, 1.2 s ZMP crawl, straight ahead): 0.12 m per cycle walks,
  // 0.144 m (the apex at 0.93 of the length) fell within 2.4 s; the full length allowed 0.156 m.
  constexpr double kUsableReach = 0.9;
  double best = std::numeric_limits<double>::infinity();
  for (const LegApex& leg : apexes(robot, model, lift_height))
    for (int k = 0; k < 32; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 32;
      const Eigen::Vector3d e(std::cos(angle), std::sin(angle), 0.0);
      // |a + s e|² = reach²: s = −a·e + √((a·e)² − |a|² + reach²), the larger root.
      const double reach = kUsableReach * leg.reach;
      const double ae = leg.apex.dot(e), disc = ae * ae - leg.apex.squaredNorm() + reach * reach;
      const double s = disc > 0.0 ? -ae + std::sqrt(disc) : 0.0;
      best = std::min(best, s / 0.75);
    }
  return std::max(best, 0.0);
}

}  // namespace legik::sim
