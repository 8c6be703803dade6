// An outside project: loads a URDF and computes a COG Jacobian with the installed legik.
#include <legik/model/kinematics.hpp>
#include <legik/urdf/urdf_loader.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const legik::Model model = legik::urdf::loadModel(argv[1]);
  legik::Data data(model);
  legik::forwardKinematics(model, data, legik::Configuration::neutral(model));
  legik::centerOfGravity(model, data);
  legik::Matrix3X J(3, model.velocityCount());
  legik::cogJacobian(model, data, J);
  std::cout << "joints " << model.jointCount() << " mass " << model.totalMass() << " |J_cog| " << J.norm() << "\n";
  return 0;
}
