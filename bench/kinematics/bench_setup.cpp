#include "bench_setup.hpp"

#include <random>

#include "stance/kinematics/configuration.hpp"
#include "stance/kinematics/urdf_loader.hpp"

namespace stance::bench {

const BenchSetup& benchSetup() {
  static const BenchSetup setup = [] {
    BenchSetup s;
    s.urdfPath = std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.urdf";
    s.model = kinematics::loadUrdfFile(s.urdfPath);
    std::mt19937_64 random(20090101);
    s.configurations.reserve(kConfigurationCount);
    for (int k = 0; k < kConfigurationCount; ++k) {
      Eigen::VectorXd q(s.model.nq);
      kinematics::randomConfiguration(s.model, random, q);
      s.configurations.push_back(std::move(q));
    }
    return s;
  }();
  return setup;
}

}  // namespace stance::bench
