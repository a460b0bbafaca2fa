// Robot collision model: sidecar loading, pair filters, broadphase completeness,
// distance Jacobians against finite differences, no allocation.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "allocation_counter.hpp"
#include "shape_sampling.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/configuration.hpp"
#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/kinematics/jacobians.hpp"
#include "stance/kinematics/urdf_loader.hpp"

namespace stance::collision {
namespace {

namespace kin = stance::kinematics;
const std::string kData = std::string(STANCE_SOURCE_DIR) + "/tests/collision/data/";

struct Scene {
  kin::Model model = kin::loadUrdfFile(kData + "twoarm.urdf");
  CollisionModel collision = formats::loadCollisionModel(model, kData + "twoarm.stance.yaml");
  Scene() {
    collision.addPlane("floor", Transform(Matrix3::Identity(), Vector3(0, 0, -0.6)));
    collision.addBox("table", Transform(kin::rotationFromRpy(0, 0, 0.3), Vector3(0.35, 0, -0.1)),
                     Vector3(0.3, 0.8, 0.05));
    collision.addConvexHull("rock", Transform(Matrix3::Identity(), Vector3(-0.3, 0.1, -0.3)),
                            {Vector3(0, 0, 0), Vector3(0.1, 0, 0), Vector3(0, 0.1, 0), Vector3(0, 0, 0.1)});
    collision.addCapsule("bar", Vector3(-0.2, -0.5, 0.0), Vector3(-0.2, 0.5, 0.0), 0.02);
  }
};

// What reading `yaml` as the sidecar `source` says: its error, or "no error".
std::string sidecarError(const kin::Model& model, const std::string& yaml, const std::string& source) {
  try {
    formats::loadCollisionModelFromString(model, yaml, source);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CollisionModel, LoadsSidecarAndFiltersPairs) {
  Scene s;
  ASSERT_EQ(s.collision.robotShapes().size(), 6u);
  EXPECT_EQ(s.collision.robotShapes()[3].link, "r_tool");
  EXPECT_EQ(s.collision.robotShapes()[3].body, s.model.bodyIndex("r_fore"));  // merged fixed link
  const kin::Index base = s.model.bodyIndex("base");
  for (const CollisionPair& p : s.collision.pairs()) {
    if (p.environment) continue;
    const kin::Index a = s.collision.robotShapes()[p.shapeA].body, b = s.collision.robotShapes()[p.shapeB].body;
    EXPECT_NE(a, b);
    EXPECT_NE(s.model.parent[std::max(a, b)], std::min(a, b)) << "adjacent pair kept";
    EXPECT_FALSE(std::min(a, b) == base && std::max(a, b) == s.model.bodyIndex("l_fore"));
  }
  const auto selfPairs = [&] {
    int n = 0;
    for (const CollisionPair& p : s.collision.pairs()) n += !p.environment;
    return n;
  };
  // 6 shapes on 5 bodies: r_fore carries two; 15 shape pairs minus same-body (1),
  // adjacent (base-r_upper, r_upper-r_fore x2, base-l_upper, l_upper-l_fore) and excluded (1).
  EXPECT_EQ(selfPairs(), 15 - 1 - 5 - 1);
  s.collision.includeSelfPair(s.model, "base", "l_fore");
  EXPECT_EQ(selfPairs(), 15 - 1 - 5);
  s.collision.setExcludeAdjacent(false);
  EXPECT_EQ(selfPairs(), 15 - 1);
  EXPECT_EQ(s.collision.pairs().size() - selfPairs(), 6u * 4u);
}

TEST(CollisionModel, SidecarErrorsNameFileLineElementAndExpectation) {
  const kin::Model model = kin::loadUrdfFile(kData + "twoarm.urdf");
  const auto message = [&](const std::string& yaml) { return sidecarError(model, yaml, "bad.stance.yaml"); };
  EXPECT_EQ(message("collision:\n  - link: base\n    sphere: {center: [0, 0], radius: 0.1}\n"),
            "bad.stance.yaml:3:22: collision[0].sphere.center: expected a list of 3 numbers");
  EXPECT_EQ(message("collision:\n  - link: nose\n    sphere: {center: [0, 0, 0], radius: 0.1}\n"),
            "bad.stance.yaml:2:11: collision[0].link: expected a link of the URDF, not 'nose'");
  EXPECT_EQ(message("collision:\n  - link: base\n    capsule: {a: [0, 0, 0], b: [0, 0, 1]}\n"),
            "bad.stance.yaml:3:14: collision[0].capsule: expected a key 'radius'");
  EXPECT_EQ(message("collision:\n  - link: base\n"),
            "bad.stance.yaml:2:5: collision[0]: expected exactly one of capsule, box, sphere, convex");
  EXPECT_EQ(message("collision: []\nself_collision:\n  exclude: [[base, r_elbow_x]]\n"),
            "bad.stance.yaml:3:20: self_collision.exclude[0][1]: expected a link of the URDF, not 'r_elbow_x'");
  EXPECT_NE(message("collision: [\n").find("bad.stance.yaml:"), std::string::npos);
  EXPECT_THROW(formats::loadCollisionModel(model, kData + "missing.yaml"), std::runtime_error);
}

// Nesting is bounded with a message, in flow ([[[...) and block (- - - ...) style
// alike; a few hundred levels still parse (and are then refused by field).
TEST(CollisionModel, DeepYamlNestingIsAClearError) {
  const kin::Model model = kin::loadUrdfFile(kData + "twoarm.urdf");
  const auto message = [&](const std::string& yaml) { return sidecarError(model, yaml, "deep.stance.yaml"); };
  const auto repeated = [](const std::string& piece, int count) {
    std::string out;
    for (int i = 0; i < count; ++i) out += piece;
    return out;
  };
  const std::string tooDeep = "expected lists and maps nested fewer than 500 levels deep";
  for (const int depth : {600, 100000}) {
    SCOPED_TRACE(depth);
    const std::string flow = message("collision: " + repeated("[", depth) + repeated("]", depth) + "\n");
    EXPECT_NE(flow.find("deep.stance.yaml:1:"), std::string::npos) << flow;
    EXPECT_NE(flow.find(tooDeep), std::string::npos) << flow;
    const std::string block = message("collision:\n  " + repeated("- ", depth) + "x\n");
    EXPECT_NE(block.find("deep.stance.yaml:2:"), std::string::npos) << block;
    EXPECT_NE(block.find(tooDeep), std::string::npos) << block;
  }
  EXPECT_EQ(message("collision: [" + repeated("[", 300) + repeated("]", 300) + "]\n"),
            "deep.stance.yaml:1:13: collision[0]: expected a map with 'link' and one shape");
}

TEST(CollisionModel, BroadphaseNeverDropsAPairWithinTheActivationDistance) {
  Scene s;
  kin::Data data(s.model);
  CollisionData cdata(s.collision, s.model);
  std::mt19937_64 rng(3);
  Eigen::VectorXd q(s.model.nq);
  CollisionOptions options;
  options.activationDistance = 0.08;
  int checked = 0, skipped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    kin::randomConfiguration(s.model, rng, q);
    q.head<3>() = 0.1 * Eigen::Vector3d::Random();
    kin::forwardKinematics(s.model, data, q);
    evaluateCollisions(s.collision, s.model, data, cdata, options);
    std::vector<int> found(s.collision.pairs().size(), -1);
    for (int k = 0; k < cdata.activeCount; ++k) found[cdata.activePair[k]] = k;
    skipped += static_cast<int>(s.collision.pairs().size()) - cdata.broadphaseCount;
    for (std::size_t p = 0; p < s.collision.pairs().size(); ++p) {
      const CollisionPair& pair = s.collision.pairs()[p];
      const RobotShape& a = s.collision.robotShapes()[pair.shapeA];
      const Transform pa = data.worldFromBody[a.body] * a.bodyFromShape;
      Transform pb;
      const Shape* b;
      if (pair.environment) {
        b = &s.collision.environmentShapes()[pair.shapeB].shape;
        pb = s.collision.environmentShapes()[pair.shapeB].worldFromShape;
      } else {
        const RobotShape& rb = s.collision.robotShapes()[pair.shapeB];
        b = &rb.shape;
        pb = data.worldFromBody[rb.body] * rb.bodyFromShape;
      }
      DistanceResult r;
      computeDistance(a.shape, pa, *b, pb, r);
      if (r.distance <= options.activationDistance) {
        ++checked;
        ASSERT_GE(found[p], 0) << "pair " << p << " at " << r.distance << " dropped";
        EXPECT_NEAR(cdata.activeResult[found[p]].distance, r.distance, 1e-9);
      } else {
        EXPECT_LT(found[p], 0);
      }
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(skipped, 0);  // the broadphase does cull
}

TEST(CollisionModel, DistanceJacobiansMatchFiniteDifferences) {
  Scene s;
  kin::Data data(s.model), dataPlus(s.model), dataMinus(s.model);
  CollisionData cdata(s.collision, s.model), cplus(s.collision, s.model), cminus(s.collision, s.model);
  std::mt19937_64 rng(5);
  Eigen::VectorXd q(s.model.nq), qp(s.model.nq), qm(s.model.nq), v(s.model.nv);
  CollisionOptions options;
  options.activationDistance = 1e9;  // every pair
  options.warmStart = false;
  int compared = 0;
  const double h = 1e-6;
  for (int trial = 0; trial < 40; ++trial) {
    kin::randomConfiguration(s.model, rng, q);
    q.head<3>().setZero();
    kin::forwardKinematics(s.model, data, q);
    evaluateCollisions(s.collision, s.model, data, cdata, options);
    for (int j = 0; j < s.model.nv; ++j) {
      v.setZero();
      v[j] = h;
      kin::integrate(s.model, q, v, qp);
      kin::integrate(s.model, q, -v, qm);
      kin::forwardKinematics(s.model, dataPlus, qp);
      kin::forwardKinematics(s.model, dataMinus, qm);
      evaluateCollisions(s.collision, s.model, dataPlus, cplus, options);
      evaluateCollisions(s.collision, s.model, dataMinus, cminus, options);
      ASSERT_EQ(cplus.activeCount, cdata.activeCount);
      for (int k = 0; k < cdata.activeCount; ++k) {
        const double fd = (cplus.activeResult[k].distance - cminus.activeResult[k].distance) / (2 * h);
        // Away from kinks: the one-sided slopes agree.
        const double right = (cplus.activeResult[k].distance - cdata.activeResult[k].distance) / h;
        const double left = (cdata.activeResult[k].distance - cminus.activeResult[k].distance) / h;
        if (std::abs(right - left) > 1e-4) continue;
        EXPECT_NEAR(cdata.jacobian(k, j), fd, 1e-5) << "pair " << cdata.activePair[k] << " dof " << j << " method " << int(cdata.activeResult[k].method) << " d " << cdata.activeResult[k].distance << " env " << s.collision.pairs()[cdata.activePair[k]].environment << " A " << s.collision.pairs()[cdata.activePair[k]].shapeA << " B " << s.collision.pairs()[cdata.activePair[k]].shapeB;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 5000);
}

// The evaluation's Jacobian rows come from joint motions computed once per
// configuration; they must equal the per-point projections of the kinematics.
TEST(CollisionModel, PairJacobiansFromJointMotionsMatchPointJacobians) {
  Scene s;
  kin::Data data(s.model);
  JointMotions motions;
  std::mt19937_64 rng(7);
  Eigen::VectorXd q(s.model.nq);
  Eigen::RowVectorXd reference(s.model.nv), fast(s.model.nv);
  const int bodies = s.model.bodyCount();
  for (int trial = 0; trial < 50; ++trial) {
    kin::randomConfiguration(s.model, rng, q);
    kin::forwardKinematics(s.model, data, q);
    computeJointMotions(s.model, data, motions);
    kin::computeJointJacobians(s.model, data);
    EXPECT_LE((motions - data.jointJacobians).cwiseAbs().maxCoeff(), 1e-12);
    for (kin::Index bodyA = 0; bodyA < bodies; ++bodyA) {
      for (kin::Index bodyB = -1; bodyB < bodies; ++bodyB) {  // -1: the world
        DistanceResult r;
        r.normal = testing::randomUnit(rng);
        r.pointA = Eigen::Vector3d::Random();
        // Apart: pointB - pointA along the normal; penetrating witnesses need not be.
        r.pointB = trial % 2 ? Vector3(r.pointA + 0.3 * r.normal) : Vector3(Eigen::Vector3d::Random());
        reference.setZero();
        addDistanceJacobian(s.model, data, bodyA, bodyB, r, reference);
        fast.setConstant(7.0);  // overwritten whole
        setDistanceJacobian(s.model, motions, bodyA, bodyB, r, fast);
        EXPECT_LE((fast - reference).cwiseAbs().maxCoeff(), 1e-12) << bodyA << " " << bodyB;
      }
    }
  }
}

TEST(CollisionModel, EvaluationDoesNotAllocate) {
  Scene s;
  kin::Data data(s.model);
  CollisionData cdata(s.collision, s.model);
  std::mt19937_64 rng(9);
  Eigen::VectorXd q(s.model.nq);
  kin::randomConfiguration(s.model, rng, q);
  CollisionOptions options;  // default penetration (stance's EPA)
  stance::testing::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    q[7 + i % 4] += 0.05;
    kin::forwardKinematics(s.model, data, q);
    evaluateCollisions(s.collision, s.model, data, cdata, options);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(scope.mallocs(), 0u);
}

// Found by fuzzing: an anchor whose node holds an alias to itself makes yaml-cpp build
// a cycle, which every walk over the document followed until memory ran out; nested
// aliases ("billion laughs") expand a few lines past any size. Both are named errors.
TEST(CollisionModel, CyclicAndExplodingAliasesAreClearErrors) {
  const kin::Model model = kin::loadUrdfFile(kData + "twoarm.urdf");
  const auto message = [&](const std::string& yaml) { return sidecarError(model, yaml, "alias.stance.yaml"); };
  EXPECT_EQ(message("collision: &loop {a: 1, b: *loop}\n"),
            "alias.stance.yaml:1:28: YAML alias: expected an alias to a node defined before it, got one to a node it "
            "is inside (a cycle)");
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'h'; ++c) {
    laughs += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) laughs += std::string(i ? ", *" : "*") + static_cast<char>(c - 1);
    laughs += "]\n";
  }
  const std::string exploded = message(laughs + "collision: []\n");
  EXPECT_NE(exploded.find("YAML alias: expected aliases that keep the document under 100000 nodes"),
            std::string::npos)
      << exploded;
  // Aliases that stay small are YAML as usual.
  EXPECT_EQ(message("shape: &s {center: [0, 0, 0], radius: 0.1}\ncollision:\n  - {link: base, sphere: *s}\n"),
            "no error");
}

// A workspace made for another collision model, or a Data of another robot, is refused
// naming the argument (its sizes would index out of bounds); so are a distance
// Jacobian's row of the wrong size and a body out of range.
TEST(CollisionModel, ArgumentsOfAnotherModelAreRefused) {
  Scene s;
  kin::Data data(s.model);
  kin::forwardKinematics(s.model, data, kin::neutralConfiguration(s.model));
  const CollisionModel robotOnly = formats::loadCollisionModel(s.model, kData + "twoarm.stance.yaml");
  CollisionData foreign(robotOnly, s.model);
  try {
    evaluateCollisions(s.collision, s.model, data, foreign);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("evaluateCollisions: out (pairs of its collision model) has size ", 0), 0u)
        << e.what();
  }
  const kin::Model other = kin::loadUrdfFile(std::string(STANCE_SOURCE_DIR) + "/robots/wide3/wide3.urdf");
  kin::Data otherData(other);
  CollisionData cdata(s.collision, s.model);
  EXPECT_THROW(evaluateCollisions(s.collision, s.model, otherData, cdata), std::invalid_argument);
  EXPECT_GE(evaluateCollisions(s.collision, s.model, data, cdata), 0);  // the right ones pass
  DistanceResult result;
  Eigen::RowVectorXd row(s.model.nv + 2);
  try {
    setDistanceJacobian(s.model, cdata.jointMotions, 1, kin::kNoIndex, result, row);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "setDistanceJacobian: row has size " + std::to_string(s.model.nv + 2) +
                                         ", expected " + std::to_string(s.model.nv));
  }
  row.resize(s.model.nv);
  EXPECT_THROW(setDistanceJacobian(s.model, cdata.jointMotions, s.model.bodyCount(), 1, result, row),
               std::invalid_argument);
  EXPECT_NO_THROW(setDistanceJacobian(s.model, cdata.jointMotions, 1, kin::kNoIndex, result, row));
}

TEST(CollisionModel, LoadsTheHrp2Sidecar) {
  const std::string dir = std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/";
  const kin::Model model = kin::loadUrdfFile(dir + "hrp2c.urdf");
  const CollisionModel collision = formats::loadCollisionModel(model, dir + "hrp2c.stance.yaml");
  EXPECT_GE(collision.robotShapes().size(), 15u);
  EXPECT_GT(collision.pairs().size(), 50u);
}

}  // namespace
}  // namespace stance::collision
