// One "kinematics update" for LittleDog: placements, 4 foot point Jacobians, COG and COG
// Jacobian. legik against MuJoCo computing the same quantities on the same robot in the same
// run (mj_kinematics, mj_comPos, 4 × mj_jac, mj_jacSubtreeCom). Random configurations, cycled.
#include <benchmark/benchmark.h>

#include <random>

#include "legik/kinematics.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "legik/urdf/robot_description.hpp"

namespace {

using namespace legik;

struct LittleDog {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::vector<int> feet = robot.footFrames(model);
  std::vector<Configuration> configurations;
  LittleDog() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 256; ++i) {
      Configuration q = Configuration::neutral(model);
      q.joints = robot.stanceJoints(model);
      for (int j = 0; j < model.jointCount(); ++j) q.joints[j] += 0.3 * u(rng);
      q.base_position = Eigen::Vector3d(u(rng), u(rng), 0.15);
      q.base_orientation = Eigen::Quaterniond(1, 0.2 * u(rng), 0.2 * u(rng), u(rng)).normalized();
      configurations.push_back(q);
    }
  }
};

const LittleDog& littleDog() {
  static const LittleDog dog;
  return dog;
}

void BM_LegikKinematicsUpdate(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  const Model& model = dog.model;
  Data data(model);
  std::vector<Matrix3X> foot_jacobians(4, Matrix3X(3, model.velocityCount()));
  Matrix3X cog_jacobian(3, model.velocityCount());
  size_t i = 0;
  for (auto _ : state) {
    forwardKinematics(model, data, dog.configurations[i++ % dog.configurations.size()]);
    for (int leg = 0; leg < 4; ++leg) {
      const int f = dog.feet[leg];
      pointJacobian(model, data, model.frame(f).body, data.frame_position[f], foot_jacobians[leg]);
    }
    centerOfGravity(model, data);
    cogJacobian(model, data, cog_jacobian);
    benchmark::DoNotOptimize(cog_jacobian.data());
    benchmark::DoNotOptimize(foot_jacobians[3].data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LegikKinematicsUpdate);

void BM_MujocoKinematicsUpdate(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  sim::MujocoRobot mj(dog.model, dog.robot, sim::generateMjcf(dog.model, dog.robot));
  const mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  std::vector<std::vector<mjtNum>> configurations;
  for (const Configuration& q : dog.configurations) {
    mj.writeConfiguration(q);
    configurations.emplace_back(d->qpos, d->qpos + m->nq);
  }
  std::vector<int> foot_bodies;
  for (int f : dog.feet) foot_bodies.push_back(mj_name2id(m, mjOBJ_BODY, dog.model.body(dog.model.frame(f).body).name.c_str()));
  std::vector<mjtNum> jac(4 * 3 * m->nv), jac_com(3 * m->nv);
  size_t i = 0;
  for (auto _ : state) {
    const std::vector<mjtNum>& q = configurations[i++ % configurations.size()];
    std::copy(q.begin(), q.end(), d->qpos);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    for (int leg = 0; leg < 4; ++leg)
      mj_jac(m, d, jac.data() + 3 * m->nv * leg, nullptr, d->site_xpos + 3 * mj.footSite(leg), foot_bodies[leg]);
    mj_jacSubtreeCom(m, d, jac_com.data(), mj.baseBody());
    benchmark::DoNotOptimize(jac.data());
    benchmark::DoNotOptimize(jac_com.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MujocoKinematicsUpdate);

}  // namespace

BENCHMARK_MAIN();
