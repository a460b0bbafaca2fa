// The same operations with KDL 1.5: its own solver for the foot Jacobian, its
// primitives in one flat pass for the rest (see kdl_peer.hpp).
#include "kdl_peer.hpp"

namespace stance::bench {
namespace {

KdlPeer& peer() {
  static KdlPeer instance(benchSetup());
  return instance;
}

// Segment::pose per segment composed down the tree: all 49 segments (6 virtual, 13
// fixed frames), where stance places 31 merged bodies.
void ForwardKinematicsKdl(benchmark::State& state) {
  KdlPeer& p = peer();
  runCycling(state, [&](int k) { p.forwardKinematics(p.configuration(k)); });
}

void JointJacobiansKdl(benchmark::State& state) {
  KdlPeer& p = peer();
  runWithPreparedState(
      state, [&](int k) { p.forwardKinematics(p.configuration(k)); },
      [&] {
        p.jointJacobians();
        benchmark::DoNotOptimize(p.allJointJacobians().data.data());
      });
}

// TreeJntToJacSolver::JntToJac cannot reuse an FK result: it looks the segment up by
// name and recomputes the root-to-foot poses itself (more work than stance's call).
void FrameJacobianKdl(benchmark::State& state) {
  KdlPeer& p = peer();
  KDL::Jacobian jacobian(p.jointCount());
  runCycling(state, [&](int k) {
    p.segmentJacobian(p.configuration(k), kFootFrame, jacobian);
    benchmark::DoNotOptimize(jacobian.data.data());
  });
}

void CenterOfMassKdl(benchmark::State& state) {
  KdlPeer& p = peer();
  runWithPreparedState(
      state, [&](int k) { p.forwardKinematics(p.configuration(k)); },
      [&] { benchmark::DoNotOptimize(p.centerOfMass().data); });
}

void CenterOfMassJacobianKdl(benchmark::State& state) {
  KdlPeer& p = peer();
  Eigen::Matrix3Xd jacobian(3, p.jointCount());
  runWithPreparedState(
      state,
      [&](int k) {
        p.forwardKinematics(p.configuration(k));
        p.centerOfMass();
      },
      [&] {
        p.centerOfMassJacobian(jacobian);
        benchmark::DoNotOptimize(jacobian.data());
      });
}

BENCHMARK(ForwardKinematicsKdl)->Name("ForwardKinematics/kdl");
BENCHMARK(JointJacobiansKdl)->Name("JointJacobians/kdl");
BENCHMARK(FrameJacobianKdl)->Name("FrameJacobian/kdl");
BENCHMARK(CenterOfMassKdl)->Name("CenterOfMass/kdl");
BENCHMARK(CenterOfMassJacobianKdl)->Name("CenterOfMassJacobian/kdl");

}  // namespace
}  // namespace stance::bench
