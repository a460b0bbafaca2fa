#include "son_generation.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "son_candidates.hpp"
#include "transition_posture.hpp"

namespace stance::planner::detail {

SonGeneration::SonGeneration(const Scenario& scenario, const GuidePotential& potential, int workers,
                             std::stop_token stop)
    : scenario_(scenario), potential_(potential), data_(scenario.robot->model) {
  generators_.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) {
    generators_.emplace_back(scenario.scene, scenario.posture);
    generators_.back().setStopToken(stop);
  }
  root_.contacts = scenario.startContacts;
  root_.tasks = scenario.tasks;
  root_.start = scenario.startPosture;
}

TreeNode SonGeneration::nodeFrom(const PostureRequest& request, const PostureResult& result) const {
  TreeNode son;
  son.contacts = request.contacts;
  for (std::size_t c = 0; c < son.contacts.size(); ++c) {
    son.contacts[c].fixed = true;
    son.contacts[c].worldFromRobotSurface = result.placements[c];
  }
  son.q = result.q;
  son.forces = result.vertexForces;
  son.potential = potential_.value(son.q);
  return son;
}

// Under a seed (PlannerSettings::seed) the father's witness with its joints jittered.
// The stream is drawn from the seed, the witness's bits and the son's key alone
// (son_candidates.hpp), so whichever thread builds the request (speculation
// included), and whatever other sons the scenario lists, the son gets the same start.
Eigen::VectorXd SonGeneration::sonStart(const Eigen::VectorXd& father, std::size_t son) const {
  const PlannerSettings& settings = scenario_.planner;
  const kinematics::Model& model = scenario_.robot->model;
  if (settings.seed == 0 || settings.startJitter <= 0.0) return father;
  std::uint64_t hash = 0xcbf29ce484222325ULL ^ settings.seed;  // FNV-1a over the words
  for (Eigen::Index i = 0; i < father.size(); ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &father[i], sizeof bits);
    hash = (hash ^ bits) * 0x100000001b3ULL;
  }
  std::mt19937_64 random(hash ^ (0x9e3779b97f4a7c15ULL * (son + 1)));
  Eigen::VectorXd start = father;
  for (int i = model.hasFreeFlyer() ? 7 : 0; i < model.nq; ++i) {
    const double unit = static_cast<double>(random() >> 11) * 0x1.0p-53;  // [0, 1), the same on every platform
    start[i] = std::clamp(father[i] + settings.startJitter * (2.0 * unit - 1.0), model.lowerLimit[i],
                          model.upperLimit[i]);
  }
  return start;
}

// Touching down where the son puts the new contact, the robot on its father's
// contacts; from the son's witness, else from the father's (as the motion looks for it).
bool SonGeneration::touchDownExists(const TreeNode& father, const TreeNode& son, int worker) {
  if (scenario_.planner.transitions == TransitionCheck::None) return true;
  PostureRequest request = transitionRequest(father.contacts, father.q, son.contacts, son.q, scenario_.tasks, 0.0);
  if (generate(request, worker).status == PostureStatus::Solved) return true;
  request.start = father.q;
  return generate(request, worker).status == PostureStatus::Solved;
}

// The others fixed where the father holds them: the father's witness with the weight
// off that contact.
std::optional<Eigen::VectorXd> SonGeneration::releasePosture(const TreeNode& father, const ContactSet& son,
                                                             int worker) {
  if (scenario_.planner.transitions == TransitionCheck::None) return Eigen::VectorXd();
  const PostureRequest request = transitionRequest(father.contacts, father.q, son, father.q, scenario_.tasks, 0.0);
  const PostureResult result = generate(request, worker);
  if (result.status != PostureStatus::Solved) return std::nullopt;
  return result.q;
}

void SonGeneration::generateSon(Batch& b, std::size_t k, int worker) {
  try {
    PostureRequest& request = b.requests[k];
    // A son that removes a contact: its transition posture first, from the father's
    // witness (it needs no son witness); without one the son is not generated, with
    // one its generation starts there, so that its witness lies near the motion that
    // reaches it.
    const bool removing = request.contacts.size() < b.father.contacts.size();
    if (removing) {
      const std::optional<Eigen::VectorXd> release = releasePosture(b.father, request.contacts, worker);
      if (!release) {
        b.refused[k] = 1;
        return;
      }
      if (release->size() > 0) request.start = *release;
    }
    b.results[k] = generate(request, worker);
    if (b.results[k].status != PostureStatus::Solved) return;
    TreeNode son = nodeFrom(request, b.results[k]);
    if (!removing && !touchDownExists(b.father, son, worker)) {
      b.refused[k] = 1;
      return;
    }
    b.sons[k] = std::move(son);
  } catch (const std::exception& e) {
    b.results[k].status = PostureStatus::Failed;
    b.results[k].message = e.what();
  }
}

std::unique_ptr<Batch> SonGeneration::startBatch(const TreeNode& father, bool speculative, SearchTree& tree,
                                                 JobQueue& queue) {
  auto batch = std::make_unique<Batch>();
  batch->father = father;
  kinematics::forwardKinematics(scenario_.robot->model, data_, father.q);
  const auto knownDuplicate = [&tree](const ContactSet& contacts) { return tree.knownDuplicate(contacts); };
  for (SonCandidate& son : sonCandidates(scenario_, father.contacts, data_, knownDuplicate, batch->knownDuplicates)) {
    PostureRequest r;
    r.contacts = std::move(son.contacts);
    r.tasks = scenario_.tasks;
    r.start = sonStart(father.q, son.key);
    r.reference = father.q;
    r.criterion = &potential_;
    batch->requests.push_back(std::move(r));
  }
  batch->results.assign(batch->requests.size(), PostureResult{});
  batch->sons.resize(batch->requests.size());
  batch->refused.assign(batch->requests.size(), 0);
  Batch* b = batch.get();
  for (std::size_t k = 0; k < b->requests.size(); ++k) {
    b->tickets.push_back(queue.submit([this, b, k](int worker) { generateSon(*b, k, worker); }, speculative));
  }
  return batch;
}

}  // namespace stance::planner::detail
