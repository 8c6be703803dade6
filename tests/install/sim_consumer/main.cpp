// An outside project using legik::sim from an installed tree: the generated MuJoCo scene of a
// robot description compiles, MuJoCo's foot sites agree with legik's foot frames at the stance
// (two independent kinematics), and the robot, held by its servos, stands for half a second.
#include <legik/model/kinematics.hpp>
#include <legik/sim/mjcf.hpp>
#include <legik/sim/mujoco_robot.hpp>
#include <legik/urdf/robot_description.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const legik::RobotDescription robot = legik::RobotDescription::load(argv[1]);
  const legik::Model model = robot.buildModel();
  legik::sim::MujocoRobot mujoco(model, robot, legik::sim::generateMjcf(model, robot));
  mjModel* m = mujoco.mjModelPtr();
  mjData* d = mujoco.mjDataPtr();

  legik::Configuration q = legik::Configuration::neutral(model);
  q.joints = robot.stanceJoints(model);
  q.base_position.z() = legik::sim::standingHeight(model, robot, q.joints);
  mujoco.writeConfiguration(q);
  mj_forward(m, d);
  legik::Data data(model);
  legik::forwardKinematics(model, data, q);
  double foot_gap = 0.0;
  const std::vector<int> feet = robot.footFrames(model);
  for (size_t leg = 0; leg < feet.size(); ++leg) {
    const mjtNum* s = d->site_xpos + 3 * mujoco.footSite(static_cast<int>(leg));
    foot_gap = std::max(foot_gap, (data.frame_position[feet[leg]] - Eigen::Vector3d(s[0], s[1], s[2])).norm());
  }

  // Joint PD servos towards the stance, 500 steps of 1 ms.
  const Eigen::VectorXd stance = q.joints;
  Eigen::VectorXd qdot(model.velocityCount()), tau(model.jointCount());
  for (int k = 0; k < 500; ++k) {
    mujoco.readConfiguration(q);
    mujoco.readVelocity(qdot);
    tau = robot.servo.kp * (stance - q.joints) - robot.servo.kd * qdot.head(model.jointCount());
    mujoco.setTorques(tau);
    mj_step(m, d);
  }
  mujoco.readConfiguration(q);
  std::printf("feet legik-vs-mujoco %.3g m, base height after 0.5 s %.4f m\n", foot_gap, q.base_position.z());
  // Both kinematics compute the same rigid transforms in double precision: 1e-9 m leaves room
  // for the rounding of a dozen composed rotations, and catches any convention slip (>= 1e-4).
  return foot_gap < 1e-9 && q.base_position.z() > 0.5 * legik::sim::standingHeight(model, robot, stance) ? 0 : 1;
}
