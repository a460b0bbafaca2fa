#pragma once
/// @file
/// A planning problem built in code: the Scenario a scenario file gives (the file is
/// one way to build it; loadScenario), from a robot, an environment, a start and a
/// goal. What is left out takes the file format's defaults (scenarios/README.md): the
/// guide T is the start alone, every robot surface may touch every environment
/// surface, no tasks, the default potential and limits.
///
///   Environment env;
///   env.addFloor("floor");
///   Scenario s = ScenarioBuilder(formats::loadRobot("robots/hrp2c/hrp2c.stance.yaml"), std::move(env), "step")
///                    .start(q, {{"r_sole", "floor"}, {"l_sole", "floor"}})
///                    .goalRegion("waist", {0.4, -1, 0}, {10, 1, 2})
///                    .build();
///   const Plan plan = planContacts(s);
///
/// Names that are not the robot's or the environment's, a start posture that does not
/// hold its contacts, or settings out of range throw std::invalid_argument naming
/// what is wrong.
#include <string>
#include <utility>
#include <vector>

#include "stance/planner/scenario.hpp"

namespace stance::planner {

/// (robot surface, environment surface), by name.
using SurfacePair = std::pair<std::string, std::string>;

class ScenarioBuilder {
 public:
  ScenarioBuilder(Robot robot, Environment environment, std::string name = "scenario");

  /// The start posture and the contacts it holds, fixed where it puts them (each robot
  /// surface within 5 mm of its environment surface's plane and polygon, normals
  /// opposed within 0.05 rad).
  ScenarioBuilder& start(const Eigen::VectorXd& q, const std::vector<SurfacePair>& contacts);
  /// The key postures of the guide trajectory T (paper eq. 11); default: the start.
  ScenarioBuilder& guide(std::vector<Eigen::VectorXd> keyPostures);
  /// The goal: this contact set (placements free), and/or a frame's origin in a box.
  ScenarioBuilder& goalContacts(const std::vector<SurfacePair>& contacts);
  ScenarioBuilder& goalRegion(const std::string& frame, const Vector3& min, const Vector3& max);
  /// The contacts the planner may make: every pair of these lists (empty: every
  /// surface), or exactly these pairs.
  ScenarioBuilder& candidates(const std::vector<std::string>& robotSurfaces,
                              const std::vector<std::string>& environmentSurfaces);
  ScenarioBuilder& candidatePairs(const std::vector<SurfacePair>& pairs);
  /// Robot surfaces that never hold the robot by themselves.
  ScenarioBuilder& notAlone(const std::vector<std::string>& robotSurfaces);
  ScenarioBuilder& task(std::shared_ptr<const Task> task);
  /// A per-body field of eq. 12 on this frame's path along T.
  ScenarioBuilder& bodyField(const std::string& frame, double lambda = 1.0, double progressGain = 1.0);

  /// The settings, to change in place (validated by build()).
  PlannerSettings& planner() { return scenario_.planner; }
  PotentialSettings& potential() { return scenario_.potential; }
  PostureSettings& posture() { return scenario_.posture; }
  const Robot& robot() const { return *scenario_.robot; }
  const Environment& environment() const { return scenario_.scene.environment; }

  /// The scenario, checked (Scenario::validate). The builder is spent.
  Scenario build();

 private:
  int robotSurface(const std::string& name, const std::string& field) const;
  int environmentSurface(const std::string& name, const std::string& field) const;
  Index frame(const std::string& name, const std::string& field) const;

  Scenario scenario_;
  bool started_ = false, candidatesGiven_ = false, guideGiven_ = false;
};

}  // namespace stance::planner
