#include "stance/planner/balance_margin.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nnls.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::planner {
namespace {

// The equilibrium's linear map, in units of the weight: column [u; p x u] per force
// generator u at contact vertex p; the CoM c is balanced when A lambda = [e_z; c x e_z]
// for some lambda >= 0 (the moment of gravity about the origin).
class EquilibriumMap {
 public:
  EquilibriumMap(const Scene& scene, const ContactSet& contacts, const Eigen::VectorXd& q,
                 const BalanceMarginOptions& options) {
    const Robot& robot = *scene.robot;
    const kinematics::Model& model = robot.model;
    kinematics::Data data(model);
    kinematics::forwardKinematics(model, data, q);
    com_ = kinematics::centerOfMass(model, data);
    std::vector<Eigen::Matrix<double, 6, 1>> columns;
    for (const Contact& c : contacts) {
      if (!c.loaded) continue;  // held in place, carrying nothing
      const RobotSurface& rs = robot.surfaces[c.robotSurface];
      const EnvironmentSurface& es = scene.environment.surfaces()[c.environmentSurface];
      const Matrix3& frame = es.worldFromSurface.rotation;
      const double mu = options.frictionScale * es.friction;
      const Transform placed = kinematics::frameTransform(model, data, rs.frame);
      for (const Vector2& vertex : rs.polygon) {
        const Vector3 p = placed.act(Vector3(vertex.x(), vertex.y(), 0.0));
        for (int k = 0; k < options.coneSides; ++k) {
          const double angle = 2.0 * std::numbers::pi * k / options.coneSides;
          // On the cone: the pyramid of these edges is inscribed in it.
          const Vector3 u = frame.col(2) + mu * (std::cos(angle) * frame.col(0) + std::sin(angle) * frame.col(1));
          Eigen::Matrix<double, 6, 1> column;
          column.head<3>() = u;
          column.tail<3>() = p.cross(u);
          columns.push_back(column);
        }
      }
    }
    a_.resize(6, static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) a_.col(static_cast<Eigen::Index>(k)) = columns[k];
  }

  const Vector3& com() const { return com_; }

  bool balancedAt(double x, double y) const {
    if (a_.cols() == 0) return false;
    Eigen::VectorXd b(6);
    b << 0.0, 0.0, 1.0, y, -x, 0.0;
    const detail::NnlsResult r = detail::solveNnls(a_, b);
    return r.converged && r.residual <= 1e-9;
  }

 private:
  Eigen::MatrixXd a_;
  Vector3 com_;
};

double distanceToSegment(const Vector2& point, const Vector2& a, const Vector2& b) {
  const Vector2 ab = b - a;
  const double length = ab.squaredNorm();
  const double t = length > 0.0 ? std::clamp((point - a).dot(ab) / length, 0.0, 1.0) : 0.0;
  return (point - (a + t * ab)).norm();
}

}  // namespace

bool canBalanceAt(const Scene& scene, const ContactSet& contacts, const Eigen::VectorXd& q, const Vector3& com,
                  const BalanceMarginOptions& options) {
  return EquilibriumMap(scene, contacts, q, options).balancedAt(com.x(), com.y());
}

BalanceMargin balanceMargin(const Scene& scene, const ContactSet& contacts, const Eigen::VectorXd& q,
                            const BalanceMarginOptions& options) {
  const EquilibriumMap map(scene, contacts, q, options);
  const Vector2 c = map.com().head<2>();
  BalanceMargin margin;
  if (!map.balancedAt(c.x(), c.y())) return margin;
  margin.balanced = true;
  const int n = std::max(options.directions, 3);
  std::vector<Vector2> extent(static_cast<std::size_t>(n));
  double upper = options.reach;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    const Vector2 u(std::cos(angle), std::sin(angle));
    double inside = 0.0, outside = options.reach;
    if (map.balancedAt(c.x() + outside * u.x(), c.y() + outside * u.y())) {
      inside = outside;
    } else {
      while (outside - inside > options.resolution) {
        const double t = 0.5 * (inside + outside);
        (map.balancedAt(c.x() + t * u.x(), c.y() + t * u.y()) ? inside : outside) = t;
      }
    }
    extent[static_cast<std::size_t>(k)] = c + inside * u;
    upper = std::min(upper, outside);
  }
  double lower = options.reach;
  for (int k = 0; k < n; ++k) {
    lower = std::min(lower, distanceToSegment(c, extent[static_cast<std::size_t>(k)],
                                              extent[static_cast<std::size_t>((k + 1) % n)]));
  }
  margin.lower = lower;
  margin.upper = upper;
  return margin;
}

}  // namespace stance::planner
