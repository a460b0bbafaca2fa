// The operations as stance does them (API of stance/kinematics).
#include "bench_setup.hpp"
#include "stance/kinematics/kinematics.hpp"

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

BENCHMARK(ForwardKinematicsStance)->Name("ForwardKinematics/stance");
BENCHMARK(JointJacobiansStance)->Name("JointJacobians/stance");
BENCHMARK(FrameJacobianStance)->Name("FrameJacobian/stance");
BENCHMARK(CenterOfMassStance)->Name("CenterOfMass/stance");
BENCHMARK(CenterOfMassJacobianStance)->Name("CenterOfMassJacobian/stance");

}  // namespace
}  // namespace stance::bench
