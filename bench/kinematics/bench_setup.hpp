#pragma once
// What every kinematics benchmark shares: the HRP-2-class model with its free-flyer,
// the foot frame, and one set of random configurations (fixed seed) that every
// implementation replays in the same order.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "stance/kinematics/model.hpp"

namespace stance::bench {

inline constexpr const char* kFootFrame = "r_sole";
inline constexpr int kConfigurationCount = 256;
// Dependent operations (Jacobians after FK, ...) keep one configuration's prepared
// state for this many iterations, so the untimed re-preparation costs < 1 ns per
// iteration while every configuration is still visited.
inline constexpr int kIterationsPerPreparedState = 256;

struct BenchSetup {
  std::string urdfPath;
  kinematics::Model model;
  // Configurations in stance's layout: [position, quaternion (x, y, z, w), joints].
  std::vector<Eigen::VectorXd> configurations;
};

// Built on first use: loads robots/hrp2c/hrp2c.urdf, draws the configurations.
const BenchSetup& benchSetup();

// Times `operation()` while cycling through the configurations; `prepare(k)` builds
// the untimed prerequisite state for configuration k (FK before a Jacobian, ...).
template <class Prepare, class Operation>
void runWithPreparedState(benchmark::State& state, Prepare prepare, Operation operation) {
  int configuration = 0;
  int sincePrepare = 0;
  prepare(configuration);
  for (auto _ : state) {
    if (++sincePrepare == kIterationsPerPreparedState) {
      state.PauseTiming();
      configuration = (configuration + 1) % kConfigurationCount;
      prepare(configuration);
      sincePrepare = 0;
      state.ResumeTiming();
    }
    operation();
    benchmark::ClobberMemory();
  }
}

// Times `operation(k)` with the configuration index k advancing every iteration.
template <class Operation>
void runCycling(benchmark::State& state, Operation operation) {
  int configuration = 0;
  for (auto _ : state) {
    operation(configuration);
    benchmark::ClobberMemory();
    configuration = (configuration + 1) % kConfigurationCount;
  }
}

}  // namespace stance::bench
