#include "stance/planner/robot.hpp"

namespace stance::planner {

int Robot::surfaceIndex(const std::string& surfaceName) const {
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].name == surfaceName) return static_cast<int>(i);
  }
  return -1;
}

int Robot::toolIndex(const std::string& toolName) const {
  for (std::size_t i = 0; i < tools.size(); ++i) {
    if (tools[i].name == toolName) return static_cast<int>(i);
  }
  return -1;
}

void computeNormalAngles(Robot& robot) {
  // Within 0.05 rad; paths of up to three rotating joints (a knee and an ankle, a
  // wrist): beyond that the bounds cost more than they prune.
  constexpr double kAccuracy = 0.05;  // rad
  constexpr int kMaxJoints = 3;
  const std::size_t n = robot.surfaces.size();
  robot.normalAngles.assign(n * n, kinematics::AngleRange{});
  for (std::size_t i = 0; i < n; ++i) {
    const kinematics::Frame& fi = robot.model.frames[robot.surfaces[i].frame];
    for (std::size_t j = i + 1; j < n; ++j) {
      const kinematics::Frame& fj = robot.model.frames[robot.surfaces[j].frame];
      const kinematics::AngleRange range =
          kinematics::directionAngleRange(robot.model, fi.body, fi.bodyFromFrame.rotation.col(2), fj.body,
                                          fj.bodyFromFrame.rotation.col(2), kAccuracy, kMaxJoints);
      robot.normalAngles[i * n + j] = robot.normalAngles[j * n + i] = range;
    }
  }
}

}  // namespace stance::planner
