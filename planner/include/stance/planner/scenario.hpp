#pragma once
/// @file
/// A planning scenario (scenarios/*.yaml): robot, environment, start, guide
/// trajectory T, tasks, potential parameters, end condition and limits.
/// Format: scenarios/README.md. Loading errors name the file, line and field.
#include <memory>
#include <string>
#include <vector>

#include "stance/planner/contact.hpp"
#include "stance/planner/posture_generator.hpp"
#include "stance/planner/scene.hpp"
#include "stance/planner/task.hpp"

namespace stance::planner {

/// Per-body field f_Ti of eq. 12: a frame's path along T, weight lambda_i.
struct BodyField {
  std::string frame;
  Index frameIndex = 0;
  double lambda = 1.0;
  double progressGain = 1.0;  ///< k_i
};

struct PotentialSettings {
  double progressGain = 1.0;  ///< k of eq. 11
  double alpha = 1.0;         ///< weight of f_T in eq. 12
  std::vector<BodyField> bodyFields;
  bool useBodyFields = true;  ///< false: the ablation (--no-body-fields)
  std::string validate() const;  ///< "" or what is wrong, naming the scenario file's field
};

struct EndCondition {
  /// Reached when the node's contact set equals goalContacts (when not empty) and
  /// the frame's origin lies in the box [regionMin, regionMax] (when a frame is set).
  ContactSet goalContacts;
  std::string frame;
  Index frameIndex = kinematics::kNoIndex;
  Vector3 regionMin = Vector3::Constant(-kinematics::kInfinity);
  Vector3 regionMax = Vector3::Constant(kinematics::kInfinity);
};

enum class TransitionCheck { None, KeyPostures, Motion };
const char* toString(TransitionCheck check);  ///< "none", "key_postures", "motion"

struct PlannerSettings {
  int maxNodes = 5000;           ///< nodes generated (successful posture generations)
  double maxSeconds = 120.0;
  /// 0: every son's generation starts from its father's witness. S > 0: from that
  /// witness with each joint moved by a pseudo-random offset within +-startJitter
  /// (radians, or metres for a prismatic joint), drawn from S, the father's posture
  /// and what the son changes: another search of the same scenario, still the same for
  /// any thread count. (The search itself makes no random choice.)
  unsigned seed = 0;
  double startJitter = 0.02;
  int threads = 0;               ///< 0: all cores
  double minNodeDistance = 0.05; ///< sons closer than this (config distance) to a node are discarded
  bool recordExploration = false;  ///< keep every generated waist position (Fig. 6)
  /// What the search must show of each step (limits.check_transitions).
  /// KeyPostures: a son joins the tree only with its transition posture
  /// (transition_posture.hpp; the moving contact touching, the robot balanced on the
  /// contacts it keeps), one more solve per solved son; a plan is then made of steps a
  /// robot can start and finish, and its motion (motion.hpp) fails only where no path
  /// between the key postures is found. Motion, the default: besides, a node is taken
  /// as the goal only once the whole motion of every step to it (motion.hpp: waypoints,
  /// every segment proven clear) is made, lazily, as Lazy PRM checks edges: the steps of
  /// the path proposed, each made once; a step that cannot be made is repaired by
  /// another witness of the son's stance near the transition posture, else the son and
  /// its subtree leave the search, which goes on. The plan comes with its motion,
  /// complete, at the cost of the motion alone where no step fails (which `stance plan`
  /// computes anyway); where steps fail early in a long plan, their subtrees are lost
  /// and the search grows them again (KeyPostures then plans faster, the motion left
  /// incomplete where it fails). None: the paper's search (the sons' witnesses alone).
  TransitionCheck transitions = TransitionCheck::Motion;
  std::string validate() const;  ///< "" or what is wrong, naming the scenario file's field
};

/// A contact the planner may add: this robot surface on this environment surface.
struct CandidateContact {
  int robotSurface = -1;
  int environmentSurface = -1;
};

struct Scenario {
  std::string name;
  std::string path;
  std::string description;
  std::unique_ptr<Robot> robot;  ///< stable address: the scene points to it
  Scene scene;
  Eigen::VectorXd startPosture;
  ContactSet startContacts;
  std::vector<Eigen::VectorXd> guide;  ///< key postures of T (the first is usually the start)
  std::vector<std::shared_ptr<const Task>> tasks;
  /// Contacts the planner may create, in the order a node's sons are made: the file's
  /// pairs, or its robot surfaces x environment surfaces (robot surface major).
  std::vector<CandidateContact> candidates;
  /// Robot surfaces (indices) that never hold the robot by themselves: a son whose
  /// contacts are all among them is not tried (a humanoid on one palm is statically
  /// balanced in the paper's model, which has no joint torques, but not on a real robot;
  /// the default model's torque limits bound that, at the cost of a generation).
  std::vector<int> notAlone;
  PotentialSettings potential;
  EndCondition end;
  PlannerSettings planner;
  PostureSettings posture = PostureSettings::forPlanning();

  /// "" or what is wrong with a scenario built in code (the loader's checks, without
  /// its line numbers): the settings, the start posture and guide (sizes, finite
  /// values), candidate and not_alone indices.
  std::string validate() const;
};


}  // namespace stance::planner
