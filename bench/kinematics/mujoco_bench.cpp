// The same operations with MuJoCo 2.2.2, the closest equivalent of each.
#include <vector>

#include "mujoco_peer.hpp"

namespace stance::bench {
namespace {

MujocoPeer& peer() {
  static MujocoPeer instance(benchSetup());
  return instance;
}

// Body poses only: the state mj_comPos starts from.
void preparePoses(int k) {
  MujocoPeer& p = peer();
  p.setConfiguration(k);
  mj_kinematics(p.model(), p.data());
}

// Before any Jacobian or CoM query MuJoCo needs mj_kinematics and mj_comPos.
void prepareSmoothState(int k) {
  MujocoPeer& p = peer();
  p.setConfiguration(k);
  mj_kinematics(p.model(), p.data());
  mj_comPos(p.model(), p.data());
}

// mj_kinematics: body poses (xpos, xquat, xmat) as stance's FK does, plus, beyond it,
// inertial frames (xipos, ximat) and joint anchors/axes; no geoms or sites exist here.
void ForwardKinematicsMujoco(benchmark::State& state) {
  MujocoPeer& p = peer();
  runCycling(state, [&](int k) {
    p.setConfiguration(k);
    mj_kinematics(p.model(), p.data());
    benchmark::DoNotOptimize(p.data()->xpos);
  });
}

// mj_comPos: the joint motion subspaces cdof (6 per dof, world axes, taken at the
// root's subtree CoM) = MuJoCo's all-joint Jacobian columns; beyond stance's
// operation it also computes subtree CoMs and the com-based inertias cinert.
void JointJacobiansMujoco(benchmark::State& state) {
  MujocoPeer& p = peer();
  runWithPreparedState(
      state,
      preparePoses,
      [&] {
        mj_comPos(p.model(), p.data());
        benchmark::DoNotOptimize(p.data()->cdof);
      });
}

// mj_jac at the foot frame's origin on its (fused) body: 3 x nv translational and
// 3 x nv rotational Jacobians, like stance's 6 x nv. MuJoCo's free-joint angular
// columns are in the body frame, stance's in world axes: same work, other basis.
void FrameJacobianMujoco(benchmark::State& state) {
  MujocoPeer& p = peer();
  std::vector<mjtNum> jacp(3 * p.model()->nv), jacr(3 * p.model()->nv);
  runWithPreparedState(state, prepareSmoothState, [&] {
    mjtNum foot[3];
    p.footPosition(foot);
    mj_jac(p.model(), p.data(), jacp.data(), jacr.data(), foot, p.footBody());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacr.data());
  });
}

// MuJoCo has no CoM-only call: the CoM (subtree_com of the world body) comes out of
// mj_comPos, which also computes cinert and cdof (beyond stance's operation).
void CenterOfMassMujoco(benchmark::State& state) {
  MujocoPeer& p = peer();
  runWithPreparedState(
      state,
      preparePoses,
      [&] {
        mj_comPos(p.model(), p.data());
        benchmark::DoNotOptimize(p.data()->subtree_com);
      });
}

// mj_jacSubtreeCom on the world body: the whole-robot CoM Jacobian (3 x nv). MuJoCo
// builds it as the mass-weighted sum of one body-CoM Jacobian per body, O(n nv).
void CenterOfMassJacobianMujoco(benchmark::State& state) {
  MujocoPeer& p = peer();
  std::vector<mjtNum> jacp(3 * p.model()->nv);
  runWithPreparedState(state, prepareSmoothState, [&] {
    mj_jacSubtreeCom(p.model(), p.data(), jacp.data(), 0);
    benchmark::DoNotOptimize(jacp.data());
  });
}

BENCHMARK(ForwardKinematicsMujoco)->Name("ForwardKinematics/mujoco");
BENCHMARK(JointJacobiansMujoco)->Name("JointJacobians/mujoco");
BENCHMARK(FrameJacobianMujoco)->Name("FrameJacobian/mujoco");
BENCHMARK(CenterOfMassMujoco)->Name("CenterOfMass/mujoco");
BENCHMARK(CenterOfMassJacobianMujoco)->Name("CenterOfMassJacobian/mujoco");

}  // namespace
}  // namespace stance::bench
