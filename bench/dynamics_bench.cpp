// LittleDog's dynamics, legik against MuJoCo on the same robot and the same states (random
// configurations near the stance, random velocities and accelerations, cycled), each side
// computing everything from the configuration:
//   inverse dynamics  legik: inverseDynamics = forwardKinematics + RNEA (τ = M a + h)
//                     MuJoCo: mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1)
//   mass matrix       legik: massMatrix = forwardKinematics + centerOfGravity + CRBA (dense)
//                     MuJoCo: mj_kinematics + mj_comPos + mj_crb + mj_fullM (sparse qM → dense)
// (MuJoCo's stages also compute things legik's do not — geom and site placements, cinert,
// cdof — because mj_rne and mj_crb read them.) And the contact-consistent torque solve
// (ContactConsistentTorques::solve, given M, h, J_c and a) with 4 and 3 stance feet.
#include <benchmark/benchmark.h>

#include <random>

#include "legik/control/contact_consistent_torques.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "legik/urdf/robot_description.hpp"

namespace {

using namespace legik;

struct State {
  Configuration q;
  Eigen::VectorXd v, a;
};

struct LittleDog {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::vector<int> feet = robot.footFrames(model);
  std::vector<State> states;
  LittleDog() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    const int nv = model.velocityCount();
    for (int i = 0; i < 256; ++i) {
      State s{Configuration::neutral(model), Eigen::VectorXd(nv), Eigen::VectorXd(nv)};
      s.q.joints = robot.stanceJoints(model);
      for (int j = 0; j < model.jointCount(); ++j) s.q.joints[j] += 0.3 * u(rng);
      s.q.base_position = Eigen::Vector3d(u(rng), u(rng), 0.15);
      s.q.base_orientation = Eigen::Quaterniond(1, 0.2 * u(rng), 0.2 * u(rng), u(rng)).normalized();
      for (int k = 0; k < nv; ++k) {
        s.v[k] = u(rng);
        s.a[k] = u(rng);
      }
      states.push_back(s);
    }
  }
};

const LittleDog& littleDog() {
  static const LittleDog dog;
  return dog;
}

// MuJoCo's qpos, qvel, qacc of every state, converted once outside the timing.
struct MujocoStates {
  std::vector<std::vector<mjtNum>> qpos, qvel, qacc;
  MujocoStates(const sim::MujocoRobot& mj, const std::vector<State>& states) {
    const mjModel* m = mj.mjModelPtr();
    const mjData* d = mj.mjDataPtr();
    for (const State& s : states) {
      mj.writeConfiguration(s.q);
      mj.writeVelocity(s.v);
      mj.writeAcceleration(s.a);
      qpos.emplace_back(d->qpos, d->qpos + m->nq);
      qvel.emplace_back(d->qvel, d->qvel + m->nv);
      qacc.emplace_back(d->qacc, d->qacc + m->nv);
    }
  }
};

void BM_LegikInverseDynamics(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  Data data(dog.model);
  Eigen::VectorXd tau(dog.model.velocityCount());
  size_t i = 0;
  for (auto _ : state) {
    const State& s = dog.states[i++ % dog.states.size()];
    inverseDynamics(dog.model, data, s.q, s.v, s.a, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LegikInverseDynamics);

void BM_MujocoInverseDynamics(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  sim::MujocoRobot mj(dog.model, dog.robot, sim::generateMjcf(dog.model, dog.robot));
  const mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  const MujocoStates states(mj, dog.states);
  std::vector<mjtNum> result(m->nv);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % dog.states.size();
    std::copy(states.qpos[k].begin(), states.qpos[k].end(), d->qpos);
    std::copy(states.qvel[k].begin(), states.qvel[k].end(), d->qvel);
    std::copy(states.qacc[k].begin(), states.qacc[k].end(), d->qacc);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, result.data());
    benchmark::DoNotOptimize(result.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MujocoInverseDynamics);

void BM_LegikMassMatrix(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  Data data(dog.model);
  Eigen::MatrixXd M(dog.model.velocityCount(), dog.model.velocityCount());
  size_t i = 0;
  for (auto _ : state) {
    massMatrix(dog.model, data, dog.states[i++ % dog.states.size()].q, M);
    benchmark::DoNotOptimize(M.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LegikMassMatrix);

void BM_MujocoMassMatrix(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  sim::MujocoRobot mj(dog.model, dog.robot, sim::generateMjcf(dog.model, dog.robot));
  const mjModel* m = mj.mjModelPtr();
  mjData* d = mj.mjDataPtr();
  const MujocoStates states(mj, dog.states);
  std::vector<mjtNum> full(m->nv * m->nv);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % dog.states.size();
    std::copy(states.qpos[k].begin(), states.qpos[k].end(), d->qpos);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, full.data(), d->qM);
    benchmark::DoNotOptimize(full.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MujocoMassMatrix);

// The solve alone, on precomputed M, h, J_c of each state; a random (not contact-consistent:
// the cost is the same).
void BM_LegikContactTorques(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  const int contacts = static_cast<int>(state.range(0));
  const int nv = dog.model.velocityCount();
  struct Problem {
    Eigen::MatrixXd M, Jc;
    Eigen::VectorXd h, a;
  };
  std::vector<Problem> problems;
  Data data(dog.model);
  Matrix3X J(3, nv);
  for (size_t k = 0; k < 64; ++k) {
    const State& s = dog.states[k];
    Problem p{Eigen::MatrixXd(nv, nv), Eigen::MatrixXd(3 * contacts, nv), Eigen::VectorXd(nv), s.a};
    massMatrix(dog.model, data, s.q, p.M);
    nonlinearEffects(dog.model, data, s.q, s.v, p.h);
    for (int leg = 0; leg < contacts; ++leg) {
      framePositionJacobian(dog.model, data, dog.feet[leg], J);
      p.Jc.middleRows<3>(3 * leg) = J;
    }
    problems.push_back(p);
  }
  ContactConsistentTorques solver(dog.model.jointCount(), 4);
  solver.setTorqueLimits(dog.robot.torqueLimits(dog.model));
  size_t i = 0;
  for (auto _ : state) {
    const Problem& p = problems[i++ % problems.size()];
    const ContactTorques& r = solver.solve(p.M, p.h, p.Jc, p.a);
    benchmark::DoNotOptimize(r.tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LegikContactTorques)->Arg(4)->Arg(3);

}  // namespace

BENCHMARK_MAIN();
