#include "stance/kinematics/reach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <vector>

#include "stance/kinematics/forward_kinematics.hpp"

namespace stance::kinematics {

namespace {

// Largest distance between the joint origin of `body` and its parent's frame origin.
double jointOffsetBound(const Model& model, Index body) {
  const double fixed = model.parentFromJointFrame[static_cast<std::size_t>(body)].translation.norm();
  if (model.jointType[static_cast<std::size_t>(body)] != JointType::Prismatic) return fixed;
  const Index q = model.qIndex[static_cast<std::size_t>(body)];
  return fixed + std::max(std::abs(model.lowerLimit[q]), std::abs(model.upperLimit[q]));
}

}  // namespace

double maximumPointDistance(const Model& model, Index bodyA, const Vector3& pointInA, Index bodyB,
                            const Vector3& pointInB) {
  // Walk both ends up to their common ancestor. `anchor*` is the point reached so far
  // on each side, expressed in the frame of the body the walk stands on.
  Index a = bodyA, b = bodyB;
  Vector3 anchorA = pointInA, anchorB = pointInB;
  double length = 0.0;
  auto climb = [&](Index& body, Vector3& anchor) {
    // From `anchor` in `body` to the body's joint origin (its frame origin), then to
    // the parent: the origin sits at a bounded offset in the parent's frame.
    length += anchor.norm();
    if (model.jointType[static_cast<std::size_t>(body)] == JointType::Prismatic) {
      length += jointOffsetBound(model, body);
      anchor = Vector3::Zero();  // bounded above: continue from the parent's origin
    } else {
      anchor = model.parentFromJointFrame[static_cast<std::size_t>(body)].translation;
    }
    body = model.parent[static_cast<std::size_t>(body)];
  };
  // Bodies are numbered parents first, so the higher index is never the ancestor.
  while (a != b) {
    if (a > b) {
      climb(a, anchorA);
    } else {
      climb(b, anchorB);
    }
  }
  // Both anchors are now fixed in the common ancestor's frame.
  return length + (anchorA - anchorB).norm();
}

namespace {

// One side of the tree path, from the common ancestor down to the body: each body's
// placement and, for a rotating joint, the index of its coordinate among the path's.
struct PathLink {
  Index body = 0;
  int joint = -1;
};

double angleBetween(const Vector3& a, const Vector3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// A box of the path's joint coordinates with the angle at its centre.
struct Box {
  std::vector<double> low, high;
  double centre = 0.0;  // the angle at the box's centre
  double radius = 0.0;  // half the box's L1 diameter: no angle in it is farther from `centre`
};

}  // namespace

AngleRange directionAngleRange(const Model& model, Index bodyA, const Vector3& directionInA, Index bodyB,
                               const Vector3& directionInB, double accuracy, int maxJoints) {
  // The path: both ends walked up to their common ancestor, as in maximumPointDistance.
  std::vector<PathLink> sideA, sideB;
  std::vector<double> lower, upper;
  for (Index a = bodyA, b = bodyB; a != b;) {
    Index& body = a > b ? a : b;
    PathLink link{body, -1};
    const auto k = static_cast<std::size_t>(body);
    if (model.jointType[k] != JointType::Prismatic) {
      link.joint = static_cast<int>(lower.size());
      const Index q = model.qIndex[k];
      const bool bounded = model.jointType[k] == JointType::Revolute && std::isfinite(model.lowerLimit[q]) &&
                           std::isfinite(model.upperLimit[q]) &&
                           model.upperLimit[q] - model.lowerLimit[q] < 2.0 * std::numbers::pi;
      lower.push_back(bounded ? model.lowerLimit[q] : -std::numbers::pi);
      upper.push_back(bounded ? model.upperLimit[q] : std::numbers::pi);
    }
    (a > b ? sideA : sideB).push_back(link);
    body = model.parent[k];
  }
  const int joints = static_cast<int>(lower.size());
  if (joints > maxJoints) return {};
  std::reverse(sideA.begin(), sideA.end());  // from the ancestor down
  std::reverse(sideB.begin(), sideB.end());

  auto direction = [&](const std::vector<PathLink>& side, const Vector3& local, const std::vector<double>& q) {
    Matrix3 rotation = Matrix3::Identity();
    for (const PathLink& link : side) {
      const auto k = static_cast<std::size_t>(link.body);
      rotation = rotation * model.parentFromJointFrame[k].rotation;
      if (link.joint >= 0) {
        const double t = q[static_cast<std::size_t>(link.joint)];
        rotation = rotation * jointRotation(model.axisKind[k], model.jointAxis[k], std::cos(t), std::sin(t));
      }
    }
    return Vector3(rotation * local);
  };
  auto evaluate = [&](Box& box) {
    std::vector<double> centre(box.low.size());
    box.radius = 0.0;
    for (std::size_t i = 0; i < centre.size(); ++i) {
      centre[i] = 0.5 * (box.low[i] + box.high[i]);
      box.radius += 0.5 * (box.high[i] - box.low[i]);
    }
    box.centre = angleBetween(direction(sideA, directionInA, centre), direction(sideB, directionInB, centre));
  };

  // Branch and bound on the smallest angle (sign = +1) or the largest (sign = -1):
  // always split the box with the best bound; stop when no box can beat the best
  // angle seen by more than `accuracy`. The evaluation cap keeps the bound sound.
  auto extreme = [&](double sign) {
    auto bound = [&](const Box& b) { return sign * b.centre - b.radius; };  // of sign * angle
    auto worse = [&](const Box& x, const Box& y) { return bound(x) > bound(y); };
    std::priority_queue<Box, std::vector<Box>, decltype(worse)> open(worse);
    Box all{lower, upper};
    evaluate(all);
    double best = sign * all.centre;  // of sign * angle, attained
    open.push(std::move(all));
    for (int evaluations = 1; evaluations < 20000; evaluations += 2) {
      const Box top = open.top();
      if (bound(top) >= best - accuracy) break;
      open.pop();
      std::size_t widest = 0;
      for (std::size_t i = 1; i < top.low.size(); ++i)
        if (top.high[i] - top.low[i] > top.high[widest] - top.low[widest]) widest = i;
      const double middle = 0.5 * (top.low[widest] + top.high[widest]);
      Box halves[2] = {top, top};
      halves[0].high[widest] = middle;
      halves[1].low[widest] = middle;
      for (Box& half : halves) {
        evaluate(half);
        best = std::min(best, sign * half.centre);
        open.push(std::move(half));
      }
    }
    return sign * bound(open.top());
  };
  if (joints == 0) {
    const double angle = angleBetween(direction(sideA, directionInA, {}), direction(sideB, directionInB, {}));
    return {angle, angle};
  }
  return {std::max(0.0, extreme(1.0)), std::min(std::numbers::pi, extreme(-1.0))};
}

}  // namespace stance::kinematics
