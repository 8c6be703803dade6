#include "walk_fields.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <type_traits>

#include "legik/error.hpp"

namespace legik::python {

namespace {

using sim::WalkMetrics;
using sim::WalkSample;
using sim::WalkSettings;

// ------------------------------------------------------------------ settings
template <class T>
T castSetting(const std::string& name, py::handle value) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error("walk: setting '" + name + "' cannot take " + std::string(py::str(py::type::handle_of(value))));
  }
}

// A WalkSettings field, or a field of one of its members (settings.gait.stride).
template <class T>
SettingField setting(std::string name, T WalkSettings::*field) {
  return {name, [field](const WalkSettings& s) { return py::cast(s.*field); },
          [name, field](WalkSettings& s, py::handle v) { s.*field = castSetting<T>(name, v); }};
}
template <class S, class T>
SettingField setting(std::string name, S WalkSettings::*outer, T S::*field) {
  return {name, [outer, field](const WalkSettings& s) { return py::cast(s.*outer.*field); },
          [name, outer, field](WalkSettings& s, py::handle v) { s.*outer.*field = castSetting<T>(name, v); }};
}

// A WalkSettings choice given by its CLI name ("zmp", "dynamics"): read back as that name, parsed
// (one-line InvalidArgument naming the text) when set.
template <class E>
SettingField choice(std::string name, E WalkSettings::*field, const char* (*name_of)(E), E (*parse)(const std::string&)) {
  return {name, [field, name_of](const WalkSettings& s) { return py::cast(std::string(name_of(s.*field))); },
          [name, field, parse](WalkSettings& s, py::handle v) { s.*field = parse(castSetting<std::string>(name, v)); }};
}

// ------------------------------------------------------------------ log columns
// How one field value lays out in the stacked array: its trailing shape and its scalars.
template <class T>
struct Layout {  // scalars: double, int, bool
  using Scalar = T;
  static std::vector<py::ssize_t> shape(const T&) { return {}; }
  static void write(const T& v, Scalar* out) { *out = v; }
};
template <>
struct Layout<Eigen::Vector3d> {
  using Scalar = double;
  static std::vector<py::ssize_t> shape(const Eigen::Vector3d&) { return {3}; }
  static void write(const Eigen::Vector3d& v, double* out) { Eigen::Map<Eigen::Vector3d>{out} = v; }
};
template <>
struct Layout<Eigen::VectorXd> {
  using Scalar = double;
  static std::vector<py::ssize_t> shape(const Eigen::VectorXd& v) { return {v.size()}; }
  static void write(const Eigen::VectorXd& v, double* out) { Eigen::Map<Eigen::VectorXd>(out, v.size()) = v; }
};
template <>
struct Layout<Eigen::Vector2d> {
  using Scalar = double;
  static std::vector<py::ssize_t> shape(const Eigen::Vector2d&, int = 0) { return {2}; }
  static void write(const Eigen::Vector2d& v, double* out, int = 0) { Eigen::Map<Eigen::Vector2d>{out} = v; }
};
template <class E, std::size_t N>
struct Layout<std::array<E, N>> {  // per leg: (legs, ...), the robot's legs of the kMaxLegs slots
  using Scalar = typename Layout<E>::Scalar;
  static std::vector<py::ssize_t> shape(const std::array<E, N>& a, int legs) {
    std::vector<py::ssize_t> s = {static_cast<py::ssize_t>(legs)};
    for (py::ssize_t d : Layout<E>::shape(a[0])) s.push_back(d);
    return s;
  }
  static void write(const std::array<E, N>& a, Scalar* out, int legs) {
    const py::ssize_t each = elementSize(a[0]);
    for (int k = 0; k < legs; ++k) Layout<E>::write(a[k], out + k * each);
  }
  static py::ssize_t elementSize(const E& e) {
    py::ssize_t n = 1;
    for (py::ssize_t d : Layout<E>::shape(e)) n *= d;
    return n;
  }
};
template <>
struct Layout<LegSet> {  // per leg: (legs,) bools
  using Scalar = bool;
  static std::vector<py::ssize_t> shape(const LegSet&, int legs) { return {legs}; }
  static void write(const LegSet& s, bool* out, int legs) {
    for (int k = 0; k < legs; ++k) out[k] = s.contains(k);
  }
};

// Fields without a per-leg axis ignore the leg count.
template <class L, class T>
auto shapeOf(const T& v, int legs) -> decltype(L::shape(v, legs)) {
  return L::shape(v, legs);
}
template <class L, class T, class... Ignored>
std::vector<py::ssize_t> shapeOf(const T& v, Ignored...) {
  return L::shape(v);
}
template <class L, class T, class S>
auto writeOf(const T& v, S* out, int legs) -> decltype(L::write(v, out, legs)) {
  return L::write(v, out, legs);
}
template <class L, class T, class S, class... Ignored>
void writeOf(const T& v, S* out, Ignored...) {
  L::write(v, out);
}

template <class T>
SampleField column(std::string name, T WalkSample::*field) {
  return {name, [name, field](const std::vector<WalkSample>& log, int legs) -> py::object {
            using L = Layout<T>;
            std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(log.size())};
            const std::vector<py::ssize_t> each = log.empty() ? std::vector<py::ssize_t>{} : shapeOf<L>(log[0].*field, legs);
            shape.insert(shape.end(), each.begin(), each.end());
            py::ssize_t stride = 1;
            for (py::ssize_t d : each) stride *= d;
            py::array_t<typename L::Scalar> out(shape);
            auto* p = out.mutable_data();
            for (std::size_t t = 0; t < log.size(); ++t) {
              if (shapeOf<L>(log[t].*field, legs) != each)
                throw InvalidArgument("walk log: field '" + name + "' changes size at tick " + std::to_string(t));
              writeOf<L>(log[t].*field, p + t * stride, legs);
            }
            return out;
          }};
}

template <class T>
MetricField metric(std::string name, T WalkMetrics::*field) {
  return {name, [field](const WalkMetrics& m) { return py::cast(m.*field); }};
}

}  // namespace

// One line per field. The names are the C++ field names (with the CLI's option names for the
// settings it has: lambda, lambda_max, epsilon, period, stride, lift, margin).
#define LEGIK_METRIC(field) metric(#field, &WalkMetrics::field)
#define LEGIK_SAMPLE(field) column(#field, &WalkSample::field)

const std::vector<SettingField>& settingFields() {
  static const std::vector<SettingField> fields = {
      setting("lambda", &WalkSettings::controller, &BalanceConfig::lambda),
      setting("lambda_max", &WalkSettings::controller, &BalanceConfig::lambda_max),
      setting("epsilon", &WalkSettings::controller, &BalanceConfig::epsilon),
      setting("rank_tolerance", &WalkSettings::controller, &BalanceConfig::rank_tolerance),
      setting("sigma_min_diagnostics", &WalkSettings::controller, &BalanceConfig::sigma_min_diagnostics),
      setting("cog_xy_gain", &WalkSettings::gains, &TaskGains::cog_xy),
      setting("swing_gain", &WalkSettings::gains, &TaskGains::swing),
      setting("cog_height_gain", &WalkSettings::gains, &TaskGains::cog_height),
      setting("orientation_gain", &WalkSettings::gains, &TaskGains::orientation),
      setting("gait", &WalkSettings::pattern, &sim::GaitChoice::name),
      setting("period", &WalkSettings::pattern, &sim::GaitChoice::period),
      setting("swing_order", &WalkSettings::pattern, &sim::GaitChoice::order),
      setting("swing_fraction", &WalkSettings::pattern, &sim::GaitChoice::swing_fraction),
      setting("gait_phases", &WalkSettings::pattern, &sim::GaitChoice::lift_off),
      setting("gait_swing", &WalkSettings::pattern, &sim::GaitChoice::swing),
      setting("stride", &WalkSettings::gait, &GaitSettings::stride),
      setting("lift", &WalkSettings::gait, &GaitSettings::lift_height),
      setting("margin", &WalkSettings::gait, &GaitSettings::stability_margin),
      setting("cog_centering", &WalkSettings::gait, &GaitSettings::cog_centering),
      setting("zmp_height", &WalkSettings::gait, &GaitSettings::zmp_height),
      setting("command_blend", &WalkSettings::gait, &GaitSettings::command_blend),
      setting("max_step", &WalkSettings::gait, &GaitSettings::max_step),
      setting("rolling_contact", &WalkSettings::rolling_contact),
      choice("joint_limits", &WalkSettings::joint_limits, &sim::toString, &sim::parseJointLimitMode),
      choice("torque_force_cone", &WalkSettings::torque_force_cone, &legik::toString, &sim::parseForceCone),
      setting("joint_limit_brake", &WalkSettings::joint_limit_brake),
      setting("knee_branch", &WalkSettings::knee_branch),
      setting("duration", &WalkSettings::duration),
      setting("physics_dt", &WalkSettings::physics_dt),
      setting("control_rate", &WalkSettings::control_rate),
      setting("settle_time", &WalkSettings::settle_time),
      setting("touchdown_force", &WalkSettings::touchdown_force),
      setting("touchdown_speed", &WalkSettings::touchdown_speed),
      setting("distortion_every", &WalkSettings::distortion_every),
      setting("floor_friction", &WalkSettings::floor_friction),
      setting("torque_joint_damping", &WalkSettings::torque_joint_damping),
      setting("torque_load_ramp", &WalkSettings::torque_load_ramp),
      setting("torque_knee_guard", &WalkSettings::torque_knee_guard, &KneeGuardSettings::margin),
      setting("torque_knee_guard_stiffness", &WalkSettings::torque_knee_guard, &KneeGuardSettings::stiffness),
      setting("torque_knee_guard_damping", &WalkSettings::torque_knee_guard, &KneeGuardSettings::damping),
      choice("cog_plan", &WalkSettings::cog_plan, &sim::toString, &sim::parseCogPlan),
      choice("servo_feedforward", &WalkSettings::servo_feedforward, &sim::toString, &sim::parseServoFeedforward),
      setting("terrain_clearance", &WalkSettings::terrain_clearance),
      setting("map_error", &WalkSettings::map_error),
      setting("map_error_seed", &WalkSettings::map_error_seed),
  };
  return fields;
}

const std::vector<MetricField>& metricFields() {
  static const std::vector<MetricField> fields = {
      LEGIK_METRIC(controller),
      LEGIK_METRIC(control),
      LEGIK_METRIC(lambda),
      LEGIK_METRIC(duration),
      LEGIK_METRIC(distance),
      LEGIK_METRIC(speed),
      LEGIK_METRIC(roll_rms),
      LEGIK_METRIC(pitch_rms),
      LEGIK_METRIC(planned_distance),
      LEGIK_METRIC(fell),
      LEGIK_METRIC(cog_rms),
      LEGIK_METRIC(cog_max),
      LEGIK_METRIC(min_stability_margin),
      LEGIK_METRIC(lf_swing_z_rms),
      LEGIK_METRIC(lf_swing_z_max),
      LEGIK_METRIC(switch_jumps),
      LEGIK_METRIC(switch_jump_max),
      LEGIK_METRIC(median_knee_change),
      LEGIK_METRIC(switch_jump_ratio),
      LEGIK_METRIC(mean_E),
      LEGIK_METRIC(max_E),
      LEGIK_METRIC(peak_joint_qdot),
      LEGIK_METRIC(switch_torque_jump_max),
      LEGIK_METRIC(median_torque_change),
      LEGIK_METRIC(switch_force_jump_max),
      LEGIK_METRIC(peak_torque),
      LEGIK_METRIC(infeasible_force_share),
      LEGIK_METRIC(cone_usage_max),
      LEGIK_METRIC(cone_fallback_share),
      LEGIK_METRIC(saturated_share),
      LEGIK_METRIC(max_constraint_residual),
      LEGIK_METRIC(stance_slip_max),
      LEGIK_METRIC(stance_contact_lost),
      LEGIK_METRIC(final_stance_error),
      LEGIK_METRIC(final_height_error),
      LEGIK_METRIC(gait_reduced_margins),
      LEGIK_METRIC(gait_rejected_measurements),
      LEGIK_METRIC(gait_smallest_margin),
      LEGIK_METRIC(min_swing_clearance),
      LEGIK_METRIC(min_planned_swing_clearance),
      LEGIK_METRIC(early_touchdowns),
      LEGIK_METRIC(physics_warnings),
      LEGIK_METRIC(gait),
      LEGIK_METRIC(stance_centre_travel_max),
      LEGIK_METRIC(clamped_commands),
      LEGIK_METRIC(deferred_commands),
      LEGIK_METRIC(joint_limit_share),
      LEGIK_METRIC(joints_held_max),
      LEGIK_METRIC(joint_stop_share),
      LEGIK_METRIC(max_stop_depth),
      LEGIK_METRIC(smallest_command_scale),
      LEGIK_METRIC(foothold_fallbacks),
      LEGIK_METRIC(final_heading_error),
      LEGIK_METRIC(heading_error_rms),
      LEGIK_METRIC(goal_distance),
      LEGIK_METRIC(goal_heading_error),
      LEGIK_METRIC(goal_reached_time),
      LEGIK_METRIC(base_drift),
      LEGIK_METRIC(turned),
      {"command_segments",
       [](const WalkMetrics& m) {
         // As summary.json's: start_s, end_s and the commanded, achieved and rms-error twists.
         py::list out;
         for (const sim::CommandSegment& c : m.command_segments) {
           py::dict d;
           d["start_s"] = c.start;
           d["end_s"] = c.end;
           d["commanded"] = std::vector<double>{c.commanded.x(), c.commanded.y(), c.commanded.z()};
           d["achieved"] = std::vector<double>{c.achieved.x(), c.achieved.y(), c.achieved.z()};
           d["rms_error"] = std::vector<double>{c.rms_error.x(), c.rms_error.y(), c.rms_error.z()};
           out.append(d);
         }
         return py::object(out);
       }},
      LEGIK_METRIC(end),
      LEGIK_METRIC(leg_names),
      LEGIK_METRIC(knee_joints),
      LEGIK_METRIC(wall_time),
      LEGIK_METRIC(real_time_factor),
      LEGIK_METRIC(physics_floor_time),
      LEGIK_METRIC(floor_ratio),
  };
  return fields;
}

const std::vector<SampleField>& sampleFields() {
  static const std::vector<SampleField> fields = {
      LEGIK_SAMPLE(t),
      LEGIK_SAMPLE(cog_desired),
      LEGIK_SAMPLE(cog),
      LEGIK_SAMPLE(foot_desired),
      LEGIK_SAMPLE(foot),
      LEGIK_SAMPLE(stance),
      LEGIK_SAMPLE(contact_force),
      LEGIK_SAMPLE(swing_leg),
      LEGIK_SAMPLE(lift_off),
      LEGIK_SAMPLE(joint_qdot),
      LEGIK_SAMPLE(torque),
      LEGIK_SAMPLE(saturated),
      LEGIK_SAMPLE(planned_force),
      LEGIK_SAMPLE(forces_feasible),
      LEGIK_SAMPLE(joints_held),
      LEGIK_SAMPLE(stop_depth),
      LEGIK_SAMPLE(norm_E2),
      LEGIK_SAMPLE(norm_E3),
      LEGIK_SAMPLE(sigma_min_A),
      LEGIK_SAMPLE(sigma_min_B),
      LEGIK_SAMPLE(lambda),
      LEGIK_SAMPLE(constraint_residual),
      LEGIK_SAMPLE(stability_margin),
      LEGIK_SAMPLE(base_position),
      LEGIK_SAMPLE(base_rpy),
      LEGIK_SAMPLE(zmp_reference),
      LEGIK_SAMPLE(swing),
      LEGIK_SAMPLE(contact_velocity),
      LEGIK_SAMPLE(command_target),
      LEGIK_SAMPLE(command),
      LEGIK_SAMPLE(base_twist),
      LEGIK_SAMPLE(heading_reference),
  };
  return fields;
}

}  // namespace legik::python
