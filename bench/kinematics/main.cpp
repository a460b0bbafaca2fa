// bench_kinematics: stance, MuJoCo and KDL on the HRP-2-class model, in one run.
// The peers are first checked to compute the same quantities (peer_check.hpp).
#include <benchmark/benchmark.h>

#include <iostream>

#include "peer_check.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const stance::bench::PeerCheck check = stance::bench::checkPeersAgree();
  if (!check.agree) {
    std::cerr << "bench_kinematics: the implementations disagree, timings would compare different work."
              << "\nLargest differences over the configurations:\n" << check.report;
    return 1;
  }
  std::cerr << "bench_kinematics: stance, MuJoCo and KDL agree to 1e-9 on every configuration;"
            << " largest differences:\n" << check.report;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
