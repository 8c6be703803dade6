// One "kinematics update" for LittleDog: placements, 4 foot point Jacobians, COG and COG
// Jacobian. legik against MuJoCo computing the same quantities on the same robot in the same
// run (mj_kinematics, mj_comPos, 4 × mj_jac, mj_jacSubtreeCom). Random configurations, cycled.
// And the four foot Jacobians alone (placements + 4 point Jacobians) against Orocos KDL's
// TreeJntToJacSolver on the same tree (KDL has no floating base and no COG: joint columns only).
#include <benchmark/benchmark.h>

#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <random>

#include "legik/model/kinematics.hpp"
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
    for (int leg = 0; leg < 4; ++leg) framePositionJacobian(model, data, dog.feet[leg], foot_jacobians[leg]);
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

void BM_LegikFootJacobians(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  const Model& model = dog.model;
  Data data(model);
  std::vector<Matrix3X> foot_jacobians(4, Matrix3X(3, model.velocityCount()));
  size_t i = 0;
  for (auto _ : state) {
    forwardKinematics(model, data, dog.configurations[i++ % dog.configurations.size()]);
    for (int leg = 0; leg < 4; ++leg) framePositionJacobian(model, data, dog.feet[leg], foot_jacobians[leg]);
    benchmark::DoNotOptimize(foot_jacobians[3].data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LegikFootJacobians);

// The legik tree as a KDL tree: per body a fixed segment for the joint origin, then the joint
// segment; a fixed segment per foot. Bodies are added in legik order, so KDL's joint numbers
// are legik's joint indices.
KDL::Tree kdlTree(const Model& model, const std::vector<int>& feet) {
  auto frame = [](const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                      KDL::Vector(t.x(), t.y(), t.z()));
  };
  KDL::Tree tree(model.body(0).name);
  for (int b = 1; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    const std::string origin = body.name + "_origin";
    tree.addSegment(KDL::Segment(origin, KDL::Joint(KDL::Joint::None), frame(body.origin_rotation, body.origin_translation)),
                    model.body(body.parent).name);
    const KDL::Vector axis(body.axis.x(), body.axis.y(), body.axis.z());
    const auto type = body.joint_type == JointType::Revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    tree.addSegment(KDL::Segment(body.name, KDL::Joint(body.joint_name, KDL::Vector::Zero(), axis, type)), origin);
  }
  for (int f : feet) {
    const Frame& foot = model.frame(f);
    tree.addSegment(KDL::Segment(foot.name, KDL::Joint(KDL::Joint::None), frame(foot.rotation, foot.translation)),
                    model.body(foot.body).name);
  }
  return tree;
}

void BM_KdlFootJacobians(benchmark::State& state) {
  const LittleDog& dog = littleDog();
  const Model& model = dog.model;
  const KDL::Tree tree = kdlTree(model, dog.feet);
  KDL::TreeJntToJacSolver solver(tree);
  std::vector<KDL::JntArray> configurations;
  for (const Configuration& q : dog.configurations) {
    KDL::JntArray a(model.jointCount());
    for (int j = 0; j < model.jointCount(); ++j) a(j) = q.joints[j];
    configurations.push_back(a);
  }
  std::vector<KDL::Jacobian> jacobians(4, KDL::Jacobian(model.jointCount()));
  std::vector<std::string> names;
  for (int f : dog.feet) names.push_back(model.frame(f).name);
  {  // Same numbers as legik's joint columns (base at the identity: KDL's base frame is world).
    Configuration q = dog.configurations[0];
    q.base_position.setZero();
    q.base_orientation.setIdentity();
    Data data(model);
    forwardKinematics(model, data, q);
    Matrix3X J(3, model.velocityCount());
    for (int leg = 0; leg < 4; ++leg) {
      const int f = dog.feet[leg];
      framePositionJacobian(model, data, f, J);
      solver.JntToJac(configurations[0], jacobians[leg], names[leg]);
      const Eigen::MatrixXd kdl = jacobians[leg].data.topRows(3);
      if ((kdl - J.leftCols(model.jointCount())).cwiseAbs().maxCoeff() > 1e-12) {
        state.SkipWithError("KDL and legik foot Jacobians disagree");
        return;
      }
    }
  }
  size_t i = 0;
  for (auto _ : state) {
    const KDL::JntArray& q = configurations[i++ % configurations.size()];
    for (int leg = 0; leg < 4; ++leg) solver.JntToJac(q, jacobians[leg], names[leg]);
    benchmark::DoNotOptimize(jacobians[3].data.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_KdlFootJacobians);

}  // namespace

BENCHMARK_MAIN();
