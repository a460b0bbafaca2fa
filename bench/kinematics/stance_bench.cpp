// The operations as stance does them (API of stance/kinematics).
#include "bench_setup.hpp"
#include "stance/kinematics/kinematics.hpp"

// The name under which stance's timings are reported: "stance", or the target of
// bench_kinematics_v3 (the same code built for x86-64-v3 beside the portable default).
#ifndef STANCE_BENCH_NAME
#define STANCE_BENCH_NAME "stance"
#endif

namespace stance::bench {
namespace {

namespace kin = stance::kinematics;

void ForwardKinematicsStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  runCycling(state, [&](int k) {
    kin::forwardKinematics(s.model, data, s.configurations[k]);
    benchmark::DoNotOptimize(data.worldFromBody.data());
  });
}

void JointJacobiansStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  runWithPreparedState(
      state, [&](int k) { kin::forwardKinematics(s.model, data, s.configurations[k]); },
      [&] {
        kin::computeJointJacobians(s.model, data);
        benchmark::DoNotOptimize(data.jointJacobians.data());
      });
}

void FrameJacobianStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  const kin::Index foot = s.model.frameIndexOrThrow(kFootFrame);
  kin::Matrix6X jacobian(6, s.model.nv);
  runWithPreparedState(
      state, [&](int k) { kin::forwardKinematics(s.model, data, s.configurations[k]); },
      [&] {
        kin::frameJacobian(s.model, data, foot, jacobian);
        benchmark::DoNotOptimize(jacobian.data());
      });
}

void CenterOfMassStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  runWithPreparedState(
      state, [&](int k) { kin::forwardKinematics(s.model, data, s.configurations[k]); },
      [&] { benchmark::DoNotOptimize(kin::centerOfMass(s.model, data).data()); });
}

void CenterOfMassJacobianStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  kin::Matrix3X jacobian(3, s.model.nv);
  runWithPreparedState(
      state,
      [&](int k) {
        kin::forwardKinematics(s.model, data, s.configurations[k]);
        kin::centerOfMass(s.model, data);
      },
      [&] {
        kin::centerOfMassJacobian(s.model, data, jacobian);
        benchmark::DoNotOptimize(jacobian.data());
      });
}

// Static torques of gravity and eight contact forces (two soles' corners), then every
// joint's gradient row: what the posture generator's torque rows cost per evaluation.
void StaticTorquesStance(benchmark::State& state) {
  const BenchSetup& s = benchSetup();
  kin::Data data(s.model);
  kin::StaticTorques torques(s.model);
  Eigen::VectorXd tau(s.model.nv);
  Eigen::RowVectorXd row(s.model.nv);
  const kin::Index foot = s.model.frames[s.model.frameIndexOrThrow(kFootFrame)].body;
  runWithPreparedState(
      state,
      [&](int k) {
        kin::forwardKinematics(s.model, data, s.configurations[k]);
        kin::computeJointJacobians(s.model, data);
      },
      [&] {
        torques.reset(s.model, data);
        for (int c = 0; c < 8; ++c) {
          const kin::Vector3 corner(0.1 * ((c & 1) ? 1 : -1), 0.05 * ((c & 2) ? 1 : -1), -0.1);
          torques.addForce(foot, data.worldFromBody[foot].act(corner), kin::Vector3(0.0, 0.0, 70.0));
        }
        torques.torques(s.model, data, tau);
        for (kin::Index b = 1; b < s.model.bodyCount(); ++b) {
          row.setZero();
          torques.addJointTorqueGradient(s.model, data, b, 1.0, row);
          benchmark::DoNotOptimize(row.data());
        }
        benchmark::DoNotOptimize(tau.data());
      });
}

BENCHMARK(ForwardKinematicsStance)->Name("ForwardKinematics/" STANCE_BENCH_NAME);
BENCHMARK(StaticTorquesStance)->Name("StaticTorquesAndGradients/" STANCE_BENCH_NAME);
BENCHMARK(JointJacobiansStance)->Name("JointJacobians/" STANCE_BENCH_NAME);
BENCHMARK(FrameJacobianStance)->Name("FrameJacobian/" STANCE_BENCH_NAME);
BENCHMARK(CenterOfMassStance)->Name("CenterOfMass/" STANCE_BENCH_NAME);
BENCHMARK(CenterOfMassJacobianStance)->Name("CenterOfMassJacobian/" STANCE_BENCH_NAME);

}  // namespace
}  // namespace stance::bench
