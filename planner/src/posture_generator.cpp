#include "stance/planner/posture_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "posture_problem.hpp"
#include "reach_check.hpp"
#include "stance/planner/posture_check.hpp"

namespace stance::planner {

const char* toString(PostureStatus status) {
  switch (status) {
    case PostureStatus::Solved: return "solved";
    case PostureStatus::Infeasible: return "infeasible";
    case PostureStatus::Failed: return "failed";
    case PostureStatus::InvalidRequest: return "invalid request";
    case PostureStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

sqp::Settings PostureSettings::defaultSolverSettings() {
  sqp::Settings s;
  s.maxIterations = 150;
  s.optimalityTolerance = 1e-4;
  s.feasibilityTolerance = 1e-8;
  s.complementarityTolerance = 1e-4;
  // Feasibility is re-checked independently and the criterion only guides the
  // search: at a kink of a box distance, stop once the criterion has stalled.
  s.acceptableIterations = 5;
  return s;
}

PostureSettings PostureSettings::forPlanning() {
  PostureSettings s;
  s.solver.maxIterations = 60;
  s.iterationBudget = 100;
  // In the planner the criterion is the potential: how far a witness gets down it is
  // the search's progress. Stopping at a stall left sit_glass needing 859 nodes
  // instead of 388 (measured), so planning solves run to full convergence.
  s.solver.acceptableIterations = 0;
  return s;
}

PostureSettings& PostureSettings::withPaperModel() {
  balanceMargin = 0.0;
  frictionMargin = 0.0;
  torqueLimitScale = std::numeric_limits<double>::infinity();
  return *this;
}

bool PostureSettings::modelsTorques() const { return std::isfinite(torqueLimitScale); }

std::string PostureSettings::validate() const {
  auto atLeastZero = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!atLeastZero(environmentMargin)) return "environment_margin must be a finite number >= 0";
  if (!atLeastZero(selfMargin)) return "self_margin must be a finite number >= 0";
  if (!atLeastZero(balanceMargin)) return "balance_margin must be a finite number >= 0 (m)";
  if (!(frictionMargin >= 0.0 && frictionMargin < 1.0)) return "friction_margin must lie in [0, 1)";
  if (!(torqueLimitScale > 0.0)) return "torque_limit_scale must be > 0 (infinity: torques not modelled)";
  if (!atLeastZero(contactInset)) return "contact_inset must be a finite number >= 0";
  if (!atLeastZero(referenceWeight)) return "reference_weight must be a finite number >= 0";
  if (!atLeastZero(forceRegularization)) return "force_regularization must be a finite number >= 0";
  if (frictionPyramidSides < 3) return "friction_pyramid_sides must be >= 3";
  if (!(rootRotationBound > 0.0)) return "root_rotation_bound must be > 0";
  if (!(checkTolerance > 0.0) || !std::isfinite(checkTolerance)) return "check_tolerance must be a finite number > 0";
  if (iterationBudget < 1) return "iteration_budget must be >= 1";
  return "";
}

PostureGenerator::PostureGenerator(const Scene& scene, PostureSettings settings)
    : scene_(&scene),
      settings_(std::move(settings)),
      problem_(std::make_unique<PostureProblem>(scene, settings_)),
      solver_(settings_.solver) {
  if (const std::string wrong = settings_.validate(); !wrong.empty()) {
    throw std::invalid_argument("posture settings: " + wrong);
  }
}

PostureGenerator::~PostureGenerator() = default;
PostureGenerator::PostureGenerator(PostureGenerator&&) noexcept = default;
PostureGenerator& PostureGenerator::operator=(PostureGenerator&&) noexcept = default;

void PostureGenerator::setStopToken(std::stop_token stop) {
  stop_ = stop;
  solver_.setStopToken(std::move(stop));
}

const PostureResult& PostureGenerator::generate(const PostureRequest& request) {
  if (stop_.stop_requested()) {
    result_ = PostureResult{};
    result_.status = PostureStatus::Interrupted;
    result_.message = "interrupted";
    return result_;
  }
  budgetLeft_ = settings_.iterationBudget;
  solve(request, -1);
  if (!std::isfinite(settings_.reachDistance)) return result_;
  // A pair or polygon edge left out for being out of reach of the start came into
  // reach: again with the rows within reach of the failed witness too, and if that
  // fails the same way, with every row. (From the start again: from the failed
  // witness the solver must first undo its penetrations, which took more iterations.)
  // A retry whose rows are those of the solve before is that solve again (from the
  // same start, with less budget): not run. Rows only ever grow from one attempt to
  // the next, so the same count means the same rows.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (result_.status != PostureStatus::Failed || budgetLeft_ <= 0 ||
        std::max(result_.violations.collision, result_.violations.contact) <= settings_.checkTolerance)
      break;
    if (attempt == 0) {
      problem_->setReachPosture(result_.q);
    } else {
      problem_->setReachDistance(std::numeric_limits<double>::infinity());
    }
    PostureResult failed = std::move(result_);
    if (!solve(request, solvedRows_)) {
      result_ = std::move(failed);
      continue;
    }
    result_.solve.seconds += failed.solve.seconds;
    result_.solve.iterations += failed.solve.iterations;
    result_.solves += failed.solves;
  }
  problem_->setReachPosture({});
  problem_->setReachDistance(settings_.reachDistance);
  return result_;
}

const sqp::Result& PostureGenerator::budgetedSolve(const Eigen::VectorXd& x0) {
  solver_.settings().maxIterations = std::min(settings_.solver.maxIterations, std::max(budgetLeft_, 1));
  const sqp::Result& r = solver_.solve(*problem_, x0);
  budgetLeft_ -= std::max(r.iterations, 1);
  return r;
}

bool PostureGenerator::solve(const PostureRequest& request, int unlessRows) {
  result_ = PostureResult{};
  std::string message;
  if (!problem_->configure(request, message)) {
    result_.status = PostureStatus::InvalidRequest;
    result_.message = message;
    return true;
  }
  const int rows = problem_->dimensions().inequalities;
  if (rows == unlessRows) return false;
  solvedRows_ = rows;
  // Slack over the exact reach bounds: 1 mm (1 mrad between normals) over what the
  // re-check lets through, two contacts and up to three joint limits at its tolerance.
  const double slack = 1e-3 + 5.0 * settings_.checkTolerance;
  const std::string conflict = detail::reachConflict(*scene_, request.contacts, slack, slack);
  if (!conflict.empty()) {
    result_.status = PostureStatus::Infeasible;
    result_.message = "out of reach: " + conflict;
    return true;
  }
  if (!problem_->forcesCanHoldTheWeight()) {
    result_.status = PostureStatus::Infeasible;
    result_.message = "no combination of the contacts' friction cones holds the weight";
    return true;
  }
  const int n = problem_->dimensions().variables;
  Eigen::VectorXd x0(n);
  problem_->initialPoint(x0);
  problem_->setCollisionsEnabled(true);
  result_.solve = budgetedSolve(x0);
  result_.solves = 1;
  if (result_.solve.status != sqp::Status::Converged && result_.solve.status != sqp::Status::Interrupted &&
      settings_.stagedRetry && budgetLeft_ > 0) {
    // Homotopy: from a start far from the contacts, collision rows (and their
    // penetration gradients) steer the first iterations into local traps. Reach the
    // contacts, stability and tasks first, then restore the margins from there.
    // The effort of the solves before the last, added to the last one's result.
    double seconds = result_.solve.seconds;
    int iterations = result_.solve.iterations;
    problem_->setCollisionsEnabled(false);
    const sqp::Result& relaxed = budgetedSolve(x0);
    problem_->setCollisionsEnabled(true);
    if (relaxed.status == sqp::Status::Converged && budgetLeft_ > 0) {
      seconds += relaxed.seconds;
      iterations += relaxed.iterations;
      const Eigen::VectorXd x1 = relaxed.x;
      result_.solve = budgetedSolve(x1);
      result_.solves = 3;
    } else {
      result_.solve = relaxed;  // infeasible even without collisions, or no budget left
      if (relaxed.status == sqp::Status::Converged) result_.solve.status = sqp::Status::IterationLimit;
      result_.solves = 2;
    }
    result_.solve.seconds += seconds;
    result_.solve.iterations += iterations;
  }
  const sqp::Result& solve = result_.solve;
  const kinematics::Model& model = scene_->robot->model;
  result_.q.resize(model.nq);
  const Eigen::VectorXd& x = solve.x.size() == n ? solve.x : x0;
  problem_->configuration(x, result_.q);
  problem_->vertexForces(x, result_.vertexForces);
  result_.torques = staticTorques(*scene_, request.contacts, result_.vertexForces, result_.q);
  result_.criterion = problem_->criterion(x);

  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, result_.q);
  PostureCheckInput check{scene_, &settings_, request.contacts, result_.vertexForces, request.tasks, result_.q};
  for (std::size_t i = 0; i < request.contacts.size(); ++i) {
    const Transform placed =
        kinematics::frameTransform(model, data, scene_->robot->surfaces[request.contacts[i].robotSurface].frame);
    result_.placements.push_back(placed);
    if (!check.contacts[i].fixed) check.contacts[i].worldFromRobotSurface = placed;
  }
  result_.violations = checkPosture(check);

  switch (solve.status) {
    case sqp::Status::Converged:
      if (result_.violations.maximum() <= settings_.checkTolerance) {
        result_.status = PostureStatus::Solved;
      } else {
        result_.status = PostureStatus::Failed;
        result_.message = "solver converged but the re-check failed: " + result_.violations.worst;
      }
      break;
    case sqp::Status::Interrupted:
      result_.status = PostureStatus::Interrupted;
      result_.message = "interrupted";
      break;
    case sqp::Status::Infeasible:
      result_.status = PostureStatus::Infeasible;
      result_.message = "no posture satisfies the constraints (locally infeasible)";
      break;
    default:
      result_.status = PostureStatus::Failed;
      result_.message = std::string("solver stopped: ") + sqp::toString(solve.status);
      if (!solve.message.empty()) result_.message += ": " + solve.message;
      break;
  }
  return true;
}

}  // namespace stance::planner
