#pragma once
// The motion of one step of a plan, alone: whether a son can be reached from its
// father by the motion planMotion would make (motion.hpp), for the search to refuse
// the steps it cannot make (TransitionCheck::Motion).
#include <memory>

#include "stance/planner/motion.hpp"
#include "stance/planner/posture_generator.hpp"

namespace stance::planner::detail {

class SweptClearance;

// The posture settings of the motion's waypoints: the scenario's model with the
// general solver effort.
PostureSettings waypointPostureSettings(const Scenario& scenario);

class StepMotion {
 public:
  StepMotion(const Scenario& scenario, const MotionSettings& settings = {});
  ~StepMotion();
  StepMotion(const StepMotion&) = delete;
  StepMotion& operator=(const StepMotion&) = delete;

  // True when the motion from `from` to `to` (one contact more or less) can be made.
  bool possible(const PlanNode& from, const PlanNode& to);

 private:
  const Scenario& scenario_;
  MotionSettings settings_;
  std::unique_ptr<PostureGenerator> generator_;
  std::unique_ptr<SweptClearance> swept_;
};

}  // namespace stance::planner::detail
