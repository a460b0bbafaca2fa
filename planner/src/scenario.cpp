// A scenario's own checks: what the loader enforces for a file, for a scenario built
// in code (named by the file's fields, so that one vocabulary serves both).
#include <cmath>
#include <string>

#include "stance/planner/scenario.hpp"

namespace stance::planner {

const char* toString(TransitionCheck check) {
  switch (check) {
    case TransitionCheck::None: return "none";
    case TransitionCheck::KeyPostures: return "key_postures";
    case TransitionCheck::Motion: return "motion";
  }
  return "?";
}

namespace {

bool finiteAtLeastZero(double v) { return std::isfinite(v) && v >= 0.0; }

// "" when q is a configuration of the model (size, finite values), else what is wrong.
std::string configurationProblem(const kinematics::Model& model, const Eigen::VectorXd& q, const std::string& field) {
  if (q.size() != model.nq) {
    return field + ": expected " + std::to_string(model.nq) + " values (the robot's configuration), got " +
           std::to_string(q.size());
  }
  if (!q.allFinite()) return field + ": expected finite values";
  return "";
}

std::string contactProblem(const Robot& robot, const Environment& environment, const Contact& c,
                           const std::string& field) {
  if (c.robotSurface < 0 || c.robotSurface >= static_cast<int>(robot.surfaces.size()))
    return field + ": robot surface index " + std::to_string(c.robotSurface) + " out of range";
  if (c.environmentSurface < 0 || c.environmentSurface >= static_cast<int>(environment.surfaces().size()))
    return field + ": environment surface index " + std::to_string(c.environmentSurface) + " out of range";
  return "";
}

}  // namespace

std::string PotentialSettings::validate() const {
  if (!finiteAtLeastZero(progressGain)) return "potential.k must be a finite number >= 0";
  if (!finiteAtLeastZero(alpha)) return "potential.alpha must be a finite number >= 0";
  for (std::size_t i = 0; i < bodyFields.size(); ++i) {
    const std::string field = "potential.body_fields[" + std::to_string(i) + "]";
    if (!finiteAtLeastZero(bodyFields[i].lambda)) return field + ".lambda must be a finite number >= 0";
    if (!finiteAtLeastZero(bodyFields[i].progressGain)) return field + ".k must be a finite number >= 0";
  }
  return "";
}

std::string PlannerSettings::validate() const {
  if (maxNodes < 1) return "limits.max_nodes must be >= 1";
  // Infinity: no time limit (the node limit, the goal or a stop ends the search).
  if (!(maxSeconds > 0.0)) return "limits.max_seconds must be > 0 (s; infinity: no limit)";
  if (!finiteAtLeastZero(startJitter)) return "limits.start_jitter must be a finite number >= 0";
  if (threads < 0) return "limits.threads must be >= 0 (0: every core)";
  if (!finiteAtLeastZero(minNodeDistance)) return "limits.min_node_distance must be a finite number >= 0";
  return "";
}

std::string Scenario::validate() const {
  if (!robot) return "robot: none loaded";
  if (std::string wrong = planner.validate(); !wrong.empty()) return wrong;
  if (std::string wrong = potential.validate(); !wrong.empty()) return wrong;
  if (std::string wrong = posture.validate(); !wrong.empty()) return "posture." + wrong;
  const kinematics::Model& model = robot->model;
  if (std::string wrong = configurationProblem(model, startPosture, "start.posture"); !wrong.empty()) return wrong;
  if (startContacts.empty()) return "start_contacts: expected at least one contact";
  for (std::size_t i = 0; i < startContacts.size(); ++i) {
    const std::string field = "start_contacts[" + std::to_string(i) + "]";
    if (std::string wrong = contactProblem(*robot, scene.environment, startContacts[i], field); !wrong.empty())
      return wrong;
  }
  if (guide.empty()) return "guide: expected at least one key posture";
  for (std::size_t i = 0; i < guide.size(); ++i) {
    if (std::string wrong = configurationProblem(model, guide[i], "guide[" + std::to_string(i) + "]"); !wrong.empty())
      return wrong;
  }
  for (std::size_t i = 0; i < potential.bodyFields.size(); ++i) {
    if (potential.bodyFields[i].frameIndex < 0 || potential.bodyFields[i].frameIndex >= static_cast<int>(model.frames.size()))
      return "potential.body_fields[" + std::to_string(i) + "].frame: frame index out of range";
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Contact c;
    c.robotSurface = candidates[i].robotSurface;
    c.environmentSurface = candidates[i].environmentSurface;
    if (std::string wrong = contactProblem(*robot, scene.environment, c, "candidates[" + std::to_string(i) + "]");
        !wrong.empty())
      return wrong;
  }
  for (std::size_t i = 0; i < notAlone.size(); ++i) {
    if (notAlone[i] < 0 || notAlone[i] >= static_cast<int>(robot->surfaces.size()))
      return "candidates.not_alone[" + std::to_string(i) + "]: robot surface index out of range";
  }
  for (std::size_t i = 0; i < end.goalContacts.size(); ++i) {
    const std::string field = "goal.contacts[" + std::to_string(i) + "]";
    if (std::string wrong = contactProblem(*robot, scene.environment, end.goalContacts[i], field); !wrong.empty())
      return wrong;
  }
  if (!end.frame.empty() && (end.frameIndex < 0 || end.frameIndex >= static_cast<int>(model.frames.size()))) return "goal.frame: frame index out of range";
  if (!(end.regionMin.array() <= end.regionMax.array()).all())
    return "goal.region: expected min <= max on every axis";
  return "";
}

}  // namespace stance::planner
