// The options of a walk as a program takes them (`legik walk`, `compare`, `robustness`, `sweep`,
// `view`, and Python's legik.walk): one table of names, help texts and fields, and one function
// turning the values into WalkSettings. The command line registers the table with CLI11
// (apps/walk_options.cpp), the Python module reads keyword arguments by the same names
// (python/src/sim_bindings.cpp): an option added here is an option of both.
//
// Names: an option's `name` is its keyword (load_ramp); its command-line spelling is
// `--` + the name with dashes (--load-ramp), `--no-` + that for a flag that is on by default
// (figures: --no-figures).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "legik/sim/walk_simulation.hpp"
#include "legik/terrain/boards.hpp"

namespace legik::sim {

struct WalkOptions {
  std::string robot;                   // a *.robot.json beside its URDF (programs: LittleDog's by default)
  std::string controller = "method3";  // method1 | method2 | method3 | adaptive
  std::string control = "servo";       // servo | torque
  double lambda = 0.05;
  double lambda_max = 0.05;
  double epsilon = 0.05;
  int cycles = 3;
  bool cycles_given = false;  // cycles set by the caller (else a terrain board sets them)
  // Unset: the robot description's value.
  std::optional<double> period, stride, lift, margin, swing_fraction;
  std::string feedforward = "auto";          // servo mode: auto | none | gravity | dynamics
  std::string cog_plan = "auto";             // auto | static | zmp
  std::vector<std::string> pushes;           // "T,FX,FY,DURATION" each
  std::optional<double> friction;            // floor friction (default: the robot's)
  std::optional<double> joint_damping;       // torque mode: N·m·s/rad around the planned velocity
  std::optional<double> load_ramp;           // torque mode: s of the stance-load ramps
  std::optional<double> knee_guard;          // torque mode: rad, the knees' barrier margin (0: off)
  std::string force_cone = "auto";           // torque mode: auto | weighted | pyramid (the cones as hard constraints)
  std::optional<double> knee_branch;         // rad: the knees' branch held as a joint limit (0: off)
  std::string method2_swing = "floating_base";  // floating_base | joint_columns
  std::string posture = "compensated";       // compensated | literal
  // Terrain: a built-in board's name or a *.terrain.json file; empty: the flat floor of old.
  std::string terrain;
  // A board given directly (the API's terrain: a Board or a HeightMap; no command-line spelling).
  // Set, it replaces `terrain`.
  std::optional<Board> terrain_board;
  unsigned seed = 1;              // the rocks board's
  double map_error = 0.0;         // m, unmodelled bumps in the physics only
  std::optional<double> clearance;  // m, swing clearance over the ground
  // The gait (gaitPreset) and its custom phases; commands, a goal, a path; the walk's length.
  std::string gait = "auto";                 // auto (the robot's: crawl, wave beyond 4 legs) | a preset | custom
  std::vector<double> gait_phases, gait_swing;  // custom: per leg φ_i and s_i
  std::vector<std::string> commands;         // "T:VX,VY,WZ" each
  std::string goal;                          // "X,Y,YAW"
  std::string path;                          // a *.path.json file
  // A path given directly (the API's; no command-line spelling): "X,Y,YAW" each, as --goal's.
  std::vector<std::string> path_poses;
  std::optional<double> duration;            // s of gait time
  std::string contact_point = "rolling";     // rolling | centre: what the stance rows hold
  std::string joint_limits = "off";          // off | position | all: the limits the solve holds
  std::string footholds = "auto";            // auto | cycle_end | mid_stance
  std::optional<double> step_feedback;       // s, the footstep velocity feedback
  std::string out = "out";                   // the output folder; empty: write nothing
  bool figures = true;
  bool physics_floor = true;
};

// One row of the table: a WalkOptions field, its keyword and its help text. A bool field is a
// flag on by default, turned off by --no-<name>.
struct WalkOption {
  using Field = std::variant<std::string WalkOptions::*, double WalkOptions::*, int WalkOptions::*, unsigned WalkOptions::*,
                             std::optional<double> WalkOptions::*, std::vector<double> WalkOptions::*,
                             std::vector<std::string> WalkOptions::*, bool WalkOptions::*>;
  std::string name;  // the keyword (load_ramp)
  Field field;
  std::string help;
  bool shows_default = false;  // --help prints the field's default
  bool list = false;           // a list: repeatable, or comma-separated numbers (vector<double>)
  bool existing_file = false;  // the value names a file that must exist (--robot)
  bool per_controller = false; // names the one controller walked (not on compare, robustness, sweep)
};

// Every option, in the command line's --help order.
const std::vector<WalkOption>& walkOptions();
// "--load-ramp" for load_ramp; "--no-figures" for the flag figures.
std::string commandLineName(const WalkOption& option);

// What setting an option does besides its field: cycles marks cycles_given.
void markGiven(WalkOptions& o, const WalkOption& option);

BalanceMethod parseMethod(const std::string& name);
// "T,FX,FY,DURATION" (s, N, N, s) → a push on the base; InvalidArgument naming the text otherwise.
Push parsePush(const std::string& text);
// The settings for a run of `method`; validates everything (InvalidArgument on bad values).
WalkSettings makeSettings(const RobotDescription& robot, const WalkOptions& o, BalanceMethod method);
// "3 cycles of 6 s, stride 0.08 m" (the paper's walk), or the gait and the commands or goal.
std::string describeWalk(const WalkSettings& settings);

// What a program writes of a finished walk into the folder `out` (created if missing):
// <name>.csv (the log), <name>_footholds.csv (every step that landed) and, on a terrain,
// terrain.json (the planner's map, for scripts/plot_terrain.py).
void writeWalkFiles(const std::string& out, const std::string& name, const WalkSimulation& walk,
                    const RobotDescription& robot, const WalkSettings& settings);
// Runs a walk, with physics_floor also times MuJoCo replaying its torques; writes its files
// (writeWalkFiles) unless o.out is empty; returns the metrics. `walk`, if given, receives the
// finished simulation (its log and gait).
WalkMetrics runWalk(const RobotDescription& robot, const WalkSettings& settings, const WalkOptions& o,
                    const std::string& name, std::unique_ptr<WalkSimulation>* walk = nullptr);

}  // namespace legik::sim
