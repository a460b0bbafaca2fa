#pragma once
#include <string>

namespace stance::bench {

// Checks, before anything is timed, that stance, MuJoCo and KDL compute the same
// thing from the same configurations: foot position, CoM, and the joint columns of the
// foot's translational Jacobian and of the CoM Jacobian, all to `tolerance`.
struct PeerCheck {
  bool agree = false;
  std::string report;  // the largest difference of each quantity, one per line
};
PeerCheck checkPeersAgree(double tolerance = 1e-9);

}  // namespace stance::bench
