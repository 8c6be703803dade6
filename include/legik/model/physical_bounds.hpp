// The magnitudes no robot has, in one place. A model or robot description with a finite number
// beyond them is refused when it is built or loaded, so that a model which loads has finite
// kinematics (1e308 m offsets or 1e300 kg·m² inertias are finite and still overflow).
// The bounds are deliberately loose: they refuse nonsense, not unusual robots.
#pragma once

#include <string>

namespace legik::bounds {

// m: any offset (joint origin, link COM, frame or foot offset, prismatic travel). A robot
// fits in a 1 km ball; with at most ~1e3 links in a chain, positions stay below 1e6 m and
// their squares below 1e12, far from overflow.
inline constexpr double max_length = 1e3;

// kg: a link's mass and the whole robot's (the heaviest machines on legs are ~1e3 t).
inline constexpr double max_mass = 1e6;

// kg·m²: a link's principal inertias about its COM are at most m r² for a mass m spread
// within r of the COM, so I ≤ m · max_length² for that link; over the whole range of masses
// that is at most max_mass · max_length².
inline constexpr double max_inertia = max_mass * max_length * max_length;  // 1e12

// rad: a revolute joint's finite limits. Continuous joints (and ±inf limits) are unlimited;
// a finite limit beyond ~160 turns is a typo, and sin/cos lose all precision long before 1e16.
inline constexpr double max_angle = 1e3;

// rad/s or m/s: a finite velocity limit (+inf means "none"). Fast small motors spin ~1e4 rad/s
// (~100 000 rpm) before any gearing.
inline constexpr double max_joint_speed = 1e4;

// N·m or N: a finite effort limit (+inf means "none"). Holding the heaviest robot at the
// farthest reach against gravity takes max_mass · 9.81 · max_length ≈ 1e10.
inline constexpr double max_effort = 1e10;

// Servo gains, per joint: a stiffness that turns a 1 mrad error into the largest effort, and a
// damping that does the same for 1 mrad/s; the largest rotor armature is the largest inertia.
inline constexpr double max_stiffness = max_effort / 1e-3;  // N·m/rad, 1e13
inline constexpr double max_damping = max_effort / 1e-3;    // N·m·s/rad, 1e13
inline constexpr double max_armature = max_inertia;         // kg·m²
// The same for a prismatic joint: 1 mm and 1 mm/s to the largest force; the largest reflected
// mass is the largest mass.
inline constexpr double max_linear_stiffness = max_effort / 1e-3;  // N/m, 1e13
inline constexpr double max_linear_damping = max_effort / 1e-3;    // N·s/m, 1e13
inline constexpr double max_reflected_mass = max_mass;             // kg

// Coulomb friction coefficient: rubber on rough rock is ~1–2; no pair of materials reaches 10.
inline constexpr double max_friction = 10.0;

// s: a gait cycle longer than a day is not walking (and its log would not fit in memory).
inline constexpr double max_gait_period = 86400.0;

// The one wording of a violated bound: "<what> 1e+308 m is beyond the 1e+03 m any robot has".
std::string beyond(const std::string& what, double value, double bound, const char* unit);

}  // namespace legik::bounds
