#include "stance/planner/contact_planner.hpp"
#include "stance/planner/posture_check.hpp"
#include "step_motion.hpp"
#include "transition_posture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <queue>
#include <random>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/potential.hpp"
#include "job_queue.hpp"
#include "nodes_by_surfaces.hpp"
#include "son_candidates.hpp"
#include "worker_pool.hpp"

namespace stance::planner {

namespace {

struct TreeNode {
  ContactSet contacts;  // every contact fixed at its placement
  Eigen::VectorXd q;
  std::vector<std::vector<Vector3>> forces;
  double potential = 0.0;
  int parent = -1;
  // Out of the search: the motion to it, or to one of its ancestors, could not be made
  // (TransitionCheck::Motion).
  bool dead = false;
};

bool sameSurfaceSet(const ContactSet& a, const ContactSet& b) {
  if (a.size() != b.size()) return false;
  return std::all_of(a.begin(), a.end(), [&](const Contact& c) {
    return std::any_of(b.begin(), b.end(), [&](const Contact& d) { return c.sameSurfaces(d); });
  });
}

// Two nodes with the same contact surfaces whose placements all lie within the
// node distance (metres, and radians of yaw) are the same node for the search.
// `slack` tightens both bounds: a son whose fixed contacts may still move by up to
// the re-check's tolerance is too close whatever its witness, once tooClose with
// that slack holds.
bool tooClose(const ContactSet& a, const ContactSet& b, double distance, double slack = 0.0) {
  if (!sameSurfaceSet(a, b)) return false;
  for (const Contact& c : a) {
    for (const Contact& d : b) {
      if (!c.sameSurfaces(d)) continue;
      const double move = (c.worldFromRobotSurface.translation - d.worldFromRobotSurface.translation).norm();
      const double turn = kinematics::rotationLog(c.worldFromRobotSurface.rotation *
                                                  d.worldFromRobotSurface.rotation.transpose()).norm();
      if (move > distance - slack || turn > 4.0 * distance - slack) return false;
    }
  }
  return true;
}

bool reachedGoal(const Scenario& scenario, const TreeNode& node, const kinematics::Data& data) {
  const EndCondition& end = scenario.end;
  if (!end.goalContacts.empty() && !sameSurfaceSet(end.goalContacts, node.contacts)) return false;
  if (end.frameIndex != kinematics::kNoIndex) {
    const Vector3 p = kinematics::frameTransform(scenario.robot->model, data, end.frameIndex).translation;
    if ((p.array() < end.regionMin.array()).any() || (p.array() > end.regionMax.array()).any()) return false;
  }
  return !end.goalContacts.empty() || end.frameIndex != kinematics::kNoIndex;
}

// How many fathers ahead of the round a guess may go.
constexpr std::size_t kGuessDepth = 16;
// How many speculative batches are kept, finished ones included.
constexpr std::size_t kKeptGuesses = 64;

// The same node: same contacts at the same placements, same posture (bit for bit).
bool sameNode(const TreeNode& a, const TreeNode& b) {
  if (a.contacts.size() != b.contacts.size() || a.q.size() != b.q.size() || a.q != b.q) return false;
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    const Contact& c = a.contacts[i];
    const Contact& d = b.contacts[i];
    if (!c.sameSurfaces(d) || c.worldFromRobotSurface.translation != d.worldFromRobotSurface.translation ||
        c.worldFromRobotSurface.rotation != d.worldFromRobotSurface.rotation) {
      return false;
    }
  }
  return true;
}

// Where a son's generation starts (PlannerSettings::seed): the father's witness, or
// under a seed that witness with its joints jittered. The stream is drawn from the
// seed, the witness's bits and the son's key alone (son_candidates.hpp), so whichever
// thread builds the request (speculation included), and whatever other sons the
// scenario lists, the son gets the same start.
Eigen::VectorXd sonStart(const kinematics::Model& model, const Eigen::VectorXd& father, const PlannerSettings& settings,
                         std::size_t son) {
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

// The tree node a solved request becomes: its contacts fixed where the witness puts
// them. Its parent is set when it joins the tree.
TreeNode nodeFrom(const PostureRequest& request, const PostureResult& result, const GuidePotential& potential) {
  TreeNode son;
  son.contacts = request.contacts;
  for (std::size_t c = 0; c < son.contacts.size(); ++c) {
    son.contacts[c].fixed = true;
    son.contacts[c].worldFromRobotSurface = result.placements[c];
  }
  son.q = result.q;
  son.forces = result.vertexForces;
  son.potential = potential.value(son.q);
  return son;
}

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

using OpenList = std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                                     std::greater<std::pair<double, int>>>;  // (potential, id): smallest first

}  // namespace

Plan planContacts(const Scenario& scenario, const PlanControl& control) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  if (const std::string wrong = scenario.validate(); !wrong.empty())
    throw std::invalid_argument((scenario.path.empty() ? std::string("scenario") : scenario.path) + ": " + wrong);
  const kinematics::Model& model = scenario.robot->model;
  const PlannerSettings& settings = scenario.planner;
  // Every generation of the search (and of its motion) watches `halt`: the caller's
  // stop, or the deadline, interrupts those under way instead of waiting for them.
  std::stop_source halt;
  const std::stop_callback cancelled(control.stop, [&halt] { halt.request_stop(); });
  std::jthread deadline;
  if (settings.maxSeconds < 1e9) {  // else no limit worth a thread
    const auto until = started + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(settings.maxSeconds));
    deadline = std::jthread([&halt, until](std::stop_token finished) {
      std::mutex mutex;
      std::condition_variable_any wake;
      std::unique_lock lock(mutex);
      wake.wait_until(lock, finished, until, [] { return false; });
      if (!finished.stop_requested()) halt.request_stop();
    });
  }
  const GuidePotential potential(model, scenario.guide, scenario.potential);

  // One generator per worker: a generation depends on its request alone (the solver
  // and the collision warm starts restart with every request), so the plan is
  // bit-identical for any thread count, and workspaces are allocated once.
  const int threads = detail::threadCount(settings.threads);
  std::vector<PostureGenerator> generators;
  generators.reserve(static_cast<std::size_t>(threads));  // never moved: Eigen's LLT inside
  for (int w = 0; w < threads; ++w) {
    generators.emplace_back(scenario.scene, scenario.posture);
    generators.back().setStopToken(halt.get_token());
  }
  auto generate = [&](const PostureRequest& request, int worker) { return generators[worker].generate(request); };
  PostureRequest rootRequest;
  rootRequest.contacts = scenario.startContacts;
  rootRequest.tasks = scenario.tasks;
  rootRequest.start = scenario.startPosture;
  // Batches outlive the queue (declared before it): a speculative job still running
  // when the search ends writes into its batch until the queue's destructor joins it.
  // Speculative batches: those of the guessed path, and finished ones kept in case
  // their father is expanded later. A batch with a dropped job is abandoned instead,
  // kept until none of its jobs can run.
  std::vector<std::unique_ptr<Batch>> ahead, abandoned;
  // Each worker first generates the root too, result unused, while this thread does:
  // a thread's first generation is slow (see worker_pool.hpp), and this keeps that
  // off the first round in a process's first plan.
  detail::JobQueue queue(threads, [&](int worker) { generators[worker].generate(rootRequest); });

  Plan plan;
  plan.scenario = scenario.name;
  PlanStatistics& stats = plan.statistics;
  stats.threads = queue.size();
  stats.seed = settings.seed;
  stats.bodyFields = scenario.potential.useBodyFields;

  // The root: the start contacts held where the start posture puts them.
  std::vector<TreeNode> tree;
  // The tree's ids by contact surfaces. Its find() writes a scratch key: used by this
  // thread, and by the idle hook while this thread is inside queue.wait() (never both).
  detail::NodesBySurfaces nodesBySurfaces;
  {
    const PostureRequest& request = rootRequest;
    const PostureResult root = generate(request, 0);
    ++stats.postureGenerations;
    if (root.status == PostureStatus::Interrupted) {
      stats.stopReason = control.stop.stop_requested() ? StopReason::Cancelled : StopReason::TimeLimit;
      stats.seconds = std::chrono::duration<double>(Clock::now() - started).count();
      return plan;
    }
    if (root.status != PostureStatus::Solved) {
      throw std::runtime_error(scenario.path + ": the start posture cannot hold the start contacts (" +
                               std::string(toString(root.status)) + ": " + root.message + ")");
    }
    ++stats.postureSuccesses;
    tree.push_back({request.contacts, root.q, root.vertexForces, potential.value(root.q), -1});
    nodesBySurfaces.add(tree[0].contacts, 0);
  }
  OpenList open;  // ties by id
  open.push({tree[0].potential, 0});
  stats.bestPotential = tree[0].potential;
  int goal = -1;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, tree[0].q);
  if (reachedGoal(scenario, tree[0], data)) goal = 0;

  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  auto isDuplicate = [&](const ContactSet& contacts, double slack) {
    const std::vector<int>& sameSurfaces = nodesBySurfaces.find(contacts);
    return std::any_of(sameSurfaces.begin(), sameSurfaces.end(), [&](int id) {
      return !tree[id].dead && tooClose(tree[id].contacts, contacts, settings.minNodeDistance, slack);
    });
  };
  // A son whose contacts are all fixed (one removed from its father) and whose set
  // is a node already (by `duplicate`) would be discarded whatever its witness.
  auto knownDuplicateBy = [&](const ContactSet& contacts, const auto& duplicate) {
    return std::all_of(contacts.begin(), contacts.end(), [](const Contact& c) { return c.fixed; }) &&
           duplicate(contacts, scenario.posture.checkTolerance);
  };
  auto knownDuplicate = [&](const ContactSet& contacts) { return knownDuplicateBy(contacts, isDuplicate); };
  auto reachesGoal = [&](const TreeNode& node) {
    kinematics::forwardKinematics(model, data, node.q);
    return reachedGoal(scenario, node, data);
  };
  // The transition posture of a son that adds a contact (PlannerSettings::transitions):
  // touching down where the son puts it, the robot on its father's contacts; from the
  // son's witness, else from the father's (as the motion looks for it).
  auto touchDownExists = [&](const TreeNode& father, const TreeNode& son, int worker) {
    if (settings.transitions == TransitionCheck::None) return true;
    PostureRequest request =
        detail::transitionRequest(father.contacts, father.q, son.contacts, son.q, scenario.tasks, 0.0);
    if (generate(request, worker).status == PostureStatus::Solved) return true;
    request.start = father.q;
    return generate(request, worker).status == PostureStatus::Solved;
  };
  // The transition posture of a son that removes a contact (the others fixed where
  // the father holds them): the father's witness with the weight off that contact.
  // Empty when transitions are not checked; nullopt when there is none.
  auto releasePosture = [&](const TreeNode& father, const ContactSet& son,
                            int worker) -> std::optional<Eigen::VectorXd> {
    if (settings.transitions == TransitionCheck::None) return Eigen::VectorXd();
    const PostureRequest request = detail::transitionRequest(father.contacts, father.q, son, father.q, scenario.tasks, 0.0);
    const PostureResult result = generate(request, worker);
    if (result.status != PostureStatus::Solved) return std::nullopt;
    return result.q;
  };
  // One job per son (son_candidates.hpp). A son that removes a contact keeps the
  // others where they are: when that set is a node already (typically the
  // grandfather, after the contact just added is taken away again), it is not
  // generated.
  auto startBatch = [&](const TreeNode& father, bool speculative) {
    auto batch = std::make_unique<Batch>();
    batch->father = father;
    kinematics::forwardKinematics(model, data, father.q);
    for (detail::SonCandidate& son :
         detail::sonCandidates(scenario, father.contacts, data, knownDuplicate, batch->knownDuplicates)) {
      PostureRequest r;
      r.contacts = std::move(son.contacts);
      r.tasks = scenario.tasks;
      r.start = sonStart(model, father.q, settings, son.key);
      r.reference = father.q;
      r.criterion = &potential;
      batch->requests.push_back(std::move(r));
    }
    batch->results.assign(batch->requests.size(), PostureResult{});
    batch->sons.resize(batch->requests.size());
    batch->refused.assign(batch->requests.size(), 0);
    Batch* b = batch.get();
    for (std::size_t k = 0; k < b->requests.size(); ++k) {
      b->tickets.push_back(queue.submit(
          [b, k, &generate, &potential, &touchDownExists, &releasePosture](int worker) {
            try {
              PostureRequest& request = b->requests[k];
              // A son that removes a contact: its transition posture first, from the
              // father's witness (it needs no son witness); without one the son is not
              // generated, with one its generation starts there, so that its witness
              // lies near the motion that reaches it.
              const bool removing = request.contacts.size() < b->father.contacts.size();
              if (removing) {
                const std::optional<Eigen::VectorXd> release = releasePosture(b->father, request.contacts, worker);
                if (!release) {
                  b->refused[k] = 1;
                  return;
                }
                if (release->size() > 0) request.start = *release;
              }
              b->results[k] = generate(request, worker);
              if (b->results[k].status != PostureStatus::Solved) return;
              TreeNode son = nodeFrom(request, b->results[k], potential);
              if (!removing && !touchDownExists(b->father, son, worker)) {
                b->refused[k] = 1;
                return;
              }
              b->sons[k] = std::move(son);
            } catch (const std::exception& e) {
              b->results[k].status = PostureStatus::Failed;
              b->results[k].message = e.what();
            }
          },
          speculative));
    }
    return batch;
  };

  // The search played on from a round whose jobs still running are taken to fail:
  // the finished sons merged by the merge's own rules (in the open list, not
  // duplicates of the tree or of each other), then the best open node expanded,
  // through the speculative batches already finished. Returns the batches on that
  // path; it ends at the first one with jobs not yet started, which it starts when
  // its father has none, or at the goal.
  auto guessPath = [&](const Batch& round, OpenList guessOpen) {
    std::vector<const TreeNode*> guessed;  // nodes beyond the tree: ids tree.size() + i
    auto duplicate = [&](const ContactSet& contacts, double slack) {
      return isDuplicate(contacts, slack) || std::any_of(guessed.begin(), guessed.end(), [&](const TreeNode* n) {
               return tooClose(n->contacts, contacts, settings.minNodeDistance, slack);
             });
    };
    auto merge = [&](const Batch& b) {  // true at the goal
      for (std::size_t k = 0; k < b.requests.size(); ++k) {
        if (!queue.finished(b.tickets[k]) || !b.sons[k]) continue;
        if (knownDuplicateBy(b.requests[k].contacts, duplicate)) continue;  // skipped
        const TreeNode& son = *b.sons[k];
        if (duplicate(son.contacts, 0.0)) continue;
        guessed.push_back(&son);
        guessOpen.push({son.potential, static_cast<int>(tree.size() + guessed.size() - 1)});
        if (reachesGoal(son)) return true;
      }
      return false;
    };
    std::vector<const Batch*> path;
    if (merge(round)) return path;
    while (!guessOpen.empty() && path.size() < kGuessDepth) {
      const auto id = static_cast<std::size_t>(guessOpen.top().second);
      guessOpen.pop();
      if (id < tree.size() && tree[id].dead) continue;
      const TreeNode& father = id < tree.size() ? tree[id] : *guessed[id - tree.size()];
      const auto known = std::find_if(ahead.begin(), ahead.end(),
                                      [&](const std::unique_ptr<Batch>& b) { return sameNode(b->father, father); });
      if (known == ahead.end()) {
        ahead.push_back(startBatch(father, true));
        path.push_back(ahead.back().get());
        break;
      }
      const Batch& b = **known;
      path.push_back(&b);
      if (std::any_of(b.tickets.begin(), b.tickets.end(), [&](int t) { return queue.waiting(t); })) break;
      if (merge(b)) break;
    }
    return path;
  };
  // Drops the jobs not yet started of the speculative batches `which` selects; those
  // that had one become abandoned.
  auto abandonWaiting = [&](const auto& which) {
    for (auto it = ahead.begin(); it != ahead.end();) {
      if (which(it->get()) && queue.drop((*it)->tickets) > 0) {
        abandoned.push_back(std::move(*it));
        it = ahead.erase(it);
      } else {
        ++it;
      }
    }
  };

  // Starts the guessed path's next batch; drops the waiting jobs of those off it.
  auto guessAhead = [&](const Batch& round) {
    const std::vector<const Batch*> path = guessPath(round, open);
    abandonWaiting([&](const Batch* b) { return std::find(path.begin(), path.end(), b) == path.end(); });
  };
  // How the generations of each surface set ended so far (speculation only): on the
  // stairs one sole alone on a tread fails from father after father, each a round of
  // one 3 ms job.
  std::map<std::vector<std::uint64_t>, std::pair<int, int>> outcomes;  // (solved, failed)
  std::vector<std::uint64_t> surfaceKey;
  auto recordOutcome = [&](const ContactSet& contacts, bool solved) {
    detail::surfaceSetKey(contacts, surfaceKey);
    std::pair<int, int>& o = outcomes[surfaceKey];
    ++(solved ? o.first : o.second);
  };
  auto onlyFailed = [&](const ContactSet& contacts) {
    detail::surfaceSetKey(contacts, surfaceKey);
    const auto it = outcomes.find(surfaceKey);
    return it != outcomes.end() && it->second.first == 0;
  };

  // A node as the plan holds it.
  auto planNode = [&](int id) {
    const TreeNode& node = tree[static_cast<std::size_t>(id)];
    PlanNode out;
    out.id = id;
    out.parent = node.parent;
    out.contacts = node.contacts;
    out.q = node.q;
    kinematics::forwardKinematics(model, data, node.q);
    out.centerOfMass = kinematics::centerOfMass(model, data);
    out.vertexForces = node.forces;
    out.torques = staticTorques(scenario.scene, node.contacts, node.forces, node.q);
    out.potential = node.potential;
    return out;
  };
  // TransitionCheck::Motion, lazily (as Lazy PRM checks edges): a node that reaches the
  // goal is taken only once the motion of every step on its path is made. The steps
  // not made yet run in parallel, each once (a step's motion depends on its two nodes
  // alone). A step that cannot be made is repaired where it can be: the son's stance
  // (its contacts where they are) is given another witness, solved from the step's
  // transition posture and drawn to it, and the step is made to that one instead.
  // The son's witness is one posture of its stance among many, and the one its
  // generation found may lie across an obstacle from the father's (a free hand that
  // the solver moved through the table's edge); the one near the transition posture
  // does not. The son's subtree stays (its contacts are unchanged); the steps from it
  // are made again from the new witness. A step that cannot be repaired takes its son
  // and the son's subtree out of the search, which goes on. The search pays for the
  // motion of the paths it proposes only, and that motion is the plan's.
  std::vector<std::unique_ptr<detail::StepMotion>> stepMotions;
  if (settings.transitions == TransitionCheck::Motion) {
    for (int w = 0; w < queue.size(); ++w) {
      stepMotions.push_back(std::make_unique<detail::StepMotion>(scenario));
      stepMotions.back()->setStopToken(halt.get_token());
    }
  }
  struct Step {
    PlanNode from, to;
    Transition made;
    std::optional<PlanNode> witness;  // the son's new witness, when the step was repaired
  };
  // The step from `step.from` to `step.to`, repaired if need be (on one worker).
  auto makeStep = [&](Step& step, int worker) {
    detail::StepMotion& motion = *stepMotions[static_cast<std::size_t>(worker)];
    step.made = motion.make(step.from, step.to, 0);
    if (step.made.ok) return;
    const bool adding = step.to.contacts.size() > step.from.contacts.size();
    PostureRequest key = detail::transitionRequest(step.from.contacts, step.from.q, step.to.contacts, step.to.q,
                                                   scenario.tasks, 0.0);
    // From the father's side of whatever the son's witness went across.
    key.start = step.from.q;
    key.reference = step.from.q;
    PostureResult touching = generate(key, worker);
    if (touching.status != PostureStatus::Solved && adding) {
      key.start = step.to.q;
      key.reference = step.to.q;
      touching = generate(key, worker);
    }
    if (touching.status != PostureStatus::Solved) return;
    PostureRequest again;
    again.contacts = step.to.contacts;
    again.tasks = scenario.tasks;
    again.start = touching.q;
    again.reference = touching.q;
    const PostureResult& r = generate(again, worker);
    if (r.status != PostureStatus::Solved) return;
    PlanNode witness = step.to;
    witness.q = r.q;
    witness.vertexForces = r.vertexForces;
    witness.torques = r.torques;
    Transition made = motion.make(step.from, witness, 0);
    if (!made.ok) return;
    step.made = std::move(made);
    step.witness = std::move(witness);
  };
  std::map<int, Transition> steps;  // by the id of the step's son: made, or failed
  double motionSeconds = 0.0;       // wall time spent making them
  // Takes `id` and its subtree out of the search (a son's id is larger than its father's).
  auto kill = [&](int id) {
    tree[static_cast<std::size_t>(id)].dead = true;
    for (std::size_t i = static_cast<std::size_t>(id) + 1; i < tree.size(); ++i) {
      if (tree[i].parent >= 0 && tree[static_cast<std::size_t>(tree[i].parent)].dead) tree[i].dead = true;
    }
  };
  auto pathTo = [&](int id) {
    std::vector<int> path;
    for (; id >= 0; id = tree[static_cast<std::size_t>(id)].parent) path.push_back(id);
    std::reverse(path.begin(), path.end());
    return path;
  };
  // True when every step to `id` can be made (repairs included); else the first that
  // cannot is killed.
  auto pathMotionMade = [&](int id) {
    if (stepMotions.empty()) return true;
    const auto begin = Clock::now();
    const std::vector<int> path = pathTo(id);
    for (;;) {
      std::vector<Step> jobs;
      jobs.reserve(path.size());  // never moved while the jobs run
      std::vector<std::size_t> at;  // each job's place on the path
      for (std::size_t i = 1; i < path.size(); ++i) {
        if (steps.count(path[i])) continue;
        jobs.push_back({planNode(path[i - 1]), planNode(path[i]), {}, {}});
        at.push_back(i);
      }
      std::vector<int> tickets;
      for (Step& step : jobs) {
        tickets.push_back(queue.submit([&makeStep, &step](int worker) { makeStep(step, worker); }, false));
      }
      queue.wait(tickets, nullptr);
      stats.motionSteps += static_cast<int>(jobs.size());
      // In path order: a step whose father got a new witness in this round was made
      // from the old one, and is made again in the next.
      std::vector<char> rewitnessed(path.size(), 0);
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (rewitnessed[at[j] - 1]) continue;
        steps[path[at[j]]] = std::move(jobs[j].made);
        if (!jobs[j].witness) continue;
        TreeNode& son = tree[static_cast<std::size_t>(path[at[j]])];
        son.q = jobs[j].witness->q;
        son.forces = jobs[j].witness->vertexForces;
        son.potential = potential.value(son.q);
        rewitnessed[at[j]] = 1;
        ++stats.witnessesRepaired;
        for (auto it = steps.begin(); it != steps.end();) {  // the steps from it, made from the old witness
          it = tree[static_cast<std::size_t>(it->first)].parent == path[at[j]] ? steps.erase(it) : std::next(it);
        }
      }
      bool missing = false;
      for (std::size_t i = 1; i < path.size() && !missing; ++i) {
        const auto made = steps.find(path[i]);
        if (made == steps.end()) {
          missing = true;
        } else if (!made->second.ok) {
          ++stats.motionRefused;
          kill(path[i]);
          motionSeconds += std::chrono::duration<double>(Clock::now() - begin).count();
          return false;
        }
      }
      if (!missing) break;
    }
    motionSeconds += std::chrono::duration<double>(Clock::now() - begin).count();
    return true;
  };

  while (goal < 0) {
    if (open.empty()) {
      stats.stopReason = StopReason::TreeExhausted;
      break;
    }
    if (stats.nodesGenerated >= settings.maxNodes) {
      stats.stopReason = StopReason::NodeLimit;
      break;
    }
    if (control.stop.stop_requested()) {
      stats.stopReason = StopReason::Cancelled;
      break;
    }
    if (halt.stop_requested() || elapsed() >= settings.maxSeconds) {
      stats.stopReason = StopReason::TimeLimit;
      break;
    }
    const int fatherId = open.top().second;
    open.pop();
    const TreeNode father = tree[fatherId];
    if (father.dead) continue;

    std::unique_ptr<Batch> batch;
    const auto hit = std::find_if(ahead.begin(), ahead.end(),
                                  [&](const std::unique_ptr<Batch>& b) { return sameNode(b->father, father); });
    if (hit != ahead.end()) {
      batch = std::move(*hit);  // started while an earlier round finished
      ahead.erase(hit);
      for (int ticket : batch->tickets) queue.promote(ticket);
      ++stats.speculationHits;
    } else {
      // A miss: the guessed path was wrong from its start. Its jobs not yet started
      // go; batches already finished stay, in case their father comes up later.
      abandonWaiting([](const Batch*) { return true; });
      batch = startBatch(father, false);
    }
    while (ahead.size() > kKeptGuesses) {  // the oldest guesses go
      queue.drop(ahead.front()->tickets);
      abandoned.push_back(std::move(ahead.front()));
      ahead.erase(ahead.begin());
    }
    // A missed speculation's storage goes once no job of it can still run.
    abandoned.erase(std::remove_if(abandoned.begin(), abandoned.end(),
                                   [&](const std::unique_ptr<Batch>& b) {
                                     return std::all_of(b->tickets.begin(), b->tickets.end(),
                                                        [&](int t) { return queue.settled(t); });
                                   }),
                    abandoned.end());
    // When a worker runs out of jobs, it starts on the sons of the node most likely to
    // be expanded next: the search is played on as if every job still running failed
    // (guessPath), through the batches already finished, up to the first father whose
    // sons have jobs not yet started, or none yet. Not before a son of the round has
    // finished: a guess from the open list alone is mostly wrong in a chain-shaped
    // search, whose sons mostly hold; unless every son's surface set has only ever
    // failed (then at once). Not once every son has finished either: the merge comes
    // next and the calling thread starts the next round at once. As jobs finish the
    // guess may change: the waiting jobs of batches off the new path are dropped.
    if (queue.size() > 1 && std::all_of(batch->requests.begin(), batch->requests.end(), [&](const PostureRequest& r) {
          return onlyFailed(r.contacts);
        })) {
      guessAhead(*batch);
    }
    queue.wait(batch->tickets, [&] {
      if (queue.size() < 2) return;
      const auto finished = std::count_if(batch->tickets.begin(), batch->tickets.end(),
                                          [&](int t) { return queue.finished(t); });
      if (finished == 0 || finished == static_cast<long>(batch->tickets.size())) return;
      guessAhead(*batch);
    });
    const std::vector<PostureRequest>& requests = batch->requests;
    // A speculative batch was made with fewer nodes in the tree: its sons that are
    // known duplicates by now are skipped as if never generated, so the statistics do
    // not depend on the thread count either. (A removal son cannot duplicate a son of
    // its own round: their surface sets differ.)
    std::vector<char> skipped(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) skipped[k] = knownDuplicate(requests[k].contacts);
    const int skips = static_cast<int>(std::count(skipped.begin(), skipped.end(), 1));
    stats.duplicatesSkipped += batch->knownDuplicates + skips;
    stats.postureGenerations += static_cast<int>(requests.size()) - skips;

    // Merge in request order: identical for any number of threads.
    for (std::size_t k = 0; k < requests.size() && goal < 0 && !tree[fatherId].dead; ++k) {
      if (skipped[k]) continue;
      recordOutcome(requests[k].contacts, batch->sons[k].has_value());
      if (batch->refused[k]) {  // no transition posture
        if (batch->results[k].status == PostureStatus::Solved) ++stats.postureSuccesses;
        ++stats.transitionsRefused;
        continue;
      }
      if (!batch->sons[k]) continue;  // not solved, or not reachable
      ++stats.postureSuccesses;
      TreeNode son = std::move(*batch->sons[k]);
      son.parent = fatherId;
      const bool duplicate = isDuplicate(son.contacts, 0.0);
      if (settings.recordExploration) plan.exploration.push_back({son.q.head<3>(), !duplicate});
      if (duplicate) {
        ++stats.discardedTooClose;
        continue;
      }
      tree.push_back(std::move(son));
      ++stats.nodesGenerated;
      const int id = static_cast<int>(tree.size() - 1);
      nodesBySurfaces.add(tree[id].contacts, id);
      stats.bestPotential = std::min(stats.bestPotential, tree[id].potential);
      open.push({tree[id].potential, id});
      // (A repair may give the goal node another witness: the goal is tested again.)
      if (reachesGoal(tree[id]) && pathMotionMade(id) && reachesGoal(tree[id])) goal = id;
    }
    if (control.progress) {
      control.progress({stats.nodesGenerated, static_cast<int>(tree.size()), stats.postureGenerations, stats.bestPotential,
                elapsed()});
    }
  }
  stats.treeSize = static_cast<int>(tree.size());
  stats.speculativeGenerations = queue.speculativeRuns();
  stats.workerSeconds = queue.busySeconds();
  stats.seconds = elapsed();
  if (goal >= 0) {
    stats.success = true;
    stats.stopReason = StopReason::GoalReached;
    const std::vector<int> path = pathTo(goal);
    for (int id : path) plan.nodes.push_back(planNode(id));
    if (!stepMotions.empty()) {
      std::vector<Transition> transitions;
      for (std::size_t i = 1; i < path.size(); ++i) {
        transitions.push_back(std::move(steps.at(path[i])));
        transitions.back().fromNode = static_cast<int>(i - 1);
        transitions.back().toNode = static_cast<int>(i);
      }
      plan.motion = detail::motionOf(scenario, MotionSettings{}, std::move(transitions));
      plan.motion.seconds = motionSeconds;
    }
  }
  return plan;
}

}  // namespace stance::planner
