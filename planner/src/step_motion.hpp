#pragma once
// The motion of one step of a plan, alone: the transition planMotion makes (motion.hpp)
// from a node to the next, for the search to make the steps of the plans it finds and
// refuse those it cannot make (TransitionCheck::Motion).
#include <memory>
#include <stop_token>
#include <vector>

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

  // The transition from `from` to `to` (one contact more or less), untimed; `index`
  // numbers its nodes (index, index + 1). Never throws: a failure is its reason.
  Transition make(const PlanNode& from, const PlanNode& to, int index);
  bool possible(const PlanNode& from, const PlanNode& to);  // make(...).ok
  // Once `stop` is requested, the transition under way fails ("interrupted") at its
  // next solver iteration, and later ones at once.
  void setStopToken(std::stop_token stop);

 private:
  const Scenario& scenario_;
  MotionSettings settings_;
  std::unique_ptr<PostureGenerator> generator_;
  std::unique_ptr<SweptClearance> swept_;
};

// The motion made of these transitions (one per consecutive pair of plan nodes): complete
// when every one is ok, timed (MotionSettings' speed limits); `seconds` left 0.
Motion motionOf(const Scenario& scenario, const MotionSettings& settings, std::vector<Transition> transitions);

}  // namespace stance::planner::detail
