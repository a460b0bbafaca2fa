// The JSON plan writer: its output parses back (yaml-cpp reads JSON) to the same
// values, and it writes the whole plan or nothing, never leaving a temporary file.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <thread>

#include "stance/formats/scenario_file.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/formats/atomic_file.hpp"
#include "stance/planner/plan.hpp"

namespace stance::planner {
namespace {

namespace fs = std::filesystem;

const Scenario& scenario() {
  static const Scenario s = formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/minimal.yaml");
  return s;
}

// A fresh empty directory per test.
class PlanWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device seed;
    directory_ = fs::temp_directory_path() / ("stance_plan_writer_" + std::to_string(seed()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    return names;
  }

  static Plan twoNodePlan() {
    const Scenario& s = scenario();
    const kinematics::Model& model = s.robot->model;
    Plan plan;
    plan.scenario = s.name;
    kinematics::Data data(model);
    for (int i = 0; i < 2; ++i) {
      PlanNode node;
      node.id = 3 * i;
      node.parent = i == 0 ? -1 : 0;
      node.contacts = s.startContacts;
      node.q = s.startPosture;
      node.q[0] += 0.1 * i + 1.0 / 3.0;  // a number that needs all 17 digits
      kinematics::forwardKinematics(model, data, node.q);
      node.centerOfMass = kinematics::centerOfMass(model, data);
      for (std::size_t c = 0; c < node.contacts.size(); ++c) {
        std::vector<Vector3> forces;
        for (std::size_t v = 0; v < s.robot->surfaces[node.contacts[c].robotSurface].polygon.size(); ++v) {
          forces.emplace_back(0.1 * v, -0.2 * c, 142.25 + v);
        }
        node.vertexForces.push_back(forces);
      }
      node.potential = -1.5 * i + 1e-300;
      plan.nodes.push_back(node);
    }
    plan.statistics.success = true;
    plan.statistics.stopReason = StopReason::GoalReached;
    plan.statistics.nodesGenerated = 17;
    plan.statistics.postureGenerations = 40;
    plan.statistics.postureSuccesses = 20;
    plan.statistics.discardedTooClose = 3;
    plan.statistics.treeSize = 18;
    plan.statistics.bestPotential = -2.75;
    plan.statistics.seconds = 0.125;
    plan.statistics.threads = 2;
    plan.statistics.seed = 7;
    plan.statistics.bodyFields = false;
    return plan;
  }

  fs::path directory_;
};

Eigen::VectorXd vectorOf(const YAML::Node& node) {
  Eigen::VectorXd v(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) v[static_cast<Eigen::Index>(i)] = node[i].as<double>();
  return v;
}

TEST_F(PlanWriter, RoundTripsThroughAJsonParser) {
  const Scenario& s = scenario();
  const kinematics::Model& model = s.robot->model;
  Plan plan = twoNodePlan();
  plan.scenario = "quote \" backslash \\ newline \n tab \t control \x01 utf-8 \xc3\xa9";
  plan.exploration = {{Vector3(0.1, 0.2, 0.6), true}, {Vector3(0.3, -0.1, 0.5), false}};
  const std::string path = (directory_ / "plan.json").string();
  formats::writePlanJson(plan, s, path);
  EXPECT_EQ(files(), std::vector<std::string>{"plan.json"});

  const YAML::Node json = YAML::LoadFile(path);
  EXPECT_EQ(json["format"].as<std::string>(), "stance-plan");
  EXPECT_EQ(json["version"].as<int>(), 1);
  EXPECT_EQ(json["scenario"].as<std::string>(), plan.scenario);
  EXPECT_EQ(json["robot"].as<std::string>(), "hrp2c");
  ASSERT_EQ(static_cast<int>(json["q_names"].size()), model.nq);
  EXPECT_EQ(json["q_names"][0].as<std::string>(), "root_x");
  EXPECT_EQ(json["q_names"][6].as<std::string>(), "root_qw");
  for (Index body = 1; body < model.bodyCount(); ++body) {
    EXPECT_EQ(json["q_names"][model.qIndex[body]].as<std::string>(), model.jointNames[body]);
  }

  const YAML::Node stats = json["statistics"];
  EXPECT_TRUE(stats["success"].as<bool>());
  EXPECT_EQ(stats["stop_reason"].as<std::string>(), "goal reached");
  EXPECT_EQ(stats["nodes_generated"].as<int>(), 17);
  EXPECT_EQ(stats["posture_generations"].as<int>(), 40);
  EXPECT_EQ(stats["posture_successes"].as<int>(), 20);
  EXPECT_EQ(stats["discarded_too_close"].as<int>(), 3);
  EXPECT_EQ(stats["tree_size"].as<int>(), 18);
  EXPECT_EQ(stats["best_potential"].as<double>(), -2.75);
  EXPECT_EQ(stats["seconds"].as<double>(), 0.125);
  EXPECT_EQ(stats["threads"].as<int>(), 2);
  EXPECT_EQ(stats["seed"].as<unsigned>(), 7u);
  EXPECT_FALSE(stats["body_fields"].as<bool>());

  ASSERT_EQ(json["nodes"].size(), 2u);
  kinematics::Data data(model);
  for (std::size_t i = 0; i < 2; ++i) {
    const PlanNode& node = plan.nodes[i];
    const YAML::Node out = json["nodes"][i];
    EXPECT_EQ(out["id"].as<int>(), node.id);
    EXPECT_EQ(out["parent"].as<int>(), node.parent);
    EXPECT_EQ(out["potential"].as<double>(), node.potential);  // exact: %.17g round-trips
    EXPECT_EQ(vectorOf(out["q"]), node.q);
    EXPECT_EQ(Vector3(vectorOf(out["com"])), node.centerOfMass);
    ASSERT_EQ(out["contacts"].size(), node.contacts.size());
    for (std::size_t c = 0; c < node.contacts.size(); ++c) {
      const YAML::Node contact = out["contacts"][c];
      EXPECT_EQ(contact["robot_surface"].as<std::string>(), s.robot->surfaces[node.contacts[c].robotSurface].name);
      EXPECT_EQ(contact["environment_surface"].as<std::string>(), "floor");
      EXPECT_TRUE(contact["fixed"].as<bool>());
      EXPECT_EQ(Vector3(vectorOf(contact["placement"]["position"])), node.contacts[c].worldFromRobotSurface.translation);
      const Eigen::VectorXd xyzw = vectorOf(contact["placement"]["quaternion"]);
      const kinematics::Quaternion quaternion(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
      EXPECT_TRUE(quaternion.toRotationMatrix().isApprox(node.contacts[c].worldFromRobotSurface.rotation, 1e-14));
      ASSERT_EQ(out["forces"][c].size(), node.vertexForces[c].size());
      for (std::size_t v = 0; v < node.vertexForces[c].size(); ++v) {
        EXPECT_EQ(Vector3(vectorOf(out["forces"][c][v])), node.vertexForces[c][v]);
      }
    }
    // Every robot surface, placed by forward kinematics of q.
    kinematics::forwardKinematics(model, data, node.q);
    ASSERT_EQ(out["surfaces"].size(), s.robot->surfaces.size());
    for (const RobotSurface& surface : s.robot->surfaces) {
      const Transform world = kinematics::frameTransform(model, data, surface.frame);
      const YAML::Node placed = out["surfaces"][surface.name];
      ASSERT_TRUE(placed.IsMap()) << surface.name;
      EXPECT_TRUE(Vector3(vectorOf(placed["position"]))
                      .isApprox(world.act(Vector3(surface.centre.x(), surface.centre.y(), 0.0)), 1e-15));
      EXPECT_TRUE(Vector3(vectorOf(placed["normal"])).isApprox(world.rotation.col(2), 1e-15));
    }
  }

  ASSERT_EQ(json["exploration"].size(), 2u);
  EXPECT_EQ(Vector3(vectorOf(json["exploration"][1]["waist"])), Vector3(0.3, -0.1, 0.5));
  EXPECT_FALSE(json["exploration"][1]["kept"].as<bool>());

  const YAML::Node env = json["environment"];
  ASSERT_EQ(env["objects"].size(), 2u);
  EXPECT_EQ(env["objects"][0]["kind"].as<std::string>(), "floor");
  EXPECT_EQ(env["objects"][1]["name"].as<std::string>(), "step");
  EXPECT_EQ(Vector3(vectorOf(env["objects"][1]["size"])), Vector3(0.4, 0.6, 0.2));
  ASSERT_EQ(env["surfaces"].size(), 2u);
  EXPECT_EQ(env["surfaces"][1]["name"].as<std::string>(), "step_top");
  EXPECT_EQ(env["surfaces"][1]["object"].as<std::string>(), "step");
  EXPECT_EQ(env["surfaces"][1]["polygon"].size(), 4u);
  EXPECT_EQ(env["surfaces"][1]["friction"].as<double>(), 0.6);
}

TEST_F(PlanWriter, NoExplorationKeyWhenNoneWasRecorded) {
  const std::string path = (directory_ / "plan.json").string();
  formats::writePlanJson(twoNodePlan(), scenario(), path);
  EXPECT_FALSE(YAML::LoadFile(path)["exploration"]);
}

TEST_F(PlanWriter, ReplacesAnExistingPlanWhole) {
  const std::string path = (directory_ / "plan.json").string();
  { std::ofstream(path) << "old contents"; }
  formats::writePlanJson(twoNodePlan(), scenario(), path);
  EXPECT_EQ(YAML::LoadFile(path)["nodes"].size(), 2u);
  EXPECT_EQ(files(), std::vector<std::string>{"plan.json"});
}

// A writer killed (SIGKILL) at random moments, over and over, while it replaces a
// 4 MB file with one of two contents: the file is always one of them, whole; only
// temporary files can be left behind.
TEST_F(PlanWriter, AWriterKilledAtRandomMomentsLeavesTheFileWhole) {
  const std::string path = (directory_ / "plan.json").string();
  const std::string a(4 << 20, 'a'), b(4 << 20, 'b');
  formats::writeFileAtomically(path, a);
  std::mt19937 random(7);
  for (int trial = 0; trial < 24; ++trial) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 0;; ++k) formats::writeFileAtomically(path, k % 2 ? a : b);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 60000)(random)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    std::ifstream file(path, std::ios::binary);
    ASSERT_TRUE(file) << "trial " << trial << ": the file is gone";
    const std::string contents((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(contents == a || contents == b) << "trial " << trial << ": " << contents.size() << " bytes";
  }
  for (const std::string& name : files()) {
    EXPECT_TRUE(name == "plan.json" || name.rfind("plan.json.tmp-", 0) == 0) << name;
  }
}

// The disk filling up at any byte of the write (a file-size limit in a child makes
// write() fail there, as a full disk does): an error naming the file, the old plan
// untouched, no temporary file left.
TEST_F(PlanWriter, AWriteCutShortAtAnyByteLeavesTheOldPlanAndNoTemporaryFile) {
  const std::string path = (directory_ / "plan.json").string();
  { std::ofstream(path) << "old contents"; }
  const std::string text(200000, 'x');
  for (const rlim_t cut : {rlim_t{0}, rlim_t{1}, rlim_t{4095}, rlim_t{4096}, rlim_t{65537}, rlim_t{199999}}) {
    SCOPED_TRACE(cut);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
      const rlimit limit{cut, cut};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(10);
      try {
        formats::writeFileAtomically(path, text);
      } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        ::_exit(message.rfind(path + ": cannot write: ", 0) == 0 ? 0 : 11);
      }
      ::_exit(12);  // written past the limit: the test cannot cut it
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "10: no limit set, 11: another message, 12: no error";
    std::ifstream file(path);
    const std::string contents((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(contents, "old contents");
    EXPECT_EQ(files(), std::vector<std::string>{"plan.json"});
  }
}

TEST_F(PlanWriter, MissingDirectoryThrowsNamingThePathAndWritesNothing) {
  const std::string path = (directory_ / "no_such_dir" / "plan.json").string();
  try {
    formats::writePlanJson(twoNodePlan(), scenario(), path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(PlanWriter, NonFiniteValuesAreRefusedAndTheOldPlanStays) {
  const std::string path = (directory_ / "plan.json").string();
  { std::ofstream(path) << "old contents"; }
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  for (const double value : bad) {
    Plan inQ = twoNodePlan();
    inQ.nodes[1].q[9] = value;
    Plan inForce = twoNodePlan();
    inForce.nodes[0].vertexForces[1][2].y() = value;
    Plan inStatistics = twoNodePlan();
    inStatistics.statistics.bestPotential = value;
    for (const Plan* plan : {&inQ, &inForce, &inStatistics}) {
      try {
        formats::writePlanJson(*plan, scenario(), path);
        FAIL() << "a non-finite value was written";
      } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
      }
    }
  }
  std::ifstream in(path);
  const std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(contents, "old contents");
  EXPECT_EQ(files(), std::vector<std::string>{"plan.json"});
}

TEST_F(PlanWriter, MessageNamesTheBadEntry) {
  Plan plan = twoNodePlan();
  plan.nodes[1].q[9] = std::numeric_limits<double>::quiet_NaN();
  try {
    formats::writePlanJson(plan, scenario(), (directory_ / "plan.json").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nodes[1].q[9]"), std::string::npos) << e.what();
  }
}

TEST_F(PlanWriter, WrongConfigurationSizeIsRefused) {
  Plan plan = twoNodePlan();
  plan.nodes[0].q.conservativeResize(5);
  EXPECT_THROW(formats::writePlanJson(plan, scenario(), (directory_ / "plan.json").string()), std::runtime_error);
  EXPECT_TRUE(files().empty());
}

TEST_F(PlanWriter, TargetThatIsADirectoryLeavesNoTemporaryFile) {
  fs::create_directory(directory_ / "plan.json");
  EXPECT_THROW(formats::writePlanJson(twoNodePlan(), scenario(), (directory_ / "plan.json").string()), std::runtime_error);
  EXPECT_EQ(files(), std::vector<std::string>{"plan.json"});
  EXPECT_TRUE(fs::is_directory(directory_ / "plan.json"));
}

}  // namespace
}  // namespace stance::planner
