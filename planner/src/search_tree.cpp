#include "search_tree.hpp"

#include <algorithm>

#include "stance/kinematics/kinematics.hpp"

namespace stance::planner::detail {

bool sameSurfaceSet(const ContactSet& a, const ContactSet& b) {
  if (a.size() != b.size()) return false;
  return std::all_of(a.begin(), a.end(), [&](const Contact& c) {
    return std::any_of(b.begin(), b.end(), [&](const Contact& d) { return c.sameSurfaces(d); });
  });
}

bool tooClose(const ContactSet& a, const ContactSet& b, double distance, double slack) {
  if (!sameSurfaceSet(a, b)) return false;
  for (const Contact& c : a) {
    for (const Contact& d : b) {
      if (!c.sameSurfaces(d)) continue;
      const double move = (c.worldFromRobotSurface.translation - d.worldFromRobotSurface.translation).norm();
      const double turn = kinematics::rotationLog(c.worldFromRobotSurface.rotation *
                                                  d.worldFromRobotSurface.rotation.transpose()).norm();
      if (move > distance - slack || turn > 4.0 * distance - slack) return false;
    }
  }
  return true;
}

bool sameNode(const TreeNode& a, const TreeNode& b) {
  if (a.contacts.size() != b.contacts.size() || a.q.size() != b.q.size() || a.q != b.q) return false;
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    const Contact& c = a.contacts[i];
    const Contact& d = b.contacts[i];
    if (!c.sameSurfaces(d) || c.worldFromRobotSurface.translation != d.worldFromRobotSurface.translation ||
        c.worldFromRobotSurface.rotation != d.worldFromRobotSurface.rotation) {
      return false;
    }
  }
  return true;
}

bool allFixed(const ContactSet& contacts) {
  return std::all_of(contacts.begin(), contacts.end(), [](const Contact& c) { return c.fixed; });
}

SearchTree::SearchTree(const Scenario& scenario) : scenario_(scenario), data_(scenario.robot->model) {}

int SearchTree::add(TreeNode node) {
  nodes_.push_back(std::move(node));
  const int id = size() - 1;
  bySurfaces_.add(nodes_.back().contacts, id);
  return id;
}

bool SearchTree::isDuplicate(const ContactSet& contacts, double slack) {
  const std::vector<int>& sameSurfaces = bySurfaces_.find(contacts);
  return std::any_of(sameSurfaces.begin(), sameSurfaces.end(), [&](int id) {
    const TreeNode& node = (*this)[id];
    return !node.dead && tooClose(node.contacts, contacts, scenario_.planner.minNodeDistance, slack);
  });
}

bool SearchTree::knownDuplicate(const ContactSet& contacts) {
  return allFixed(contacts) && isDuplicate(contacts, scenario_.posture.checkTolerance);
}

bool SearchTree::reachesGoal(const TreeNode& node) {
  const EndCondition& end = scenario_.end;
  if (!end.goalContacts.empty() && !sameSurfaceSet(end.goalContacts, node.contacts)) return false;
  if (end.frameIndex != kinematics::kNoIndex) {
    const kinematics::Model& model = scenario_.robot->model;
    kinematics::forwardKinematics(model, data_, node.q);
    const Vector3 p = kinematics::frameTransform(model, data_, end.frameIndex).translation;
    if ((p.array() < end.regionMin.array()).any() || (p.array() > end.regionMax.array()).any()) return false;
  }
  return !end.goalContacts.empty() || end.frameIndex != kinematics::kNoIndex;
}

void SearchTree::kill(int id) {
  (*this)[id].dead = true;
  for (int i = id + 1; i < size(); ++i) {  // a son's id is larger than its father's
    if ((*this)[i].parent >= 0 && (*this)[(*this)[i].parent].dead) (*this)[i].dead = true;
  }
}

std::vector<int> SearchTree::pathTo(int id) const {
  std::vector<int> path;
  for (; id >= 0; id = (*this)[id].parent) path.push_back(id);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace stance::planner::detail
