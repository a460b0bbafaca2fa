// The balance margin (balance_margin.hpp) against ground truth it does not share:
// the support polygon's exact inradius about the CoM on flat ground, and, on a wall
// and the floor, balanced points decided by the SQP module's QP solver (a different
// algorithm from the margin's non-negative least squares) on a grid and along rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "posture_catalogue.hpp"
#include "stance/planner/balance_margin.hpp"
#include "stance/sqp/qp.hpp"

namespace stance::testing {
namespace {

const Scene& scene() {
  static const Scene s = makeScene(hrp2c(), catalogueEnvironment());
  return s;
}

ContactSet contacts(const std::vector<std::pair<std::string, std::string>>& pairs) {
  ContactSet set;
  for (const auto& [robot, env] : pairs) set.push_back(contact(scene(), robot, env));
  return set;
}

// The vertices of the contact polygons, placed by q.
std::vector<Vector3> vertices(const ContactSet& set, const Eigen::VectorXd& q) {
  const kinematics::Model& model = hrp2c().model;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, q);
  std::vector<Vector3> out;
  for (const Contact& c : set) {
    const RobotSurface& rs = hrp2c().surfaces[c.robotSurface];
    const Transform placed = kinematics::frameTransform(model, data, rs.frame);
    for (const Vector2& v : rs.polygon) out.push_back(placed.act(Vector3(v.x(), v.y(), 0.0)));
  }
  return out;
}

Vector3 com(const Eigen::VectorXd& q) {
  kinematics::Data data(hrp2c().model);
  kinematics::forwardKinematics(hrp2c().model, data, q);
  return kinematics::centerOfMass(hrp2c().model, data);
}

// Distance from a point inside a convex polygon (the hull of `points`) to its boundary,
// by brute force: the smallest distance to a line through two points with every point
// on one side (a hull edge).
double insideDistance(const Vector2& c, const std::vector<Vector2>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < points.size(); ++j) {
      const Vector2 edge = points[j] - points[i];
      if (edge.norm() < 1e-9) continue;
      const Vector2 normal = Vector2(edge.y(), -edge.x()).normalized();
      bool allInside = true;
      for (const Vector2& p : points) allInside = allInside && normal.dot(p - points[i]) <= 1e-12;
      if (allInside) best = std::min(best, -normal.dot(c - points[i]));
    }
  }
  return best;
}

TEST(BalanceMargin, OnFlatGroundIsTheCentreOfMassDistanceInsideTheSupportPolygon) {
  const ContactSet feet = contacts({{"r_sole", "floor"}, {"l_sole", "floor"}});
  const ContactSet oneFoot = contacts({{"l_sole", "floor"}});
  const kinematics::Model& model = hrp2c().model;
  int compared = 0;
  for (const ContactSet* set : {&feet, &oneFoot}) {
    for (const double lean : {0.0, 0.15, -0.2, 0.3}) {
      Eigen::VectorXd q = halfSittingAt(0.0, 0.0, 0.6487);
      // Arms forward or back and a bent waist move the CoM over the feet.
      for (Index b = 1; b < model.bodyCount(); ++b) {
        if (model.jointNames[b] == "CHEST_JOINT1") q[model.qIndex[b]] = lean;
        if (model.jointNames[b] == "RARM_JOINT0") q[model.qIndex[b]] = -4.0 * lean;
      }
      std::vector<Vector2> points;
      for (const Vector3& v : vertices(*set, q)) points.push_back(v.head<2>());
      const double exact = insideDistance(com(q).head<2>(), points);
      const BalanceMargin margin = balanceMargin(scene(), *set, q);
      if (exact < 0.0) {
        EXPECT_FALSE(margin.balanced) << lean;
        continue;
      }
      ASSERT_TRUE(margin.balanced) << lean;
      const BalanceMarginOptions options;
      EXPECT_LE(margin.lower, exact + 1e-6) << lean;
      EXPECT_GE(margin.upper, exact - 1e-6) << lean;
      EXPECT_GE(margin.lower, exact * std::cos(std::numbers::pi / options.directions) - 1e-6) << lean;
      ++compared;
    }
  }
  EXPECT_GE(compared, 3);
}

// Ground truth: balanced when min |lambda|^2 s.t. A lambda = b, lambda >= 0 is feasible,
// with A built here from the same cones (16-sided pyramids on the cone).
class QpOracle {
 public:
  QpOracle(const ContactSet& set, const Eigen::VectorXd& q) {
    std::vector<Vector3> points = vertices(set, q);
    std::vector<Eigen::Matrix<double, 6, 1>> columns;
    std::size_t k = 0;
    for (const Contact& c : set) {
      const EnvironmentSurface& es = scene().environment.surfaces()[c.environmentSurface];
      const Matrix3& r = es.worldFromSurface.rotation;
      for (std::size_t v = 0; v < hrp2c().surfaces[c.robotSurface].polygon.size(); ++v, ++k) {
        for (int side = 0; side < 16; ++side) {
          const double angle = 2.0 * std::numbers::pi * side / 16;
          const Vector3 u = r.col(2) + es.friction * (std::cos(angle) * r.col(0) + std::sin(angle) * r.col(1));
          Eigen::Matrix<double, 6, 1> column;
          column.head<3>() = u;
          column.tail<3>() = points[k].cross(u);
          columns.push_back(column);
        }
      }
    }
    const int n = static_cast<int>(columns.size());
    a_.resize(6, n);
    for (int j = 0; j < n; ++j) a_.col(j) = columns[static_cast<std::size_t>(j)];
    solver_.setup(n, 6, 0);
  }

  bool balanced(double x, double y) {
    const int n = static_cast<int>(a_.cols());
    Eigen::VectorXd b(6);
    b << 0.0, 0.0, 1.0, y, -x, 0.0;
    const Eigen::MatrixXd hessian = Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n), lower = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, sqp::kInfinity), none(0);
    const sqp::RowMatrix noRows(0, n);
    const sqp::QpProblem problem{hessian, gradient, a_, b, noRows, none, none, lower, upper};
    const sqp::QpStatus status = solver_.solve(problem).status;
    EXPECT_TRUE(status == sqp::QpStatus::Solved || status == sqp::QpStatus::Infeasible) << sqp::toString(status);
    return status == sqp::QpStatus::Solved;
  }

 private:
  sqp::RowMatrix a_;
  sqp::QpSolver solver_;
};

TEST(BalanceMargin, WithAHandOnAWallMatchesBalancedPointsFoundByAQpSolver) {
  // Near the wall (its face at y = 2.45 m, on the robot's left), the left palm on it
  // and one or both feet down, in postures the generator finds: the region is no
  // longer the support polygon.
  for (const auto& pairs : std::vector<std::vector<std::pair<std::string, std::string>>>{
           {{"r_sole", "floor"}, {"l_palm", "wall_face"}},
           {{"r_sole", "floor"}, {"l_sole", "floor"}, {"l_palm", "wall_face"}}}) {
    const ContactSet set = contacts(pairs);
    PostureGenerator generator(scene());
    PostureRequest request;
    request.contacts = set;
    request.start = halfSittingAt(0.0, 1.95, 0.6487);
    const PostureResult& witness = generator.generate(request);
    ASSERT_EQ(witness.status, PostureStatus::Solved) << witness.message;
    const Eigen::VectorXd q = witness.q;
    QpOracle oracle(set, q);
    const Vector3 c = com(q);
    // Membership on a grid: the margin's test and the QP agree away from the boundary.
    const double h = 0.02;
    int inside = 0, disagreements = 0;
    for (int i = -15; i <= 15; ++i) {
      for (int j = -15; j <= 15; ++j) {
        const double x = c.x() + i * h, y = c.y() + j * h;
        const bool truth = oracle.balanced(x, y);
        inside += truth;
        if (canBalanceAt(scene(), set, q, Vector3(x, y, 0.0)) == truth) continue;
        // Only where a neighbour is on the other side of the boundary.
        const bool nearBoundary = oracle.balanced(x + h, y) != truth || oracle.balanced(x - h, y) != truth ||
                                  oracle.balanced(x, y + h) != truth || oracle.balanced(x, y - h) != truth;
        disagreements += !nearBoundary;
      }
    }
    EXPECT_GT(inside, 10);
    EXPECT_LT(inside, 31 * 31);  // the region is bounded within the grid: both kinds are tested
    EXPECT_EQ(disagreements, 0);
    // The margin's bounds along rays: within lower, every point balances; just beyond
    // upper, some direction's point does not.
    const BalanceMargin margin = balanceMargin(scene(), set, q);
    ASSERT_TRUE(margin.balanced);
    // The generator's witness keeps its margin (four force sets, not this check).
    EXPECT_GE(margin.lower, PostureSettings{}.balanceMargin * std::cos(std::numbers::pi / 32) - 1e-6);
    EXPECT_LE(margin.lower, margin.upper);
    bool beyond = false;
    for (int k = 0; k < 64; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 64;
      const Vector2 u(std::cos(angle), std::sin(angle));
      const Vector2 in = c.head<2>() + (margin.lower - 1e-6) * u, out = c.head<2>() + (margin.upper + 1e-4) * u;
      EXPECT_TRUE(oracle.balanced(in.x(), in.y())) << k;
      beyond = beyond || !oracle.balanced(out.x(), out.y());
    }
    EXPECT_TRUE(beyond);
  }
}

TEST(BalanceMargin, ACentreOfMassOutsideTheRegionIsNotBalanced) {
  const ContactSet oneFoot = contacts({{"l_sole", "floor"}});
  Eigen::VectorXd q = halfSittingAt(0.0, 0.0, 0.6487);
  const Vector3 c = com(q);
  EXPECT_FALSE(canBalanceAt(scene(), oneFoot, q, c + Vector3(0.0, 0.5, 0.0)));
  // Half-sitting on the left foot alone: the CoM is between the feet, off the sole.
  const BalanceMargin margin = balanceMargin(scene(), oneFoot, q);
  EXPECT_FALSE(margin.balanced);
  EXPECT_EQ(margin.lower, 0.0);
}

}  // namespace
}  // namespace stance::testing
