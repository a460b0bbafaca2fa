#include "son_candidates.hpp"

#include <algorithm>

#include "stance/kinematics/kinematics.hpp"

namespace stance::planner::detail {
namespace {
// Robot surfaces farther than this from an environment surface are not tried on it.
constexpr double kReach = 1.2;
}  // namespace

std::size_t sonKey(int robotSurface, int addedOnEnvironmentSurface) {
  return static_cast<std::size_t>(robotSurface) << 32 | static_cast<std::size_t>(addedOnEnvironmentSurface + 1);
}

std::vector<SonCandidate> sonCandidates(const Scenario& scenario, const ContactSet& father,
                                        const kinematics::Data& data,
                                        const std::function<bool(const ContactSet&)>& leaveOut, int& leftOut) {
  std::vector<SonCandidate> sons;
  leftOut = 0;
  auto alone = [&](const ContactSet& contacts) {
    return std::all_of(contacts.begin(), contacts.end(), [&](const Contact& c) {
      return std::find(scenario.notAlone.begin(), scenario.notAlone.end(), c.robotSurface) != scenario.notAlone.end();
    });
  };
  if (father.size() > 1) {
    for (std::size_t i = 0; i < father.size(); ++i) {
      ContactSet fewer = father;
      fewer.erase(fewer.begin() + static_cast<long>(i));
      if (alone(fewer)) continue;
      if (leaveOut && leaveOut(fewer)) {
        ++leftOut;
        continue;
      }
      sons.push_back({std::move(fewer), sonKey(father[i].robotSurface)});
    }
  }
  const Robot& robot = *scenario.robot;
  const auto& surfaces = scenario.scene.environment.surfaces();
  for (const CandidateContact& candidate : scenario.candidates) {
    const int rs = candidate.robotSurface;
    if (std::any_of(father.begin(), father.end(), [&](const Contact& c) { return c.robotSurface == rs; })) continue;
    const Vector3 at = kinematics::frameTransform(robot.model, data, robot.surfaces[rs].frame).translation;
    if (surfaces[candidate.environmentSurface].distanceTo(at) > kReach) continue;
    ContactSet more = father;
    Contact added;
    added.robotSurface = rs;
    added.environmentSurface = candidate.environmentSurface;
    more.push_back(added);
    if (alone(more)) continue;
    sons.push_back({std::move(more), sonKey(rs, candidate.environmentSurface)});
  }
  return sons;
}

}  // namespace stance::planner::detail
