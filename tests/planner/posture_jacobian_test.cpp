// Every row of the posture NLP (objective, contacts, equilibrium, tasks, collisions)
// against central finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "../../planner/src/posture_problem.hpp"
#include "posture_catalogue.hpp"

namespace stance::testing {
namespace {

class Potential final : public PostureCriterion {
 public:
  double evaluate(const kinematics::Model& model, const kinematics::Data& data, const Eigen::Ref<const Eigen::VectorXd>&,
                  Eigen::Ref<Eigen::RowVectorXd> gradient) const override {
    // Height of the right hand squared: a smooth function of q through FK.
    const Index frame = model.frameIndexOrThrow("r_palm");
    const Vector3 p = kinematics::frameTransform(model, data, frame).translation;
    kinematics::addPointJacobianProjection(model, data, model.frames[frame].body, p, Vector3::UnitZ(), 2.0 * p.z(),
                                           gradient);
    return p.z() * p.z();
  }
};

class PostureJacobianTest : public ::testing::TestWithParam<CatalogueEntry> {};

TEST_P(PostureJacobianTest, RowsMatchFiniteDifferences) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  const CatalogueEntry& entry = GetParam();
  PostureSettings settings;
  settings.activationDistance = 10.0;  // every pair active: checks every collision row
  settings.reachDistance = std::numeric_limits<double>::infinity();  // and every pair has a row
  PostureProblem problem(scene, settings);
  PostureRequest request;
  for (const auto& [robot, env] : entry.contacts) request.contacts.push_back(contact(scene, robot, env));
  request.tasks.push_back(makeKeepAxisVerticalTask(hrp2c(), "glass"));
  request.tasks.push_back(makeGazeAtPointTask(hrp2c(), "gaze", Vector3(1.0, 0.2, 0.5), 0.5));
  request.tasks.push_back(makeLookAtNewContactTask(hrp2c(), "gaze", 0.6));
  request.tasks.push_back(makeSurfaceAboveTask(hrp2c(), hrp2c().surfaceIndex("r_palm"), 0.3));
  // One fixed contact where the start places it, to cover those rows too.
  {
    kinematics::Data data(hrp2c().model);
    kinematics::forwardKinematics(hrp2c().model, data, entry.start);
    request.contacts.front().fixed = true;
    request.contacts.front().worldFromRobotSurface =
        kinematics::frameTransform(hrp2c().model, data, hrp2c().surfaces[request.contacts.front().robotSurface].frame);
  }
  // With three contacts or more, the last held only above its surface (a body tilting
  // off), to cover those rows as well.
  if (request.contacts.size() >= 3) {
    request.contacts.back().loaded = false;
    request.contacts.back().fixed = false;
    request.contacts.back().clearance = 0.02;
  }
  Potential potential;
  request.criterion = &potential;
  request.start = entry.start;
  std::string message;
  ASSERT_TRUE(problem.configure(request, message)) << message;
  const sqp::Dimensions d = problem.dimensions();
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  sqp::Evaluation analytic, plus, minus;
  analytic.resize(d);
  plus.resize(d);
  minus.resize(d);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(d.variables);
    problem.initialPoint(x);
    for (int i = 0; i < d.variables; ++i) x[i] += noise(random);
    x.tail(problem.forceVariableCount()) = x.tail(problem.forceVariableCount()).cwiseAbs();
    ASSERT_TRUE(problem.evaluate(x, true, analytic));
    // The test point must exercise every family of rows (a vacuous check is no check).
    ASSERT_GT(analytic.equalityJacobian.cwiseAbs().sum(), 0.0);
    ASSERT_GT(analytic.inequalityJacobian.bottomRows(50).cwiseAbs().sum(), 0.0);
    // The default settings bound the torques and balance with a margin (inset force
    // points on horizontal supports, four force sets on others).
    ASSERT_EQ(problem.forceSetCount(), problem.usesSupportPolygon() ? 1 : 4);
    ASSERT_EQ(problem.torqueRowCount(), 2 * hrp2c().model.jointCount());
    const auto torqueRows = analytic.inequalityJacobian.middleRows(problem.torqueRow(), problem.torqueRowCount());
    ASSERT_GT(torqueRows.leftCols(d.variables - problem.forceVariableCount()).cwiseAbs().sum(), 0.0);
    ASSERT_GT(torqueRows.rightCols(problem.forceVariableCount()).cwiseAbs().sum(), 0.0);
    const double h = 1e-6;
    int kinks = 0;
    for (int k = 0; k < d.variables; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      problem.evaluate(xp, false, plus);
      problem.evaluate(xm, false, minus);
      EXPECT_NEAR(analytic.objectiveGradient[k], (plus.objective - minus.objective) / (2 * h), 1e-6) << "column " << k;
      for (int r = 0; r < d.equalities; ++r) {
        EXPECT_NEAR(analytic.equalityJacobian(r, k), (plus.equalities[r] - minus.equalities[r]) / (2 * h), 1e-6)
            << "equality row " << r << " column " << k;
      }
      for (int r = 0; r < d.inequalities; ++r) {
        const double numeric = (plus.inequalities[r] - minus.inequalities[r]) / (2 * h);
        // Collision distances are only piecewise smooth (parallel features): a
        // one-sided mismatch there is a kink, not an error; count and bound them.
        const double forward = (plus.inequalities[r] - analytic.inequalities[r]) / h;
        const double backward = (analytic.inequalities[r] - minus.inequalities[r]) / h;
        if (std::abs(forward - backward) > 1e-3) {
          ++kinks;
          continue;
        }
        EXPECT_NEAR(analytic.inequalityJacobian(r, k), numeric, 1e-6) << "inequality row " << r << " column " << k;
      }
    }
    EXPECT_LE(kinks, d.variables) << "too many kinks for a smooth test point";
  }
}

// Storage written before (the problem clears only the collision rows it wrote there)
// gives what fresh storage gives, with the default activation distance, so that pairs
// active at the first point are inactive at the second: a row left over would differ
// by O(1); the GJK warm start of the second evaluation differs by rounding.
TEST_P(PostureJacobianTest, ReusedStorageMatchesFreshStorage) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  const CatalogueEntry& entry = GetParam();
  PostureProblem problem(scene, PostureSettings{});
  PostureRequest request;
  for (const auto& [robot, env] : entry.contacts) request.contacts.push_back(contact(scene, robot, env));
  request.start = entry.start;
  std::string message;
  ASSERT_TRUE(problem.configure(request, message)) << message;
  const sqp::Dimensions d = problem.dimensions();
  Eigen::VectorXd x0(d.variables), folded(d.variables);
  problem.initialPoint(x0);
  sqp::Evaluation reused, fresh;
  reused.resize(d);
  fresh.resize(d);
  // Several folded postures (joints far from the start: other pairs come close).
  std::mt19937_64 random(5);
  std::normal_distribution<double> fold(0.0, 0.6);
  int leftOver = 0;
  for (int trial = 0; trial < 4; ++trial) {
    folded = x0;
    for (int i = 6; i < problem.dimensions().variables - problem.forceVariableCount(); ++i) folded[i] += fold(random);
    ASSERT_TRUE(problem.evaluate(folded, true, reused));
    ASSERT_TRUE(problem.evaluate(folded, true, fresh));
    for (int r = 0; r < d.inequalities; ++r) leftOver += reused.inequalityJacobian.row(r).any() && !fresh.inequalityJacobian.row(r).any();
    ASSERT_TRUE(problem.evaluate(x0, true, reused));
    fresh.resize(d);
    ASSERT_TRUE(problem.evaluate(x0, true, fresh));
    EXPECT_LE((reused.inequalityJacobian - fresh.inequalityJacobian).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    EXPECT_LE((reused.equalityJacobian - fresh.equalityJacobian).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
  EXPECT_EQ(leftOver, 0);
}

// The reach posture adds the rows within reach of a second posture to the start's:
// the start itself adds none, a posture elsewhere adds some, every row is a superset
// of both, and an empty one restores the start's rows.
TEST(PostureProblemReach, ReachPostureAddsTheRowsWithinItsReach) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureProblem problem(scene, PostureSettings{});
  const PostureRequest request = catalogueRequest(scene, catalogueEntry("four_legged"));
  std::string message;
  ASSERT_TRUE(problem.configure(request, message)) << message;
  const int alone = problem.dimensions().inequalities;
  problem.setReachPosture(request.start);
  ASSERT_TRUE(problem.configure(request, message));
  EXPECT_EQ(problem.dimensions().inequalities, alone);
  // Standing up with the arms folded in, a metre away: other pairs come near.
  Eigen::VectorXd elsewhere = halfSittingAt(0.0, 1.0, 0.6487);
  const kinematics::Model& model = hrp2c().model;
  for (Index b = 1; b < model.bodyCount(); ++b) {
    if (model.jointNames[b] == "RARM_JOINT1") elsewhere[model.qIndex[b]] = 0.6;
    if (model.jointNames[b] == "LARM_JOINT1") elsewhere[model.qIndex[b]] = -0.6;
  }
  problem.setReachPosture(elsewhere);
  ASSERT_TRUE(problem.configure(request, message));
  const int both = problem.dimensions().inequalities;
  EXPECT_GT(both, alone);
  problem.setReachDistance(std::numeric_limits<double>::infinity());
  ASSERT_TRUE(problem.configure(request, message));
  EXPECT_GE(problem.dimensions().inequalities, both);
  problem.setReachDistance(PostureSettings{}.reachDistance);
  problem.setReachPosture({});
  ASSERT_TRUE(problem.configure(request, message));
  EXPECT_EQ(problem.dimensions().inequalities, alone);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, PostureJacobianTest, ::testing::ValuesIn(postureCatalogue()),
                         [](const ::testing::TestParamInfo<CatalogueEntry>& entry) { return entry.param.name; });

}  // namespace
}  // namespace stance::testing
