// A static crawl of a quadruped on flat ground, straight ahead (+x): the schedule, the planned
// footholds, the swing-foot splines and the COG trajectory, re-planned from measured feet.
//
// Use from a controller (500 Hz):
//   CrawlGait gait(params, measured_feet);            // plans the whole walk; allocates
//   each tick:  gait.update(t, measured_feet);         // re-plans at phase boundaries only
//               GaitPhase ph = gait.phase(t);          // stance mask / swing leg
//               SplinePoint2d c = gait.cog(t);         // COG xy task (pos, vel, acc)
//               if (ph.kind == PhaseKind::Swing) SplinePoint3d f = gait.foot(ph.swing_leg, t);
// Every query, and update()/replan() unless they throw, is allocation-free.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <vector>

#include "legik/locomotion/cog_trajectory.hpp"
#include "legik/locomotion/gait_parameters.hpp"
#include "legik/locomotion/gait_schedule.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/swing_trajectory.hpp"

namespace legik {

class CrawlGait {
 public:
  // `feet`: world positions of the four feet at t ≤ 0, indexed by leg;
  // `cog_start`: the COG xy at t ≤ 0 (default: the feet's centroid). Throws InvalidArgument on
  // bad parameters, non-finite input, or a support triangle too small for the margin.
  CrawlGait(const GaitParameters& params, const FootPositions& feet);
  CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start);

  const GaitParameters& parameters() const { return schedule_.parameters(); }
  const GaitSchedule& schedule() const { return schedule_; }

  // Calls replan(t, measured_feet) when t has entered a new phase since the last call (or
  // construction); returns whether it re-planned. Call it every tick, before the queries.
  bool update(double t, const FootPositions& measured_feet);

  // Re-plans everything not yet started from the measured feet (world). Meant for phase
  // boundaries (update() calls it there):
  //  - in a shift of quarter n (or before the walk): the footholds of quarter n are the
  //    measured feet; the hold point this shift moves to and all later ones are re-planned;
  //  - in a swing of quarter n: the current swing and hold are kept (the airborne foot's
  //    measurement is not a foothold); quarters > n start from the measured stance feet and
  //    this swing's planned target;
  //  - in the final shift: the final stand point becomes the measured feet's centroid.
  // Called inside a shift, it changes that shift's target (a jump); hence "at boundaries".
  // Throws InvalidArgument (plan unchanged) on non-finite feet or an impossible triangle.
  void replan(double t, const FootPositions& measured_feet);

  // --- Queries (allocation-free) ---
  GaitPhase phase(double t) const { return schedule_.phaseAt(t); }
  // Desired COG xy (world), velocity, acceleration; C² in t.
  SplinePoint2d cog(double t) const { return cog_.evaluate(t); }
  // Desired position, velocity, acceleration (world) of `leg`: its swing spline while it
  // swings, otherwise its planned foothold at rest.
  SplinePoint3d foot(int leg, double t) const;
  // The swing of quarter n (0 ≤ n < Q): lift-off foothold → target, over its swing phase.
  SwingTrajectory swing(int quarter) const;
  // Planned feet during quarter n (0 ≤ n ≤ Q; Q = after the last swing): stance footholds and
  // the swing leg's lift-off point. Quarters already started hold the measured feet used.
  const FootPositions& footholds(int quarter) const { return feet_[quarter]; }
  // Touch-down target of the swing of quarter n: lift-off foothold + stride x̂.
  Eigen::Vector3d target(int quarter) const { return feet_[quarter + 1][schedule_.swingLeg(quarter)]; }
  // COG hold point during the swing of quarter n (−1: start, Q: final stand point).
  const Eigen::Vector2d& cogHold(int quarter) const { return cog_.holdPoint(quarter); }

  // Contact-switch times of the first `cycles` cycles (allocates) and the forward distance.
  std::vector<ContactSwitch> contactSwitches(int cycles) const { return schedule_.contactSwitches(cycles); }
  double plannedForwardDistance(int cycles) const { return schedule_.forwardDistance(cycles); }

 private:
  // Fills scratch_[from..Q] from scratch_[from] by stepping each swing leg by one stride.
  void predictFrom(int from);

  GaitSchedule schedule_;
  std::vector<FootPositions> feet_;     // feet_[n], n = 0..Q
  std::vector<FootPositions> scratch_;  // same size: the candidate plan during replan()
  CogTrajectory cog_;
  int last_phase_ = -1;
};

}  // namespace legik
