#include "swept_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "stance/collision/distance.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::planner::detail {

SweptClearance::SweptClearance(const Scene& scene, double environmentMargin, double selfMargin)
    : scene_(&scene), environmentTarget_(0.5 * environmentMargin), selfTarget_(0.5 * selfMargin) {
  const kinematics::Model& model = scene.robot->model;
  chainLength_.assign(model.bodyCount(), 0.0);
  extent_.assign(model.bodyCount(), 0.0);
  for (Index b = 1; b < model.bodyCount(); ++b) {
    chainLength_[b] = chainLength_[model.parent[b]] + model.parentFromJointFrame[b].translation.norm();
  }
  for (const collision::RobotShape& s : scene.collision.robotShapes()) {
    const double reach = s.bodyFromShape.act(s.shape.centre()).norm() + s.boundingRadius;
    extent_[s.body] = std::max(extent_[s.body], reach);
  }
}

void SweptClearance::bodyTravel(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                                std::vector<double>& travel) const {
  const kinematics::Model& model = scene_->robot->model;
  Eigen::VectorXd dv(model.nv);
  kinematics::difference(model, qa, qb, dv);
  travel.assign(model.bodyCount(), 0.0);
  for (Index b = 0; b < model.bodyCount(); ++b) {
    double bound = 0.0;
    if (model.hasFreeFlyer()) {
      bound += dv.head<3>().norm() + dv.segment<3>(3).norm() * (chainLength_[b] + extent_[b]);
    }
    for (Index a = model.supportOffset[b]; a < model.supportOffset[b + 1]; ++a) {
      const Index joint = model.supportBodies[a];
      const double rate = std::abs(dv[model.vIndex[joint]]);
      bound += model.jointType[joint] == kinematics::JointType::Prismatic
                   ? rate
                   : rate * (chainLength_[b] - chainLength_[joint] + extent_[b]);
    }
    travel[b] = bound;
  }
}

double SweptClearance::maxTravel(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) const {
  std::vector<double> travel;
  bodyTravel(qa, qb, travel);
  return *std::max_element(travel.begin(), travel.end());
}

void SweptClearance::distances(const Eigen::VectorXd& q, const std::vector<int>& pairs,
                               std::vector<double>& out) const {
  const kinematics::Model& model = scene_->robot->model;
  const collision::CollisionModel& cm = scene_->collision;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, q);
  const auto& shapes = cm.robotShapes();
  out.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const collision::CollisionPair& pair = cm.pairs()[static_cast<std::size_t>(pairs[k])];
    const collision::RobotShape& a = shapes[pair.shapeA];
    const Transform worldFromA = data.worldFromBody[a.body] * a.bodyFromShape;
    collision::DistanceResult result;
    if (pair.environment) {
      const collision::EnvironmentShape& b = cm.environmentShapes()[pair.shapeB];
      collision::computeDistance(a.shape, worldFromA, b.shape, b.worldFromShape, result);
    } else {
      const collision::RobotShape& b = shapes[pair.shapeB];
      collision::computeDistance(a.shape, worldFromA, b.shape, data.worldFromBody[b.body] * b.bodyFromShape, result);
    }
    out[k] = result.distance;
  }
}

void SweptClearance::prove(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, const std::vector<int>& pairs,
                           const std::vector<double>& da, const std::vector<double>& db, int depth, Proof& proof,
                           double& worstExcess) const {
  const collision::CollisionModel& cm = scene_->collision;
  std::vector<double> travel;
  bodyTravel(qa, qb, travel);
  std::vector<int> open;  // pairs not proven on this segment, with their end distances
  std::vector<double> openA, openB;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const collision::CollisionPair& pair = cm.pairs()[static_cast<std::size_t>(pairs[k])];
    double moved = travel[cm.robotShapes()[pair.shapeA].body];
    if (!pair.environment) moved += travel[cm.robotShapes()[pair.shapeB].body];
    const double bound = 0.5 * (da[k] + db[k] - moved);
    const double excess = bound - (pair.environment ? environmentTarget_ : selfTarget_);
    if (excess >= 0.0 || depth <= 0) {
      proof.clearance = std::min(proof.clearance, bound);
      if (excess < 0.0) proof.proven = false;
      if (excess < worstExcess) {
        worstExcess = excess;
        proof.worstPair = pairs[k];
      }
    } else {
      open.push_back(pairs[k]);
      openA.push_back(da[k]);
      openB.push_back(db[k]);
    }
  }
  if (open.empty()) return;
  const kinematics::Model& model = scene_->robot->model;
  Eigen::VectorXd mid(model.nq);
  kinematics::interpolate(model, qa, qb, 0.5, mid);
  std::vector<double> dm;
  distances(mid, open, dm);
  prove(qa, mid, open, openA, dm, depth - 1, proof, worstExcess);
  prove(mid, qb, open, dm, openB, depth - 1, proof, worstExcess);
}

SweptClearance::Proof SweptClearance::provenClearance(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                                                      const std::vector<std::pair<Index, int>>& resting,
                                                      int maxSubdivisions) const {
  const collision::CollisionModel& cm = scene_->collision;
  std::vector<int> pairs;
  for (std::size_t p = 0; p < cm.pairs().size(); ++p) {
    const collision::CollisionPair& pair = cm.pairs()[p];
    bool rests = false;
    if (pair.environment) {
      const Index body = cm.robotShapes()[pair.shapeA].body;
      for (const auto& [restingBody, object] : resting) {
        rests = rests || (restingBody == body && scene_->objectShape[static_cast<std::size_t>(object)] == pair.shapeB);
      }
    }
    if (!rests) pairs.push_back(static_cast<int>(p));
  }
  Proof proof;
  if (pairs.empty()) return proof;
  std::vector<double> da, db;
  distances(qa, pairs, da);
  distances(qb, pairs, db);
  double worstExcess = std::numeric_limits<double>::infinity();
  prove(qa, qb, pairs, da, db, maxSubdivisions, proof, worstExcess);
  return proof;
}

std::string SweptClearance::pairName(int pair) const {
  const collision::CollisionModel& cm = scene_->collision;
  if (pair < 0 || pair >= static_cast<int>(cm.pairs().size())) return "no pair";
  const collision::CollisionPair& p = cm.pairs()[static_cast<std::size_t>(pair)];
  const std::string a = cm.robotShapes()[p.shapeA].link;
  return a + " / " + (p.environment ? cm.environmentShapes()[p.shapeB].name : cm.robotShapes()[p.shapeB].link);
}

}  // namespace stance::planner::detail
