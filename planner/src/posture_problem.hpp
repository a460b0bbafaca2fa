#pragma once
// The posture generator's NLP as an sqp::Problem.
//
// Variables x = [chart (nv) | contact forces (one per pyramid generator and polygon
// vertex, in one set, or four with a balance margin: set-major)]. The chart is the tangent of kinematics::integrate at the start posture
// q0: q(x) = q0 (+) x, so the root rotation is exp(x[3..5]) R0 and Jacobians in the
// tangent layout become chart Jacobians by right-multiplying the root-rotation
// columns with the SO(3) left Jacobian. Forces are in units of the robot's weight.
//
// Rows (all in this order, so callers can name them):
//   equalities   free contacts (3 each: normal opposition x2 as the stereographic
//                projection of n_r from the pole +n_e, plane), fixed contacts
//                (6 each: position, orientation), equilibrium (3 or 6 per force set),
//                tasks
// The balance margin d: on horizontal supports (vertical forces) one force set acts
// at the contact polygons inset by d, so the CoM moved by any |delta| <= d is held by
// the same forces moved by delta, inside the polygons; on others (friction cones),
// four force sets hold the CoM moved to the corners of the square of half-side d
// (the convex region then holds the whole square). See posture_generator.hpp.
//   inequalities free contacts (1 + vertices x edges each: away from the pole, robot
//                vertices inside the surface polygon), contacts held only above their
//                surface (one per robot vertex), tasks, joint torques (two per
//                actuated joint: tau / limit - 1 and -tau / limit - 1, with the mean
//                forces), collision pairs (one per
//                pair of the collision model within the reach distance at the start
//                and not resting on a contact; inactive ones are constant), box-corner
//                rows (one soft minimum of the corner heights per robot box over a plane)
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "stance/planner/posture_generator.hpp"
#include "stance/sqp/problem.hpp"

namespace stance::planner {

class PostureProblem final : public sqp::Problem {
 public:
  PostureProblem(const Scene& scene, const PostureSettings& settings);

  // Prepares the NLP for a request. Returns false and sets `message` when the
  // request is invalid. Allocates only when the shape of the problem changes.
  bool configure(const PostureRequest& request, std::string& message);

  sqp::Dimensions dimensions() const override { return dimensions_; }
  void bounds(Eigen::Ref<sqp::Vector> lower, Eigen::Ref<sqp::Vector> upper) const override;
  // The forces' curvature: the regularisation's weight (every row is linear in each
  // force; the equilibrium's torques are bilinear in forces and positions).
  bool knownCurvature(Eigen::Ref<sqp::Vector> diagonal) const override;
  bool evaluate(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out) override;

  // The start point of the solve: the start posture and an even force split.
  void initialPoint(Eigen::Ref<Eigen::VectorXd> x) const;
  // q(x) (nq).
  void configuration(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> q) const;
  // World forces (newtons) at each vertex of each contact polygon for x.
  void vertexForces(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::vector<Vector3>>& out) const;
  // Collision and box-corner rows as constants (inactive) or as constraints. Keeps the
  // dimensions, so a solver's workspace is reused.
  void setCollisionsEnabled(bool enabled) { collisionsEnabled_ = enabled; }
  // Environment pairs farther apart than this at the start get no row (infinity:
  // every pair). Takes effect at the next configure().
  void setReachDistance(double distance) { reachDistance_ = distance; }
  // A second posture (nq) whose pairs and polygon edges within the reach distance get
  // rows too, as the start's do; empty: the start alone. Takes effect at the next
  // configure().
  void setReachPosture(const Eigen::VectorXd& q) { reachPosture_ = q; }
  bool usesSupportPolygon() const { return supportPolygon_; }
  int forceVariableCount() const { return forceCount_; }
  int forceSetCount() const { return forceSets_; }
  // The torque rows: [torqueRow(), torqueRow() + torqueRowCount()) of the inequalities.
  int torqueRow() const { return torqueRow_; }
  int torqueRowCount() const { return 2 * static_cast<int>(torqueBodies_.size()); }
  // A necessary condition of equilibrium, exact for the NLP's own pyramids: the
  // weight's opposite lies in the cone of all contact force generators (torques
  // aside). False: no posture with these contacts can stand (feet on a wall).
  bool forcesCanHoldTheWeight() const;
  // Value of the criterion alone at x (objective without the force regularisation).
  double criterion(const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  struct ContactLayout {
    int surfaceFrame = 0;
    Index body = 0;
    const RobotSurface* robot = nullptr;
    const EnvironmentSurface* environment = nullptr;
    bool fixed = false;
    bool onlyAbove = false;            // unloaded, kept `clearance` above the plane in any pose
    double clearance = 0.0;
    Transform target;                  // fixed placement
    std::vector<Vector3> edgeNormals;  // world, outward, of the environment polygon
    std::vector<Vector3> edgePoints;
    std::vector<Vector3> generators;   // world directions of the force generators
    // Where forces act (surface frame): the robot polygon's vertices, or, for the balance
    // margin on horizontal supports, that polygon inset by the margin; and each one's
    // convex weights over the polygon's vertices (to report vertex forces).
    std::vector<Vector2> forcePoints;
    std::vector<std::vector<double>> vertexWeights;
    int firstForce = 0;                // index of its first force variable in x
    int equalityRow = 0;
    int inequalityRow = 0;
  };

  void addObjective(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out);
  void addContactRows(const ContactLayout& c, bool derivatives, sqp::Evaluation& out);
  // The regularisation's weight per force variable: the setting shared among the sets.
  double forceRegularization() const { return settings_.forceRegularization / forceSets_; }
  void addEquilibriumRows(const Eigen::Ref<const sqp::Vector>& x, int set, bool derivatives, sqp::Evaluation& out);
  void addTorqueRows(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out);
  // The mean over the force sets of the force at force point k of contact c, in units
  // of the weight.
  Vector3 meanPointForce(const Eigen::Ref<const sqp::Vector>& x, const ContactLayout& c, int point) const;
  void addCollisionRows(bool derivatives, sqp::Evaluation& out);
  void addCornerRows(bool derivatives, sqp::Evaluation& out);

  const Scene* scene_;
  const kinematics::Model* model_;
  PostureSettings settings_;
  int nv_ = 0;

  // Request.
  std::vector<ContactLayout> contacts_;
  ContactSet contactSet_;
  std::vector<std::shared_ptr<const Task>> tasks_;
  const PostureCriterion* criterion_ = nullptr;
  Eigen::VectorXd q0_;
  Eigen::VectorXd referenceChart_;
  bool supportPolygon_ = true;
  bool collisionsEnabled_ = true;
  int forceCount_ = 0;
  // Force sets: one, or four balancing the CoM moved by setShift_ (the margin square).
  int forceSets_ = 1, forcesPerSet_ = 0;
  std::vector<Vector3> setShift_;
  int equilibriumRow_ = 0, equilibriumRows_ = 0;  // rows per set
  // Torque rows: bodies whose joint gets two rows, from torqueRow_, and the bound.
  std::vector<Index> torqueBodies_;
  std::vector<double> torqueBound_;
  int torqueRow_ = 0;
  std::vector<int> taskEqualityRow_, taskInequalityRow_;
  int collisionRow_ = 0;
  // Box-on-plane pairs (feet and hands over the floor) get a soft minimum of the
  // corner heights instead of the distance, whose gradient jumps exactly where a
  // sole is parallel to the floor.
  struct CornerPair {
    int pair = 0;
    int firstRow = 0;
  };
  std::vector<CornerPair> cornerPairs_;
  int cornerRow_ = 0;
  std::vector<int> pairRow_;  // inequality row of each collision pair, -1: none
  // Collision rows whose Jacobian was written, per tagged Evaluation (its problemTag):
  // only those need clearing at the next write into the same storage, instead of the
  // whole block (a tenth of a solve). A tag not found here, or older than the last
  // configure(), clears the whole block.
  struct WrittenRows {
    std::uint64_t tag = 0;
    std::vector<int> rows;
  };
  std::array<WrittenRows, 8> writtenRows_;
  std::uint64_t lastTag_ = 0, firstValidTag_ = 1;
  int collisionRows_ = 0;
  double reachDistance_ = 0.0;
  std::vector<double> pairMargin_;
  sqp::Dimensions dimensions_;

  // Workspace.
  kinematics::Data data_;
  Eigen::VectorXd reachPosture_;
  kinematics::Data reachData_;  // kinematics at reachPosture_
  collision::CollisionData collisionData_;
  collision::CollisionOptions collisionOptions_;
  Eigen::VectorXd q_;
  kinematics::Matrix3X comJacobian_, scratchA_, scratchB_, scratchC_;
  Eigen::RowVectorXd criterionGradient_;
  kinematics::StaticTorques torques_;
  Eigen::VectorXd tau_;
  std::vector<Vector3> contactPoints_;
};

}  // namespace stance::planner
