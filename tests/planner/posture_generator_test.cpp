#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "posture_fixture.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/planner/posture_check.hpp"

namespace stance::testing {
namespace {

TEST(PostureGenerator, StandsOnBothFeet) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  PostureRequest request;
  request.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "l_sole", "floor")};
  request.start = hrp2c().postures.at("half_sitting");
  const PostureResult& result = generator.generate(request);
  ASSERT_EQ(result.status, PostureStatus::Solved) << result.message;
  EXPECT_LE(result.violations.maximum(), 1e-6) << result.violations.worst;
  ASSERT_EQ(result.placements.size(), 2u);
  // Both soles flat on the floor.
  for (const Transform& placement : result.placements) {
    EXPECT_NEAR(placement.translation.z(), 0.0, 1e-6);
    EXPECT_NEAR(placement.rotation.col(2).z(), -1.0, 1e-6);
  }
}

// A contact held only above its surface (unloaded, not fixed): every vertex of the
// robot polygon at least its clearance above the plane, the pose free; the re-check
// refuses a posture with a vertex below it.
TEST(PostureGenerator, HoldsAContactOnlyAboveItsSurface) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  PostureRequest request;
  request.contacts = {contact(scene, "l_sole", "floor"), contact(scene, "r_sole", "floor")};
  request.contacts[1].loaded = false;
  request.contacts[1].fixed = false;
  request.contacts[1].clearance = 0.05;
  request.start = hrp2c().postures.at("half_sitting");
  const PostureResult& result = generator.generate(request);
  ASSERT_EQ(result.status, PostureStatus::Solved) << result.message;
  const kinematics::Model& model = hrp2c().model;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, result.q);
  const RobotSurface& sole = hrp2c().surfaces[request.contacts[1].robotSurface];
  const Transform placed = kinematics::frameTransform(model, data, sole.frame);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vector2& v : sole.polygon) lowest = std::min(lowest, placed.act(Vector3(v.x(), v.y(), 0.0)).z());
  EXPECT_GE(lowest, 0.05 - 1e-6);
  EXPECT_LT(lowest, 0.2);  // drawn to the start, not flung away
  // All of the weight on the left sole.
  for (const Vector3& f : result.vertexForces[1]) EXPECT_EQ(f.norm(), 0.0);
  PostureCheckInput check{&scene, &generator.settings(), request.contacts, result.vertexForces, request.tasks,
                          result.q};
  check.contacts[1].clearance = lowest + 0.1;
  const PostureViolations v = checkPosture(check);
  EXPECT_NEAR(v.contact, 0.1, 1e-9);
  EXPECT_NE(v.worst.find("below its clearance"), std::string::npos) << v.worst;
}

TEST(PostureGenerator, RejectsInvalidRequests) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  PostureRequest request;
  request.start = hrp2c().postures.at("half_sitting");
  EXPECT_EQ(generator.generate(request).status, PostureStatus::InvalidRequest);  // no contact
  request.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "r_sole", "table")};
  EXPECT_EQ(generator.generate(request).status, PostureStatus::InvalidRequest);  // surface used twice
  request.contacts = {contact(scene, "r_sole", "floor")};
  request.start = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(generator.generate(request).status, PostureStatus::InvalidRequest);  // wrong size
  request.start = hrp2c().postures.at("half_sitting");
  request.start[8] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(generator.generate(request).status, PostureStatus::InvalidRequest);  // NaN
}

// A table 3 m from a fixed foot is beyond any stretch of the leg-torso-arm chain: the
// reach bound refuses it before the solver runs.
TEST(PostureGenerator, RefusesContactsOutOfReachWithoutSolving) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  PostureRequest request;
  request.start = halfSittingAt(0, 0, 0.6487);
  request.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "r_palm", "far_table")};
  Contact& foot = request.contacts[0];
  foot.fixed = true;
  foot.worldFromRobotSurface = Transform(Vector3(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix(), Vector3(0.0, -0.1, 0.0));
  const PostureResult& result = generator.generate(request);
  EXPECT_EQ(result.status, PostureStatus::Infeasible);
  EXPECT_NE(result.message.find("out of reach: 'r_sole' and 'r_palm'"), std::string::npos) << result.message;
  EXPECT_EQ(result.solves, 0);
  // The same hand on the near table is within reach: the solver runs.
  request.contacts[1] = contact(scene, "r_palm", "table");
  EXPECT_EQ(generator.generate(request).message.find("out of reach"), std::string::npos);
}

// A sole and the knee of the same leg never both lie flat on the floor (the ankle
// cannot turn the foot a right angle to the shin): refused before the solver runs. The
// same knee against a wall (a right angle) is within the pair's range, and the knee of
// the other leg on the floor is not bounded at all: neither is refused for its normals.
TEST(PostureGenerator, RefusesNormalsTheJointsCannotAlignWithoutSolving) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  const int sole = scene.robot->surfaceIndex("r_sole"), knee = scene.robot->surfaceIndex("r_knee");
  const kinematics::AngleRange& range = scene.robot->normalAngles[sole * scene.robot->surfaces.size() + knee];
  EXPECT_GT(range.lower, 0.1);  // both on the floor would need 0
  PostureGenerator generator(scene);
  PostureRequest request;
  request.start = halfSittingAt(0, 0, 0.6487);
  request.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "r_knee", "floor")};
  const PostureResult& result = generator.generate(request);
  EXPECT_EQ(result.status, PostureStatus::Infeasible);
  EXPECT_NE(result.message.find("out of reach: the normals of 'r_sole' and 'r_knee'"), std::string::npos)
      << result.message;
  EXPECT_EQ(result.solves, 0);
  request.contacts[1] = contact(scene, "r_knee", "wall_face");
  EXPECT_EQ(generator.generate(request).message.find("the normals of"), std::string::npos);
  request.contacts[1] = contact(scene, "l_knee", "floor");
  EXPECT_EQ(generator.generate(request).message.find("out of reach"), std::string::npos);
}

// The table the pre-check reads, on both shipped robots: in sampled configurations
// (and at the joint limits' corners, where the extremes of such angles lie, of the
// joints between the two surfaces) every pair's normals stay within their range.
TEST(PostureGenerator, NormalAnglesHoldInSampledConfigurations) {
  for (const std::string name : {"hrp2c", "wide3"}) {
    const Robot robot = formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/robots/" + name + "/" + name + ".stance.yaml");
    const kinematics::Model& model = robot.model;
    const std::size_t n = robot.surfaces.size();
    ASSERT_EQ(robot.normalAngles.size(), n * n);
    kinematics::Data data(model);
    std::mt19937_64 random(11);
    Eigen::VectorXd q(model.nq);
    int bounded = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      kinematics::randomConfiguration(model, random, q);
      if (trial % 2 == 0) {  // every other sample pushed to a corner of the joint box
        for (int i = model.hasFreeFlyer() ? 7 : 0; i < model.nq; ++i) {
          const double corner = (random() & 1) ? model.lowerLimit[i] : model.upperLimit[i];
          if (std::isfinite(corner)) q[i] = corner;  // a continuous joint keeps its sample
        }
      }
      kinematics::forwardKinematics(model, data, q);
      for (std::size_t i = 0; i < n; ++i) {
        const Vector3 ni = kinematics::frameTransform(model, data, robot.surfaces[i].frame).rotation.col(2);
        for (std::size_t j = 0; j < n; ++j) {
          const Vector3 nj = kinematics::frameTransform(model, data, robot.surfaces[j].frame).rotation.col(2);
          const double angle = std::atan2(ni.cross(nj).norm(), ni.dot(nj));
          const kinematics::AngleRange& range = robot.normalAngles[i * n + j];
          ASSERT_GE(angle, range.lower - 1e-12) << name << ": " << robot.surfaces[i].name << " / " << robot.surfaces[j].name;
          ASSERT_LE(angle, range.upper + 1e-12) << name << ": " << robot.surfaces[i].name << " / " << robot.surfaces[j].name;
          if (trial == 0 && (range.lower > 0.0 || range.upper < std::numbers::pi)) ++bounded;
        }
      }
    }
    EXPECT_GT(bounded, 0) << name;
  }
}

// A generation costs at most its budget, over the direct solve and every retry.
TEST(PostureGenerator, SpendsAtMostTheIterationBudget) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  for (const int budget : {1, 7, 40}) {
    PostureSettings settings;
    settings.iterationBudget = budget;
    PostureGenerator generator(scene, settings);
    PostureRequest request;
    request.start = halfSittingAt(-0.3, 0.0, 0.6487);  // the hand far from the table
    request.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "l_sole", "floor"),
                        contact(scene, "l_palm", "table")};
    const PostureResult& result = generator.generate(request);
    if (budget < 10) {
      EXPECT_NE(result.status, PostureStatus::Solved);
    }
    EXPECT_LE(result.solve.iterations, budget) << result.solve.briefReport();
    EXPECT_GE(result.solves, 1);
  }
}

// Feet on a wall: no combination of the two friction cones holds the weight up,
// which the generator sees before any solve.
TEST(PostureGenerator, RefusesContactsThatCannotHoldTheWeight) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  PostureRequest request;
  request.start = halfSittingAt(0, 2.0, 0.6487);
  request.contacts = {contact(scene, "r_sole", "wall_face"), contact(scene, "l_sole", "wall_face")};
  const PostureResult& result = generator.generate(request);
  EXPECT_EQ(result.status, PostureStatus::Infeasible);
  EXPECT_EQ(result.solves, 0) << result.message;
  // One foot on the floor instead: the cones hold the weight, the solver runs.
  request.contacts[0] = contact(scene, "r_sole", "floor");
  EXPECT_GE(generator.generate(request).solves, 1);
}

// What the planner relies on for the same plan on any number of threads: a result
// depends on the request alone, not on what the generator solved before.
TEST(PostureGenerator, ResultDependsOnTheRequestAlone) {
  const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureRequest feet, hand;
  feet.start = hand.start = halfSittingAt(0.15, 0, 0.6487);
  feet.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "l_sole", "floor")};
  hand.contacts = {contact(scene, "r_sole", "floor"), contact(scene, "l_sole", "floor"), contact(scene, "l_palm", "table")};
  PostureGenerator fresh(scene), reused(scene);
  const Eigen::VectorXd alone = fresh.generate(hand).q;
  reused.generate(feet);
  reused.generate(hand);
  reused.generate(feet);
  const PostureResult& again = reused.generate(hand);
  ASSERT_EQ(again.status, PostureStatus::Solved) << again.message;
  EXPECT_EQ(again.q, alone);  // bit for bit
}

TEST(PostureGenerator, BoxFacesHaveOutwardNormals) {
  Environment env;
  env.addBox("b", Transform(Matrix3::Identity(), Vector3(1, 2, 3)), Vector3(0.2, 0.4, 0.6));
  const BoxFace faces[] = {BoxFace::PlusX, BoxFace::MinusX, BoxFace::PlusY, BoxFace::MinusY, BoxFace::PlusZ, BoxFace::MinusZ};
  const Vector3 normals[] = {Vector3::UnitX(), -Vector3::UnitX(), Vector3::UnitY(), -Vector3::UnitY(), Vector3::UnitZ(), -Vector3::UnitZ()};
  const double half[] = {0.1, 0.1, 0.2, 0.2, 0.3, 0.3};
  for (int f = 0; f < 6; ++f) {
    const int s = env.addBoxFaceSurface("face" + std::to_string(f), "b", faces[f]);
    const EnvironmentSurface& surface = env.surfaces()[s];
    EXPECT_NEAR(surface.worldFromSurface.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LE((surface.normal() - normals[f]).norm(), 1e-12);
    EXPECT_LE((surface.worldFromSurface.translation - (Vector3(1, 2, 3) + half[f] * normals[f])).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace stance::testing
