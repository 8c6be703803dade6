// One torque-mode controller tick on LittleDog (issue 8, goal ≤ 20 µs median): kinematics,
// task velocities and drifts J̇v, M(q) by CRBA (+ armature), h(q, v) by RNEA, the prioritized
// solve at the acceleration level, the contact-consistent torques and forces — by the weighted,
// pushing force distribution with load shares, as `legik walk --control torque` runs it (and, for
// comparison, the minimum-norm torques, `_MinimumNorm`; and the friction pyramids as hard
// constraints, `--force-cone pyramid`, `_Pyramid`: goal ≤ 25 µs median). The contact set alternates 4 → 3 → 4
// legs, as the crawl does, one four-leg tick ramping a leg's share.
//   ./build/bench/torque_controller_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "legik/locomotion/locomotion_torque_controller.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/urdf/robot_description.hpp"

namespace {

using namespace legik;

struct Setup {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::array<int, 4> feet{};
  Configuration q = Configuration::neutral(model);
  Eigen::VectorXd v;
  LocomotionReferences four = LocomotionReferences::standing(4), three;
  Setup() {
    const std::vector<int> f = robot.footFrames(model);
    for (int leg = 0; leg < 4; ++leg) feet[leg] = f[leg];
    q.joints = robot.stanceJoints(model);
    q.base_position.z() = 0.14;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    v = Eigen::VectorXd::NullaryExpr(model.velocityCount(), [&] { return u(rng); });
    Data data(model);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    four.cog.position = data.cog.head<2>() + Eigen::Vector2d(0.003, 0.001);
    four.cog_height = data.cog.z();
    three = four;
    SplinePoint3d swing;
    swing.position = data.frame_position[feet[3]] + Eigen::Vector3d(0.0, 0.0, 0.01);
    three.setSwing(3, swing);
  }
};

void tick(benchmark::State& state, BalanceMethod method, bool distributed = true,
          ForceCone cone = ForceCone::Weighted) {
  static const Setup s;
  TorqueControlSettings settings;
  settings.controller.method = method;
  settings.controller.sigma_min_diagnostics = false;  // as a deployed loop would run
  settings.joint_armature = s.robot.servo.armature;
  settings.torque_limits = s.robot.torqueLimits(s.model);
  settings.friction = s.robot.friction;
  settings.force_cone = cone;
  LocomotionTorqueController c(s.model, s.feet, settings);
  const std::array<double, 4> shares{1.0, 1.0, 1.0, 0.4};
  long i = 0;
  for (auto _ : state) {
    c.setState(s.q, s.v);
    const LocomotionReferences& refs = (i++ % 3 == 0) ? s.four : s.three;
    benchmark::DoNotOptimize((distributed ? c.solve(refs, shares) : c.solve(refs)).tau.data());
  }
}

void BM_TorqueTick_Method1(benchmark::State& st) { tick(st, BalanceMethod::Method1); }
void BM_TorqueTick_Method2(benchmark::State& st) { tick(st, BalanceMethod::Method2); }
void BM_TorqueTick_Method3(benchmark::State& st) { tick(st, BalanceMethod::Method3); }
void BM_TorqueTick_AdaptiveMethod3(benchmark::State& st) { tick(st, BalanceMethod::AdaptiveMethod3); }
void BM_TorqueTick_Method3_MinimumNorm(benchmark::State& st) { tick(st, BalanceMethod::Method3, false); }
void BM_TorqueTick_Method1_Pyramid(benchmark::State& st) { tick(st, BalanceMethod::Method1, true, ForceCone::Pyramid); }
void BM_TorqueTick_Method3_Pyramid(benchmark::State& st) { tick(st, BalanceMethod::Method3, true, ForceCone::Pyramid); }
BENCHMARK(BM_TorqueTick_Method1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_Method2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_Method3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_AdaptiveMethod3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_Method3_MinimumNorm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_Method1_Pyramid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueTick_Method3_Pyramid)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
