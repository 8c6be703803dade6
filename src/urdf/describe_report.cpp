#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "legik/error.hpp"
#include "legik/urdf/robot_describer.hpp"

namespace legik::urdf {

namespace {

namespace rules = describe_rules;

// printf into the end of `out`.
[[gnu::format(printf, 2, 3)]] void appendf(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + n + 1);
    std::vsnprintf(out.data() + at, n + 1, format, again);
    out.resize(at + n);
  }
  va_end(again);
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::string describeReport(const DescribedRobot& r) {
  std::string out;
  const RobotDescription& d = r.description;
  appendf(out, "%s: robot '%s', %.4g kg, %zu joints\n", d.urdf_path.c_str(), d.name.c_str(), r.mass, r.joint_order.size());
  appendf(out, "base: link '%s'\n", r.base_link.c_str());
  appendf(out, "legs: %zu, front to back, left before right (URDF x forward, y left)\n", r.legs.size());
  for (size_t i = 0; i < r.legs.size(); ++i) {
    const DescribedLeg& leg = r.legs[i];
    const LegDescription& spec = d.legs[i];
    appendf(out, "  %-6s joints %s\n", leg.name.c_str(), joined(leg.joints).c_str());
    if (spec.foot_frame.empty())
      appendf(out, "         foot (%.4g, %.4g, %.4g) on '%s': %s\n", spec.foot_offset.x(), spec.foot_offset.y(), spec.foot_offset.z(),
                  spec.foot_link.c_str(), leg.foot_rule.c_str());
    else
      appendf(out, "         foot: %s\n", leg.foot_rule.c_str());
    appendf(out, "         hip '%s' at (%.4g, %.4g, %.4g) m; stretched hip-to-foot length %.4g m\n", leg.hip_joint.c_str(), leg.hip.x(),
                leg.hip.y(), leg.hip.z(), leg.length);
    if (leg.knee_joint.empty())
      appendf(out, "         knee: none found\n");
    else
      appendf(out, "         knee '%s', straight at %.3f rad, bent to %s angles from there: %s\n", leg.knee_joint.c_str(),
                  leg.knee_straight, leg.knee_bend > 0 ? "larger" : "smaller", leg.knee_rule.c_str());
  }
  for (const OtherChain& c : r.other_chains)
    appendf(out, "not a leg: joints %s, tip '%s' %.3g m %s the base (a leg's tip reaches at least half as deep as the deepest)\n",
                joined(c.joints).c_str(), c.tip.c_str(), std::abs(c.depth), c.depth >= 0 ? "below" : "above");
  if (!r.unplaced_joints.empty()) appendf(out, "joints in no leg, held at 0 (or their nearest limit): %s\n", joined(r.unplaced_joints).c_str());

  appendf(out, "stance: feet %.4g m below the base origin, under the hips at %.0f %% of the legs' stretched length below them; "
              "base %.4g m above the ground\n",
              r.foot_depth, 100 * rules::stance_height_fraction, r.standing_height);
  for (size_t i = 0; i < r.legs.size(); ++i) {
    std::string angles;
    for (const std::string& j : r.legs[i].joints) {
      char a[96];
      std::snprintf(a, sizeof a, "%s%s %.4f", angles.empty() ? "" : ", ", j.c_str(), d.stance.at(j));
      angles += a;
    }
    appendf(out, "  %-6s %s (foot %.2g mm from its target)\n", r.legs[i].name.c_str(), angles.c_str(), 1e3 * r.legs[i].stance_error);
  }
  const DescribedServo& s = r.servo;
  appendf(out, "servo: kp %.4g N·m/rad: a stance leg under M g / (legs - 1) = %.4g N sags %.3g mm (rule: <= %.3g mm)\n", d.servo.kp,
              s.weight_share, 1e3 * s.sag, 1e3 * rules::max_static_sag);
  appendf(out, "       armature %.4g kg·m²: the stiffest joint mode (%.3g kg·m² without it) has omega·dt = %.3g at %.0f Hz (rule: <= %.2g)\n",
              d.servo.armature, s.min_inertia, s.omega_dt, 1 / rules::control_period, rules::max_omega_dt);
  appendf(out, "       kd %.4g N·m·s/rad: damping ratio %.2g on that mode, %.2g to %.2g on the joints\n", d.servo.kd, rules::damping_ratio,
              s.zeta_min, s.zeta_max);
  if (d.servo.prismatic) {
    const ServoGains& g = *d.servo.prismatic;
    const DescribedGains& p = s.prismatic;
    appendf(out, "servo, prismatic joints (the same rules on the slides alone): kp %.4g N/m: a stance leg's slides under %.4g N "
                "sag %.3g mm (rule: <= %.3g mm); a leg with both kinds sags at most %.3g mm\n",
                g.kp, s.weight_share, 1e3 * p.sag, 1e3 * rules::max_static_sag, 1e3 * s.leg_sag_max);
    appendf(out, "       armature %.4g kg: the stiffest slide mode (%.3g kg without it) has omega·dt = %.3g (rule: <= %.2g)\n",
                g.armature, p.min_inertia, p.omega_dt, rules::max_omega_dt);
    appendf(out, "       kd %.4g N·s/m: damping ratio %.2g on that mode, %.2g to %.2g on the slides\n", g.kd, rules::damping_ratio,
                p.zeta_min, p.zeta_max);
  }
  appendf(out, "torque limits: the URDF's efforts%s\n", r.torque_filled.empty() ? "" : ", and the rule's for the joints without one (below)");
  std::string order;
  for (int leg : d.gait.swing_order) order += (order.empty() ? "" : ", ") + d.legs[leg].name;
  appendf(out, "gait: period %.3g s, stride %.3g m, lift %.3g m, margin %.3g m: LittleDog's (6 s, 0.08, 0.025, 0.015 m at a leg of %.4g m) "
              "at equal Froude number, legs %.3g times as long; swing order %s (each side hind to front)\n",
              d.gait.period, d.gait.stride, d.gait.lift, d.gait.margin, rules::reference_leg_length, r.gait_scale, order.c_str());
  appendf(out, "not inferred (check these):\n");
  for (const std::string& u : r.unknowns) appendf(out, "  - %s\n", u.c_str());
  return out;
}

RobotDescription writeDescription(const DescribedRobot& robot, const std::string& urdf_path, const std::string& path, bool force) {
  namespace fs = std::filesystem;
  if (robot.legs.size() < 3)
    throw InvalidArgument(urdf_path + ": " + std::to_string(robot.legs.size()) +
                          " legs found: a description needs at least three (a walk stands on three feet), so none was written");
  if (fs::exists(path) && !force) throw InvalidArgument(path + " exists: pass --force to overwrite it");
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  {
    std::ofstream file(path);
    file << descriptionJson(robot, path);
    if (!file) throw InvalidArgument(path + ": cannot write the description");
  }
  // Read back as `legik walk --robot` will: the file loads, its stance and torques are valid.
  RobotDescription written = RobotDescription::load(path);
  const Model model = written.buildModel();
  written.stanceJoints(model);
  written.torqueLimits(model);
  return written;
}

std::string defaultDescriptionPath(const std::string& urdf_path) {
  return std::filesystem::path(urdf_path).stem().string() + ".robot.json";
}

}  // namespace legik::urdf
