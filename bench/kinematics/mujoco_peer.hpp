#pragma once
// MuJoCo 2.2.2 loading the same URDF, with a free joint on the root.
//
// MuJoCo's URDF importer welds the root link to the world, so the model is built in
// two steps: (1) mj_loadXML on the URDF as it is (its <mujoco> element keeps every
// link as a body) gives the frame offsets, e.g. r_sole in RLEG_LINK5, at full
// precision; (2) that model saved as MJCF, with <freejoint/> added to the root body
// and fusestatic="true", is the benchmarked model: massless frame bodies are fused
// into their parents, so MuJoCo places the same 31 bodies that stance does (stance
// merges fixed joints too). The saved MJCF rounds numbers to 6 digits; on hrp2c every
// value the compared operations read (body offsets, masses, CoM offsets, right-angle
// placements) survives that exactly, and the peer check at start-up proves it. (On a
// model with arbitrary rpy placements, e.g. robots/wide3, the rounding alone moves the
// foot by ~4e-7 m, so this route would not pass a 1e-9 check there.)
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "bench_setup.hpp"

namespace stance::bench {

class MujocoPeer {
 public:
  explicit MujocoPeer(const BenchSetup& setup);
  ~MujocoPeer();
  MujocoPeer(const MujocoPeer&) = delete;
  MujocoPeer& operator=(const MujocoPeer&) = delete;

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  // Copies configuration k (converted once to MuJoCo's qpos layout) into data.
  void setConfiguration(int k);
  // Dof index (column) of a stance joint, by name.
  int dofOf(const std::string& jointName) const;

  int footBody() const { return footBody_; }
  // World position of the foot frame, after mj_kinematics: the fused body's pose
  // applied to the frame's offset in it.
  void footPosition(mjtNum out[3]) const;

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int footBody_ = -1;
  mjtNum footOffset_[3] = {0, 0, 0};
  std::vector<std::vector<mjtNum>> qpos_;
};

}  // namespace stance::bench
