// The physics check: the MuJoCo model is the robot the planner plans for (same body
// poses, mass and gravity torques), a shipped plan is followed and its nodes hold
// under pushes, and the check can fail: a hard push topples a node, a missing contact
// is reported as unplanned, ice makes the feet slip; bad input gets a clear error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>

#include <mujoco/mujoco.h>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "stance/physics/mujoco_model.hpp"
#include "stance/physics/plan_reference.hpp"
#include "stance/physics/plan_simulation.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"
#include "stance/formats/plan_file.hpp"

namespace stance::physics {
namespace {

std::string sidecar() { return std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.stance.yaml"; }

// The default scenario planned with its motion and read back from the plan file, as
// `stance simulate` reads it.
struct PlannedDefault {
  planner::Scenario scenario = formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/default.yaml");
  const planner::Robot& robot = *scenario.robot;
  collision::CollisionModel shapes = robot.collision;
  formats::PlanFile file;
  PlanReference reference;

  PlannedDefault() {
    planner::Plan plan = planner::planContacts(scenario);
    EXPECT_TRUE(plan.statistics.success);
    if (plan.motion.transitions.empty()) plan.motion = planner::planMotion(scenario, plan);
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("stance_physics_test_" + std::to_string(::getpid()) + ".json")).string();
    formats::writePlanJson(plan, scenario, path);
    file = formats::readPlanFile(path);
    std::filesystem::remove(path);
    reference = planReference(file, robot);
  }
};

const PlannedDefault& plannedDefault() {
  static const PlannedDefault planned;
  return planned;
}

TEST(MujocoModel, PlacesEveryBodyWhereStanceDoesAndWeighsTheSame) {
  const planner::Robot robot = formats::loadRobot(sidecar());
  const collision::CollisionModel& shapes = robot.collision;
  const std::vector<ContactPad> pads = contactPads(robot);
  const MujocoModel model(robot.model, shapes, {}, pads);
  // Every contact surface has its pad, on its body, outer face on the surface's plane.
  ASSERT_EQ(pads.size(), robot.surfaces.size());
  for (std::size_t p = 0; p < pads.size(); ++p) {
    const int geom = mj_name2id(model.get(), mjOBJ_GEOM, ("pad_" + std::to_string(p)).c_str());
    ASSERT_GE(geom, 0);
    EXPECT_EQ(model.robotBodyOfGeom(geom), static_cast<int>(robot.model.frames[robot.surfaces[p].frame].body));
    const kinematics::Frame& frame = robot.model.frames[robot.surfaces[p].frame];
    const Vector3 outer = frame.bodyFromFrame.actInverse(pads[p].bodyFromPad.act(Vector3(0, 0, pads[p].halfExtents.z())));
    EXPECT_NEAR(outer.z(), 0.0, 1e-12) << robot.surfaces[p].name;
  }
  const kinematics::Model& km = robot.model;
  const mjModel* m = model.get();
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, km.totalMass, 1e-9);
  EXPECT_EQ(m->nu, km.jointCount());

  mjData* data = mj_makeData(m);
  kinematics::Data kd(km);
  std::mt19937_64 random(7);
  Eigen::VectorXd q(km.nq);
  for (int trial = 0; trial < 20; ++trial) {
    kinematics::randomConfiguration(km, random, q);
    q.head<3>() = Eigen::Vector3d(0.3, -0.2, 0.8);
    model.setConfiguration(data, q);
    EXPECT_LT((model.configuration(data) - q).norm(), 1e-12);
    kinematics::forwardKinematics(km, kd, q);
    for (Index b = 0; b < km.bodyCount(); ++b) {
      const int mb = model.mujocoBody(b);
      const Eigen::Map<const Eigen::Vector3d> position(data->xpos + 3 * mb);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(data->xmat + 9 * mb);
      EXPECT_LT((position - kd.worldFromBody[b].translation).norm(), 1e-9) << km.bodyNames[b];
      EXPECT_LT((rotation - kd.worldFromBody[b].rotation).norm(), 1e-9) << km.bodyNames[b];
    }
  }
  mj_deleteData(data);
}

// MuJoCo's bias force at rest is the torque that holds the robot against gravity:
// stance's static torques with no contact force, joint by joint (mass, centres of mass
// and the torque sign the feed-forward relies on).
TEST(MujocoModel, GravityTorquesMatchStanceStaticTorques) {
  const planner::Robot robot = formats::loadRobot(sidecar());
  const collision::CollisionModel& shapes = robot.collision;
  const MujocoModel model(robot.model, shapes, {});
  const kinematics::Model& km = robot.model;
  mjData* data = mj_makeData(model.get());
  kinematics::Data kd(km);
  kinematics::StaticTorques torques(km);
  Eigen::VectorXd q(km.nq), tau(km.nv);
  std::mt19937_64 random(11);
  for (int trial = 0; trial < 10; ++trial) {
    kinematics::randomConfiguration(km, random, q);
    model.setConfiguration(data, q);
    kinematics::forwardKinematics(km, kd, q);
    kinematics::computeJointJacobians(km, kd);
    torques.reset(km, kd);
    torques.torques(km, kd, tau);
    for (Index b = 1; b < km.bodyCount(); ++b) {
      const int dof = model.get()->jnt_dofadr[mj_name2id(model.get(), mjOBJ_JOINT, km.jointNames[b].c_str())];
      EXPECT_NEAR(data->qfrc_bias[dof], tau[km.vIndex[b]], 1e-8) << km.jointNames[b];
    }
  }
  mj_deleteData(data);
}

TEST(PlanSimulation, TheDefaultPlanIsFollowedAndEveryNodeHoldsUnderPushes) {
  const PlannedDefault& p = plannedDefault();
  const MujocoModel model(p.robot.model, p.shapes, p.reference.obstacles, contactPads(p.robot));
  const SimulationReport report = simulatePlan(model, p.reference);
  SimulationSettings settings;
  EXPECT_TRUE(report.passed()) << briefReport(report, settings);
  EXPECT_TRUE(report.motionComplete);
  EXPECT_FALSE(report.motion.fell);
  EXPECT_LT(report.motion.maxWaistError, settings.waistTolerance);
  EXPECT_LT(report.motion.maxSlip, settings.slipTolerance);
  EXPECT_EQ(report.motion.unplannedContacts, 0);
  EXPECT_EQ(report.nodesHolding, static_cast<int>(p.reference.nodes.size()));
  EXPECT_NEAR(report.pushForce, 0.05 * report.weight, 1e-9);
  EXPECT_NEAR(report.weight, p.robot.model.totalMass * 9.81, 1e-6);
  // The motion was played to its end.
  EXPECT_GT(report.motion.duration, p.reference.motion.back().time);
}

// The check can fail. A push of 60 % of the weight topples a standing node.
TEST(PlanSimulation, AHardPushToppplesANode) {
  const PlannedDefault& p = plannedDefault();
  const MujocoModel model(p.robot.model, p.shapes, p.reference.obstacles, contactPads(p.robot));
  PlanReference one = p.reference;
  one.nodes.resize(1);
  SimulationSettings settings;
  settings.motion = false;
  settings.pushWeightFraction = 0.6;
  const SimulationReport report = simulatePlan(model, one, settings);
  ASSERT_EQ(report.nodes.size(), 1u);
  EXPECT_TRUE(report.nodes[0].heldUnpushed);
  EXPECT_FALSE(report.nodes[0].holds);
  bool anyFell = false;
  for (const RunReport& run : report.nodes[0].pushes) anyFell = anyFell || run.fell;
  EXPECT_TRUE(anyFell) << briefReport(report, settings);
  EXPECT_FALSE(report.passed());
}

// A node whose plan forgets one of its feet: that foot's contact is unplanned.
TEST(PlanSimulation, AContactThePlanDoesNotHoldIsReportedUnplanned) {
  const PlannedDefault& p = plannedDefault();
  const MujocoModel model(p.robot.model, p.shapes, p.reference.obstacles, contactPads(p.robot));
  PlanReference one = p.reference;
  one.nodes.resize(1);
  ASSERT_EQ(one.nodes[0].contacts.size(), 2u);
  one.nodes[0].contacts.pop_back();
  SimulationSettings settings;
  settings.motion = false;
  const SimulationReport report = simulatePlan(model, one, settings);
  EXPECT_GT(report.nodes[0].settle.unplannedContacts, 0);
  EXPECT_FALSE(report.nodes[0].heldUnpushed);
  EXPECT_NE(report.nodes[0].settle.firstUnplanned.find("LEG_LINK5 on floor"), std::string::npos)
      << report.nodes[0].settle.firstUnplanned;
}

// On ice (friction 0.01) the push slides the feet.
TEST(PlanSimulation, OnIceThePushedFeetSlip) {
  const PlannedDefault& p = plannedDefault();
  PlanReference one = p.reference;
  one.nodes.resize(1);
  for (Obstacle& o : one.obstacles) o.friction = 0.01;
  const MujocoModel model(p.robot.model, p.shapes, one.obstacles, contactPads(p.robot));
  SimulationSettings settings;
  settings.motion = false;
  const SimulationReport report = simulatePlan(model, one, settings);
  double slip = 0.0;
  for (const RunReport& run : report.nodes[0].pushes) slip = std::max(slip, run.maxSlip);
  EXPECT_GT(slip, settings.slipTolerance) << briefReport(report, settings);
  EXPECT_FALSE(report.nodes[0].holds);
}

TEST(PlanSimulation, APlanWithoutMotionIsRefusedNamingTheFileAndField) {
  const PlannedDefault& p = plannedDefault();
  formats::PlanFile file = p.file;
  file.hasMotion = false;
  file.motion.clear();
  try {
    planReference(file, p.robot);
    FAIL() << "accepted a plan without a motion";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.path + ": motion: missing"), std::string::npos) << e.what();
  }
}

TEST(PlanSimulation, AReferenceNamingAnUnknownSurfaceOrJointIsRefused) {
  const PlannedDefault& p = plannedDefault();
  formats::PlanFile file = p.file;
  file.nodes[0].contacts[0].robotSurface = "tail";
  EXPECT_THROW(
      {
        try {
          planReference(file, p.robot);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("nodes[0].contacts[0].robot_surface"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  file = p.file;
  file.motion[3].torques.emplace_back("WING_JOINT", 1.0);
  EXPECT_THROW(planReference(file, p.robot), std::runtime_error);
}

// A model MuJoCo cannot build (a flat convex hull has no volume) is an error that
// says MuJoCo refused it, not a crash.
TEST(MujocoModel, AModelMujocoCannotBuildIsAClearError) {
  const planner::Robot robot = formats::loadRobot(sidecar());
  collision::CollisionModel shapes = robot.collision;
  shapes.addRobotConvexHull(robot.model, "BODY", kinematics::Transform{},
                            {Vector3(0, 0, 0), Vector3(0.1, 0, 0), Vector3(0, 0.1, 0)});
  std::vector<ContactPad> flat = contactPads(robot);
  flat.front().halfExtents.z() = 0.0;
  try {
    const MujocoModel model(robot.model, robot.collision, {}, flat);
    FAIL() << "a pad without thickness was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contact pad " + robot.surfaces.front().name), std::string::npos) << e.what();
  }
  try {
    const MujocoModel model(robot.model, shapes, {});
    FAIL() << "MuJoCo built a model with a flat mesh";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo could not build it"), std::string::npos) << e.what();
  }
}

TEST(SimulationSettings, BadValuesAreRefusedNamingTheField) {
  SimulationSettings s;
  s.servoErrorAtEffort = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.model.timestep = 0.01;
  s.model.contactTimeConstant = 0.005;
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact_time_constant"), std::string::npos) << e.what();
  }
  s = {};
  s.threads = -1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace stance::physics
