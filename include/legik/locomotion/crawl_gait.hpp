// A static crawl of a quadruped on flat ground, straight ahead (+x): the schedule, the planned
// footholds, the swing-foot splines and the COG trajectory, re-planned from measured feet.
//
// Footholds are the paper's "predefined foot targets": the initial stance stepped forward by
// one stride per cycle, fixed at construction. A swing starts where its foot really is and
// lands on its nominal foothold, so a foot that slipped during its stance is put back at its
// next step and errors do not accumulate from cycle to cycle (re-planning touch-downs from the
// measured lift-off point instead made LittleDog's stance widen by 3 mm per foot and cycle,
// until it fell after 8–12 cycles). The COG plan uses the measured stance feet.
//
// On terrain (GaitTerrain, optional; without one the floor is flat and the gait is exactly the
// flat one): each nominal foothold is moved to the nearest flat, reachable point of the map
// that keeps the COG margin of the support triangle it completes (chooseFoothold), at the map's
// height; swings are step-overs whose apex clears the ground between footholds (stepOverApex);
// and the body follows the ground: cogHeightOffset(t) raises the COG height by the planned
// feet's mean height, basePitch(t) tilts the base to the planned feet's fore-aft slope, both
// held in swings and moved by minimum-jerk splines in the shifts, like the COG (a shift shorter
// than 0.3 s: over 0.3 s, or a quarter-cycle if shorter, centred on the shift).
//
// Use from a controller (500 Hz):
//   CrawlGait gait(params, measured_feet);            // plans the whole walk; allocates
//   each tick:  gait.update(t, measured_feet);         // re-plans at phase boundaries only
//               GaitPhase ph = gait.phase(t);          // stance mask / swing leg
//               SplinePoint2d c = gait.cog(t);         // COG xy task (pos, vel, acc)
//               if (ph.kind == PhaseKind::Swing) SplinePoint3d f = gait.foot(ph.swing_leg, t);
// Every query, update() and replan() is allocation-free, and update()/replan() never throw:
// what they had to give up is counted in degradation().
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <vector>

#include "legik/locomotion/cog_trajectory.hpp"
#include "legik/locomotion/gait_parameters.hpp"
#include "legik/locomotion/gait_schedule.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/swing_trajectory.hpp"
#include "legik/terrain/foothold_chooser.hpp"
#include "legik/terrain/height_map.hpp"
#include "legik/terrain/swing_clearance.hpp"

namespace legik {

// What re-planning from measured feet had to give up while walking, instead of throwing.
struct GaitDegradation {
  int rejected_measurements = 0;  // re-plans skipped because a measured foot was not finite
  int reduced_margins = 0;        // re-plans whose triangles could not hold the full margin
  double smallest_margin = 0.0;   // m, smallest COG margin planned (the parameter's if none reduced)
};

// Footholds and pitch for a step down (a drop of more than 8 cm: the mesa; why in
// crawl_gait.cpp). They suit a body that sinks onto its legs as servo mode's does when method 1's
// swing task outranks the COG; torque mode holds the body at its height reference, from where a
// front foothold further ahead is out of reach (measured on the mesa: torque-mode method 1 fell at
// 39.65 s with them, crossed without), so the walk turns them off in torque mode.
struct StepDownRules {
  bool enabled = true;
  double front_reach = 0.04;       // m, a front foot stepping down aims this much further ahead
  double hind_wall_radius = 0.02;  // m, a hind foot stepping down may land this near a wall's foot
  double front_pitch = 0.25;       // rad nose down (about +y) at least, while a front foot steps down
};

// The ground the gait plans on. `swing.min_lift` is replaced by the gait's lift_height.
struct GaitTerrain {
  HeightMap map;
  FootholdOptions footholds;
  SwingClearance swing;
  StepDownRules step_down;
  // rad, the base pitch the gait may ask for (|·|); a front foot stepping down asks for
  // step_down.front_pitch, beyond it, to reach
  double max_pitch = 0.15;
};

class CrawlGait {
 public:
  // `feet`: world positions of the four feet at t ≤ 0, indexed by leg;
  // `cog_start`: the COG xy at t ≤ 0 (default: the feet's centroid). Throws InvalidArgument on
  // bad parameters, non-finite input, or a support triangle too small for the margin.
  CrawlGait(const GaitParameters& params, const FootPositions& feet);
  CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start);
  // On terrain: `feet` stand on the map at t ≤ 0. Throws InvalidArgument naming the leg and
  // quarter when no foothold near a nominal one qualifies.
  CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start,
            const GaitTerrain& terrain);

  bool onTerrain() const { return on_terrain_; }
  const GaitTerrain& terrain() const { return terrain_; }

  const GaitParameters& parameters() const { return schedule_.parameters(); }
  const GaitSchedule& schedule() const { return schedule_; }

  // Calls replan(t, measured_feet) when t has entered a new phase since the last call (or
  // construction); returns whether it re-planned. Call it every tick, before the queries.
  bool update(double t, const FootPositions& measured_feet);
  const GaitDegradation& degradation() const { return degradation_; }

  // Re-plans everything not yet started from the measured feet (world). Meant for phase
  // boundaries (update() calls it there):
  //  - in a shift of quarter n (or before the walk): the footholds of quarter n are the
  //    measured feet; the hold point this shift moves to and all later ones are re-planned;
  //  - in a swing of quarter n: the current swing and hold are kept (the airborne foot's
  //    measurement is not a foothold); quarters > n start from the measured stance feet and
  //    this swing's planned target;
  //  - every later swing lands on its nominal foothold;
  //  - in the final shift: the final stand point becomes the measured feet's centroid.
  // Called inside a shift, it changes that shift's target (a jump); hence "at boundaries".
  // Never throws: non-finite feet keep the plan; a triangle too small for the margin gets a
  // smaller one (CogTrajectory::plan); both are counted in degradation().
  void replan(double t, const FootPositions& measured_feet);

  // --- Queries (allocation-free) ---
  GaitPhase phase(double t) const { return schedule_.phaseAt(t); }
  // Desired COG xy (world), velocity, acceleration; C² in t.
  SplinePoint2d cog(double t) const { return cog_.evaluate(t); }
  // When the COG starts to move (≤ 0): the dynamic plan's lead-in before the first shift.
  double startTime() const { return cog_.startTime(); }
  // Desired position, velocity, acceleration (world) of `leg`: its swing spline while it
  // swings, otherwise its planned foothold at rest.
  SplinePoint3d foot(int leg, double t) const;
  // The swing of quarter n (0 ≤ n < Q): lift-off foothold → target, over its swing phase.
  SwingTrajectory swing(int quarter) const;
  // Planned feet during quarter n (0 ≤ n ≤ Q; Q = after the last swing): stance footholds and
  // the swing leg's lift-off point. Quarters already started hold the measured feet used.
  const FootPositions& footholds(int quarter) const { return feet_[quarter]; }
  // Touch-down target of the swing of quarter n: its leg's nominal foothold.
  Eigen::Vector3d target(int quarter) const { return feet_[quarter + 1][schedule_.swingLeg(quarter)]; }
  // COG hold point during the swing of quarter n (−1: start, Q: final stand point).
  const Eigen::Vector2d& cogHold(int quarter) const { return cog_.holdPoint(quarter); }
  // The nominal (chosen) foothold of the swing of quarter n: what the walk plans to land on.
  const Eigen::Vector3d& nominalTarget(int quarter) const { return nominal_[quarter + 1][schedule_.swingLeg(quarter)]; }
  // Terrain following (0 on flat ground): COG height above its height at t ≤ 0 (m), and the
  // base pitch about y (rad, positive = nose down, as a rotation about +y), C² in t.
  double cogHeightOffset(double t) const { return posture(height_, t); }
  double basePitch(double t) const { return posture(pitch_, t); }

  // Contact-switch times of the first `cycles` cycles (allocates) and the forward distance.
  std::vector<ContactSwitch> contactSwitches(int cycles) const { return schedule_.contactSwitches(cycles); }
  double plannedForwardDistance(int cycles) const { return schedule_.forwardDistance(cycles); }

 private:
  CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start,
            const GaitTerrain* terrain);
  // Fills scratch_[from+1..Q] from scratch_[from]: each swing leg to its nominal foothold.
  void predictFrom(int from);
  // Terrain: moves nominal_ onto chosen footholds and plans the posture holds.
  void chooseFootholds(const FootPositions& feet);
  // The step-over apexes and timings of the swings of quarters [from, until) from feet_ (200
  // terrain samples each, 26 × 200 for a swing too fast for the default timing, so a re-plan
  // redoes only the swings whose lift-off point it can change).
  void planApexes(int from, int until);
  // A per-hold value (index n + 1 for the swing of quarter n, 0 before, Q + 1 after), held in
  // swings and moved by σ in shifts (or over min(quarter, 0.3 s) centred on a shorter shift).
  double posture(const std::vector<double>& holds, double t) const;

  GaitSchedule schedule_;
  std::vector<FootPositions> nominal_;  // nominal_[n]: the initial stance, stepped n quarters
  std::vector<FootPositions> feet_;     // feet_[n], n = 0..Q
  std::vector<FootPositions> scratch_;  // same size: the candidate plan during replan()
  CogTrajectory cog_;
  GaitTerrain terrain_;
  bool on_terrain_ = false;
  std::vector<double> apex_;            // apex_[n]: the step-over apex of the swing of quarter n
  std::vector<StepOverTiming> timing_;  // timing_[n]: its rise and lead (planStepOver)
  std::vector<double> height_, pitch_;  // posture holds, Q + 2 each (zeros on flat ground)
  GaitDegradation degradation_;
  int last_phase_ = -1;
};

}  // namespace legik
