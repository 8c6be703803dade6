// The task-space feedback law, one implementation for both control levels (SPEC §5, §10):
//   velocity level, law (24):   ẋ* = ẋ_d + K_p (x_d − x)
//   acceleration level:         ẍ* = ẍ_d + K_d (ẋ_d − ẋ) + K_p (x_d − x)
// The caller gives the position error x_d − x (for the base attitude the rotation log of
// R_d R_bᵀ, not a difference), and subtracts the task's drift J̇v from ẍ* to get the right-hand
// side of J a = ẍ* − J̇v (at the velocity level J̇v is taken as 0).
#pragma once

namespace legik {

enum class ControlLevel { Velocity, Acceleration };

const char* toString(ControlLevel level);

// K_p (1/s at the velocity level, 1/s² at the acceleration level) and K_d (1/s; unused at the
// velocity level).
struct FeedbackGains {
  double kp = 0.0;
  double kd = 0.0;
};

// `Vector`: a fixed-size Eigen vector or a double (the COG height row); nothing allocates.
template <class Vector>
Vector taskFeedback(ControlLevel level, const FeedbackGains& gains, const Vector& error, const Vector& desired_velocity,
                    const Vector& velocity, const Vector& desired_acceleration) {
  if (level == ControlLevel::Velocity) return desired_velocity + gains.kp * error;
  return desired_acceleration + gains.kd * (desired_velocity - velocity) + gains.kp * error;
}

}  // namespace legik
