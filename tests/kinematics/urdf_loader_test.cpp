// The URDF loader: structure of the built model and one test per error case.
#include <gtest/gtest.h>

#include <string>

#include "stance/kinematics/kinematics.hpp"

namespace stance::kinematics {
namespace {

const std::string kLink = R"(<link name="NAME"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";

std::string link(const std::string& name) {
  std::string s = kLink;
  s.replace(s.find("NAME"), 4, name);
  return s;
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
         child + "\"/><axis xyz=\"0 0 1\"/>" + extra + "</joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

// Expects loading to throw a ModelError whose message contains every fragment.
void expectError(const std::string& xml, std::initializer_list<std::string> fragments) {
  try {
    loadUrdfString(xml, "bad.urdf");
    FAIL() << "expected a ModelError for:\n" << xml;
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.urdf"), std::string::npos) << message;
    for (const std::string& f : fragments) EXPECT_NE(message.find(f), std::string::npos) << message;
  }
}

TEST(UrdfLoader, BuildsTreeAndMergesFixedJoints) {
  const std::string xml = robot(link("base") + link("a") + link("b") + link("tool") +
                                joint("j1", "revolute", "base", "a") + joint("j2", "prismatic", "a", "b") +
                                joint("fix", "fixed", "b", "tool", ""));
  const Model model = loadUrdfString(xml, "ok.urdf");
  EXPECT_EQ(model.nq, 7 + 2);
  EXPECT_EQ(model.nv, 6 + 2);
  EXPECT_EQ(model.bodyCount(), 3);
  EXPECT_NEAR(model.totalMass, 4.0, 1e-15);
  EXPECT_NEAR(model.inertia[model.bodyIndexOrThrow("b")].mass, 2.0, 1e-15);  // tool merged into b
  EXPECT_EQ(model.frames[model.frameIndexOrThrow("tool")].body, model.bodyIndexOrThrow("b"));
  EXPECT_EQ(model.jointType[model.jointIndexOrThrow("j2")], JointType::Prismatic);
  EXPECT_EQ(model.lowerLimit[model.qIndex[model.jointIndexOrThrow("j1")]], -1.0);
  EXPECT_THROW(model.frameIndexOrThrow("nope"), std::out_of_range);
}

TEST(UrdfLoader, FixedBaseOption) {
  const std::string xml = robot(link("base") + link("a") + joint("j1", "continuous", "base", "a", ""));
  const Model model = loadUrdfString(xml, "ok.urdf", {RootJoint::Fixed});
  EXPECT_EQ(model.nq, 1);
  EXPECT_EQ(model.nv, 1);
  EXPECT_EQ(model.lowerLimit[0], -kInfinity);
}

TEST(UrdfLoader, MissingFile) { EXPECT_THROW(loadUrdfFile("/nonexistent/robot.urdf"), ModelError); }

TEST(UrdfLoader, MalformedXml) { expectError("<robot name=\"r\"><link name=\"a\">", {"urdfdom"}); }

TEST(UrdfLoader, UnknownJointType) {
  expectError(robot(link("base") + link("a") + joint("j", "bendy", "base", "a")), {"<robot>", "bendy"});
}

TEST(UrdfLoader, PlanarAndFloatingJointsInsideTheTree) {
  expectError(robot(link("base") + link("a") + joint("j", "planar", "base", "a", "")), {"joint 'j'", "planar"});
  expectError(robot(link("base") + link("a") + joint("j", "floating", "base", "a", "")), {"joint 'j'", "floating"});
}

TEST(UrdfLoader, MimicJoint) {
  expectError(robot(link("base") + link("a") + link("b") + joint("j1", "revolute", "base", "a") +
                    joint("j2", "revolute", "a", "b",
                          R"(<limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/>)")),
              {"joint 'j2'", "mimic"});
}

TEST(UrdfLoader, MissingLink) {
  expectError(robot(link("base") + joint("j", "revolute", "base", "ghost")), {"ghost"});
}

TEST(UrdfLoader, Cycle) {
  expectError(robot(link("a") + link("b") + joint("j1", "revolute", "a", "b") + joint("j2", "revolute", "b", "a")),
              {"<robot>"});
}

TEST(UrdfLoader, NaNInOrigin) {
  expectError(robot(link("base") + link("a") +
                    joint("j", "revolute", "base", "a",
                          R"(<origin xyz="0 nan 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)")),
              {"[j]", "nan"});
}

TEST(UrdfLoader, NaNMass) {
  std::string bad = link("a");
  bad.replace(bad.find("value=\"1\""), 9, "value=\"nan\"");
  expectError(robot(link("base") + bad + joint("j", "revolute", "base", "a")), {"nan"});
}

TEST(UrdfLoader, NegativeMass) {
  std::string bad = link("a");
  bad.replace(bad.find("value=\"1\""), 9, "value=\"-2\"");
  expectError(robot(link("base") + bad + joint("j", "revolute", "base", "a")), {"link 'a'", "mass"});
}

TEST(UrdfLoader, IndefiniteInertia) {
  std::string bad = link("a");
  bad.replace(bad.find("ixx=\"0.1\""), 9, "ixx=\"-5\"");
  expectError(robot(link("base") + bad + joint("j", "revolute", "base", "a")), {"link 'a'", "inertia"});
}

TEST(UrdfLoader, NonUnitAxis) {
  std::string j = joint("j", "revolute", "base", "a");
  j.replace(j.find("0 0 1"), 5, "0 0 2");
  expectError(robot(link("base") + link("a") + j), {"joint 'j' <axis>", "unit"});
}

TEST(UrdfLoader, SlightlyOffUnitAxisIsNormalised) {
  std::string j = joint("j", "revolute", "base", "a");
  j.replace(j.find("0 0 1"), 5, "0 0 1.0001");
  const Model model = loadUrdfString(robot(link("base") + link("a") + j), "ok.urdf");
  EXPECT_NEAR(model.jointAxis[1].norm(), 1.0, 1e-15);
}

TEST(UrdfLoader, ZeroAxis) {
  std::string j = joint("j", "revolute", "base", "a");
  j.replace(j.find("0 0 1"), 5, "0 0 0");
  expectError(robot(link("base") + link("a") + j), {"joint 'j'"});
}

TEST(UrdfLoader, LowerAboveUpper) {
  expectError(robot(link("base") + link("a") +
                    joint("j", "revolute", "base", "a", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)")),
              {"joint 'j' <limit>", "lower"});
}

TEST(UrdfLoader, RevoluteWithoutLimit) {
  expectError(robot(link("base") + link("a") + joint("j", "revolute", "base", "a", "")), {});
}

}  // namespace
}  // namespace stance::kinematics
