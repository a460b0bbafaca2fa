// A planning problem built in code with ScenarioBuilder is the one the scenario file
// describes: the stairs built from the same numbers plan the same plan, node for
// node; bad names, a start that does not hold its contacts, a missing goal and
// settings out of range are refused naming what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/scenario_builder.hpp"

namespace stance::planner {
namespace {

const std::string kSource = STANCE_SOURCE_DIR;

Eigen::VectorXd halfSittingAt(const Robot& robot, double x, double z) {
  Eigen::VectorXd q = robot.postures.at("half_sitting");
  q[0] = x;
  q[2] = z;
  return q;
}

// scenarios/stairs.yaml, written in code.
ScenarioBuilder stairs() {
  Robot robot = formats::loadRobot(kSource + "/robots/hrp2c/hrp2c.stance.yaml");
  Environment env;
  env.addFloor("floor");
  const struct {
    const char *box, *tread;
    double x, height, depth;
  } steps[] = {{"step_1", "step_1_tread", 0.50, 0.15, 0.30},
               {"step_2", "step_2_tread", 0.80, 0.30, 0.30},
               {"landing", "landing_top", 1.35, 0.45, 0.80}};
  for (const auto& s : steps) {
    env.addBox(s.box, Transform(Matrix3::Identity(), Vector3(s.x, 0.0, s.height / 2)), Vector3(s.depth, 1.0, s.height));
    env.addBoxFaceSurface(s.tread, s.box, BoxFace::PlusZ, 0.7, 0.005);
  }
  const double z = 0.6486973981146498;
  const Eigen::VectorXd start = halfSittingAt(robot, 0.0, z);
  const std::vector<Eigen::VectorXd> guide = {start, halfSittingAt(robot, 0.471, z + 0.15),
                                              halfSittingAt(robot, 0.771, z + 0.30),
                                              halfSittingAt(robot, 1.25, z + 0.45)};
  ScenarioBuilder b(std::move(robot), std::move(env), "stairs");
  b.start(start, {{"r_sole", "floor"}, {"l_sole", "floor"}})
      .guide(guide)
      .candidates({"r_sole", "l_sole"}, {"floor", "step_1_tread", "step_2_tread", "landing_top"})
      .bodyField("r_sole")
      .bodyField("l_sole")
      .goalContacts({{"r_sole", "landing_top"}, {"l_sole", "landing_top"}});
  b.posture().referenceWeight = 3.0;
  b.planner().maxNodes = 2000;
  b.planner().maxSeconds = 30;
  return b;
}

TEST(ScenarioBuilder, TheStairsBuiltInCodePlanAsTheFileDoes) {
  const Scenario file = formats::loadScenario(kSource + "/scenarios/stairs.yaml");
  const Scenario code = stairs().build();
  ASSERT_EQ(code.startContacts.size(), file.startContacts.size());
  for (std::size_t i = 0; i < file.startContacts.size(); ++i) {
    EXPECT_TRUE(code.startContacts[i].sameSurfaces(file.startContacts[i]));
    EXPECT_LE((code.startContacts[i].worldFromRobotSurface.translation -
               file.startContacts[i].worldFromRobotSurface.translation).norm(), 1e-12);
  }
  ASSERT_EQ(code.candidates.size(), file.candidates.size());
  const Plan a = planContacts(file), b = planContacts(code);
  ASSERT_TRUE(b.statistics.success) << toString(b.statistics.stopReason);
  EXPECT_EQ(a.statistics.nodesGenerated, b.statistics.nodesGenerated);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_LE((a.nodes[i].q - b.nodes[i].q).cwiseAbs().maxCoeff(), 1e-9) << "node " << i;
  }
  EXPECT_EQ(a.motion.complete, b.motion.complete);
}

std::string refusal(const std::function<void(ScenarioBuilder&)>& spoil) {
  try {
    ScenarioBuilder b = stairs();
    spoil(b);
    b.build();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ScenarioBuilder, RefusesWhatIsWrongNamingIt) {
  auto expect = [](const std::function<void(ScenarioBuilder&)>& spoil, const std::string& part) {
    const std::string message = refusal(spoil);
    EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  expect([](ScenarioBuilder& b) { b.goalContacts({{"r_hand", "landing_top"}}); },
         "goal.contacts[0]: expected a contact surface of robot 'hrp2c'");
  expect([](ScenarioBuilder& b) { b.candidates({"r_sole"}, {"roof"}); },
         "candidates.environment_surfaces[0]: expected an environment surface (floor, step_1_tread");
  expect([](ScenarioBuilder& b) { b.goalRegion("tail", Vector3::Zero(), Vector3::Ones()); }, "goal.frame");
  expect([](ScenarioBuilder& b) { b.bodyField("nose"); }, "potential.body_fields[2].frame");
  expect([](ScenarioBuilder& b) { b.notAlone({"r_sole", "third_foot"}); }, "candidates.not_alone[1]");
  // A start 3 cm above the floor does not hold its soles.
  expect(
      [](ScenarioBuilder& b) {
        Eigen::VectorXd q = halfSittingAt(b.robot(), 0.0, 0.68);
        b.start(q, {{"r_sole", "floor"}});
      },
      "start_contacts[0]: expected robot surface 'r_sole' lying on 'floor' in the start posture, but it is 0.03");
  expect([](ScenarioBuilder& b) { b.start(Eigen::VectorXd::Zero(3), {{"r_sole", "floor"}}); }, "start.posture");
  expect([](ScenarioBuilder& b) { b.start(halfSittingAt(b.robot(), 0.0, 0.6487), {}); }, "start_contacts");
  expect([](ScenarioBuilder& b) { b.planner().maxNodes = 0; }, "stairs: limits.max_nodes");
  expect([](ScenarioBuilder& b) { b.potential().alpha = std::nan(""); }, "potential.alpha");
  expect([](ScenarioBuilder& b) { b.guide({Eigen::VectorXd::Zero(4)}); }, "guide[0]");
  expect([](ScenarioBuilder& b) { b.task(nullptr); }, "tasks");
  // No start, or no goal.
  Robot robot = formats::loadRobot(kSource + "/robots/hrp2c/hrp2c.stance.yaml");
  Environment env;
  env.addFloor("floor");
  ScenarioBuilder bare(std::move(robot), std::move(env), "bare");
  EXPECT_THROW(bare.build(), std::invalid_argument);
  ScenarioBuilder noGoal = stairs();
  ScenarioBuilder& b = noGoal.goalContacts({});
  try {
    b.build();
    ADD_FAILURE() << "no goal was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal: expected goal contacts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stance::planner
