// The C++ side of the Python tests: loads a robot description, evaluates the kinematics at a
// configuration given on the command line and prints every quantity the tests compare as JSON
// (doubles printed to round-trip exactly). On a bad file it prints the exception's message, so
// the tests can check that Python raises with the same one.
//   legik_kinematics_reference ROBOT.robot.json [q_1 … q_n  p_x p_y p_z  w x y z]
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "legik/error.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/urdf/robot_description.hpp"

namespace {

template <class M>
nlohmann::json rows(const M& matrix) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(matrix(i, j));
    out.push_back(row);
  }
  return out;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: legik_kinematics_reference ROBOT.robot.json [q_1 .. q_n p_x p_y p_z w x y z]\n";
    return 2;
  }
  try {
    const legik::RobotDescription robot = legik::RobotDescription::load(argv[1]);
    const legik::Model model = robot.buildModel();
    const int n = model.jointCount();
    legik::Configuration q = legik::Configuration::neutral(model);
    if (argc > 2) {
      if (argc != 2 + n + 7) throw legik::InvalidArgument("need " + std::to_string(n + 7) + " numbers after the file");
      for (int j = 0; j < n; ++j) q.joints[j] = std::strtod(argv[2 + j], nullptr);
      for (int k = 0; k < 3; ++k) q.base_position[k] = std::strtod(argv[2 + n + k], nullptr);
      double w[4];
      for (int k = 0; k < 4; ++k) w[k] = std::strtod(argv[2 + n + 3 + k], nullptr);
      // As the Python Configuration does with a quaternion it is given: normalize on entry.
      q.base_orientation = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized();
    }
    legik::Data data(model);
    legik::forwardKinematics(model, data, q);
    legik::centerOfGravity(model, data);

    nlohmann::json out;
    out["joint_names"] = nlohmann::json::array();
    for (int j = 0; j < n; ++j) out["joint_names"].push_back(model.jointName(j));
    out["total_mass"] = model.totalMass();
    out["cog"] = vec(data.cog);
    out["frame_positions"] = nlohmann::json::array();
    for (const Eigen::Vector3d& p : data.frame_position) out["frame_positions"].push_back(vec(p));
    legik::Matrix3X J(3, model.velocityCount());
    legik::cogJacobian(model, data, J);
    out["cog_jacobian"] = rows(J);
    out["foot_jacobians"] = nlohmann::json::array();
    for (int f : robot.footFrames(model)) {
      legik::framePositionJacobian(model, data, f, J);
      out["foot_jacobians"].push_back(rows(J));
    }
    legik::Matrix6X J6(6, model.velocityCount());
    legik::frameJacobian(model, data, robot.footFrames(model)[0], J6);
    out["first_foot_frame_jacobian"] = rows(J6);
    std::cout << out.dump() << "\n";
  } catch (const std::exception& e) {
    std::cout << nlohmann::json{{"error", e.what()}}.dump() << "\n";
    return 1;
  }
  return 0;
}
