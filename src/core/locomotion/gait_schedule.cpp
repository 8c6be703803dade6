#include "legik/locomotion/gait_schedule.hpp"

#include <cmath>
#include <limits>

namespace legik {

GaitSchedule::GaitSchedule(const GaitParameters& params) : params_(params) { validate(params_); }

GaitPhase GaitSchedule::phaseAt(double t) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int q_count = quarterCount();
  GaitPhase p;
  if (!(t >= 0.0)) {  // before the walk (NaN also lands here: stand still)
    p.index = -1;
    p.quarter = -1;
    p.start = -kInf;
    p.end = 0.0;
    return p;
  }
  const double tq = quarterDuration();
  const int n = static_cast<int>(std::floor(t / tq));
  if (n >= q_count) {
    const double final_start = shiftStart(q_count);
    if (t < endTime()) {
      p.kind = PhaseKind::Shift;
      p.index = 2 * q_count;
      p.quarter = q_count;
      p.start = final_start;
      p.end = endTime();
      p.progress = (t - p.start) / shiftDuration();
    } else {
      p.index = 2 * q_count + 1;
      p.quarter = q_count + 1;
      p.start = endTime();
      p.end = kInf;
    }
    return p;
  }
  p.quarter = n;
  if (t < liftOffTime(n)) {
    p.kind = PhaseKind::Shift;
    p.index = 2 * n;
    p.start = shiftStart(n);
    p.end = liftOffTime(n);
    p.progress = (t - p.start) / shiftDuration();
  } else {
    p.kind = PhaseKind::Swing;
    p.index = 2 * n + 1;
    p.swing_leg = swingLeg(n);
    p.start = liftOffTime(n);
    p.end = touchDownTime(n);
    p.progress = (t - p.start) / swingDuration();
    p.stance[p.swing_leg] = false;
  }
  // floor() rounding can leave progress a hair outside [0, 1).
  if (p.progress < 0.0) p.progress = 0.0;
  if (p.progress >= 1.0) p.progress = std::nextafter(1.0, 0.0);
  return p;
}

std::vector<ContactSwitch> GaitSchedule::contactSwitches(int cycles) const {
  std::vector<ContactSwitch> out;
  if (cycles <= 0) return out;
  out.reserve(8 * static_cast<std::size_t>(cycles));
  for (int n = 0; n < 4 * cycles; ++n) {
    out.push_back({liftOffTime(n), swingLeg(n), true});
    out.push_back({touchDownTime(n), swingLeg(n), false});
  }
  return out;
}

}  // namespace legik
