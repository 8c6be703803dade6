// A legik robot inside MuJoCo: the compiled mjModel/mjData of its generated scene, the map
// between legik's joint indices and MuJoCo's addresses, and the one place where MuJoCo's
// conventions are converted to legik's (SPEC §1):
//   MuJoCo free joint: qpos = [p, quat(w,x,y,z)], qvel = [v_world, ω_body], base dofs first;
//   legik:             v = [q̇_r ; ṗ_b (world) ; ω_b (world)], joints first.
#pragma once

#include "legik/config.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::sim {

class MujocoRobot {
 public:
  // Compiles an MJCF text (e.g. generateMjcf's); throws ModelError with MuJoCo's message.
  MujocoRobot(const Model& model, const RobotDescription& robot, const std::string& mjcf_xml);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  mjModel* mjModelPtr() const { return m_; }
  mjData* mjDataPtr() const { return d_; }
  const Model& model() const { return model_; }

  // Configuration and velocity from MuJoCo's state, and back.
  void readConfiguration(Configuration& q) const;
  void readVelocity(Eigen::Ref<Eigen::VectorXd> v) const;
  void writeConfiguration(const Configuration& q) const;
  // A MuJoCo Jacobian (3 × m->nv, row-major, as mj_jac writes it) in legik's columns, at the
  // current base orientation (ω_body = R_bᵀ ω_world).
  void convertJacobian(const mjtNum* jac, Eigen::Ref<Matrix3X> J) const;

  // Joint torques (legik joint order) into the motors' controls.
  void setTorques(const Eigen::Ref<const Eigen::VectorXd>& tau) const;
  // Normal force of the floor on each foot (legik leg order), from the contacts.
  void footNormalForces(Eigen::Ref<Eigen::VectorXd> forces) const;

  int baseBody() const { return base_body_; }
  int footSite(int leg) const { return foot_sites_[leg]; }
  int jointDof(int j) const { return dof_[j]; }

 private:
  const Model& model_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int base_body_ = -1, base_qpos_ = -1, base_dof_ = -1;
  std::vector<int> qpos_, dof_, actuator_, foot_sites_, foot_geoms_;
};

}  // namespace legik::sim
