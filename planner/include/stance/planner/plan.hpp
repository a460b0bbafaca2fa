#pragma once
/// @file
/// A plan: the sequence of contact sets from the start to the goal with a witness
/// posture each, and the statistics of the search that found it.
#include <string>
#include <vector>

#include "stance/planner/contact.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner {

struct PlanNode {
  int id = 0;      ///< node id in the search tree
  int parent = -1; ///< parent id in the tree, -1 for the root
  ContactSet contacts;  ///< placements = where each robot surface is
  Eigen::VectorXd q;
  Vector3 centerOfMass = Vector3::Zero();
  std::vector<std::vector<Vector3>> vertexForces;  ///< per contact, per polygon vertex (N)
  /// Static torques tau = g(q) - sum J' f of those forces (nv, tangent layout; the
  /// root's entries are the residual wrench, zero in equilibrium), N m or N.
  Eigen::VectorXd torques;
  double potential = 0.0;
};

/// One generated node of the search, for the exploration scatter (paper Fig. 6).
struct ExploredNode {
  Vector3 waist = Vector3::Zero();
  bool kept = false;  ///< false: discarded as too close to an existing node
};

/// Why a search ended.
enum class StopReason {
  NotRun,
  GoalReached,
  NodeLimit,      ///< PlannerSettings::maxNodes nodes generated
  TimeLimit,      ///< PlannerSettings::maxSeconds elapsed
  TreeExhausted,  ///< no node left to expand
  Cancelled,      ///< the caller's stop token (PlanControl::stop)
};
/// "not run", "goal reached", "node limit", "time limit", "tree exhausted", "cancelled"
/// (the plan file's statistics.stop_reason).
const char* toString(StopReason reason);

struct PlanStatistics {
  bool success = false;
  // The nodes end short of the goal: the path to the best node of a search that
  // stopped (PlanControl::partialOnStop).
  bool partial = false;
  StopReason stopReason = StopReason::NotRun;
  int nodesGenerated = 0;   ///< successful posture generations that became tree nodes
  int postureGenerations = 0;  ///< posture generator calls
  int postureSuccesses = 0;
  /// Sons refused for want of a transition posture from their father (one that removes
  /// a contact before it is generated, one that adds a contact after).
  int transitionsRefused = 0;
  /// TransitionCheck::Motion: the steps whose motion the search made (failed ones and
  /// those made again after a repair included), the nodes given another witness for the
  /// motion to them, and the nodes taken out of the search with their subtrees because
  /// the motion to them could not be made.
  int motionSteps = 0;
  int witnessesRepaired = 0;
  int motionRefused = 0;
  int discardedTooClose = 0;
  /// Sons that remove a contact from a set whose remainder is a node already: known
  /// to be too close before any generation, so none is run for them.
  int duplicatesSkipped = 0;
  /// Expansions whose generations had been started speculatively, while the previous
  /// round finished (threads > 1), and the speculative generations run in all
  /// (a miss's are wasted). Neither changes the plan.
  int speculationHits = 0;
  int speculativeGenerations = 0;
  /// Seconds the workers spent in posture generations of the search, summed over the
  /// workers (speculations included): over threads x seconds, how busy the cores were.
  double workerSeconds = 0.0;
  int treeSize = 0;
  double bestPotential = 0.0;
  double seconds = 0.0;
  int threads = 1;
  unsigned seed = 1;
  bool bodyFields = true;
};

struct MotionSample {
  double time = 0.0;      ///< s from the start of the plan
  Eigen::VectorXd q;
  ContactSet contacts;    ///< held here: loaded ones carry the robot, unloaded ones hover or touch
  std::vector<std::vector<Vector3>> vertexForces;  ///< per contact per vertex (N)
  Eigen::VectorXd torques;  ///< static joint torques (nv)
  Vector3 centerOfMass = Vector3::Zero();
  /// A travelling robot surface whose polygon is kept above a height here (-1: none),
  /// and that height (m).
  int swingSurface = -1;
  double swingFloor = 0.0;
};

struct Transition {
  int fromNode = 0, toNode = 0;     ///< indices into Plan::nodes
  bool ok = false;
  std::string failure;              ///< why not, when !ok
  std::vector<MotionSample> samples;  ///< the first is the from-node's witness, the last the to-node's
  /// Bounds measured on the path between samples: the least clearance proven for any
  /// collision pair (m, against its margin-free distance), and the largest drift of a
  /// held contact's reference point off its place along the interpolation (m).
  double provenClearance = 0.0;
  double contactDrift = 0.0;
  int waypointSolves = 0;
};

/// The motion between the nodes of a plan (motion.hpp makes it).
struct Motion {
  std::vector<Transition> transitions;
  bool complete = false;  ///< every transition ok
  double duration = 0.0;  ///< s
  double seconds = 0.0;   ///< wall time spent computing it
};

struct Plan {
  std::string scenario;
  std::vector<PlanNode> nodes;  ///< from the start to the goal (or to the best node: PlanStatistics::partial)
  PlanStatistics statistics;
  std::vector<ExploredNode> exploration;  ///< when PlannerSettings::recordExploration
  Motion motion;  ///< no transitions: not computed
};


}  // namespace stance::planner
