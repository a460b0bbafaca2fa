// Reading PLAN.json back: the fields the viewer needs, and errors that name the
// file and the field for a missing file, malformed JSON and missing or mistyped
// fields.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "stance/formats/plan_file.hpp"
#include "viewer_test_support.hpp"

namespace stance::viewer {
namespace {

using testing::glassPlanPath;
using testing::glassPlanText;
using Json = nlohmann::json;

// The error message of parsing `text` as a plan, "" when it parses.
std::string parseError(const std::string& text) {
  try {
    formats::parsePlanText(text, "edited.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string editedPlanError(void (*edit)(Json&)) {
  Json plan = Json::parse(glassPlanText());
  edit(plan);
  return parseError(plan.dump());
}

TEST(PlanFile, ReadsWhatThePlannerWrote) {
  const formats::PlanFile plan = formats::readPlanFile(glassPlanPath());
  EXPECT_EQ(plan.path, glassPlanPath());
  EXPECT_EQ(plan.scenario, "sit_glass");
  EXPECT_EQ(plan.robot, "hrp2c");
  EXPECT_EQ(plan.qNames.size(), 37u);
  ASSERT_EQ(plan.heldTools.size(), 1u);
  EXPECT_EQ(plan.heldTools[0], "glass");
  ASSERT_EQ(plan.nodes.size(), 2u);
  EXPECT_EQ(plan.nodes[1].id, 1);
  EXPECT_EQ(plan.nodes[1].q.size(), 37);
  ASSERT_EQ(plan.nodes[1].contacts.size(), 2u);
  EXPECT_EQ(plan.nodes[1].contacts[0].robotSurface, "r_sole");
  EXPECT_EQ(plan.nodes[1].contacts[0].environmentSurface, "floor");
  EXPECT_TRUE(plan.nodes[1].contacts[0].fixed);
  EXPECT_FALSE(plan.nodes[1].contacts[1].fixed);
  ASSERT_EQ(plan.exploration.size(), 3u);
  EXPECT_FALSE(plan.exploration[2].kept);
  EXPECT_NEAR(plan.exploration[2].waist.y(), 0.05, 1e-15);
  ASSERT_EQ(plan.objects.size(), 3u);  // floor, chair, table
  EXPECT_TRUE(plan.objects[0].floor);
  EXPECT_EQ(plan.objects[1].name, "chair");
  EXPECT_NEAR(plan.objects[1].size.z(), 0.42, 1e-15);
  EXPECT_EQ(plan.surfaces.size(), 3u);  // floor, seat, table_top
  ASSERT_TRUE(plan.hasMotion);
  EXPECT_TRUE(plan.motionComplete);
  ASSERT_EQ(plan.motion.size(), 3u);
  EXPECT_DOUBLE_EQ(plan.motion[2].time, 1.0);
  EXPECT_NEAR(plan.motion[2].q[0] - plan.motion[0].q[0], 0.3, 1e-15);
}

TEST(PlanFile, AMotionIsOptionalAndItsTimesMustNotGoBack) {
  EXPECT_EQ(editedPlanError([](Json& p) { p.erase("motion"); }), "");
  EXPECT_FALSE(formats::parsePlanText(Json::parse(glassPlanText()).dump(), "x.json").motion.empty());
  const std::string error = editedPlanError([](Json& p) { p["motion"]["transitions"][0]["samples"][2]["t"] = 0.1; });
  EXPECT_NE(error.find("edited.json: motion.transitions[0].samples[2].t: expected a time not before the last"),
            std::string::npos)
      << error;
  const std::string size = editedPlanError([](Json& p) { p["motion"]["transitions"][0]["samples"][1]["q"] = {1.0}; });
  EXPECT_NE(size.find("motion.transitions[0].samples[1].q: expected 37 numbers"), std::string::npos) << size;
}

TEST(PlanFile, MissingFileNamesIt) {
  try {
    formats::readPlanFile("/nonexistent/plan.json");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/plan.json"), std::string::npos) << e.what();
  }
}

TEST(PlanFile, MalformedJsonNamesFileLineAndColumn) {
  const std::string error = parseError("{\n  \"format\": \"stance-plan\",\n  \"version\": ]\n}");
  EXPECT_NE(error.find("edited.json: not valid JSON"), std::string::npos) << error;
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_NE(parseError("").find("edited.json"), std::string::npos);
  EXPECT_NE(parseError("[1, 2]").find("expected a JSON object"), std::string::npos);
}

TEST(PlanFile, MissingFieldIsNamedWithItsPath) {
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1].erase("q"); }), "edited.json: nodes[1].q: missing");
  EXPECT_EQ(editedPlanError([](Json& p) { p.erase("robot"); }), "edited.json: robot: missing");
  EXPECT_EQ(editedPlanError([](Json& p) { p["environment"]["objects"][1].erase("size"); }),
            "edited.json: environment.objects[1].size: missing");
}

TEST(PlanFile, MistypedFieldIsNamedWithWhatWasExpected) {
  EXPECT_EQ(editedPlanError([](Json& p) { p["version"] = "1"; }), "edited.json: version: expected an integer");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][0]["q"][7] = "x"; }),
            "edited.json: nodes[0].q[7]: expected a number");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][0]["contacts"][1]["fixed"] = 1; }),
            "edited.json: nodes[0].contacts[1].fixed: expected true or false");
  EXPECT_EQ(editedPlanError([](Json& p) { p["environment"]["objects"][1]["kind"] = "cone"; }),
            "edited.json: environment.objects[1].kind: expected \"floor\" or \"box\", got \"cone\"");
  EXPECT_EQ(editedPlanError([](Json& p) { p["environment"]["surfaces"][1]["quaternion"] = {0, 0, 0, 2}; }),
            "edited.json: environment.surfaces[1].quaternion: expected a unit quaternion");
  EXPECT_EQ(editedPlanError([](Json& p) { p["format"] = "other"; }),
            "edited.json: format: expected \"stance-plan\", got \"other\"");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"] = Json::array(); }), "edited.json: nodes: expected at least one node");
}

// What a damaged or hand-edited file may hold that no planner writes: numbers beyond
// any plan's (which would reach the page as infinities), numbers beyond a double,
// a node list that is not a path from the root, contacts on surfaces the plan's
// environment does not have.
TEST(PlanFile, RefusesWhatNoPlanHolds) {
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1]["q"][10] = 1e308; }),
            "edited.json: nodes[1].q[10]: expected a finite number of magnitude at most 1e9");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1]["potential"] = -1e300; }),
            "edited.json: nodes[1].potential: expected a finite number of magnitude at most 1e9");
  EXPECT_EQ(editedPlanError([](Json& p) { p["exploration"][0]["waist"][2] = 2e9; }),
            "edited.json: exploration[0].waist[2]: expected a finite number of magnitude at most 1e9");
  std::string text = glassPlanText();
  text.replace(text.find("\"potential\": "), 13, "\"potential\": 1e400, \"was\": ");
  const std::string overflow = parseError(text);
  EXPECT_NE(overflow.find("edited.json: not valid JSON"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("1e400"), std::string::npos) << overflow;
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1]["id"] = p["nodes"][0]["id"]; }),
            "edited.json: nodes[1].id: expected an id of its own, got 0, the id of nodes[0]");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1]["parent"] = p["nodes"][1]["id"]; }),
            "edited.json: nodes[1].parent: expected 0, the id of the node before, got 1");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][0]["parent"] = 1; }),
            "edited.json: nodes[0].parent: expected -1 (the first node is the search's root), got 1");
  EXPECT_EQ(editedPlanError([](Json& p) { p["nodes"][1]["contacts"][0]["environment_surface"] = "moon"; }),
            "edited.json: nodes[1].contacts[0].environment_surface: expected a surface of environment.surfaces, got "
            "'moon'");
  const std::string held = editedPlanError(
      [](Json& p) { p["motion"]["transitions"][0]["samples"][1]["contacts"][0]["environment_surface"] = "moon"; });
  EXPECT_NE(held.find("contacts.environment_surface: expected a surface of environment.surfaces, got 'moon'"),
            std::string::npos)
      << held;
  // Plans written before parents were: read as a path.
  EXPECT_EQ(editedPlanError([](Json& p) {
              for (Json& node : p["nodes"]) node.erase("parent");
            }),
            "");
}

TEST(PlanFile, HeldToolsAndExplorationAreOptional) {
  Json plan = Json::parse(glassPlanText());
  plan.erase("held_tools");
  plan.erase("exploration");
  const formats::PlanFile read = formats::parsePlanText(plan.dump(), "old.json");
  EXPECT_TRUE(read.heldTools.empty());
  EXPECT_TRUE(read.exploration.empty());
}

}  // namespace
}  // namespace stance::viewer
