#include "posture_instances.hpp"

#include <ctime>
#include <random>

#include "posture_problem.hpp"

namespace stance::bench {
namespace {

// Per-solve times are the thread's CPU time: the machine is shared, and wall time
// would count other processes' turns on the core.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Eigen::VectorXd perturbed(const kinematics::Model& model, const Eigen::VectorXd& q, std::mt19937_64& random) {
  std::normal_distribution<double> joint(0.0, 0.05), position(0.0, 0.02), angle(0.0, 0.03);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  for (int i = 0; i < 3; ++i) v[i] = position(random);
  for (int i = 3; i < 6; ++i) v[i] = angle(random);
  for (int i = 6; i < model.nv; ++i) v[i] = joint(random);
  Eigen::VectorXd out(model.nq);
  kinematics::integrate(model, q, v, out);
  kinematics::clampToLimits(model, out);
  return out;
}

// The re-check of the generator, applied to any solver's x.
bool accepted(planner::PostureProblem& problem, const planner::Scene& scene, const planner::PostureSettings& settings,
              const planner::PostureRequest& request, const sqp::Vector& x) {
  if (x.size() != problem.dimensions().variables || !x.allFinite()) return false;
  const kinematics::Model& model = scene.robot->model;
  planner::PostureCheckInput check{&scene, &settings, request.contacts, {}, request.tasks, Eigen::VectorXd(model.nq)};
  problem.configuration(x, check.q);
  problem.vertexForces(x, check.vertexForces);
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, check.q);
  for (planner::Contact& c : check.contacts) {
    if (!c.fixed) c.worldFromRobotSurface = kinematics::frameTransform(model, data, scene.robot->surfaces[c.robotSurface].frame);
  }
  return planner::checkPosture(check).maximum() <= settings.checkTolerance;
}

}  // namespace

std::vector<PostureInstance> makePostureInstances(const planner::Scene& scene, int perturbations, unsigned seed) {
  using namespace stance::testing;
  const std::vector<CatalogueEntry> catalogue = postureCatalogue();
  planner::PostureGenerator generator(scene);
  std::mt19937_64 random(seed);
  std::vector<PostureInstance> instances;
  for (const CatalogueEntry& entry : catalogue) {
    const std::optional<planner::PostureRequest> request = entryRequest(generator, scene, entry, catalogue);
    if (!request) continue;  // a transition whose parent is not solved: reported by the tests
    for (int k = 0; k < perturbations; ++k) {
      PostureInstance instance{entry.name, entry.feasible, !entry.parent.empty(), k, *request};
      instance.request.start = perturbed(scene.robot->model, request->start, random);
      instances.push_back(std::move(instance));
    }
  }
  return instances;
}

PostureAttempt solveWithGenerator(planner::PostureGenerator& generator, const PostureInstance& instance) {
  const double begin = threadSeconds();
  const planner::PostureResult& result = generator.generate(instance.request);
  const double seconds = threadSeconds() - begin;
  const bool solved = result.status == planner::PostureStatus::Solved;
  return {solved, seconds, result.solve.iterations, solved ? std::string() : result.message + "; worst: " + result.violations.worst};
}

PostureAttempt solveWithPeer(SolverAdapter& peer, planner::PostureProblem& problem, const planner::Scene& scene,
                             const planner::PostureSettings& settings, const PostureInstance& instance) {
  const double begin = threadSeconds();
  std::string message;
  PostureAttempt attempt;
  if (!problem.configure(instance.request, message)) return attempt;
  sqp::Vector x0(problem.dimensions().variables);
  problem.initialPoint(x0);
  problem.setCollisionsEnabled(true);
  SolveOutcome outcome = peer.solve(problem, x0);
  attempt.iterations = outcome.iterations;
  attempt.solved = accepted(problem, scene, settings, instance.request, outcome.x);
  if (!attempt.solved && settings.stagedRetry) {
    problem.setCollisionsEnabled(false);
    const SolveOutcome relaxed = peer.solve(problem, x0);
    problem.setCollisionsEnabled(true);
    attempt.iterations += relaxed.iterations;
    if (relaxed.x.size() == x0.size() && relaxed.x.allFinite()) {
      outcome = peer.solve(problem, relaxed.x);
      attempt.iterations += outcome.iterations;
      attempt.solved = accepted(problem, scene, settings, instance.request, outcome.x);
    }
  }
  attempt.seconds = threadSeconds() - begin;
  return attempt;
}

}  // namespace stance::bench
