#pragma once
// The sons of a node and the posture generations that decide them (paper section
// II-A: each son adds or removes one contact, and the posture generator, with the
// potential as its criterion, says whether the son's contact set can hold the robot
// and where its new contact goes). One expansion's generations form a Batch, one job
// per son on the search's JobQueue; speculation.hpp starts batches ahead of time.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "stance/kinematics/model.hpp"
#include "stance/planner/posture_generator.hpp"
#include "stance/planner/potential.hpp"
#include "stance/planner/scenario.hpp"
#include "job_queue.hpp"
#include "search_tree.hpp"

namespace stance::planner::detail {

// One expansion's posture generations: the father's sons, each request's result and
// node (made by the job that solved it), and the job tickets that fill them.
struct Batch {
  TreeNode father;
  std::vector<PostureRequest> requests;
  std::vector<PostureResult> results;
  std::vector<std::optional<TreeNode>> sons;
  std::vector<char> refused;  // no transition posture from the father (before or after the solve)
  std::vector<int> tickets;
  int knownDuplicates = 0;  // sons not generated: their contact set is a node already
};

class SonGeneration {
 public:
  // One generator per worker: a generation depends on its request alone (the solver
  // and the collision warm starts restart with every request), so the plan is
  // bit-identical for any thread count, and workspaces are allocated once. Every
  // generation watches `stop`.
  SonGeneration(const Scenario& scenario, const GuidePotential& potential, int workers, std::stop_token stop);

  // A posture generation on `worker`'s generator.
  // Valid until the next generation on that worker.
  const PostureResult& generate(const PostureRequest& request, int worker) {
    return generators_[static_cast<std::size_t>(worker)].generate(request);
  }
  // The root's: the start contacts held where the start posture puts them.
  const PostureRequest& rootRequest() const { return root_; }
  // The tree node a solved request becomes: its contacts fixed where the witness puts
  // them. Its parent is set when it joins the tree.
  TreeNode nodeFrom(const PostureRequest& request, const PostureResult& result) const;

  // Starts one job per son of `father` (son_candidates.hpp) on `queue`. A son that
  // removes a contact keeps the others where they are: when that set is a node of
  // `tree` already (typically the grandfather, after the contact just added is taken
  // away again), it is not generated. Called by one thread at a time.
  std::unique_ptr<Batch> startBatch(const TreeNode& father, bool speculative, SearchTree& tree, JobQueue& queue);

 private:
  // Where a son's generation starts: the father's witness, jittered under a seed.
  Eigen::VectorXd sonStart(const Eigen::VectorXd& father, std::size_t son) const;
  // The job of son `k` of `batch`, on `worker`.
  void generateSon(Batch& batch, std::size_t k, int worker);
  // The transition posture of a son that adds a contact (PlannerSettings::transitions).
  bool touchDownExists(const TreeNode& father, const TreeNode& son, int worker);
  // The transition posture of a son that removes a contact: empty when transitions
  // are not checked; nullopt when there is none.
  std::optional<Eigen::VectorXd> releasePosture(const TreeNode& father, const ContactSet& son, int worker);

  const Scenario& scenario_;
  const GuidePotential& potential_;
  std::vector<PostureGenerator> generators_;  // never moved: Eigen's LLT inside
  PostureRequest root_;
  kinematics::Data data_;  // for startBatch's thread
};

}  // namespace stance::planner::detail
