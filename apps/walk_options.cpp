#include "walk_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/leg_reach.hpp"
#include "legik/sim/walk_output.hpp"
#include "legik/urdf/terrain_file.hpp"

namespace legik::cli {

void addWalkOptions(CLI::App& cmd, WalkOptions& o, bool with_controller) {
  o.robot = defaultRobotPath();
  cmd.add_option("--robot", o.robot, "Robot description (JSON) beside its URDF")->check(CLI::ExistingFile);
  if (with_controller)
    cmd.add_option("--controller", o.controller, "method1 | method2 | method3 | adaptive")->capture_default_str();
  cmd.add_option("--control", o.control,
                 "servo (the paper: q̇ into joint PD servos) | torque (the tasks at the acceleration level, "
                 "inverse-dynamics torques to the motors)")
      ->capture_default_str();
  cmd.add_option("--load-ramp", o.load_ramp,
                 "Torque mode: seconds over which a foot's load is ramped in after touch-down and out before lift-off (0: minimum-norm torques)");
  cmd.add_option("--knee-guard", o.knee_guard,
                 "Torque mode: margin [rad] from the straight knee inside which a barrier keeps each knee on its branch (0: off; default 0.2)");
  cmd.add_option("--joint-damping", o.joint_damping,
                 "Torque mode: joint damping around the planned velocity [N m s/rad] (default: the walk's)");
  cmd.add_option("--lambda", o.lambda, "Damping λ of methods 2 and 3")->capture_default_str();
  cmd.add_option("--lambda-max", o.lambda_max, "Adaptive method 3: λ at a singular J_A")->capture_default_str();
  cmd.add_option("--epsilon", o.epsilon, "Adaptive method 3: σ_min(J_A) below which damping starts")->capture_default_str();
  cmd.add_option("--cycles", o.cycles, "Gait cycles to walk (default 3, or what crosses the --terrain board)")
      ->capture_default_str()
      ->each([&o](const std::string&) { o.cycles_given = true; });
  cmd.add_option("--terrain", o.terrain,
                 "Walk over a terrain: a board (flat, slope, steps, rocks, barrier, gap, mesa) or a .terrain.json file");
  cmd.add_option("--seed", o.seed, "Seed of the rocks board (and of the --map-error bumps)")->capture_default_str();
  cmd.add_option("--map-error", o.map_error, "Unmodelled bumps of up to +-E m in the physics only (needs --terrain)")
      ->capture_default_str();
  cmd.add_option("--clearance", o.clearance, "Swing clearance over the terrain [m] (default 0.01)");
  cmd.add_option("--period", o.period, "Seconds per gait cycle (default: the robot's, 6 for LittleDog)");
  cmd.add_option("--stride", o.stride, "Forward step of each foot per cycle [m] (default: the robot's)");
  cmd.add_option("--lift", o.lift, "Swing foot lift [m] (default: the robot's)");
  cmd.add_option("--margin", o.margin, "COG stability margin inside the support triangle [m]");
  cmd.add_option("--swing-fraction", o.swing_fraction, "Share of each quarter-cycle a leg swings, in (0, 1) (default: 0.5 static plan, 0.7 zmp)");
  cmd.add_option("--feedforward", o.feedforward,
                 "Servo mode: torque added to the PD servos: auto (none with the static COG plan, dynamics with zmp) | "
                 "none (the paper) | gravity | dynamics (contact-consistent inverse dynamics)")
      ->capture_default_str();
  cmd.add_option("--cog-plan", o.cog_plan,
                 "auto (static at periods >= 4 s, zmp below) | static (the paper: the COG in the support "
                 "triangles) | zmp (the cart-table ZMP in them, for fast crawls)")
      ->capture_default_str();
  cmd.add_option("--push", o.pushes, "Push the base: T,FX,FY,DURATION (s, N, N, s); repeatable")->take_all();
  cmd.add_option("--friction", o.friction, "Floor friction coefficient (default: the robot's)");
  cmd.add_option("--method2-swing", o.method2_swing,
                 "Method 2's J_swing#: floating_base (the literal reading) | joint_columns (the leg's joints)")
      ->capture_default_str();
  cmd.add_option("--posture", o.posture,
                 "Posture level of every method: compensated (J_P q̇ = ẋ_P held) | literal (N J_P# ẋ_P as written)")
      ->capture_default_str();
  cmd.add_option("--out", o.out, "Output folder (CSV, JSON summary, figures)")->capture_default_str();
  cmd.add_flag("!--no-figures", o.figures, "Do not plot the figures");
  cmd.add_flag("!--no-physics-floor", o.physics_floor, "Do not time MuJoCo replaying the torques alone");
}

BalanceMethod parseMethod(const std::string& name) {
  if (name == "method1" || name == "1") return BalanceMethod::Method1;
  if (name == "method2" || name == "2") return BalanceMethod::Method2;
  if (name == "method3" || name == "3") return BalanceMethod::Method3;
  if (name == "adaptive" || name == "adaptive_method3") return BalanceMethod::AdaptiveMethod3;
  throw InvalidArgument("unknown controller '" + name + "' (choose method1, method2, method3 or adaptive)");
}

sim::Push parsePush(const std::string& text) {
  double v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4)
    throw InvalidArgument("--push takes T,FX,FY,DURATION (four numbers), got '" + text + "'");
  sim::Push push;
  push.start = v[0];
  push.force = Eigen::Vector3d(v[1], v[2], 0.0);
  push.duration = v[3];
  return push;  // WalkSettings::validate() checks the values
}

sim::WalkSettings makeSettings(const RobotDescription& robot, const WalkOptions& o, BalanceMethod method) {
  sim::WalkSettings s = sim::WalkSettings::forRobot(robot);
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
  s.control = sim::parseControlMode(o.control);
  if (o.joint_damping) s.torque_joint_damping = *o.joint_damping;
  if (o.load_ramp) s.torque_load_ramp = *o.load_ramp;
  if (o.knee_guard) s.torque_knee_guard.margin = *o.knee_guard;
  s.controller.lambda = o.lambda;
  s.controller.lambda_max = o.lambda_max;
  s.controller.epsilon = o.epsilon;
  s.gait.cycles = o.cycles;
  if (!o.terrain.empty()) {
    const Board board = loadBoard(o.terrain, o.seed);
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
  if (o.period) s.gait.period = *o.period;
  if (o.stride) s.gait.stride = *o.stride;
  if (o.lift) s.gait.lift_height = *o.lift;
  if (o.margin) s.gait.stability_margin = *o.margin;
  // auto: the paper's static plan where it walks (LittleDog, every stride: periods >= 4 s), and
  // where its 4->3 switches are the smoother (the static COG rests at each lift-off; the
  // dynamic one moves through it: method 3's knee jump at 6 s is 0.08 rad/s static, 0.20 zmp);
  // the dynamic plan below, where the static one falls (3 s and shorter).
  constexpr double kStaticPlanShortestPeriod = 4.0;
  if (o.cog_plan == "auto") s.cog_plan = s.gait.period >= kStaticPlanShortestPeriod ? sim::CogPlan::Static : sim::CogPlan::Zmp;
  else s.cog_plan = sim::parseCogPlan(o.cog_plan);
  // auto: the paper's plain PD servos with the paper's static plan (its evaluation and figures
  // stay the paper's setup), the dynamics feed-forward with the fast crawl's plan, where a kp 25
  // servo alone lags into saturation (method 1 at 0.9 s x 0.10 m: 34 % saturated ticks and a
  // fall without it, 8 % and a walk with it). At 6 s it helps too (COG error 1.54 -> 0.83 mm RMS
  // for method 1), measured and reported, but the default there stays the paper's.
  if (o.feedforward == "auto")
    s.servo_feedforward = s.cog_plan == sim::CogPlan::Zmp ? sim::ServoFeedforward::Dynamics : sim::ServoFeedforward::None;
  else s.servo_feedforward = sim::parseServoFeedforward(o.feedforward);
  s.gait.swing_fraction = o.swing_fraction ? *o.swing_fraction : defaultSwingFraction(s.cog_plan == sim::CogPlan::Zmp);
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
  s.validate();  // the gait itself, the control rate, the log's memory
  sim::requireSwingWithinReach(robot, robot.buildModel(), s.gait);
  return s;
}

sim::WalkMetrics runAndSave(const RobotDescription& robot, const sim::WalkSettings& settings, const WalkOptions& o,
                            const std::string& name) {
  sim::WalkSimulation walk(robot, settings);
  sim::WalkMetrics m = walk.run();
  if (o.physics_floor) {
    m.physics_floor_time = walk.replayTorques();
    m.floor_ratio = m.wall_time / m.physics_floor_time;
  }
  std::vector<std::string> joints;
  for (int j = 0; j < walk.model().jointCount(); ++j) joints.push_back(walk.model().jointName(j));
  sim::writeCsv(o.out + "/" + name + ".csv", walk.log(), joints);
  if (settings.terrain) {  // for scripts/plot_terrain.py: the planner's map and the planned footholds
    std::ofstream(o.out + "/terrain.json") << terrainFileText(settings.terrain->empty() ? HeightMap(0.005, {-0.4, -0.3}, 2, 2, {0, 0, 0, 0}) : *settings.terrain);
    std::ofstream footholds(o.out + "/" + name + "_footholds.csv");
    footholds << "quarter,leg,x,y,z,apex\n";
    const CrawlGait& gait = walk.gait();
    for (int n = 0; n < gait.schedule().quarterCount(); ++n) {
      const Eigen::Vector3d& f = gait.nominalTarget(n);
      footholds << n << "," << gait.schedule().swingLeg(n) << "," << f.x() << "," << f.y() << "," << f.z() << ","
                << gait.swing(n).apex() << "\n";
    }
  }
  return m;
}

void plotFigures(const std::string& out, const std::string& name) {
  const std::string script = plotScriptPath(name);
  if (!std::filesystem::exists(script) || std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) {
    std::cerr << "legik: figures skipped (needs /usr/bin/python3 with matplotlib and " << script << ")\n";
    return;
  }
  std::cout.flush();
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "legik: plotting failed: " << cmd << "\n";
}

}  // namespace legik::cli
