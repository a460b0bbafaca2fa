#pragma once
// The posture benchmark's instances: every catalogue entry
// (tests/planner/posture_catalogue.hpp) from several perturbed starts, and one
// solve routine per solver that judges success identically for all of them: the
// returned x must pass the posture generator's independent re-check
// (checkPosture, tolerance PostureSettings::checkTolerance).
#include <string>
#include <vector>

#include "posture_catalogue.hpp"
#include "solver_adapter.hpp"

namespace stance::bench {

struct PostureInstance {
  std::string entry;     // catalogue entry name
  bool feasible = true;
  bool transition = false;  // planner-shaped: parent's posture, one contact added
  int perturbation = 0;     // which of the entry's perturbed starts
  planner::PostureRequest request;
};

// `perturbations` starts per entry: the entry's start (a transition: its parent's
// witness posture) with joints moved by N(0, 0.05 rad) inside their limits and the
// root by N(0, 0.02 m) and N(0, 0.03 rad). Deterministic for a seed.
std::vector<PostureInstance> makePostureInstances(const planner::Scene& scene, int perturbations, unsigned seed);

struct PostureAttempt {
  bool solved = false;
  double seconds = 0.0;  // thread CPU time
  int iterations = 0;
  std::string failure;  // why a feasible instance was not solved (the generator's message)
};

// The posture generator (stance SQP, with its staged retry).
PostureAttempt solveWithGenerator(planner::PostureGenerator& generator, const PostureInstance& instance);

// A peer on the same PostureProblem, with the same staged retry as the generator:
// direct solve; if it fails, without collision rows and then with them from there.
PostureAttempt solveWithPeer(SolverAdapter& peer, planner::PostureProblem& problem, const planner::Scene& scene,
                             const planner::PostureSettings& settings, const PostureInstance& instance);

}  // namespace stance::bench
