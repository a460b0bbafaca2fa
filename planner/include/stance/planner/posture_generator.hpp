#pragma once
/// @file
/// The posture generator (paper section II-B, eqs. 1-8): for a set of contacts it
/// builds and solves
///
///   min f(q)  s.t.  joint limits (2), self-collision (3) and environment collision
///                   (4) margins, static stability (5), contacts (6, 7), tasks (8)
///
/// and returns a witness posture, or reports the set infeasible. New (free) contacts
/// leave their place on the environment surface and their yaw to the optimiser
/// (the paper's contact choice inside the generator); fixed contacts keep theirs.
///
/// Static stability: contact forces are extra variables, one per friction-pyramid
/// generator at each vertex of each contact polygon, with the static equilibrium of
/// gravity and contact wrenches about the centre of mass as equalities (Bretl & Lall
/// style). When every contact surface is horizontal this reduces exactly to the CoM
/// projection lying in the support polygon, and the generator uses that cheaper
/// form (one vertical generator per vertex, three equilibrium rows).
///
/// Robust balance (PostureSettings::balanceMargin d > 0): the disk of radius d about
/// the CoM lies in the static-equilibrium CoM region of the contact set (a vertical
/// prism with a convex cross-section, Bretl & Lall 2008), so the CoM can drift or be
/// mis-modelled by d in any horizontal direction and the contacts still hold the robot.
/// On horizontal supports (the support-polygon model) the forces act at the contact
/// polygons inset by d: forces holding the CoM c hold c + delta, |delta| <= d, once
/// moved by delta, and those points stay inside the polygons; no extra variables, and
/// about exact (the region is the convex hull of the polygons, and the hull of the
/// inset polygons is the hull inset by d up to its corners). On other supports that
/// argument fails (moving a force off a tilted plane changes its moment), so four force
/// sets hold the CoM moved by (+-d, +-d, 0) each: the square of half-side d, hence the
/// disk, lies in the region, by convexity. Chosen over an explicit region (a polytope
/// projection per evaluation, not smooth in q). The reported forces are the sets' mean,
/// which balances the robot at the CoM itself, expressed at the polygon vertices. The
/// forces also stay inside cones of friction coefficient (1 - frictionMargin) mu.
///
/// Joint torques (torqueLimitScale finite): the static torques of gravity and the
/// reported forces, tau = g(q) - sum J_c' f, lie within torqueLimitScale times the
/// URDF effort limits, two rows per actuated joint (stance::kinematics::StaticTorques).
///
/// One generator per thread: it owns its workspaces and allocates only when the
/// shape of the problem (numbers of contacts, rows) changes.
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "stance/planner/contact.hpp"
#include "stance/planner/scene.hpp"
#include "stance/planner/task.hpp"
#include "stance/sqp/solver.hpp"

namespace stance::planner {

/// An extra criterion (the planner's potential, eq. 11-12): value and gradient with
/// respect to the tangent v (nv), after forward kinematics.
class PostureCriterion {
 public:
  virtual ~PostureCriterion() = default;
  virtual double evaluate(const kinematics::Model& model, const kinematics::Data& data,
                          const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::RowVectorXd> gradient) const = 0;
};

enum class StabilityModel { Automatic, SupportPolygon, FrictionCones };

struct PostureSettings {
  double environmentMargin = 0.01;    ///< epsilon_ik of eq. 4 (m)
  double selfMargin = 0.005;          ///< epsilon_ij of eq. 3 (m)
  double activationDistance = 0.06;   ///< pairs farther than this are not constraints (m)
  /// Collision pairs farther apart than this in the start posture, and edges of a
  /// contact's surface polygon farther inside it, get no NLP row (m); if the re-check
  /// then finds a collision or a contact outside its surface, the generator solves
  /// again with every row. Infinity: every row always.
  double reachDistance = 0.5;
  double contactInset = 0.0;          ///< robot polygon vertices this far inside the surface (m)
  double referenceWeight = 1.0;       ///< weight of 1/2 |q (-) q_ref|^2 in the criterion
  double forceRegularization = 1e-2;  ///< 1/2 w |lambda|^2 (forces in units of the weight)
  StabilityModel stability = StabilityModel::Automatic;
  int frictionPyramidSides = 4;
  /// Robust balance (m): the CoM may move this far horizontally in any direction and
  /// the contacts still hold the robot. 2 cm by default: what a position-controlled
  /// humanoid's balance loop is commonly kept within (the ZMP error of HRP-2-class
  /// stabilisers), and the static lean a steady horizontal push of 2.5 % of the weight
  /// at a standing CoM height (0.8 m) needs; it keeps single-knee and tip-toe stances
  /// out (a 6 cm pad leaves a 2 cm square). 0: the paper's model (equilibrium only).
  double balanceMargin = 0.02;
  /// Forces inside cones of friction coefficient (1 - frictionMargin) mu: 20 % spare
  /// against a friction coefficient known to a few tenths, as is usual. In [0, 1).
  double frictionMargin = 0.2;
  /// Static joint torques within this factor of the URDF effort limits (every
  /// actuated joint must then have one); infinity: torques not modelled (the paper).
  double torqueLimitScale = 1.0;
  double rootRotationBound = 1.5;     ///< chart bound on each rotation-vector component (rad)
  double checkTolerance = 1e-6;       ///< acceptance of the independent re-check
  /// When the direct solve fails: solve without collision rows, then with them from
  /// there (see PostureGenerator::generate).
  bool stagedRetry = true;
  /// SQP iterations one generate() may spend over all its solves (the retries
  /// included): a set the solver cannot settle quickly is, for the planner, as good
  /// as infeasible, and the retries of hopeless sets dominated planning time.
  int iterationBudget = 300;
  sqp::Settings solver = defaultSolverSettings();

  static sqp::Settings defaultSolverSettings();
  /// The planner's defaults: sons start from their father's witness posture, and one
  /// the solver cannot settle within 60 iterations (100 over all retries) is dropped;
  /// the father gets other sons. The catalogue's far starts need the general defaults.
  static PostureSettings forPlanning();
  /// The paper's model (eqs. 5-7 as written): static equilibrium with no margin, the
  /// full friction cones and no joint torques.
  PostureSettings& withPaperModel();
  bool modelsTorques() const;
  /// "" when the settings are usable, else what is wrong, naming the field.
  std::string validate() const;
};

struct PostureRequest {
  ContactSet contacts;
  std::vector<std::shared_ptr<const Task>> tasks;
  Eigen::VectorXd start;      ///< initial guess (nq)
  Eigen::VectorXd reference;  ///< for the distance criterion; empty: the start
  const PostureCriterion* criterion = nullptr;  ///< optional, not owned
};

enum class PostureStatus {
  Solved,          ///< converged and re-checked
  Infeasible,      ///< the solver found no feasible posture
  Failed,          ///< iteration limit, numerical failure, or the re-check refused the result
  InvalidRequest,  ///< bad indices or sizes in the request
  Interrupted,     ///< a stop was requested (PostureGenerator::setStopToken)
};
const char* toString(PostureStatus status);

/// Worst violation of each family of constraints, measured independently of the
/// NLP (see posture_check.hpp); all >= 0, 0 when satisfied.
struct PostureViolations {
  double contact = 0.0;      ///< distance of robot vertices to the plane / polygon, pose error of fixed contacts
  double collision = 0.0;    ///< margin minus distance, worst pair
  double equilibrium = 0.0;  ///< force and torque residual (units of the weight, and m)
  double friction = 0.0;     ///< forces outside their cones (units of the weight)
  double limits = 0.0;       ///< joint limit excess
  double tasks = 0.0;        ///< task residual
  double torques = 0.0;      ///< static torque beyond its bound, in units of the bound
  std::string worst;         ///< which constraint is worst, for messages
  double maximum() const;
};

struct PostureResult {
  PostureStatus status = PostureStatus::Failed;
  Eigen::VectorXd q;
  /// Per contact: where the robot surface ended up, and the forces at its vertices
  /// (world frame, newtons).
  std::vector<Transform> placements;
  std::vector<std::vector<Vector3>> vertexForces;
  Eigen::VectorXd torques;  ///< static torques (nv; the root's are the residual wrench), N m or N
  PostureViolations violations;
  double criterion = 0.0;
  sqp::Result solve;  ///< the last solve; iterations and seconds summed over all solves
  int solves = 0;     ///< 1, or 2-3 with the staged retry
  std::string message;
};

class PostureProblem;  ///< the NLP (src/posture_problem.hpp)

class PostureGenerator {
 public:
  explicit PostureGenerator(const Scene& scene, PostureSettings settings = {});
  ~PostureGenerator();
  PostureGenerator(PostureGenerator&&) noexcept;
  PostureGenerator& operator=(PostureGenerator&&) noexcept;

  const PostureResult& generate(const PostureRequest& request);
  /// Once `stop` is requested (from any thread), the generation under way ends at its
  /// solver's next iteration and every later one at once, as Interrupted.
  void setStopToken(std::stop_token stop);
  const PostureResult& result() const { return result_; }
  const PostureSettings& settings() const { return settings_; }
  PostureProblem& problem() { return *problem_; }  // for tests and benchmarks

 private:
  /// One configuration of the NLP, with the staged retry. Returns false, leaving the
  /// result as it was, when the configured NLP has `unlessRows` inequality rows.
  bool solve(const PostureRequest& request, int unlessRows);
  /// One SQP solve within what is left of the iteration budget.
  const sqp::Result& budgetedSolve(const Eigen::VectorXd& x0);

  const Scene* scene_;
  PostureSettings settings_;
  std::unique_ptr<PostureProblem> problem_;
  sqp::Solver solver_;
  std::stop_token stop_;
  PostureResult result_;
  int budgetLeft_ = 0;
  int solvedRows_ = 0;  ///< inequality rows of the NLP last solved
};

}  // namespace stance::planner
