// One "controller tick" for LittleDog: LocomotionController::update(configuration, references),
// i.e. the kinematics at the measured configuration (placements, 4 foot Jacobians, COG and COG
// Jacobian), the task Jacobians and law (24), and the prioritized solve.
//
//   BM_Tick/<method>/<legs>   methods 1, 2, 3 and adaptive 3; 4-leg stance, and 3-leg stance
//                             with leg 0 swinging.
//   BM_ReferenceMethod3/<legs>  the same tick with the same kinematics and task matrices, solved
//                             by legik::reference::method3 (dynamic matrices, JacobiSVD, equation
//                             (23) literally): the baseline the fast controller is measured against.
//
//   …/smooth                  along a smooth 1 s trajectory at 500 Hz (warm-started σ_min
//                             iteration, as in a control loop), …/smooth/no_sigma without the
//                             σ_min diagnostics.
// 64 perturbed stance configurations are cycled (base level ±0.05 rad roll/pitch at height
// ~0.14 m, joints ±0.1 rad around the stance posture); the COG and swing references are slightly
// off the current COG and foot, so every task has a nonzero velocity.
// scripts/bench_report.py build-ctl/bench/controller_bench --repetitions 10
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <string>
#include <vector>

#include "legik/model/kinematics.hpp"
#include "legik/locomotion/locomotion_controller.hpp"
#include "legik/ik/reference_method3.hpp"
#include "legik/urdf/robot_description.hpp"

namespace {

using namespace legik;

constexpr int kConfigurations = 64;   // independent random poses, cycled (pessimistic)
constexpr int kTrajectoryTicks = 500;  // one second of a smooth 500 Hz motion (what a loop sees)

// Configurations and the references of each, in 4-leg (index 0) and 3-leg stance (index 1,
// leg 0 swinging).
struct Dataset {
  std::vector<Configuration> configurations;
  std::array<std::vector<LocomotionReferences>, 2> references;
};

struct LittleDog {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::array<int, 4> feet{};
  Dataset random, trajectory;

  // `offset(k, i)` ∈ [−1, 1]: the k-th pose's i-th perturbation (0..n−1 joints, n.. base).
  template <typename Offset>
  Dataset makeDataset(int count, Offset offset) const {
    Dataset set;
    const int n = model.jointCount();
    const Eigen::VectorXd stance = robot.stanceJoints(model);
    Data data(model);
    for (int k = 0; k < count; ++k) {
      Configuration q = Configuration::neutral(model);
      q.joints = stance;
      for (int j = 0; j < n; ++j) q.joints[j] += 0.1 * offset(k, j);
      q.base_position = Eigen::Vector3d(0.01 * offset(k, n), 0.01 * offset(k, n + 1), 0.14 + 0.005 * offset(k, n + 2));
      q.base_orientation = Eigen::AngleAxisd(0.05 * offset(k, n + 3), Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(0.05 * offset(k, n + 4), Eigen::Vector3d::UnitY());
      set.configurations.push_back(q);

      forwardKinematics(model, data, q);
      centerOfGravity(model, data);
      LocomotionReferences four = LocomotionReferences::standing(4);
      four.cog.position = data.cog.head<2>() + Eigen::Vector2d(0.005, -0.003);
      four.cog.velocity = Eigen::Vector2d(0.01, 0.0);
      four.cog_height = data.cog.z() + 0.002;
      LocomotionReferences three = four;
      SplinePoint3d swing;
      swing.position = data.frame_position[feet[0]] + Eigen::Vector3d(0.004, 0.0, 0.006);
      swing.velocity = Eigen::Vector3d(0.05, 0.0, 0.1);
      three.setSwing(0, swing);
      set.references[0].push_back(four);
      set.references[1].push_back(three);
    }
    return set;
  }

  LittleDog() {
    const std::vector<int> f = robot.footFrames(model);
    for (int leg = 0; leg < 4; ++leg) feet[leg] = f[leg];
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> draws(kConfigurations * (model.jointCount() + 5));
    for (double& d : draws) d = u(rng);  // drawn in a fixed order
    const int stride = model.jointCount() + 5;
    random = makeDataset(kConfigurations, [&](int k, int i) { return draws[k * stride + i]; });
    // Each coordinate a slow sinusoid of its own phase: consecutive ticks 2 ms apart.
    trajectory = makeDataset(kTrajectoryTicks, [](int k, int i) {
      return std::sin(2.0 * M_PI * k / kTrajectoryTicks + 0.7 * i);
    });
  }
};

const LittleDog& littleDog() {
  static const LittleDog dog;
  return dog;
}

// The task matrices of LocomotionController::buildTasks, rebuilt in dynamic matrices for the
// reference solve: stance rows of the legs in contact (but the swing leg), J_swing, J_cogxy,
// J_P = [0 0 I; J_cogz], and law (24) for their desired velocities.
struct ReferenceTick {
  const Model& model;
  std::array<int, 4> feet;
  TaskGains gains;
  double lambda;
  Data data{model};
  std::array<Matrix3X, 4> foot_jacobian;
  Matrix3X cog_jacobian;

  bool closed_form = true;  // the fair reference; false: the five-SVD literal one

  ReferenceTick(const Model& m, const std::array<int, 4>& f, double lambda_, bool closed_form_ = true)
      : model(m), feet(f), lambda(lambda_), cog_jacobian(3, m.velocityCount()), closed_form(closed_form_) {
    for (Matrix3X& J : foot_jacobian) J.resize(3, m.velocityCount());
  }

  Eigen::VectorXd operator()(const Configuration& q, const LocomotionReferences& refs) {
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    cogJacobian(model, data, cog_jacobian);
    for (int leg = 0; leg < 4; ++leg)
      framePositionJacobian(model, data, feet[leg], foot_jacobian[leg]);

    const int nv = model.velocityCount();
    int contacts = 0;
    for (int leg = 0; leg < 4; ++leg) contacts += refs.stance.contains(leg) && !refs.swing.contains(leg);
    Eigen::MatrixXd J_stance(3 * contacts, nv);
    for (int leg = 0, row = 0; leg < 4; ++leg) {
      if (!refs.stance.contains(leg) || refs.swing.contains(leg)) continue;
      J_stance.middleRows(row, 3) = foot_jacobian[leg];
      row += 3;
    }
    const Eigen::MatrixXd J_cogxy = cog_jacobian.topRows(2);
    const Eigen::VectorXd x_cogxy = refs.cog.velocity + gains.cog_xy * (refs.cog.position - data.cog.head<2>());
    Eigen::MatrixXd J_swing(0, nv);
    Eigen::VectorXd x_swing(0);
    if (refs.swing.contains(0)) {  // the only leg these references swing
      J_swing = foot_jacobian[0];
      x_swing = refs.swing_targets[0].velocity + gains.swing * (refs.swing_targets[0].position - data.frame_position[feet[0]]);
    }
    Eigen::MatrixXd J_P = Eigen::MatrixXd::Zero(4, nv);
    J_P.block(0, model.baseAngularIndex(), 3, 3).setIdentity();
    J_P.row(3) = cog_jacobian.row(2);
    Eigen::VectorXd x_P(4);
    x_P.head(3) = gains.orientation * rotationLog(refs.base_orientation * data.body_rotation[0].transpose());
    x_P(3) = gains.cog_height * (refs.cog_height - data.cog.z());
    if (closed_form) return reference::method3ClosedForm(J_stance, J_swing, J_cogxy, J_P, x_swing, x_cogxy, x_P, lambda);
    return reference::method3(J_stance, J_swing, J_cogxy, J_P, x_swing, x_cogxy, x_P, lambda);
  }
};

// legs: 4 or 3 (leg 0 swinging); `smooth`: the trajectory instead of the random poses;
// `diagnostics`: σ_min of J_A and J_B reported on every tick; `posture`: the posture level's
// form (Literal is the work the references do).
void tick(benchmark::State& state, BalanceMethod method, int legs, bool smooth, bool diagnostics,
          PostureTracking posture) {
  const LittleDog& dog = littleDog();
  const Dataset& set = smooth ? dog.trajectory : dog.random;
  const size_t count = set.configurations.size();
  BalanceConfig config;
  config.method = method;
  config.sigma_min_diagnostics = diagnostics;
  config.posture_tracking = posture;
  LocomotionController controller(dog.model, dog.feet, config);
  const std::vector<LocomotionReferences>& refs = set.references[legs == 4 ? 0 : 1];
  if (method == BalanceMethod::Method3 && posture == PostureTracking::Literal) {  // both references: the same q̇
    for (bool closed_form : {true, false}) {
      ReferenceTick reference(dog.model, dog.feet, config.lambda, closed_form);
      for (size_t k = 0; k < count; ++k) {
        const Eigen::VectorXd expected = reference(set.configurations[k], refs[k]);
        const Eigen::VectorXd& qdot = controller.update(set.configurations[k], refs[k]).qdot;
        if ((qdot - expected).norm() > 1e-8 * (1.0 + expected.norm())) {
          state.SkipWithError("controller and a reference method 3 disagree");
          return;
        }
      }
    }
  }
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % count;
    const BalanceResult& r = controller.update(set.configurations[k], refs[k]);
    benchmark::DoNotOptimize(r.qdot.data());
    benchmark::ClobberMemory();
  }
}

// Method 3, four legs, random poses, with joint bounds above the tasks (BalanceController's SNS):
// `rate` rad/s on every joint, wide (nothing held: the check alone) or binding (0.5 rad/s: some joints held, each
// one more solve). state.counters["held"]: the mean number of joints held per tick.
void boundedTick(benchmark::State& state, double rate) {
  const LittleDog& dog = littleDog();
  LocomotionController controller(dog.model, dog.feet, BalanceConfig{});
  const int n = dog.model.jointCount();
  controller.setJointBounds(Eigen::VectorXd::Constant(n, -rate), Eigen::VectorXd::Constant(n, rate));
  const std::vector<LocomotionReferences>& refs = dog.random.references[0];
  size_t i = 0;
  double held = 0;
  for (auto _ : state) {
    const size_t k = i++ % kConfigurations;
    const BalanceResult& r = controller.update(dog.random.configurations[k], refs[k]);
    held += r.saturated_joints;
    benchmark::DoNotOptimize(r.qdot.data());
    benchmark::ClobberMemory();
  }
  state.counters["held"] = held / static_cast<double>(std::max<size_t>(i, 1));
}

void referenceTick(benchmark::State& state, int legs, bool closed_form) {
  const LittleDog& dog = littleDog();
  ReferenceTick reference(dog.model, dog.feet, BalanceConfig{}.lambda, closed_form);
  const std::vector<LocomotionReferences>& refs = dog.random.references[legs == 4 ? 0 : 1];
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % kConfigurations;
    const Eigen::VectorXd qdot = reference(dog.random.configurations[k], refs[k]);
    benchmark::DoNotOptimize(qdot.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<const char*, BalanceMethod> methods[] = {{"method1", BalanceMethod::Method1},
                                                           {"method2", BalanceMethod::Method2},
                                                           {"method3", BalanceMethod::Method3},
                                                           {"adaptive", BalanceMethod::AdaptiveMethod3}};
  benchmark::RegisterBenchmark("BM_Tick/method3/4legs/joint_bounds_wide", boundedTick, 1e6);
  benchmark::RegisterBenchmark("BM_Tick/method3/4legs/joint_bounds_binding", boundedTick, 0.5);
  for (int legs : {4, 3}) {
    std::string suffix = "/";
    suffix += std::to_string(legs);
    suffix += "legs";
    for (const auto& [name, method] : methods) {
      const std::string base = "BM_Tick/" + std::string(name) + suffix;
      const PostureTracking compensated = PostureTracking::Compensated;
      benchmark::RegisterBenchmark(base.c_str(), tick, method, legs, false, true, compensated);
      benchmark::RegisterBenchmark((base + "/smooth").c_str(), tick, method, legs, true, true, compensated);
      benchmark::RegisterBenchmark((base + "/smooth/no_sigma").c_str(), tick, method, legs, true, false, compensated);
    }
    // Like for like with the references: method 3 with the literal posture level, random poses.
    const std::string literal = "BM_Tick/method3" + suffix + "/literal_posture";
    benchmark::RegisterBenchmark(literal.c_str(), tick, BalanceMethod::Method3, legs, false, true, PostureTracking::Literal);
    benchmark::RegisterBenchmark((literal + "/no_sigma").c_str(), tick, BalanceMethod::Method3, legs, false, false,
                                 PostureTracking::Literal);
    benchmark::RegisterBenchmark(("BM_ReferenceMethod3/closed_form" + suffix).c_str(), referenceTick, legs, true);
    benchmark::RegisterBenchmark(("BM_ReferenceMethod3/five_svd" + suffix).c_str(), referenceTick, legs, false);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
