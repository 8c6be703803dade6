// The timing of a static crawl: which phase a time t falls in, which legs are in stance, and
// when the contacts switch. Pure function of GaitParameters; the walk starts at t = 0.
//
// Quarter n (0 ≤ n < Q = 4·cycles) spans [n·Tq, (n+1)·Tq), Tq = period / 4:
//   shift  [n·Tq, n·Tq + Ts)      four legs in stance, the COG moves (Ts = (1 − f)·Tq),
//   swing  [n·Tq + Ts, (n+1)·Tq)  leg swing_order[n % 4] in the air (4→3 at its start, 3→4 at its end).
// After the last quarter a final shift moves the COG to the feet's centre; before t = 0 and
// after that the robot stands.
#pragma once

#include <array>
#include <vector>

#include "legik/locomotion/gait_parameters.hpp"

namespace legik {

enum class PhaseKind { Stand, Shift, Swing };

struct GaitPhase {
  PhaseKind kind = PhaseKind::Stand;
  // Phase number: 2n is the shift of quarter n, 2n+1 its swing, 2Q the final shift; −1 is the
  // stand before the walk and 2Q+1 the stand after it. Increases by one at each boundary.
  int index = -1;
  int quarter = -1;     // n for the shift/swing of quarter n, Q for the final shift, −1/Q+1 for stands
  int swing_leg = -1;   // the airborne leg, −1 unless kind == Swing
  double start = 0.0;   // s, phase start (−inf for the stand before the walk)
  double end = 0.0;     // s, phase end (+inf for the stand after the walk)
  double progress = 0.0;  // (t − start) / (end − start) in [0, 1); 0 for stands
  std::array<bool, 4> stance = {true, true, true, true};  // per leg: in ground contact
};

struct ContactSwitch {
  double time = 0.0;
  int leg = -1;
  bool lift_off = true;  // true: 4→3 (lift-off), false: 3→4 (touch-down)
};

class GaitSchedule {
 public:
  // Throws InvalidArgument on bad parameters (see validate()).
  explicit GaitSchedule(const GaitParameters& params);

  const GaitParameters& parameters() const { return params_; }
  int quarterCount() const { return 4 * params_.cycles; }
  double quarterDuration() const { return params_.period / 4.0; }
  double shiftDuration() const { return (1.0 - params_.swing_fraction) * quarterDuration(); }
  double swingDuration() const { return params_.swing_fraction * quarterDuration(); }

  int swingLeg(int quarter) const { return params_.swing_order[quarter % 4]; }
  double shiftStart(int quarter) const { return quarter * quarterDuration(); }
  double liftOffTime(int quarter) const { return shiftStart(quarter) + shiftDuration(); }
  double touchDownTime(int quarter) const { return shiftStart(quarter + 1); }
  // End of the final shift: from then on the robot stands.
  double endTime() const { return shiftStart(quarterCount()) + shiftDuration(); }

  // Allocation-free; t may be anything (before, during, after the walk).
  GaitPhase phaseAt(double t) const;

  // Lift-offs and touch-downs of the first `cycles` cycles (any cycles ≥ 0, not limited to the
  // planned walk), in time order. Allocates: not for the control loop.
  std::vector<ContactSwitch> contactSwitches(int cycles) const;

  // Forward (+x) distance every foot, and on average the body, travels in `cycles` cycles.
  double forwardDistance(int cycles) const { return cycles * params_.stride; }

 private:
  GaitParameters params_;
};

}  // namespace legik
