#include "constrained_connect.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "swept_clearance.hpp"

namespace stance::planner::detail {

namespace {

struct TreeNode {
  MotionSample sample;
  int parent = -1;
};

std::uint64_t hashOf(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a over the words
  for (const Eigen::VectorXd* v : {&a, &b}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, &(*v)[i], sizeof bits);
      hash = (hash ^ bits) * 0x100000001b3ULL;
    }
  }
  return hash;
}

class Connector {
 public:
  Connector(const Scenario& scenario, PostureGenerator& generator, const SweptClearance& swept,
            const ContactSet& contacts, const std::vector<int>& sampled,
            const std::vector<std::pair<Index, int>>& resting, const ConnectSettings& settings)
      : scenario_(scenario),
        model_(scenario.robot->model),
        generator_(generator),
        swept_(swept),
        contacts_(contacts),
        sampled_(sampled),
        resting_(resting),
        settings_(settings) {}

  std::optional<ConnectResult> run(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    random_.seed(hashOf(from, to));
    trees_[0].push_back({endSample(from), -1});
    trees_[1].push_back({endSample(to), -1});
    if (swept_.maxTravel(from, to) <= settings_.maxTravel && proven(from, to)) return ConnectResult{{}, solves_};
    for (int side = 0; solves_ < settings_.maxSolves; side = 1 - side) {
      const int added = extend(side, randomConfiguration());
      if (added < 0) continue;
      // The other tree grown greedily towards the new node until they meet.
      const Eigen::VectorXd& target = trees_[side][static_cast<std::size_t>(added)].sample.q;
      for (int last = nearest(1 - side, target); solves_ < settings_.maxSolves;) {
        const Eigen::VectorXd& q = trees_[1 - side][static_cast<std::size_t>(last)].sample.q;
        if (swept_.maxTravel(q, target) <= settings_.maxTravel && proven(q, target)) {
          return path(side, added, last);
        }
        last = extend(1 - side, target, last);
        if (last < 0) break;
      }
    }
    return std::nullopt;
  }

 private:
  MotionSample endSample(const Eigen::VectorXd& q) const {
    MotionSample s;
    s.q = q;
    s.contacts = contacts_;
    return s;
  }

  // Near the straight line between the ends: a point of it drawn uniformly, each
  // sampled coordinate moved by a normal offset of `spread` (clamped to its limits).
  // A detour round an obstacle lies near that line; configurations drawn over the
  // whole joint ranges (30 and more dimensions) leave the trees wandering apart.
  Eigen::VectorXd randomConfiguration() {
    Eigen::VectorXd q(model_.nq);
    kinematics::interpolate(model_, trees_[0].front().sample.q, trees_[1].front().sample.q, unit(), q);
    for (int i : sampled_) {
      // Box-Muller from two draws of the stream (the same on every platform).
      const double u1 = 1.0 - unit(), u2 = unit();
      const double normal = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
      q[i] = std::clamp(q[i] + settings_.spread * normal, model_.lowerLimit[i], model_.upperLimit[i]);
    }
    return q;
  }

  double unit() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }  // [0, 1)

  double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    double d = 0.0;
    for (int i : sampled_) d += (a[i] - b[i]) * (a[i] - b[i]);
    return d;
  }

  int nearest(int side, const Eigen::VectorXd& q) const {
    int best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < trees_[side].size(); ++k) {
      const double d = distance(trees_[side][k].sample.q, q);
      if (d < bestDistance) {
        bestDistance = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  // One step of tree `side` from node `from` (its nearest to `towards` when -1)
  // towards `towards`, projected on the manifold and proven clear: the new node's
  // index, or -1.
  int extend(int side, const Eigen::VectorXd& towards, int from = -1) {
    if (from < 0) from = nearest(side, towards);
    const Eigen::VectorXd near = trees_[side][static_cast<std::size_t>(from)].sample.q;
    Eigen::VectorXd step = near;
    double largest = 0.0;
    for (int i : sampled_) largest = std::max(largest, std::abs(towards[i] - near[i]));
    if (largest < 1e-9) return -1;
    double share = std::min(1.0, settings_.jointStep / largest);
    for (int halvings = 0;; ++halvings) {
      kinematics::interpolate(model_, near, towards, share, step);  // the root too: the trees must meet in it
      if (swept_.maxTravel(near, step) <= settings_.maxTravel || halvings == 6) break;
      share *= 0.5;
    }
    PostureRequest request;
    request.contacts = contacts_;
    request.tasks = scenario_.tasks;
    request.start = near;
    request.reference = step;
    ++solves_;
    const PostureResult& r = generator_.generate(request);
    if (r.status != PostureStatus::Solved) return -1;
    // A projection that does not get on, or one whose segment is not clear.
    const double travel = swept_.maxTravel(near, r.q);
    if (travel < kLeastTravel || travel > 2.0 * settings_.maxTravel || !proven(near, r.q)) return -1;
    MotionSample s = endSample(r.q);
    s.vertexForces = r.vertexForces;
    s.torques = r.torques;
    trees_[side].push_back({std::move(s), from});
    return static_cast<int>(trees_[side].size()) - 1;
  }

  bool proven(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    return swept_.provenClearance(a, b, resting_, settings_.maxSubdivisions).proven;
  }

  // The path through node `a` of tree `side` and node `b` of the other, from the
  // first end to the second, ends left out, then shortened.
  ConnectResult path(int side, int a, int b) {
    std::vector<MotionSample> first, second;  // tree 0's branch, tree 1's branch
    const int nodeFirst = side == 0 ? a : b, nodeSecond = side == 0 ? b : a;
    for (int k = nodeFirst; k > 0; k = trees_[0][static_cast<std::size_t>(k)].parent) {
      first.push_back(trees_[0][static_cast<std::size_t>(k)].sample);
    }
    std::reverse(first.begin(), first.end());
    for (int k = nodeSecond; k > 0; k = trees_[1][static_cast<std::size_t>(k)].parent) {
      second.push_back(trees_[1][static_cast<std::size_t>(k)].sample);
    }
    std::vector<MotionSample> all;
    all.push_back(trees_[0].front().sample);
    all.insert(all.end(), first.begin(), first.end());
    all.insert(all.end(), second.begin(), second.end());
    all.push_back(trees_[1].front().sample);
    // Shortcuts: from each kept node, the farthest later one a proven segment reaches.
    std::vector<MotionSample> kept{all.front()};
    for (std::size_t i = 0; i + 1 < all.size();) {
      std::size_t j = all.size() - 1;
      for (; j > i + 1; --j) {
        if (swept_.maxTravel(all[i].q, all[j].q) <= settings_.maxTravel && proven(all[i].q, all[j].q)) break;
      }
      kept.push_back(all[j]);
      i = j;
    }
    ConnectResult result;
    result.samples.assign(kept.begin() + 1, kept.end() - 1);
    result.solves = solves_;
    return result;
  }

  static constexpr double kLeastTravel = 1e-3;  // m, of any point

  const Scenario& scenario_;
  const kinematics::Model& model_;
  PostureGenerator& generator_;
  const SweptClearance& swept_;
  const ContactSet& contacts_;
  const std::vector<int>& sampled_;
  const std::vector<std::pair<Index, int>>& resting_;
  const ConnectSettings& settings_;
  std::vector<TreeNode> trees_[2];
  std::mt19937_64 random_;
  int solves_ = 0;
};

}  // namespace

std::optional<ConnectResult> connectPostures(const Scenario& scenario, PostureGenerator& generator,
                                             const SweptClearance& swept, const ContactSet& contacts,
                                             const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                             const std::vector<int>& sampled,
                                             const std::vector<std::pair<Index, int>>& resting,
                                             const ConnectSettings& settings) {
  if (sampled.empty()) return std::nullopt;
  Connector connector(scenario, generator, swept, contacts, sampled, resting, settings);
  return connector.run(from, to);
}

}  // namespace stance::planner::detail
