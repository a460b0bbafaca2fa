#include "stance/planner/contact_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <thread>

#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/potential.hpp"
#include "worker_pool.hpp"

namespace stance::planner {
namespace {

// Robot surfaces farther than this from an environment surface are not tried on it.
constexpr double kReach = 1.2;
// Two nodes with the same contact surfaces whose placements all lie within the
// node distance (metres, and radians of yaw) are the same node for the search.
struct TreeNode {
  ContactSet contacts;  // every contact fixed at its placement
  Eigen::VectorXd q;
  std::vector<std::vector<Vector3>> forces;
  double potential = 0.0;
  int parent = -1;
};

bool sameSurfaceSet(const ContactSet& a, const ContactSet& b) {
  if (a.size() != b.size()) return false;
  return std::all_of(a.begin(), a.end(), [&](const Contact& c) {
    return std::any_of(b.begin(), b.end(), [&](const Contact& d) { return c.sameSurfaces(d); });
  });
}

bool tooClose(const ContactSet& a, const ContactSet& b, double distance) {
  if (!sameSurfaceSet(a, b)) return false;
  for (const Contact& c : a) {
    for (const Contact& d : b) {
      if (!c.sameSurfaces(d)) continue;
      const double move = (c.worldFromRobotSurface.translation - d.worldFromRobotSurface.translation).norm();
      const double turn = kinematics::rotationLog(c.worldFromRobotSurface.rotation *
                                                  d.worldFromRobotSurface.rotation.transpose()).norm();
      if (move > distance || turn > 4.0 * distance) return false;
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

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

Plan planContacts(const Scenario& scenario, const ProgressCallback& progress) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const Robot& robot = *scenario.robot;
  const kinematics::Model& model = robot.model;
  const Environment& environment = scenario.scene.environment;
  const PlannerSettings& settings = scenario.planner;
  const GuidePotential potential(model, scenario.guide, scenario.potential);

  detail::WorkerPool pool(threadCount(settings.threads));
  // One generator per worker: a generation depends on its request alone (the solver
  // and the collision warm starts restart with every request), so the plan is
  // bit-identical for any thread count, and workspaces are allocated once.
  std::vector<PostureGenerator> generators;
  generators.reserve(static_cast<std::size_t>(pool.size()));  // never moved: Eigen's LLT inside
  for (int w = 0; w < pool.size(); ++w) generators.emplace_back(scenario.scene, scenario.posture);
  auto generate = [&](const PostureRequest& request, int worker) { return generators[worker].generate(request); };

  Plan plan;
  plan.scenario = scenario.name;
  PlanStatistics& stats = plan.statistics;
  stats.threads = pool.size();
  stats.seed = settings.seed;
  stats.bodyFields = scenario.potential.useBodyFields;

  // The root: the start contacts held where the start posture puts them.
  std::vector<TreeNode> tree;
  {
    PostureRequest request;
    request.contacts = scenario.startContacts;
    request.tasks = scenario.tasks;
    request.start = scenario.startPosture;
    const PostureResult root = generate(request, 0);
    ++stats.postureGenerations;
    if (root.status != PostureStatus::Solved) {
      throw std::runtime_error(scenario.path + ": the start posture cannot hold the start contacts (" +
                               std::string(toString(root.status)) + ": " + root.message + ")");
    }
    ++stats.postureSuccesses;
    tree.push_back({request.contacts, root.q, root.vertexForces, potential.value(root.q), -1});
  }
  using Entry = std::pair<double, int>;  // (potential, node id): smallest first, ties by id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({tree[0].potential, 0});
  stats.bestPotential = tree[0].potential;
  int goal = -1;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, tree[0].q);
  if (reachedGoal(scenario, tree[0], data)) goal = 0;

  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  std::vector<PostureRequest> requests;
  std::vector<PostureResult> results;
  while (goal < 0) {
    if (open.empty()) {
      stats.stopReason = "tree exhausted";
      break;
    }
    if (stats.nodesGenerated >= settings.maxNodes) {
      stats.stopReason = "node limit";
      break;
    }
    if (elapsed() >= settings.maxSeconds) {
      stats.stopReason = "time limit";
      break;
    }
    const int fatherId = open.top().second;
    open.pop();
    const TreeNode father = tree[fatherId];

    // Sons: remove one contact, or add one free contact (reachable surfaces only).
    requests.clear();
    auto request = [&](ContactSet contacts) {
      PostureRequest r;
      r.contacts = std::move(contacts);
      r.tasks = scenario.tasks;
      r.start = father.q;
      r.reference = father.q;
      r.criterion = &potential;
      requests.push_back(std::move(r));
    };
    if (father.contacts.size() > 1) {
      for (std::size_t i = 0; i < father.contacts.size(); ++i) {
        ContactSet fewer = father.contacts;
        fewer.erase(fewer.begin() + static_cast<long>(i));
        request(std::move(fewer));
      }
    }
    kinematics::forwardKinematics(model, data, father.q);
    for (int rs : scenario.candidateRobotSurfaces) {
      if (std::any_of(father.contacts.begin(), father.contacts.end(),
                      [&](const Contact& c) { return c.robotSurface == rs; })) {
        continue;
      }
      const Vector3 at = kinematics::frameTransform(model, data, robot.surfaces[rs].frame).translation;
      for (int es : scenario.candidateEnvironmentSurfaces) {
        if (environment.surfaces()[es].distanceTo(at) > kReach) continue;
        ContactSet more = father.contacts;
        Contact added;
        added.robotSurface = rs;
        added.environmentSurface = es;
        more.push_back(added);
        request(std::move(more));
      }
    }

    results.assign(requests.size(), PostureResult{});
    pool.run(static_cast<int>(requests.size()), [&](int index, int worker) {
      try {
        results[index] = generate(requests[index], worker);
      } catch (const std::exception& e) {
        results[index].status = PostureStatus::Failed;
        results[index].message = e.what();
      }
    });
    stats.postureGenerations += static_cast<int>(requests.size());

    // Merge in request order: identical for any number of threads.
    for (std::size_t k = 0; k < requests.size() && goal < 0; ++k) {
      const PostureResult& result = results[k];
      if (result.status != PostureStatus::Solved) continue;
      ++stats.postureSuccesses;
      TreeNode son;
      son.contacts = requests[k].contacts;
      for (std::size_t c = 0; c < son.contacts.size(); ++c) {
        son.contacts[c].fixed = true;
        son.contacts[c].worldFromRobotSurface = result.placements[c];
      }
      son.q = result.q;
      son.forces = result.vertexForces;
      son.potential = potential.value(son.q);
      son.parent = fatherId;
      const bool duplicate = std::any_of(tree.begin(), tree.end(), [&](const TreeNode& node) {
        return tooClose(node.contacts, son.contacts, settings.minNodeDistance);
      });
      if (settings.recordExploration) plan.exploration.push_back({son.q.head<3>(), !duplicate});
      if (duplicate) {
        ++stats.discardedTooClose;
        continue;
      }
      tree.push_back(std::move(son));
      ++stats.nodesGenerated;
      const int id = static_cast<int>(tree.size() - 1);
      stats.bestPotential = std::min(stats.bestPotential, tree[id].potential);
      open.push({tree[id].potential, id});
      kinematics::forwardKinematics(model, data, tree[id].q);
      if (reachedGoal(scenario, tree[id], data)) goal = id;
    }
    if (progress) {
      progress({stats.nodesGenerated, static_cast<int>(tree.size()), stats.postureGenerations, stats.bestPotential,
                elapsed()});
    }
  }
  stats.treeSize = static_cast<int>(tree.size());
  stats.seconds = elapsed();
  if (goal >= 0) {
    stats.success = true;
    stats.stopReason = "goal reached";
    std::vector<int> path;
    for (int id = goal; id >= 0; id = tree[id].parent) path.push_back(id);
    std::reverse(path.begin(), path.end());
    for (int id : path) {
      const TreeNode& node = tree[id];
      PlanNode out;
      out.id = id;
      out.parent = node.parent;
      out.contacts = node.contacts;
      out.q = node.q;
      kinematics::forwardKinematics(model, data, node.q);
      out.centerOfMass = kinematics::centerOfMass(model, data);
      out.vertexForces = node.forces;
      out.potential = node.potential;
      plan.nodes.push_back(std::move(out));
    }
  }
  return plan;
}

}  // namespace stance::planner
