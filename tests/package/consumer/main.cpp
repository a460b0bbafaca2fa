#include <iostream>

#include "stance/kinematics/kinematics.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  using namespace stance::kinematics;
  const Model model = loadUrdfFile(argv[1]);
  Data data(model);
  forwardKinematics(model, data, neutralConfiguration(model));
  std::cout << "nq=" << model.nq << " mass=" << model.totalMass << " com_z=" << centerOfMass(model, data).z()
            << "\n";
  return model.nq > 7 ? 0 : 1;
}
