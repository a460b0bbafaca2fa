#pragma once
/// @file
/// stance::sqp::Solver — the SQP driver, the entry point of sqp/:
///
///   Solver solver;                          // Settings{} or your own
///   const Result& r = solver.solve(problem, x0);
///   if (r.status == Status::Converged) use(r.x);
///   std::cout << r.briefReport() << "\n";
///
/// Algorithm (sqp/README.md): SQP with the problem's exact Lagrangian Hessian
/// (shifted by delta I until the QP is convex) or a damped-BFGS (Powell) or
/// limited-memory damped-BFGS Hessian model, QP subproblems by QpSolver (warm-started from the
/// previous active set), an l1 exact-penalty merit line search with a
/// second-order correction against the Maratos effect, and Powell's relaxed
/// subproblem as feasibility restoration when the linearised constraints are
/// inconsistent. Every iterate satisfies the variable bounds exactly.
/// The workspace is allocated when the problem's dimensions change; a solve with
/// the same dimensions allocates nothing.
#include <stance/sqp/problem.hpp>
#include <stance/sqp/qp.hpp>

#include <stop_token>
#include <string>

#include <stance/sqp/hessian_shift.hpp>

namespace stance::sqp {

enum class Status {
  NotRun,
  Converged,         ///< scaled KKT residuals below the tolerances
  Infeasible,        ///< stationary point of the constraint violation that is not feasible
  IterationLimit,
  NumericalFailure,  ///< non-finite start, QP failure, or no descent possible
  EvaluationError,   ///< the problem threw, returned false or non-finite values
  Interrupted,       ///< a stop was requested (Solver::setStopToken); x is the last iterate
};
const char* toString(Status status);

/// Which Hessian of the Lagrangian the QP subproblems use.
enum class HessianMode {
  QuasiNewton,  ///< damped BFGS (Settings::limitedMemory), whatever the problem offers
  /// Problem::lagrangianHessian at (x_k, lambda_k), plus delta I where the QP's
  /// reduced Hessian is not positive definite (sqp/README.md); the quasi-Newton
  /// model for an iteration where that fails. A problem without a Hessian is an
  /// error (NumericalFailure with a message).
  Exact,
  Automatic,  ///< Exact when Problem::hasHessian(), QuasiNewton otherwise
};
const char* toString(HessianMode mode);

struct Settings {
  int maxIterations = 200;
  /// Stationarity ||grad L||_inf / max(1, ||grad f||_inf).
  double optimalityTolerance = 1e-6;
  /// Max violation of the equalities and inequalities (bounds always hold).
  double feasibilityTolerance = 1e-7;
  /// max |lambda_i c_i| over inequalities and bounds, scaled like stationarity.
  double complementarityTolerance = 1e-6;
  /// IPOPT's "acceptable level": stop as converged after this many consecutive
  /// iterations within acceptableFactor x the feasibility, stationarity and
  /// complementarity tolerances (as IPOPT's acceptable_*_tol), over which the objective
  /// moved by at most acceptableObjectiveChange x max(1, |f|). At a kink of the
  /// problem (box distances, a nearest-segment potential) the quasi-Newton model
  /// stiffens, the steps vanish and stationarity stays at the gradient's jump: full
  /// convergence never comes. 0 disables.
  int acceptableIterations = 10;
  double acceptableFactor = 100.0;
  double acceptableObjectiveChange = 1e-8;
  HessianMode hessian = HessianMode::Automatic;
  /// Largest shift delta (relative to max |H_ij|, see HessianShift) put on an exact
  /// Hessian; an iteration that needs more uses the quasi-Newton model instead.
  double maxHessianShift = 1e-2;
  /// 0: dense damped BFGS; k > 0: limited memory, the model rebuilt from the last
  /// k damped pairs (cheaper to keep, same QP cost).
  int limitedMemory = 0;
  double armijo = 1e-4;
  /// Nonmonotone line search: a trial point is compared with the largest merit of the
  /// current and this many previous iterates (0: monotone Armijo).
  int nonmonotoneMemory = 4;
  int maxBacktracks = 40;
  bool secondOrderCorrection = true;
  /// A start within this (relative) distance of a bound is moved inside (IPOPT's
  /// bound_push rule); 0 keeps the start as given (clamped into the bounds).
  double boundPush = 1e-2;
  double initialPenalty = 1.0;
  /// Restoration iterations without a 0.1% decrease of the violation before the
  /// problem is declared (locally) infeasible.
  int restorationPatience = 15;
  QpSettings qp;
};

struct Result {
  Status status = Status::NotRun;
  int iterations = 0;
  int functionEvaluations = 0;  ///< calls of Problem::evaluate (values and derivatives)
  int qpIterations = 0;
  int secondOrderCorrections = 0;
  int restorationIterations = 0;
  /// QPs (one per iteration, the final one included) solved with the problem's Hessian.
  int exactHessianIterations = 0;
  double hessianShift = 0.0;  ///< the largest delta added to it (relative to max |H_ij|)
  double objective = 0.0;
  double stationarity = 0.0;  ///< scaled, as in Settings
  double feasibility = 0.0;
  double complementarity = 0.0;
  bool acceptableLevel = false;  ///< converged by the acceptable-level rule (Settings)
  double seconds = 0.0;
  Vector x;
  Vector equalityMultipliers;    ///< L = f + lambdaE' c_E + lambdaI' c_I + z' x
  Vector inequalityMultipliers;  ///< >= 0
  Vector boundMultipliers;       ///< > 0 at upper bounds, < 0 at lower bounds
  std::string message;           ///< set on evaluation errors (exception text); empty otherwise

  /// One paragraph in the spirit of Ceres' Summary::BriefReport().
  std::string briefReport() const;
};

class Solver {
 public:
  explicit Solver(const Settings& settings = {}) : settings_(settings) {}

  const Result& solve(Problem& problem, const Eigen::Ref<const Vector>& x0);
  /// Solves end with Status::Interrupted at the next iteration once `stop` is
  /// requested (from any thread): an application cancels a long computation made of
  /// many solves without waiting for the one under way. Default: never.
  void setStopToken(std::stop_token stop) { stop_ = std::move(stop); }
  Settings& settings() { return settings_; }
  const Result& result() const { return result_; }

 private:
  enum class Evaluated { Ok, Failed, Threw };

  void setup(const Dimensions& dimensions);
  Evaluated evaluate(Problem& problem, const Vector& x, Evaluation& out);
  double violation(const Evaluation& e) const;
  double linearizedViolation(const Evaluation& e, const Vector& step);
  const QpResult* solveSubproblem(const Evaluation& e, bool secondOrder, const Evaluation* trial,
                                  bool& relaxed, double& relaxation);
  const QpResult* solveRelaxed(const Evaluation& e, double& relaxation);
  static void addActiveRows(const RowMatrix& jacobian, const Vector& multipliers, double scale, Vector& v);
  void measureKkt(const Evaluation& e, const QpResult& qp);
  void updateHessian(const Evaluation& from, const Evaluation& to);
  void resetHessian(double scale);
  /// hessian_ = diag(knownCurvature_ where known, scale elsewhere).
  void initialModel(double scale);
  void rebuildLimitedMemory();
  Evaluated evaluateHessian(Problem& problem);
  const QpResult* solveConvexified(const Evaluation& e, bool& relaxed, double& relaxation);
  void pushInsideBounds();
  Status finish(Status status);

  Settings settings_;
  std::stop_token stop_;
  Result result_;
  Dimensions dims_{-1, -1, -1};
  /// Storage (sized in setup).
  Vector lower_, upper_, x_, trialX_, step_, socStep_, bs_, sVec_, yVec_, scratchE_, scratchI_;
  Evaluation current_, trial_;
  Eigen::MatrixXd hessian_;  ///< the quasi-Newton model
  /// The problem's Lagrangian Hessian at x_k and the shifted copy the QP gets.
  Eigen::MatrixXd exactHessian_, shiftedHessian_;
  double exactScale_ = 1.0;
  HessianShift shift_;
  /// The model the QPs of this iteration use: shiftedHessian_ or hessian_ (a flag,
  /// not a pointer, so that a Solver stays copyable and movable).
  bool exactModel_ = false;
  const Eigen::MatrixXd& model() const { return exactModel_ ? shiftedHessian_ : hessian_; }
  QpSolver qp_, relaxedQp_;
  /// QP data: the regular subproblem and Powell's relaxed one (one more variable).
  Vector qpEqualityValues_, qpInequalityLower_, qpInequalityUpper_, qpLower_, qpUpper_;
  Eigen::MatrixXd relaxedHessian_;
  Vector relaxedGradient_, relaxedEqualityValues_, relaxedInequalityLower_,
      relaxedInequalityUpper_, relaxedLower_, relaxedUpper_;
  RowMatrix relaxedEqualityRows_, relaxedInequalityRows_;
  /// Limited-memory pairs (ring buffer).
  Eigen::MatrixXd memoryS_, memoryY_;
  int memoryCount_ = 0, memoryNext_ = 0;
  /// Objective and violation of the last accepted iterates (nonmonotone reference).
  Vector historyObjective_, historyViolation_;
  int historyCount_ = 0, historyNext_ = 0;
  double memoryScale_ = 1.0;
  Vector knownCurvature_;  ///< Problem::knownCurvature (zeros: none known)
  bool hessianScaled_ = false;
  bool qpWarm_ = false, relaxedWarm_ = false;
  /// The last iteration's step was a relaxed one (see solveSubproblem).
  bool restoring_ = false;
  std::vector<int> savedRelaxedActive_;
  /// A relaxed QP that keeps theta at least this is retried as a regular one.
  static constexpr double kRegularRelaxation = 0.9;
};

}  // namespace stance::sqp
