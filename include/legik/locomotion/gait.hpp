// The gait of any legged robot: a gait pattern (which legs swing when), footsteps planned
// online from a velocity command and the measured state, swing-foot trajectories, and the COG
// plan over the support modes ahead (BalancePlan), re-planned at every contact switch.
//
// Time is gait time: the walk's first cycle starts at t = 0; before it the robot stands (the
// dynamic COG plan starts moving at startTime() < 0, its lead-in). Steps are generated cycle by
// cycle from the pattern (GaitPattern) a horizon ahead and kept in time order; each step's
// foothold is the nominal footprint (the feet's places in the heading frame at the start) carried
// by the heading frame (the pose the filtered command integrates to) to the step's anchor time
// (FootholdAnchor), plus a feedback on the measured COG velocity's error (Raibert), corrected on
// terrain by the foothold chooser; it is re-planned at every re-plan until its lift-off and fixed
// from then on. A swing starts where its foot was measured when it was last re-planned in stance.
//
// The paper's walk is the default: the crawl pattern, the command v_x = stride / period from the
// start, footholds anchored at each cycle's end, no feedback. Its footholds are then the paper's
// "predefined foot targets", the initial stance stepped forward by one stride per cycle.
//
// A walk is fixed (settings.cycles > 0: that many cycles, then a final move of the COG to the
// feet's centroid and a stand) or open-ended (cycles = 0: it walks while the command asks to;
// once the command has been zero for a whole cycle the next cycle does not start and the robot
// stands, and a non-zero command starts a new cycle after a lead-in).
//
// Use from a controller (500 Hz):
//   Gait gait(settings, measured_feet, start_pose);      // allocates
//   each tick:  gait.setCommand(u);                       // optional, any tick
//               gait.update(t, measured_feet, cog_velocity);  // re-plans at contact switches
//               GaitPhase ph = gait.phase(t);  SplinePoint2d c = gait.cog(t);  gait.foot(leg, t) ...
// update(), replan(), setCommand() and every query allocate nothing and never throw: what they
// had to give up is counted in degradation().
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "legik/locomotion/balance_plan.hpp"
#include "legik/locomotion/gait_pattern.hpp"
#include "legik/locomotion/legs.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/swing_trajectory.hpp"
#include "legik/locomotion/velocity_command.hpp"
#include "legik/terrain/foothold_chooser.hpp"
#include "legik/terrain/height_map.hpp"
#include "legik/terrain/swing_clearance.hpp"

namespace legik {

// When a step's foothold is the footprint carried by the heading frame:
//  - CycleEnd: at the end of the cycle the step lifts off in (the paper's crawl: every foot one
//    stride ahead per cycle, the footprint re-formed at each cycle's end);
//  - MidStance: at the middle of the stance that follows the step (Raibert's neutral point: the
//    hip passes over the foot halfway through its stance).
enum class FootholdAnchor { CycleEnd, MidStance };
const char* toString(FootholdAnchor anchor);

struct FootstepSettings {
  FootholdAnchor anchor = FootholdAnchor::CycleEnd;
  // s: a foothold moves by k (ċ − ċ_planned), the measured COG velocity's error (xy, world), at
  // each re-plan before its lift-off (Raibert's k (v − v_d); √(z_c/g) puts the foot at the
  // capture point of the error). 0: none (the paper's predefined footholds).
  double velocity_feedback = 0.0;
  double max_feedback = 0.05;  // m, the largest correction the feedback may make
};

// Footholds and pitch for a step down (a drop of more than 8 cm: the mesa; why in gait.cpp).
// They suit a body that sinks onto its legs as servo mode's does when method 1's swing task
// outranks the COG; torque mode holds the body at its height reference, from where a front
// foothold further ahead is out of reach (measured on the mesa: torque-mode method 1 fell at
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

struct GaitSettings {
  GaitPattern pattern;                 // which legs swing when (and the period)
  // Flat feet's sole outlines (soleOutlines of the robot's contacts); empty: point feet. Their
  // support regions are the soles', level and facing the heading.
  SoleOutlines soles{};
  double stride = 0.08;                // m per cycle: the default command v_x = stride / period
  double lift_height = 0.025;          // m, swing apex above the lift-off→target line
  double stability_margin = 0.015;     // m, min COG (ZMP) distance to the support region's edge in a swing
  // Where the COG holds during a swing, inside the region that keeps the margin: 0 = the point
  // of that region nearest the previous hold (least sway), 1 = its centre. In [0, 1].
  double cog_centering = 0.5;
  // The COG plan: 0 the static plan (the COG in the support regions, the paper's); > 0 the
  // cart-table height z_c (m) of the dynamic plan (BalancePlan). In [0, 1e3].
  double zmp_height = 0.0;
  int cycles = 4;                      // > 0: a fixed walk of that many cycles; 0: open-ended
  FootstepSettings footsteps;
  // s, how long a command change takes (CommandFilter's 99 %); 0: a quarter of the period.
  double command_blend = 0.0;
  // m, the largest distance a foothold moves from one cycle to the next (leg reach): commands
  // asking for more are scaled down to it (reported in degradation()). Infinite: no limit.
  double max_step = std::numeric_limits<double>::infinity();
};

// The swing's share of a one-leg-at-a-time slot when the user gives none, by COG plan. Static:
// the paper's 0.5, since its COG moves only in the four-leg shifts and needs their time. Dynamic:
// 0.7, since its COG moves through the swings and only the ZMP needs the shift; the longer swing
// lowers the swing foot's accelerations by (0.5 / 0.7)² = 0.51 at the same period (LittleDog,
// 1.2 s cycles: saturated ticks 28 % → 15 % for method 3, and it walks instead of falling).
inline constexpr double kStaticSwingFraction = 0.5;
inline constexpr double kDynamicSwingFraction = 0.7;
inline double defaultSwingFraction(bool dynamic_cog_plan) {
  return dynamic_cog_plan ? kDynamicSwingFraction : kStaticSwingFraction;
}

// Throws InvalidArgument naming the first bad field and its value
// (e.g. "gait: stride must be finite and > 0, got -0.1").
void validate(const GaitSettings& settings);
// The same for everything but the pattern (checked by validate(GaitPattern) once it is made).
void validateExceptPattern(const GaitSettings& settings);

// What the gait had to give up while walking, instead of throwing.
struct GaitDegradation {
  int rejected_measurements = 0;  // re-plans skipped because a measured foot was not finite
  int rejected_commands = 0;      // setCommand calls ignored: a component not finite
  int reduced_margins = 0;        // re-plans whose regions could not hold the full margin
  double smallest_margin = 0.0;   // m, smallest COG margin planned (the parameter's if none reduced)
  int clamped_commands = 0;       // setCommand calls scaled down to the gait's limits
  double smallest_command_scale = 1.0;  // the strongest such scaling (1: none)
  int deferred_commands = 0;      // changes that waited for the end of the cycle under way
  int foothold_fallbacks = 0;     // terrain: steps with no qualifying foothold (the nominal kept)
};

// The planned contacts at one instant.
struct GaitPhase {
  LegSet stance;                  // legs planned in contact
  LegSet swinging;                // legs in the air (every other leg)
  // For each swinging leg: its swing's start and end (s) and progress (t − start)/(end − start).
  FixedVector<double, kMaxLegs> swing_start, swing_end, progress;
  // Increases by one at every contact switch (lift-off or touch-down) from the gait's start.
  long mode = 0;
  bool walking = false;           // a cycle is under way (false: standing, before or after)
};

// One step of the plan: leg `leg` swings from `start` to `target` over [lift_off, touch_down).
struct PlannedStep {
  int leg = -1;
  long cycle = 0;
  double cycle_start = 0.0;  // s, when the step's cycle began
  double lift_off = 0.0, touch_down = 0.0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();
  Eigen::Vector3d nominal = Eigen::Vector3d::Zero();  // the footprint's foothold, before terrain and feedback
  // Terrain: the step-over's apex and timing (planned for start → target, SwingClearance).
  double apex = 0.0;
  StepOverTiming timing;
  Eigen::Vector3d apex_start = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d apex_target = apex_start;  // the ends the apex was planned for
  bool started = false;  // lift-off passed: start, target and apex fixed
};

class Gait {
 public:
  // `feet`: the feet's world positions at t ≤ 0 (leg order; their count is the robot's legs and
  // must match the pattern's); `start`: the COG xy and the heading (yaw) at t ≤ 0; `terrain`:
  // the ground to plan on (nullptr: the flat floor). Plans the first cycles from the default
  // command (stride / period forward) and checks them: throws InvalidArgument on bad settings,
  // non-finite input, a static plan on a gait with fewer than three feet down, a support region
  // too small for the margin, or (terrain) a step with no qualifying foothold.
  Gait(const GaitSettings& settings, const FootPositions& feet, const PlanarPose& start,
       const GaitTerrain* terrain = nullptr);

  const GaitSettings& settings() const { return settings_; }
  const GaitPattern& pattern() const { return settings_.pattern; }
  int legCount() const { return legs_; }
  bool onTerrain() const { return on_terrain_; }
  const GaitTerrain& terrain() const { return terrain_; }

  // --- The command (body frame), blended in over settings.command_blend. ---
  // Before the walk's start (no update yet) it applies at once, without a blend. Non-finite
  // components are ignored; a command beyond settings.max_step per cycle is scaled down to it.
  // Both are counted in degradation(). Takes effect on footholds from the next re-plan, except
  // while a cycle is under way (a step of it has lifted off and another has not) if it moves
  // the footprint at the cycle's end by more than twice the stability margin: then it waits for
  // that cycle's end (commandDeferredUntil(); counted in degradation()). The cycle's landed steps
  // were placed for the command they were planned with (the first leg of a crawl a whole stride
  // ahead), and re-planning only its other steps leaves that foot out of place by that shift:
  // at the 6 s pace a stop, a slow-down, a reversal or a side step right after the hind foot's
  // step fell within 4.5-6.5 s, at the 1.2 s pace a stop or a reversal did (a check of the
  // re-planned support regions' room did not tell those walks from the ones that stood). Smaller
  // changes (a goal law's, the end of a slow turn) apply at once. A later command replaces a
  // waiting one.
  void setCommand(const VelocityCommand& command);
  // When a command waiting for its cycle's end applies (s); NaN: none waits.
  double commandDeferredUntil() const { return command_waiting_ ? command_waiting_until_ : std::numeric_limits<double>::quiet_NaN(); }
  // The command last set (after its clamp), waiting or applied.
  const VelocityCommand& commandTarget() const { return command_waiting_ ? waiting_command_ : frame_.filter().target(); }
  // The frame's twist now (the filtered command) and its pose.
  VelocityCommand command() const { return frame_.velocity(); }
  const HeadingFrame& headingFrame() const { return frame_; }
  // The largest command in the direction of u the gait can walk (max_step), as the scale s ∈
  // (0, 1] with s·u within it.
  // Two limits: leg reach (settings.max_step) and balance: a walk at s·u from the footprint must
  // stand, in every swing of its first cycles, on a support region whose inradius is at least
  // twice settings.stability_margin, so that the COG plan keeps its full margin (BalancePlan holds
  // keep min(margin, inradius / 2)). Turning in place at the 6 s pace, 0.15 rad/s (0.9 rad per
  // cycle) fell within 5 s: every foot reached, but the triangles had skewed to 2.7 cm inradius.
  // The balance limit applies only where it can help: when the footprint itself has that room,
  // and to gaits with three feet down in every swing (line or point support is the dynamic
  // plan's to judge).
  double commandScale(const VelocityCommand& u) const;
  // The smallest inradius of the support regions the swings of a walk at the constant command u
  // stand on, from the footprint over its first three cycles, every foot landing on its planned
  // foothold; +∞ if some swing has fewer than three feet down.
  double plannedSupportRoom(const VelocityCommand& u) const;

  // --- Each tick ---
  // Advances the heading frame to t and re-plans (replan) when t has passed a contact switch or
  // a cycle start since the last re-plan; returns whether it re-planned. `cog_velocity`: the
  // measured COG xy velocity (world) for the footstep feedback (ignored when its gain is 0).
  bool update(double t, const FootPositions& measured_feet,
              const Eigen::Vector2d& cog_velocity = Eigen::Vector2d::Zero());
  // Re-plans everything not yet started from the measured feet: the stance feet are where they
  // were measured; swings under way keep their targets; pending steps are re-planned from the
  // command and the state; the COG plan is re-planned from t (BalancePlan: keeps where the
  // reference is). Meant for contact switches (update() calls it there). Never throws.
  void replan(double t, const FootPositions& measured_feet, const Eigen::Vector2d& cog_velocity = Eigen::Vector2d::Zero());
  const GaitDegradation& degradation() const { return degradation_; }

  // --- Queries, for t from the last re-plan on (allocation-free) ---
  GaitPhase phase(double t) const;
  // Desired COG xy (world), velocity, acceleration; C² in t.
  SplinePoint2d cog(double t) const { return balance_.cog(t); }
  // The static plan at t: the COG of the static plan, the ZMP reference of the dynamic one.
  SplinePoint2d zmpReference(double t) const { return balance_.reference(t); }
  // Desired position, velocity, acceleration (world) of `leg`: its swing while it swings, else
  // where it stands (its last touch-down target, or where it was measured standing).
  SplinePoint3d foot(int leg, double t) const;
  // The swing of `step` (one of steps()).
  SwingTrajectory swing(const PlannedStep& step) const;
  // The heading reference: yaw (rad), yaw rate, yaw acceleration, from the heading frame (at the
  // frame's time; call after update()).
  struct Heading {
    double yaw = 0.0, rate = 0.0, acceleration = 0.0;
  };
  Heading heading() const;
  // Terrain following (0 on flat ground): COG height above its height at t ≤ 0 (m), and the
  // base pitch (rad, positive = nose down, about the heading frame's y), C² in t.
  double cogHeightOffset(double t) const { return posture(t, 0); }
  double basePitch(double t) const { return posture(t, 1); }
  // When the COG starts to move (≤ 0): the dynamic plan's lead-in before the first cycle.
  double startTime() const { return start_time_; }
  // Fixed walks: when the final move of the COG ends (the robot stands from then on); +∞ for an
  // open-ended walk.
  double endTime() const;

  // The steps not yet landed, in lift-off order (the swing under way first).
  int stepCount() const { return step_count_; }
  const PlannedStep& step(int i) const { return steps_[(step_head_ + i) % steps_.size()]; }
  // Every step that has landed since construction, the oldest first, up to the last
  // kLandedHistory: for figures and reports (the walk's footholds).
  static constexpr int kLandedHistory = 4096;
  const std::vector<PlannedStep>& landed() const { return landed_; }
  // The footprint: each leg's place in the heading frame, relative to the COG at the start.
  const FixedVector<Eigen::Vector2d, kMaxLegs>& footprint() const { return footprint_; }
  // Planned distance (m) of a fixed walk: cycles × stride (the default command's).
  double plannedForwardDistance() const { return settings_.cycles * settings_.stride; }

 private:
  void generateSteps(double until);
  bool startCycle(double at);
  void planStep(PlannedStep& s, const Eigen::Vector3d& start, const Eigen::Vector2d& feedback,
                const FootPositions& planned_feet);
  void buildModes(double now);
  double posture(double t, int which) const;
  void planPosture(double now);
  PlannedStep& stepAt(int i) { return steps_[(step_head_ + i) % steps_.size()]; }
  double anchorTime(const PlannedStep& s) const;
  // Sets the (already clamped) command as the filter's target and asks for a re-plan.
  void applyCommand(const VelocityCommand& u);
  // How far the command u would move the footprint at `time` (m), against the command applied.
  double footprintShiftAt(double time, const VelocityCommand& u) const;
  // The end of the cycle under way (a step of it has lifted off, another has not); NaN: none.
  double cycleUnderWayEnd() const;
  // Throws (construction only): plans the walk ahead from the default command with ideal tracking.
  void checkPlan();

  GaitSettings settings_;
  int legs_ = 0;
  bool on_terrain_ = false;
  GaitTerrain terrain_;
  FootholdSearch foothold_search_;
  FixedVector<Eigen::Vector2d, kMaxLegs> footprint_;
  FixedVector<double, kMaxLegs> above_ground_;  // foot centre above the ground at the start
  HeadingFrame frame_;
  bool started_ = false;   // update() has run: commands blend
  // A command waiting for the end of the cycle under way (setCommand).
  bool command_waiting_ = false;
  VelocityCommand waiting_command_;
  double command_waiting_until_ = 0.0;
  // The steps: a ring buffer in lift-off order, fixed capacity.
  std::vector<PlannedStep> steps_;
  int step_head_ = 0, step_count_ = 0;
  std::vector<PlannedStep> landed_;
  FootPositions stand_;    // per leg: where it stands (measured at the last re-plan in stance) or will land
  // Cycles: the next one to generate, when it starts, and whether the walk is walking.
  long next_cycle_ = 0;
  double next_cycle_start_ = 0.0;
  bool walking_ = true;           // generating cycles
  bool finished_ = false;         // a fixed walk generated its last cycle
  double zero_command_since_ = std::numeric_limits<double>::infinity();
  double first_transit_ = 0.0;    // s from a cycle's start to its first lift-off
  double final_move_ = 0.0;
  double horizon_ = 0.0;          // s ahead that steps are generated
  double start_time_ = 0.0;
  double last_replan_ = -std::numeric_limits<double>::infinity();
  double next_event_ = -std::numeric_limits<double>::infinity();
  BalancePlan balance_;
  std::vector<SupportMode> modes_;
  int mode_count_ = 0;
  // Terrain posture holds per mode of the last plan (height, pitch), and their pieces.
  struct PosturePiece {
    double t0, t1;
    double from[2], to[2];
    bool moves;
  };
  std::vector<PosturePiece> posture_;
  int posture_count_ = 0;
  double z0_ = 0.0, slope0_ = 0.0;
  GaitDegradation degradation_;
  // Construction's dry run (checkPlan) records the first reason the plan is impossible.
  bool checking_ = false;
  std::string failure_;
};

}  // namespace legik
