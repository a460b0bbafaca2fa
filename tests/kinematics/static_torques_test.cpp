// Static torques against an independent formula (gravity through the CoM Jacobian,
// contact forces through point Jacobians) and their derivatives against central
// finite differences, on every test model.
#include <gtest/gtest.h>

#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

// A force fixed in the world, applied at a point fixed on a body.
struct BodyForce {
  Index body;
  Vector3 local;  // body frame
  Vector3 force;  // world
};

std::vector<BodyForce> randomForces(const Model& model, std::mt19937_64& random) {
  std::uniform_int_distribution<Index> body(0, model.bodyCount() - 1);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<BodyForce> forces;
  for (int k = 0; k < 6; ++k) {
    forces.push_back({body(random), Vector3(normal(random), normal(random), normal(random)) * 0.1,
                      Vector3(normal(random), normal(random), normal(random)) * 50.0});
  }
  return forces;
}

void torquesAt(const Model& model, Data& data, StaticTorques& torques, const std::vector<BodyForce>& forces,
               const Eigen::VectorXd& q, Eigen::VectorXd& tau) {
  forwardKinematics(model, data, q);
  computeJointJacobians(model, data);
  torques.reset(model, data);
  for (const BodyForce& f : forces) torques.addForce(f.body, data.worldFromBody[f.body].act(f.local), f.force);
  torques.torques(model, data, tau);
}

class StaticTorquesTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StaticTorquesTest, EqualGravityThroughTheComJacobianMinusContactJacobiansTransposed) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  StaticTorques torques(model);
  std::mt19937_64 random(5);
  Eigen::VectorXd q(model.nq), tau(model.nv);
  Matrix3X com(3, model.nv), point(3, model.nv);
  for (int trial = 0; trial < 20; ++trial) {
    randomConfiguration(model, random, q);
    const std::vector<BodyForce> forces = randomForces(model, random);
    torquesAt(model, data, torques, forces, q, tau);
    centerOfMass(model, data);
    centerOfMassJacobian(model, data, com);
    // g(q) = dV/dq with V = M g0 z_com.
    Eigen::VectorXd expected = kStandardGravity * model.totalMass * com.row(2).transpose();
    for (const BodyForce& f : forces) {
      pointJacobian(model, data, f.body, data.worldFromBody[f.body].act(f.local), point);
      expected -= point.transpose() * f.force;
    }
    EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff())) << trial;
  }
}

TEST_P(StaticTorquesTest, JointTorqueGradientsMatchFiniteDifferences) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  StaticTorques torques(model);
  std::mt19937_64 random(7);
  Eigen::VectorXd q(model.nq), qp(model.nq), qm(model.nq), tau(model.nv), tp(model.nv), tm(model.nv);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(model.nv);
  Eigen::MatrixXd numeric(model.nv, model.nv);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    randomConfiguration(model, random, q);
    const std::vector<BodyForce> forces = randomForces(model, random);
    for (int i = 0; i < model.nv; ++i) {
      step.setZero();
      step[i] = h;
      integrate(model, q, step, qp);
      step[i] = -h;
      integrate(model, q, step, qm);
      torquesAt(model, data, torques, forces, qp, tp);
      torquesAt(model, data, torques, forces, qm, tm);
      numeric.col(i) = (tp - tm) / (2.0 * h);
    }
    torquesAt(model, data, torques, forces, q, tau);
    for (Index b = 1; b < model.bodyCount(); ++b) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(model.nv);
      torques.addJointTorqueGradient(model, data, b, 1.0, row);
      const Eigen::RowVectorXd expected = numeric.row(model.vIndex[b]);
      EXPECT_LE((row - expected).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + expected.cwiseAbs().maxCoeff()))
          << "joint " << model.jointNames[b] << ", trial " << trial;
      // Not a vacuous comparison: the torque does move with the posture.
      if (trial == 0 && b == 1) {
        EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1e-3);
      }
    }
  }
}

TEST_P(StaticTorquesTest, ForceGradientIsMinusThePointJacobianColumn) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  StaticTorques torques(model);
  std::mt19937_64 random(9);
  Eigen::VectorXd q(model.nq), tau(model.nv);
  Matrix3X point(3, model.nv);
  randomConfiguration(model, random, q);
  torquesAt(model, data, torques, {}, q, tau);
  for (Index applied = 0; applied < model.bodyCount(); ++applied) {
    const Vector3 p = data.worldFromBody[applied].act(Vector3(0.05, -0.02, 0.1));
    pointJacobian(model, data, applied, p, point);
    for (Index b = 1; b < model.bodyCount(); ++b) {
      const Vector3 g = torques.forceGradient(model, data, b, applied, p);
      EXPECT_LE((g + point.col(model.vIndex[b])).norm(), 1e-12) << b << " " << applied;
    }
  }
}

TEST_P(StaticTorquesTest, SubtreesAreContiguousRanges) {
  const Model model = loadUrdfFile(GetParam());
  StaticTorques torques(model);
  EXPECT_EQ(torques.subtreeEnd(0), model.bodyCount());
  for (Index b = 1; b < model.bodyCount(); ++b) {
    for (Index d = b; d < torques.subtreeEnd(b); ++d) EXPECT_TRUE(model.isAncestor(b, d));
    if (torques.subtreeEnd(b) < model.bodyCount()) {
      EXPECT_FALSE(model.isAncestor(b, torques.subtreeEnd(b)));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, StaticTorquesTest, ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

}  // namespace
}  // namespace stance::kinematics
