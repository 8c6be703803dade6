#include "legik/sim/walk_options.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "legik/error.hpp"
#include "legik/sim/leg_reach.hpp"
#include "legik/sim/walk_output.hpp"
#include "legik/urdf/terrain_file.hpp"
#include "legik/urdf/walk_commands.hpp"

namespace legik::sim {

namespace {

using O = WalkOptions;

// A row of the table (designated initializers would need every field in order).
WalkOption option(std::string name, WalkOption::Field field, std::string help, bool shows_default = false) {
  WalkOption o;
  o.name = std::move(name);
  o.field = field;
  o.help = std::move(help);
  o.shows_default = shows_default;
  o.list = std::holds_alternative<std::vector<double> O::*>(field) || std::holds_alternative<std::vector<std::string> O::*>(field);
  return o;
}

}  // namespace

const std::vector<WalkOption>& walkOptions() {
  static const std::vector<WalkOption> table = [] {
    std::vector<WalkOption> t;
    WalkOption robot = option("robot", &O::robot, "Robot description (JSON) beside its URDF");
    robot.existing_file = true;
    t.push_back(robot);
    WalkOption controller = option("controller", &O::controller, "method1 | method2 | method3 | adaptive", true);
    controller.per_controller = true;
    t.push_back(controller);
    t.push_back(option("control", &O::control,
                       "servo (the paper: q̇ into joint PD servos) | torque (the tasks at the acceleration level, "
                       "inverse-dynamics torques to the motors)",
                       true));
    t.push_back(option("load_ramp", &O::load_ramp,
                       "Torque mode: seconds over which a foot's load is ramped in after touch-down and out before lift-off (0: minimum-norm torques)"));
    t.push_back(option("force_cone", &O::force_cone,
                       "Torque mode: the distributed forces' friction cones, auto (pyramid for the gaits with two "
                       "feet down, weighted otherwise) | weighted (encouraged by a tangential weight) | pyramid "
                       "(held as hard constraints: inscribed pyramids in a QP)",
                       true));
    t.push_back(option("knee_guard", &O::knee_guard,
                       "Torque mode: margin [rad] from the straight knee inside which a barrier keeps each knee on its branch (0: off; default 0.2)"));
    t.push_back(option("knee_branch", &O::knee_branch,
                       "Keep each knee this far [rad] from its straight angle, on its stance branch, by a joint limit the "
                       "solve holds (0: off, the default; with --knee-guard 0 it replaces the barrier)"));
    t.push_back(option("joint_damping", &O::joint_damping,
                       "Torque mode: joint damping around the planned velocity [N m s/rad] (default: the walk's)"));
    t.push_back(option("lambda", &O::lambda, "Damping λ of methods 2 and 3", true));
    t.push_back(option("lambda_max", &O::lambda_max, "Adaptive method 3: λ at a singular J_A", true));
    t.push_back(option("epsilon", &O::epsilon, "Adaptive method 3: σ_min(J_A) below which damping starts", true));
    t.push_back(option("cycles", &O::cycles, "Gait cycles to walk (default 3, or what crosses the --terrain board)", true));
    t.push_back(option("terrain", &O::terrain,
                       "Walk over a terrain: a board (flat, slope, steps, rocks, barrier, gap, mesa, rock_field) or a .terrain.json file"));
    t.push_back(option("seed", &O::seed, "Seed of the rocks board (and of the --map-error bumps)", true));
    t.push_back(option("map_error", &O::map_error, "Unmodelled bumps of up to +-E m in the physics only (needs --terrain)", true));
    t.push_back(option("clearance", &O::clearance, "Swing clearance over the terrain [m] (default 0.01)"));
    t.push_back(option("period", &O::period, "Seconds per gait cycle (default: the robot's, 6 for LittleDog; 0.6 for trot, walking_trot, pace and bound)"));
    t.push_back(option("stride", &O::stride, "Forward step of each foot per cycle [m] (default: the robot's)"));
    t.push_back(option("lift", &O::lift, "Swing foot lift [m] (default: the robot's)"));
    t.push_back(option("margin", &O::margin, "COG stability margin inside the support triangle [m]"));
    t.push_back(option("swing_fraction", &O::swing_fraction,
                       "One-leg-at-a-time gaits: share of each leg's slot it swings, in (0, 1) (default: 0.5 static plan, 0.7 zmp)"));
    t.push_back(option("gait", &O::gait,
                       "auto (the robot's: crawl; wave beyond four legs; walk for two) | crawl | wave | walking_trot | trot | pace | "
                       "bound | tripod | walk (a biped's) | stand | custom (with --gait-phases and --gait-swing)",
                       true));
    t.push_back(option("gait_phases", &O::gait_phases, "Custom gait: each leg's lift-off phase in [0, 1), leg order"));
    t.push_back(option("gait_swing", &O::gait_swing, "Custom gait: each leg's swing share of the cycle in (0, 1) (one value: all legs)"));
    t.push_back(option("command", &O::commands,
                       "Velocity command from gait time T on: T:VX,VY,WZ (s: m/s, m/s, rad/s, body frame); repeatable, "
                       "times increasing; blended in smoothly"));
    t.push_back(option("goal", &O::goal, "Walk to the world pose X,Y,YAW (m, m, rad) and stop there"));
    t.push_back(option("path", &O::path,
                       "Walk through the poses of a JSON file ({\"poses\": [[x, y, yaw], ...]}), stopping at the last"));
    t.push_back(option("duration", &O::duration,
                       "Seconds of gait time to walk with --command (default: the last command's time + --cycles periods) or a "
                       "goal (default: long enough to get there; it ends once there)"));
    t.push_back(option("contact_point", &O::contact_point,
                       "What the stance rows hold still: rolling (the foot sphere's contact point: it may roll) | centre (the "
                       "sphere's centre, the paper's reading)",
                       true));
    t.push_back(option("joint_limits", &O::joint_limits,
                       "The URDF's joint limits the solve holds, above every task: off (the paper's IK, which knows "
                       "none) | position (the ranges) | all (also the velocity limits)",
                       true));
    t.push_back(option("footholds", &O::footholds,
                       "Where a foothold is the footprint carried by the command: auto (cycle_end for the crawl and wave, "
                       "mid_stance otherwise) | cycle_end (the paper's) | mid_stance (Raibert's)",
                       true));
    t.push_back(option("step_feedback", &O::step_feedback,
                       "Footholds move by K times the COG velocity's error (s; default 0: the paper's predefined footholds)"));
    t.push_back(option("feedforward", &O::feedforward,
                       "Servo mode: torque added to the PD servos: auto (none with the static COG plan, dynamics with zmp) | "
                       "none (the paper) | gravity | dynamics (contact-consistent inverse dynamics)",
                       true));
    t.push_back(option("cog_plan", &O::cog_plan,
                       "auto (static at periods >= 4 s, zmp below) | static (the paper: the COG in the support "
                       "triangles) | zmp (the cart-table ZMP in them, for fast crawls)",
                       true));
    t.push_back(option("push", &O::pushes, "Push the base: T,FX,FY,DURATION (s, N, N, s); repeatable"));
    t.push_back(option("friction", &O::friction, "Floor friction coefficient (default: the robot's)"));
    t.push_back(option("method2_swing", &O::method2_swing,
                       "Method 2's J_swing#: floating_base (the literal reading) | joint_columns (the leg's joints)", true));
    t.push_back(option("posture", &O::posture,
                       "Posture level of every method: compensated (J_P q̇ = ẋ_P held) | literal (N J_P# ẋ_P as written)", true));
    t.push_back(option("out", &O::out, "Output folder (CSV, JSON summary, figures)", true));
    t.push_back(option("figures", &O::figures, "Do not plot the figures"));
    t.push_back(option("physics_floor", &O::physics_floor, "Do not time MuJoCo replaying the torques alone"));
    return t;
  }();
  return table;
}

std::string commandLineName(const WalkOption& option) {
  std::string name = option.name;
  for (char& c : name)
    if (c == '_') c = '-';
  return std::holds_alternative<bool O::*>(option.field) ? "--no-" + name : "--" + name;
}

void markGiven(WalkOptions& o, const WalkOption& option) {
  if (option.name == "cycles") o.cycles_given = true;
}

BalanceMethod parseMethod(const std::string& name) {
  if (name == "method1" || name == "1") return BalanceMethod::Method1;
  if (name == "method2" || name == "2") return BalanceMethod::Method2;
  if (name == "method3" || name == "3") return BalanceMethod::Method3;
  if (name == "adaptive" || name == "adaptive_method3") return BalanceMethod::AdaptiveMethod3;
  throw InvalidArgument("unknown controller '" + name + "' (choose method1, method2, method3 or adaptive)");
}

Push parsePush(const std::string& text) {
  double v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    throw InvalidArgument("--push takes T,FX,FY,DURATION (four numbers), got '" + text + "'");
  Push push;
  push.start = v[0];
  push.force = Eigen::Vector3d(v[1], v[2], 0.0);
  push.duration = v[3];
  return push;  // WalkSettings::validate() checks the values
}

WalkSettings makeSettings(const RobotDescription& robot, const WalkOptions& o, BalanceMethod method) {
  WalkSettings s = WalkSettings::forRobot(robot);
  auto nonNegative = [](double x, const char* what) {
    if (!std::isfinite(x) || x < 0) throw InvalidArgument(std::string(what) + " must be a finite number >= 0, got " + std::to_string(x));
  };
  nonNegative(o.lambda, "--lambda");
  nonNegative(o.lambda_max, "--lambda-max");
  if (!std::isfinite(o.epsilon) || o.epsilon <= 0) throw InvalidArgument("--epsilon must be finite and > 0");
  if (o.cycles < 1) throw InvalidArgument("--cycles must be at least 1, got " + std::to_string(o.cycles));
  // λ is a damping added to singular values of Jacobians of order 0.1–1 (metres per radian);
  // beyond 1e3 it only scales the command to zero. ε is such a singular value.
  for (const auto& [x, what] : {std::pair{o.lambda, "--lambda"}, {o.lambda_max, "--lambda-max"}, {o.epsilon, "--epsilon"}})
    if (x > 1e3) {
      char m[96];
      std::snprintf(m, sizeof m, "%s must be at most 1e3, got %g", what, x);
      throw InvalidArgument(m);
    }
  s.controller.method = method;
  s.control = parseControlMode(o.control);
  if (o.joint_damping) s.torque_joint_damping = *o.joint_damping;
  if (o.load_ramp) s.torque_load_ramp = *o.load_ramp;
  if (o.knee_guard) s.torque_knee_guard.margin = *o.knee_guard;
  if (o.knee_branch) s.knee_branch = *o.knee_branch;
  s.controller.lambda = o.lambda;
  s.controller.lambda_max = o.lambda_max;
  s.controller.epsilon = o.epsilon;
  s.gait.cycles = o.cycles;
  if (!o.terrain.empty() || o.terrain_board) {
    const Board board = o.terrain_board ? *o.terrain_board : loadBoard(o.terrain, o.seed);
    s.terrain = std::make_shared<const HeightMap>(board.map);
    // Enough cycles to cross the board, unless given.
    if (!o.cycles_given) s.gait.cycles = crossingCycles(board, o.stride ? *o.stride : s.gait.stride);
    if (!std::isfinite(o.map_error) || o.map_error < 0 || o.map_error > 0.05)
      throw InvalidArgument("--map-error must be in [0, 0.05] m, got " + std::to_string(o.map_error));
    s.map_error = o.map_error;
    s.map_error_seed = o.seed;
    // The file's friction is the ground's, the floor's around the grid as well as the grid's:
    // MuJoCo takes the larger of two touching geoms' frictions, so a terrain geom of its own
    // could only ever raise the feet's. --friction, given, overrides it (below).
    if (board.friction >= 0) s.floor_friction = board.friction;
    if (o.clearance) {
      if (!std::isfinite(*o.clearance) || *o.clearance < 0 || *o.clearance > 0.1)
        throw InvalidArgument("--clearance must be in [0, 0.1] m, got " + std::to_string(*o.clearance));
      s.terrain_clearance = *o.clearance;
    }
  } else if (o.map_error != 0.0) {
    throw InvalidArgument("--map-error needs --terrain");
  }
  // Options given override the robot's values; validate() below rejects NaN and the like.
  if (o.period) s.pattern.period = *o.period;
  if (o.stride) s.gait.stride = *o.stride;
  if (o.lift) s.gait.lift_height = *o.lift;
  if (o.margin) s.gait.stability_margin = *o.margin;
  // auto: the paper's static plan where it walks (LittleDog, every stride: periods >= 4 s), and
  // where its 4->3 switches are the smoother (the static COG rests at each lift-off; the
  // dynamic one moves through it: method 3's knee jump at 6 s is 0.08 rad/s static, 0.20 zmp);
  // the dynamic plan below, where the static one falls (3 s and shorter).
  constexpr double kStaticPlanShortestPeriod = 4.0;
  // A gait with fewer than three feet down in a swing has only the dynamic plan.
  if (o.gait != "auto") s.pattern.name = o.gait;
  if (s.pattern.name == "custom") {
    if (o.gait_phases.empty()) throw InvalidArgument("--gait custom needs --gait-phases (one per leg)");
    s.pattern.lift_off = o.gait_phases;
    s.pattern.swing = o.gait_swing.size() == 1 ? std::vector<double>(o.gait_phases.size(), o.gait_swing[0]) : o.gait_swing;
  } else if (!o.gait_phases.empty() || !o.gait_swing.empty()) {
    throw InvalidArgument("--gait-phases and --gait-swing need --gait custom");
  }
  const bool two_feet_gait = s.pattern.name == "trot" || s.pattern.name == "walking_trot" || s.pattern.name == "pace" ||
                             s.pattern.name == "bound";
  // The biped's walk has its robot's period (its description's gait); the quadrupeds' two-feet
  // gaits their own, below.
  const bool needs_zmp = two_feet_gait || s.pattern.name == "walk";
  // The robot's period is a crawl's (LittleDog: 6 s, a trot's swing of 3 s falls within 1.1 s):
  // the dynamic gaits bring their own unless --period says otherwise.
  if (two_feet_gait && !o.period) s.pattern.period = kDynamicGaitPeriod;
  if (o.cog_plan == "auto")
    s.cog_plan = s.pattern.period >= kStaticPlanShortestPeriod && !needs_zmp ? CogPlan::Static : CogPlan::Zmp;
  else s.cog_plan = parseCogPlan(o.cog_plan);
  // auto: the paper's plain PD servos with the paper's static plan (its evaluation and figures
  // stay the paper's setup), the dynamics feed-forward with the fast crawl's plan, where a kp 25
  // servo alone lags into saturation (method 1 at 0.9 s x 0.10 m: 34 % saturated ticks and a
  // fall without it, 8 % and a walk with it). At 6 s it helps too (COG error 1.54 -> 0.83 mm RMS
  // for method 1), measured and reported, but the default there stays the paper's.
  if (o.feedforward == "auto")
    s.servo_feedforward = s.cog_plan == CogPlan::Zmp ? ServoFeedforward::Dynamics : ServoFeedforward::None;
  else s.servo_feedforward = parseServoFeedforward(o.feedforward);
  if (o.swing_fraction) {
    if (!std::isfinite(*o.swing_fraction) || !(*o.swing_fraction > 0.0) || !(*o.swing_fraction < 1.0))
      throw InvalidArgument("gait: swing_fraction must be in (0, 1), got " + std::to_string(*o.swing_fraction));
    s.pattern.swing_fraction = *o.swing_fraction;
  }
  // Commands, a goal or a path (one of them), and the walk's length.
  if (!o.commands.empty()) s.commands = parseCommandTimeline(o.commands);
  if (int(!o.goal.empty()) + int(!o.path.empty()) + int(!o.path_poses.empty()) > 1)
    throw InvalidArgument("--goal and --path: give one");
  if (!o.goal.empty()) s.goal = {parsePose(o.goal)};
  if (!o.path.empty()) s.goal = loadPathFile(o.path);
  if (o.path_poses.size() > static_cast<std::size_t>(kMaxPathPoses))
    throw InvalidArgument("a path has " + std::to_string(o.path_poses.size()) + " poses, at most " + std::to_string(kMaxPathPoses));
  for (const std::string& pose : o.path_poses) s.goal.push_back(parsePose(pose, "path"));
  if (!s.goal.empty() && !s.commands.empty()) throw InvalidArgument("--command and --goal/--path: give one");
  if (o.duration) {
    if (!std::isfinite(*o.duration) || !(*o.duration > 0.0) || *o.duration > 1e6)
      throw InvalidArgument("--duration must be in (0, 1e6] s, got " + std::to_string(*o.duration));
    if (!s.commanded()) throw InvalidArgument("--duration needs --command, --goal or --path (else --cycles sets the walk)");
    s.duration = *o.duration;
  }
  if (s.terrain) {
    for (const PlanarPose& g : s.goal) {
      // A goal must be on the map, and on ground a foot can stand on (not in an obstacle).
      const HeightMap& map = *s.terrain;
      if (!map.empty()) {
        const Eigen::Vector2d lo = map.origin(), hi = lo + map.resolution() * Eigen::Vector2d(map.cols() - 1, map.rows() - 1);
        if ((g.position.array() < lo.array()).any() || (g.position.array() > hi.array()).any())
          throw InvalidArgument("--goal (" + std::to_string(g.position.x()) + ", " + std::to_string(g.position.y()) +
                                ") is off the terrain map");
        if (map.gradient(g.position).norm() > 0.36 || map.height(g.position) - map.minHeight() > 0.2)
          throw InvalidArgument("--goal (" + std::to_string(g.position.x()) + ", " + std::to_string(g.position.y()) +
                                ") is on an obstacle of the terrain map");
      }
    }
  }
  s.joint_limits = parseJointLimitMode(o.joint_limits);
  // auto: the cones held where a gait has two feet down (measured, docs/gaits.md: the trots' and
  // walking trots' planned forces reach 5-600 times their cones when only encouraged, and walk
  // as far with the cones held); the crawls keep the weighted distribution their numbers were
  // measured with.
  if (o.force_cone == "auto") {
    const bool two_feet = needs_zmp || (s.pattern.name == "custom" &&
                                        customGait(s.pattern.period, s.pattern.lift_off, s.pattern.swing).minimumStanceLegs() < 3);
    s.torque_force_cone = two_feet ? ForceCone::Pyramid : ForceCone::Weighted;
  } else {
    s.torque_force_cone = parseForceCone(o.force_cone);
  }
  if (o.contact_point == "rolling") s.rolling_contact = true;
  else if (o.contact_point == "centre") s.rolling_contact = false;
  else throw InvalidArgument("unknown --contact-point '" + o.contact_point + "' (choose rolling or centre)");
  const bool one_at_a_time = s.pattern.name == "crawl" || s.pattern.name == "wave";
  if (o.footholds == "auto")
    s.gait.footsteps.anchor = one_at_a_time ? FootholdAnchor::CycleEnd : FootholdAnchor::MidStance;
  else if (o.footholds == "cycle_end") s.gait.footsteps.anchor = FootholdAnchor::CycleEnd;
  else if (o.footholds == "mid_stance") s.gait.footsteps.anchor = FootholdAnchor::MidStance;
  else throw InvalidArgument("unknown --footholds '" + o.footholds + "' (choose auto, cycle_end or mid_stance)");
  if (o.step_feedback) s.gait.footsteps.velocity_feedback = *o.step_feedback;
  for (const std::string& p : o.pushes) s.pushes.push_back(parsePush(p));
  if (o.friction) {
    if (!std::isfinite(*o.friction) || *o.friction <= 0 || *o.friction > 10)
      throw InvalidArgument("--friction must be in (0, 10], got " + std::to_string(*o.friction));
    s.floor_friction = *o.friction;
  }
  if (o.method2_swing == "floating_base") s.controller.method2_swing = SwingInverse::FloatingBase;
  else if (o.method2_swing == "joint_columns") s.controller.method2_swing = SwingInverse::JointColumns;
  else throw InvalidArgument("unknown --method2-swing '" + o.method2_swing + "' (choose floating_base or joint_columns)");
  if (o.posture == "compensated") s.controller.posture_tracking = PostureTracking::Compensated;
  else if (o.posture == "literal") s.controller.posture_tracking = PostureTracking::Literal;
  else throw InvalidArgument("unknown --posture '" + o.posture + "' (choose compensated or literal)");
  s.validate();  // the control rate, the log's memory
  const Model model = robot.buildModel();
  requireSwingWithinReach(robot, model, s.gait.stride, s.gait.lift_height);
  GaitSettings gait = s.gait;
  gait.pattern = gaitPatternFor(robot, model, s);  // the gait's own checks, before simulating
  // The dynamic plan's cart-table height is measured when the walk starts: checked as dynamic.
  if (s.cog_plan == CogPlan::Zmp && gait.zmp_height == 0.0) gait.zmp_height = kZmpHeightToBeMeasured;
  legik::validate(gait);
  return s;
}

std::string describeWalk(const WalkSettings& s) {
  std::ostringstream os;
  const std::string gait = s.pattern.name == "crawl" ? std::string() : s.pattern.name + " gait, ";
  if (!s.commands.empty()) {
    os << gait << s.commands.entries().size() << " command" << (s.commands.entries().size() > 1 ? "s" : "")
       << ", cycles of " << s.pattern.period << " s";
  } else if (!s.goal.empty()) {
    const PlanarPose& g = s.goal.back();
    os << gait << "to the goal (" << g.position.x() << ", " << g.position.y() << ", " << g.yaw << ")"
       << (s.goal.size() > 1 ? " through " + std::to_string(s.goal.size() - 1) + " waypoints" : std::string())
       << ", cycles of " << s.pattern.period << " s";
  } else {
    os << gait << s.gait.cycles << " cycles of " << s.pattern.period << " s, stride " << s.gait.stride << " m";
  }
  return os.str();
}

void writeWalkFiles(const std::string& out, const std::string& name, const WalkSimulation& walk,
                    const RobotDescription& robot, const WalkSettings& settings) {
  std::filesystem::create_directories(out);
  std::vector<std::string> joints, legs;
  for (int j = 0; j < walk.model().jointCount(); ++j) joints.push_back(walk.model().jointName(j));
  for (const LegDescription& leg : robot.legs) legs.push_back(leg.name);
  writeCsv(out + "/" + name + ".csv", walk.log(), legs, joints);
  {  // every step that landed, for figures (top views) and reports
    std::ofstream steps(out + "/" + name + "_footholds.csv");
    steps << "step,cycle,leg,lift_off,touch_down,x,y,z,nominal_x,nominal_y,apex\n";
    const std::vector<PlannedStep>& landed = walk.gait().landed();
    for (std::size_t k = 0; k < landed.size(); ++k) {
      const PlannedStep& f = landed[k];
      steps << k << "," << f.cycle << "," << f.leg << "," << f.lift_off << "," << f.touch_down << "," << f.target.x() << ","
            << f.target.y() << "," << f.target.z() << "," << f.nominal.x() << "," << f.nominal.y() << ","
            << (walk.gait().onTerrain() ? f.apex : std::nan("")) << "\n";
    }
  }
  if (settings.terrain)  // for scripts/plot_terrain.py: the planner's map
    std::ofstream(out + "/terrain.json")
        << terrainFileText(settings.terrain->empty() ? HeightMap(0.005, {-0.4, -0.3}, 2, 2, {0, 0, 0, 0}) : *settings.terrain);
}

WalkMetrics runWalk(const RobotDescription& robot, const WalkSettings& settings, const WalkOptions& o,
                    const std::string& name, std::unique_ptr<WalkSimulation>* finished) {
  auto walk = std::make_unique<WalkSimulation>(robot, settings);
  WalkMetrics m = walk->run();
  if (o.physics_floor) {
    m.physics_floor_time = walk->replayTorques();
    m.floor_ratio = m.wall_time / m.physics_floor_time;
  }
  if (!o.out.empty()) writeWalkFiles(o.out, name, *walk, robot, settings);
  if (finished) *finished = std::move(walk);
  return m;
}

}  // namespace legik::sim
