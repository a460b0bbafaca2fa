// SQP driver (see solver.hpp and sqp/README.md for the algorithm and its
// departures from FSQP).
#include <stance/sqp/solver.hpp>

#include "damped_bfgs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace stance::sqp {

const char* toString(Status status) {
  switch (status) {
    case Status::NotRun: return "not run";
    case Status::Converged: return "converged";
    case Status::Infeasible: return "infeasible";
    case Status::IterationLimit: return "iteration limit";
    case Status::NumericalFailure: return "numerical failure";
    case Status::EvaluationError: return "evaluation error";
    case Status::Interrupted: return "interrupted";
  }
  return "unknown";
}

const char* toString(HessianMode mode) {
  switch (mode) {
    case HessianMode::QuasiNewton: return "quasi-Newton";
    case HessianMode::Exact: return "exact";
    case HessianMode::Automatic: return "automatic";
  }
  return "unknown";
}

namespace {
double maxAbs(const Vector& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// x * 0 is 0 for finite x and NaN for +-inf or NaN, so one vectorised sum tells;
// Eigen's allFinite() is a scalar loop, which on the posture generator's
// Jacobians cost half as much as the evaluation itself (callgrind).
template <class Matrix>
bool finite(const Matrix& m) {
  return !std::isnan((m.array() * 0.0).sum());
}

// Runs a problem callback; an exception is caught and described in `message`
// ("<callback> threw: <what>"). Returns false when it threw.
template <class Call>
bool callCaught(const char* callback, std::string& message, Call&& call) {
  try {
    call();
    return true;
  } catch (const std::exception& error) {
    message.assign(callback).append(" threw: ").append(error.what());
  } catch (...) {
    message.assign(callback).append(" threw a non-standard exception");
  }
  return false;
}
}  // namespace

void Solver::setup(const Dimensions& d) {
  dims_ = d;
  const int n = d.variables, me = d.equalities, mi = d.inequalities;
  for (Vector* v : {&lower_, &upper_, &x_, &trialX_, &step_, &socStep_, &bs_, &sVec_, &yVec_, &knownCurvature_})
    v->setZero(n);
  scratchE_.setZero(me);
  scratchI_.setZero(mi);
  current_.resize(d);
  trial_.resize(d);
  hessian_.setIdentity(n, n);
  exactHessian_.setZero(n, n);
  shiftedHessian_.setZero(n, n);
  exactModel_ = false;
  qp_.setup(n, me, mi, settings_.qp);
  relaxedQp_.setup(n + 1, me, mi, settings_.qp);
  savedRelaxedActive_.reserve(static_cast<std::size_t>(n + 1));
  qpEqualityValues_.setZero(me);
  qpInequalityLower_.setConstant(mi, -kInfinity);
  qpInequalityUpper_.setZero(mi);
  qpLower_.setZero(n);
  qpUpper_.setZero(n);
  relaxedHessian_.setZero(n + 1, n + 1);
  relaxedGradient_.setZero(n + 1);
  relaxedEqualityValues_.setZero(me);
  relaxedInequalityLower_.setConstant(mi, -kInfinity);
  relaxedInequalityUpper_.setZero(mi);
  relaxedLower_.setZero(n + 1);
  relaxedUpper_.setZero(n + 1);
  relaxedEqualityRows_.setZero(me, n + 1);
  relaxedInequalityRows_.setZero(mi, n + 1);
  historyObjective_.setZero(std::max(settings_.nonmonotoneMemory, 0));
  historyViolation_.setZero(std::max(settings_.nonmonotoneMemory, 0));
  const int memory = std::max(settings_.limitedMemory, 0);
  memoryS_.setZero(n, memory);
  memoryY_.setZero(n, memory);
  result_.x.setZero(n);
  result_.equalityMultipliers.setZero(me);
  result_.inequalityMultipliers.setZero(mi);
  result_.boundMultipliers.setZero(n);
  result_.message.reserve(256);
}

Solver::Evaluated Solver::evaluate(Problem& problem, const Vector& x, Evaluation& out) {
  ++result_.functionEvaluations;
  bool ok = false;
  if (!callCaught("Problem::evaluate", result_.message, [&] { ok = problem.evaluate(x, true, out); }))
    return Evaluated::Threw;
  const int n = dims_.variables, me = dims_.equalities, mi = dims_.inequalities;
  if (out.objectiveGradient.size() != n || out.equalities.size() != me ||
      out.inequalities.size() != mi || out.equalityJacobian.rows() != me ||
      out.inequalityJacobian.rows() != mi ||
      (me > 0 && out.equalityJacobian.cols() != n) ||
      (mi > 0 && out.inequalityJacobian.cols() != n)) {
    result_.message.assign("Problem::evaluate resized its output");
    return Evaluated::Threw;
  }
  if (!ok || !std::isfinite(out.objective) || !finite(out.objectiveGradient) || !finite(out.equalities) ||
      !finite(out.inequalities) || !finite(out.equalityJacobian) || !finite(out.inequalityJacobian))
    return Evaluated::Failed;
  return Evaluated::Ok;
}

double Solver::violation(const Evaluation& e) const {
  return e.equalities.cwiseAbs().sum() + e.inequalities.cwiseMax(0.0).sum();
}

double Solver::linearizedViolation(const Evaluation& e, const Vector& step) {
  scratchE_ = e.equalities;
  scratchE_.noalias() += e.equalityJacobian * step;
  scratchI_ = e.inequalities;
  scratchI_.noalias() += e.inequalityJacobian * step;
  return scratchE_.cwiseAbs().sum() + scratchI_.cwiseMax(0.0).sum();
}

// The QP subproblem at `e`:  min 1/2 d'Bd + grad f'd  s.t.  J_E d = -c_E,
// J_I d <= -c_I, lower - x <= d <= upper - x. With `secondOrder`, the constraint
// values are those at the trial point minus J d (second-order correction, Nocedal
// & Wright 18.51). If the linearisation is inconsistent, Powell's relaxation
// (1978): violated rows scaled by theta in [0, 1], with rho/2 (1-theta)^2 added.
const QpResult* Solver::solveSubproblem(const Evaluation& e, bool secondOrder,
                                        const Evaluation* trial, bool& relaxed,
                                        double& relaxation) {
  relaxed = false;
  relaxation = 1.0;
  // In restoration the linearisation is mostly still inconsistent, and proving a
  // regular QP infeasible costs about as much as solving the relaxed one (a quarter
  // of sit_glass's time went there). So the relaxed QP comes first; only when it
  // keeps (almost) all of the constraints, theta ~ 1, is the regular one tried. An
  // infeasible regular solve leaves the QP's warm start untouched, so skipping it
  // changes nothing else.
  qpLower_ = lower_ - x_;
  qpUpper_ = upper_ - x_;
  const QpResult* relaxedFirst = nullptr;
  const bool relaxedWarm = relaxedWarm_;
  if (!secondOrder && restoring_) {
    relaxedQp_.saveWarmStart(savedRelaxedActive_);
    relaxedFirst = solveRelaxed(e, relaxation);
    if (relaxedFirst->status == QpStatus::Solved && relaxation < kRegularRelaxation) {
      relaxed = true;
      return relaxedFirst;
    }
  }
  if (secondOrder) {
    qpEqualityValues_ = -trial->equalities;
    qpEqualityValues_.noalias() += e.equalityJacobian * step_;
    qpInequalityUpper_ = -trial->inequalities;
    qpInequalityUpper_.noalias() += e.inequalityJacobian * step_;
  } else {
    qpEqualityValues_ = -e.equalities;
    qpInequalityUpper_ = -e.inequalities;
  }
  const QpProblem problem{model(),           e.objectiveGradient, e.equalityJacobian,
                          qpEqualityValues_,  e.inequalityJacobian, qpInequalityLower_,
                          qpInequalityUpper_, qpLower_,             qpUpper_};
  // A correction keeps the model and the Jacobians of the QP just solved.
  const QpResult& regular = secondOrder ? qp_.resolve(problem, qpWarm_) : qp_.solve(problem, qpWarm_);
  result_.qpIterations += regular.iterations;
  if (regular.status == QpStatus::Solved) {
    qpWarm_ = true;
    relaxation = 1.0;
    if (relaxedFirst) {  // as if the relaxed QP had not been solved
      relaxedQp_.restoreWarmStart(savedRelaxedActive_);
      relaxedWarm_ = relaxedWarm;
    }
    return &regular;
  }
  if (regular.status != QpStatus::Infeasible || secondOrder) return &regular;
  relaxed = true;
  // The relaxed QP that the plain rule would solve now, from the same warm start:
  // the one solved first (relaxedQp_'s result, still in place), failed or not.
  if (relaxedFirst) return relaxedFirst;
  return solveRelaxed(e, relaxation);
}

// Powell's relaxed subproblem in (d, theta) at `e`, with the bounds of the last
// regular set-up (qpLower_, qpUpper_).
const QpResult* Solver::solveRelaxed(const Evaluation& e, double& relaxation) {
  const int n = dims_.variables;
  const double rho = 1e6 * std::max(1.0, model().diagonal().maxCoeff());
  relaxedHessian_.topLeftCorner(n, n) = model();
  relaxedHessian_(n, n) = rho;
  relaxedGradient_.head(n) = e.objectiveGradient;
  relaxedGradient_[n] = -rho;
  relaxedEqualityRows_.leftCols(n) = e.equalityJacobian;
  // (Not on an empty matrix: a column of no rows is an offset from a null pointer.)
  if (dims_.equalities > 0) relaxedEqualityRows_.col(n) = e.equalities;
  relaxedEqualityValues_.setZero();
  relaxedInequalityRows_.leftCols(n) = e.inequalityJacobian;
  for (int i = 0; i < dims_.inequalities; ++i) {
    const bool violated = e.inequalities[i] > 0.0;
    relaxedInequalityRows_(i, n) = violated ? e.inequalities[i] : 0.0;
    relaxedInequalityUpper_[i] = violated ? 0.0 : -e.inequalities[i];
  }
  relaxedLower_.head(n) = qpLower_;
  relaxedUpper_.head(n) = qpUpper_;
  relaxedLower_[n] = 0.0;
  relaxedUpper_[n] = 1.0;
  const QpProblem relaxedProblem{relaxedHessian_,         relaxedGradient_,
                                 relaxedEqualityRows_,    relaxedEqualityValues_,
                                 relaxedInequalityRows_,  relaxedInequalityLower_,
                                 relaxedInequalityUpper_, relaxedLower_,
                                 relaxedUpper_};
  // Restoration steps follow each other: the previous relaxed active set is the
  // best guess for the next one.
  const QpResult& r = relaxedQp_.solve(relaxedProblem, relaxedWarm_);
  relaxedWarm_ = r.status == QpStatus::Solved;
  result_.qpIterations += r.iterations;
  relaxation = r.status == QpStatus::Solved ? std::clamp(r.x[n], 0.0, 1.0) : 0.0;
  return &r;
}

// v += scale J' lambda over the rows with a nonzero multiplier only: most of the
// posture generator's inequality rows are inactive, and this keeps their cost out
// of every iteration.
void Solver::addActiveRows(const RowMatrix& jacobian, const Vector& multipliers, double scale, Vector& v) {
  for (Eigen::Index i = 0; i < multipliers.size(); ++i)
    if (multipliers[i] != 0.0) v.noalias() += (scale * multipliers[i]) * jacobian.row(i).transpose();
}

void Solver::measureKkt(const Evaluation& e, const QpResult& qp) {
  const int n = dims_.variables;
  result_.equalityMultipliers = qp.equalityMultipliers;
  result_.inequalityMultipliers = qp.inequalityMultipliers;
  result_.boundMultipliers = qp.boundMultipliers.head(n);
  bs_ = e.objectiveGradient + result_.boundMultipliers;
  bs_.noalias() += e.equalityJacobian.transpose() * result_.equalityMultipliers;
  addActiveRows(e.inequalityJacobian, result_.inequalityMultipliers, 1.0, bs_);
  const double scale = std::max(1.0, maxAbs(e.objectiveGradient));
  result_.stationarity = maxAbs(bs_) / scale;
  result_.feasibility = std::max(maxAbs(e.equalities),
                                 dims_.inequalities ? std::max(0.0, e.inequalities.maxCoeff()) : 0.0);
  double complementarity = 0.0;
  for (int i = 0; i < dims_.inequalities; ++i)
    complementarity = std::max(complementarity,
                               std::abs(result_.inequalityMultipliers[i] * e.inequalities[i]));
  for (int k = 0; k < n; ++k) {
    const double z = result_.boundMultipliers[k];
    const double gap = z > 0.0 ? upper_[k] - x_[k] : x_[k] - lower_[k];
    if (z != 0.0 && std::isfinite(gap)) complementarity = std::max(complementarity, std::abs(z) * gap);
  }
  result_.complementarity = complementarity / scale;
}

void Solver::initialModel(double scale) {
  hessian_.setZero();
  for (Eigen::Index k = 0; k < hessian_.rows(); ++k)
    hessian_(k, k) = knownCurvature_[k] > 0.0 ? knownCurvature_[k] : scale;
}

void Solver::resetHessian(double scale) {
  initialModel(scale);
  memoryCount_ = memoryNext_ = 0;
  memoryScale_ = scale;
  hessianScaled_ = false;
}

void Solver::rebuildLimitedMemory() {
  initialModel(memoryScale_);
  const int memory = static_cast<int>(memoryS_.cols());
  for (int k = 0; k < memoryCount_; ++k) {
    const int slot = (memoryNext_ - memoryCount_ + k + memory) % memory;
    sVec_ = memoryS_.col(slot);
    yVec_ = memoryY_.col(slot);
    dampedBfgsUpdate(hessian_, sVec_, yVec_, bs_);
  }
}

// y = grad L(x+, lambda) - grad L(x, lambda) with the newest multipliers.
void Solver::updateHessian(const Evaluation& from, const Evaluation& to) {
  sVec_ = trialX_ - x_;
  yVec_ = to.objectiveGradient - from.objectiveGradient;
  yVec_.noalias() += to.equalityJacobian.transpose() * result_.equalityMultipliers;
  yVec_.noalias() -= from.equalityJacobian.transpose() * result_.equalityMultipliers;
  addActiveRows(to.inequalityJacobian, result_.inequalityMultipliers, 1.0, yVec_);
  addActiveRows(from.inequalityJacobian, result_.inequalityMultipliers, -1.0, yVec_);
  const double sy = sVec_.dot(yVec_);
  if (!hessianScaled_ && sy > 0.0) {
    // Shanno-Phua initial scaling before the first update.
    memoryScale_ = std::clamp(yVec_.squaredNorm() / sy, 1e-6, 1e6);
    initialModel(memoryScale_);
    hessianScaled_ = true;
  }
  if (settings_.limitedMemory > 0) {
    const int memory = static_cast<int>(memoryS_.cols());
    memoryS_.col(memoryNext_) = sVec_;
    memoryY_.col(memoryNext_) = yVec_;
    memoryNext_ = (memoryNext_ + 1) % memory;
    memoryCount_ = std::min(memoryCount_ + 1, memory);
    rebuildLimitedMemory();
  } else if (!dampedBfgsUpdate(hessian_, sVec_, yVec_, bs_)) {
    resetHessian(memoryScale_);
  }
}

// The problem's Hessian of L = f + lambdaE' c_E + lambdaI' c_I at x_k, with the
// multipliers of the last regular QP (zero before the first): the Newton-SQP model.
Solver::Evaluated Solver::evaluateHessian(Problem& problem) {
  bool ok = false;
  if (!callCaught("Problem::lagrangianHessian", result_.message, [&] {
        ok = problem.lagrangianHessian(x_, 1.0, result_.equalityMultipliers, result_.inequalityMultipliers,
                                       exactHessian_);
      }))
    return Evaluated::Threw;
  if (!ok || !finite(exactHessian_)) return Evaluated::Failed;
  exactScale_ = std::max(1.0, exactHessian_.cwiseAbs().maxCoeff());
  return Evaluated::Ok;
}

// The QP with the exact Hessian, shifted by delta I (delta relative to exactScale_)
// until the QP's reduced Hessian factorises (HessianShift: IPOPT's inertia
// correction schedule). nullptr when no shift up to Settings::maxHessianShift does:
// the caller then uses the quasi-Newton model for this iteration.
const QpResult* Solver::solveConvexified(const Evaluation& e, bool& relaxed, double& relaxation) {
  exactModel_ = true;
  shiftedHessian_ = exactHessian_;
  double shift = 0.0;
  for (;;) {
    const QpResult* qp = solveSubproblem(e, false, nullptr, relaxed, relaxation);
    if (qp->status != QpStatus::NonConvex) {
      if (qp->status == QpStatus::Solved) {
        shift_.accept(shift);
        result_.hessianShift = std::max(result_.hessianShift, shift);
      }
      return qp;
    }
    shift = shift > 0.0 ? shift_.grow(shift) : shift_.first();
    if (shift > std::min(settings_.maxHessianShift, HessianShift::kMaximum)) return nullptr;
    shiftedHessian_ = exactHessian_;
    shiftedHessian_.diagonal().array() += shift * exactScale_;
  }
}

// A start on a bound is moved inside by IPOPT's rule (Waechter & Biegler 2006,
// eq. 14): min(k max(1, |bound|), k (upper - lower) / 2). A bound active at the start
// is often a symmetry plane of the problem (f and c even in that variable), on which
// derivatives never point off it: HS033 from its standard start stays on x2 = 0 and
// stops at a KKT point that is a saddle.
void Solver::pushInsideBounds() {
  const double k = settings_.boundPush;
  if (!(k > 0.0)) return;
  for (int i = 0; i < x_.size(); ++i) {
    const double span = upper_[i] - lower_[i];
    if (!(span > 0.0)) continue;
    const double half = std::isfinite(span) ? 0.5 * k * span : kInfinity;
    if (std::isfinite(lower_[i]))
      x_[i] = std::max(x_[i], lower_[i] + std::min(k * std::max(1.0, std::abs(lower_[i])), half));
    if (std::isfinite(upper_[i]))
      x_[i] = std::min(x_[i], upper_[i] - std::min(k * std::max(1.0, std::abs(upper_[i])), half));
  }
}

Status Solver::finish(Status status) {
  result_.status = status;
  result_.x = x_;
  result_.objective = current_.objective;
  if (!std::isfinite(result_.objective)) result_.objective = 0.0;
  return status;
}

const Result& Solver::solve(Problem& problem, const Eigen::Ref<const Vector>& x0) {
  const auto start = std::chrono::steady_clock::now();
  const Dimensions d = problem.dimensions();
  if (d.variables != dims_.variables || d.equalities != dims_.equalities ||
      d.inequalities != dims_.inequalities || settings_.limitedMemory != memoryS_.cols() ||
      std::max(settings_.nonmonotoneMemory, 0) != historyObjective_.size())
    setup(d);
  Result& r = result_;
  r.status = Status::NotRun;
  r.iterations = r.functionEvaluations = r.qpIterations = 0;
  r.secondOrderCorrections = r.restorationIterations = 0;
  r.acceptableLevel = false;
  r.secondOrderCorrections = r.restorationIterations = r.exactHessianIterations = 0;
  r.hessianShift = 0.0;
  r.stationarity = r.feasibility = r.complementarity = kInfinity;
  r.message.clear();
  r.equalityMultipliers.setZero();
  r.inequalityMultipliers.setZero();
  r.boundMultipliers.setZero();
  qpWarm_ = relaxedWarm_ = restoring_ = false;
  // A solve depends on its problem and start alone, not on the problems this solver
  // saw before (the planner reuses solvers and needs the same plan on any thread count).
  qp_.forgetAnalysis();
  relaxedQp_.forgetAnalysis();
  shift_.reset();
  exactModel_ = false;
  auto elapsed = [&] {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  problem.bounds(lower_, upper_);
  if (x0.size() != d.variables || !x0.allFinite() || lower_.hasNaN() || upper_.hasNaN() ||
      (lower_.array() > upper_.array()).any()) {
    x_.setZero();
    current_.objective = 0.0;
    r.message.assign("start point or bounds invalid (size, NaN or lower > upper)");
    finish(Status::NumericalFailure);
    elapsed();
    return r;
  }
  const bool exact = settings_.hessian == HessianMode::Exact ||
                     (settings_.hessian == HessianMode::Automatic && problem.hasHessian());
  if (exact && !problem.hasHessian()) {
    x_ = x0.cwiseMax(lower_).cwiseMin(upper_);
    current_.objective = 0.0;
    r.message.assign("Settings::hessian is Exact but the problem has no Hessian");
    finish(Status::NumericalFailure);
    elapsed();
    return r;
  }
  x_ = x0.cwiseMax(lower_).cwiseMin(upper_);  // every iterate honours the bounds
  pushInsideBounds();
  knownCurvature_.setZero();
  if (!callCaught("Problem::knownCurvature", r.message, [&] {
        if (!problem.knownCurvature(knownCurvature_)) knownCurvature_.setZero();
      })) {
    current_.objective = 0.0;
    finish(Status::EvaluationError);
    elapsed();
    return r;
  }
  for (double& curvature : knownCurvature_)
    if (!(curvature > 0.0 && std::isfinite(curvature))) curvature = 0.0;  // unknown, or not a curvature
  resetHessian(1.0);
  if (evaluate(problem, x_, current_) != Evaluated::Ok) {
    if (r.message.empty()) r.message.assign("not evaluable at the start point");
    current_.objective = 0.0;
    finish(Status::EvaluationError);
    elapsed();
    return r;
  }

  double penalty = settings_.initialPenalty;
  historyCount_ = historyNext_ = 0;
  int stalledRestoration = 0;
  bool freshHessian = true;
  bool correctionFailed = false;
  int acceptableStreak = 0;
  double streakObjective = kInfinity;  // the objective at the previous regular iteration
  // Set after an exact-Hessian iteration found no acceptable step: the next
  // attempt uses the quasi-Newton model.
  bool quasiNewtonRetry = false;
  Status status = Status::IterationLimit;
  for (r.iterations = 0; r.iterations < settings_.maxIterations; ++r.iterations) {
    if (stop_.stop_requested()) {
      status = Status::Interrupted;
      break;
    }
    bool relaxed = false;
    double relaxation = 1.0;
    const QpResult* qp = nullptr;
    if (exact && !quasiNewtonRetry) {
      const Evaluated hessian = evaluateHessian(problem);
      if (hessian == Evaluated::Threw) {
        status = Status::EvaluationError;
        break;
      }
      if (hessian == Evaluated::Ok) qp = solveConvexified(current_, relaxed, relaxation);
    }
    const bool usedExact = qp != nullptr && qp->status == QpStatus::Solved;
    quasiNewtonRetry = false;
    if (!usedExact) {
      exactModel_ = false;
      qp = solveSubproblem(current_, false, nullptr, relaxed, relaxation);
    }
    r.exactHessianIterations += usedExact;
    if (qp->status != QpStatus::Solved) {
      if (!freshHessian) {  // a worn model can make the QP fail: retry once from identity
        resetHessian(1.0);
        freshHessian = true;
        qpWarm_ = relaxedWarm_ = false;
        --r.iterations;
        continue;
      }
      r.message.assign("QP subproblem: ").append(toString(qp->status));
      status = Status::NumericalFailure;
      break;
    }
    step_ = qp->x.head(d.variables);
    restoring_ = relaxed;
    const double currentViolation = violation(current_);
    if (!relaxed) {
      measureKkt(current_, *qp);
      if (r.stationarity <= settings_.optimalityTolerance &&
          r.feasibility <= settings_.feasibilityTolerance &&
          r.complementarity <= settings_.complementarityTolerance) {
        status = Status::Converged;
        break;
      }
      const double factor = settings_.acceptableFactor;
      const double f = current_.objective;
      const bool stalled = std::abs(f - streakObjective) <= settings_.acceptableObjectiveChange * std::max(1.0, std::abs(f));
      streakObjective = f;
      const bool acceptable = r.feasibility <= factor * settings_.feasibilityTolerance &&
                              r.stationarity <= factor * settings_.optimalityTolerance &&
                              r.complementarity <= factor * settings_.complementarityTolerance;
      acceptableStreak = acceptable && stalled ? acceptableStreak + 1 : 0;
      if (settings_.acceptableIterations > 0 && acceptableStreak >= settings_.acceptableIterations) {
        r.acceptableLevel = true;
        status = Status::Converged;
        break;
      }
    } else {
      acceptableStreak = 0;
      ++r.restorationIterations;
      r.feasibility = std::max(maxAbs(current_.equalities),
                               d.inequalities ? std::max(0.0, current_.inequalities.maxCoeff()) : 0.0);
      // Powell's relaxation finds no linearised progress: a stationary point of the violation.
      if (relaxation <= 1e-8 && maxAbs(step_) <= 1e-10 * (1.0 + maxAbs(x_))) {
        status = Status::Infeasible;
        break;
      }
    }
    const double stepNorm = maxAbs(step_);
    if (stepNorm <= 1e-14 * (1.0 + maxAbs(x_))) {
      status = r.feasibility <= settings_.feasibilityTolerance ? Status::Converged
                                                               : Status::Infeasible;
      break;
    }

    // l1 merit: phi = f + nu (|c_E|_1 + |max(0, c_I)|_1); its directional derivative
    // along d is at most D = grad f'd + nu (Vlin(d) - V) (Nocedal & Wright 18.29).
    // A solved regular QP satisfies its linearised constraints (to its tolerance):
    // only Powell's relaxed step leaves a linearised violation worth an O(m n) product.
    const double linearViolation = relaxed ? linearizedViolation(current_, step_) : 0.0;
    bs_.noalias() = model() * step_;
    // An exact model is convex on the equalities' null space only; N&W 18.36 counts
    // the curvature term only where it is positive.
    const double curvature = std::max(0.0, step_.dot(bs_));
    const double gradientStep = current_.objectiveGradient.dot(step_);
    // The penalty must exceed the multipliers (exactness) and make the model predict
    // descent (Nocedal & Wright 18.36); above that it decays like Powell's (1978)
    // nu = max(required, (nu + required) / 2), so that one transient multiplier
    // spike far from the solution does not freeze the steps for the rest of the solve.
    double required = settings_.initialPenalty;
    if (!relaxed)
      required = std::max(required, 2.0 * std::max(maxAbs(qp->equalityMultipliers),
                                                    maxAbs(qp->inequalityMultipliers)));
    const double predictedDecrease = currentViolation - linearViolation;
    if (predictedDecrease > 1e-12 * (1.0 + currentViolation))
      required = std::max(required, (gradientStep + 0.5 * curvature) / (0.9 * predictedDecrease));
    penalty = std::max(required, 0.5 * (penalty + required));
    const double meritSlope = gradientStep - penalty * predictedDecrease;
    const double merit = current_.objective + penalty * currentViolation;
    // Nonmonotone reference (Grippo, Lampariello & Lucidi 1986; FSQP's nonmonotone
    // search is of this kind, Zhou & Tits 1993): the largest merit of the last few
    // accepted points, re-priced with today's penalty. Full steps that the Maratos
    // effect makes locally uphill are accepted while the merit keeps falling over a
    // short window.
    double reference = merit;
    for (int j = 0; j < historyCount_; ++j)
      reference = std::max(reference, historyObjective_[j] + penalty * historyViolation_[j]);

    // Backtracking line search with a second-order correction on the full step.
    double alpha = 1.0;
    bool accepted = false;
    int trials = 0, unevaluable = 0;
    // A correction that failed on the previous iteration is skipped on this one:
    // near degenerate points (singular Jacobians) it fails repeatedly and only
    // costs evaluations.
    bool triedCorrection = !settings_.secondOrderCorrection || correctionFailed;
    correctionFailed = false;
    for (int backtrack = 0; backtrack <= settings_.maxBacktracks && !accepted; ++backtrack) {
      trialX_ = (x_ + alpha * step_).cwiseMax(lower_).cwiseMin(upper_);
      const Evaluated outcome = evaluate(problem, trialX_, trial_);
      ++trials;
      unevaluable += outcome == Evaluated::Failed;
      if (outcome == Evaluated::Threw) {
        status = Status::EvaluationError;
        break;
      }
      const double slack = 1e-13 * std::abs(merit);
      if (outcome == Evaluated::Ok) {
        const double trialMerit = trial_.objective + penalty * violation(trial_);
        if (trialMerit <= reference + settings_.armijo * alpha * meritSlope + slack) {
          accepted = true;
          break;
        }
        // Maratos signature: the full step was rejected because the violation grew.
        if (!triedCorrection && alpha == 1.0 && !relaxed &&
            violation(trial_) > currentViolation) {
          triedCorrection = true;
          // Maratos effect: correct the full step for the constraints' curvature.
          socStep_ = step_;
          bool socRelaxed = false;
          double socRelaxation = 1.0;
          const QpResult* soc = solveSubproblem(current_, true, &trial_, socRelaxed, socRelaxation);
          if (soc->status == QpStatus::Solved) {
            ++r.secondOrderCorrections;
            trialX_ = (x_ + soc->x).cwiseMax(lower_).cwiseMin(upper_);
            const Evaluated socOutcome = evaluate(problem, trialX_, trial_);
            if (socOutcome == Evaluated::Threw) {
              status = Status::EvaluationError;
              break;
            }
            if (socOutcome == Evaluated::Ok &&
                trial_.objective + penalty * violation(trial_) <=
                    reference + settings_.armijo * meritSlope + slack) {
              accepted = true;
              break;
            }
          }
          correctionFailed = true;
          step_ = socStep_;
        }
        // Safeguarded quadratic interpolation of the merit along d.
        const double denominator = 2.0 * (trialMerit - merit - alpha * meritSlope);
        double next = denominator > 0.0 ? -meritSlope * alpha * alpha / denominator : 0.5 * alpha;
        alpha = std::clamp(next, 0.1 * alpha, 0.5 * alpha);
      } else {
        alpha *= 0.5;  // not evaluable there: step back
      }
    }
    if (status == Status::EvaluationError) break;
    if (!accepted && unevaluable == trials) {
      r.message.assign("Problem::evaluate failed (false or non-finite) at every trial point");
      status = Status::EvaluationError;
      break;
    }
    if (!accepted) {
      if (usedExact) {  // the Newton model gave no descent: one try with the quasi-Newton one
        quasiNewtonRetry = true;
        continue;
      }
      if (!freshHessian) {
        resetHessian(1.0);
        freshHessian = true;
        continue;
      }
      status = r.feasibility <= settings_.feasibilityTolerance &&
                       r.stationarity <= 1e3 * settings_.optimalityTolerance
                   ? Status::Converged  // at the precision limit of the merit function
                   : Status::NumericalFailure;
      break;
    }

    if (relaxed) {
      const double newViolation = violation(trial_);
      stalledRestoration = newViolation < 0.999 * currentViolation ? 0 : stalledRestoration + 1;
      if (stalledRestoration >= settings_.restorationPatience) {
        status = Status::Infeasible;
        std::swap(current_, trial_);
        x_ = trialX_;
        break;
      }
    } else {
      stalledRestoration = 0;
    }
    // BFGS uses the multipliers measureKkt() took from the regular QP at x (a
    // correction QP has overwritten qp_'s result; relaxed multipliers mix in theta's,
    // so a restoration step keeps the previous estimate). With the exact Hessian
    // this keeps the quasi-Newton model current for the iterations that fall back to it.
    updateHessian(current_, trial_);
    freshHessian = false;
    if (historyObjective_.size() > 0) {
      historyObjective_[historyNext_] = current_.objective;
      historyViolation_[historyNext_] = currentViolation;
      historyNext_ = (historyNext_ + 1) % static_cast<int>(historyObjective_.size());
      historyCount_ = std::min(historyCount_ + 1, static_cast<int>(historyObjective_.size()));
    }
    std::swap(current_, trial_);
    x_ = trialX_;
  }
  if (status == Status::IterationLimit || status == Status::Infeasible) {
    r.feasibility = std::max(maxAbs(current_.equalities),
                             d.inequalities ? std::max(0.0, current_.inequalities.maxCoeff()) : 0.0);
  }
  finish(status);
  elapsed();
  return r;
}

}  // namespace stance::sqp
