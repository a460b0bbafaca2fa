// The page `stance view` writes: self-contained (no external resource), the scene
// escaped so that no name can end its script element, written whole or not at all,
// and clear errors for unknown robots.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stance/viewer/viewer.hpp"
#include "viewer_test_support.hpp"

namespace stance::viewer {
namespace {

namespace fs = std::filesystem;
using testing::glassPlanPath;
using testing::glassPlanText;
using testing::robotsDirectory;

ViewOptions options() {
  ViewOptions o;
  o.robotsDirectory = robotsDirectory();
  return o;
}

std::string read(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// True when some element opened by `tag` carries `attribute` before its '>'.
bool hasAttribute(const std::string& page, const std::string& tag, const std::string& attribute) {
  for (std::size_t at = page.find(tag); at != std::string::npos; at = page.find(tag, at + 1)) {
    const std::string element = page.substr(at, page.find('>', at) - at);
    if (element.find(attribute) != std::string::npos) return true;
  }
  return false;
}

class ViewerPage : public testing::ScratchDirectory {
 protected:
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string writeEditedPlan(const std::string& name, void (*edit)(nlohmann::json&)) const {
    nlohmann::json plan = nlohmann::json::parse(glassPlanText());
    edit(plan);
    const std::string path = (directory_ / name).string();
    std::ofstream(path) << plan.dump();
    return path;
  }
};

TEST_F(ViewerPage, IsOneSelfContainedFile) {
  const std::string page = viewerPageForPlan(glassPlanPath(), options());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // Two inline scripts (the scene, the bundle), nothing loaded from elsewhere.
  EXPECT_EQ(count(page, "<script"), 2u);
  EXPECT_EQ(count(page, "</script>"), 2u);
  for (const char* tag : {"<script", "<img", "<iframe"}) EXPECT_FALSE(hasAttribute(page, tag, " src=")) << tag;
  EXPECT_EQ(count(page, "<link"), 0u);
  EXPECT_EQ(count(page, "@STANCE_"), 0u);
  EXPECT_NE(page.find("<title>stance: sit_glass</title>"), std::string::npos);
  EXPECT_NE(page.find("\"format\":\"stance-view\""), std::string::npos);
  EXPECT_GT(page.size(), 200000u);  // three.js is inlined
}

TEST_F(ViewerPage, NamesCannotBreakOutOfTheScene) {
  const std::string plan = writeEditedPlan("odd.json", [](nlohmann::json& p) { p["scenario"] = "a</script><b>&\""; });
  const std::string page = viewerPageForPlan(plan, options());
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_NE(page.find("<title>stance: a&lt;/script&gt;&lt;b&gt;&amp;&quot;</title>"), std::string::npos);
  EXPECT_NE(page.find("\"scenario\":\"a\\u003c/script>\\u003cb>&\\\"\""), std::string::npos);
}

TEST_F(ViewerPage, WritesTheWholePage) {
  const fs::path html = directory_ / "plan.html";
  writeViewer(glassPlanPath(), html.string(), options());
  EXPECT_EQ(read(html), viewerPageForPlan(glassPlanPath(), options()));
  EXPECT_EQ(files(), std::vector<std::string>{"plan.html"});
}

TEST_F(ViewerPage, BadPlanLeavesNoPageAndKeepsTheOldOne) {
  const fs::path html = directory_ / "plan.html";
  std::ofstream(html) << "old page";
  const std::string bad = writeEditedPlan("bad.json", [](nlohmann::json& p) { p["nodes"][0].erase("contacts"); });
  try {
    writeViewer(bad, html.string(), options());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": nodes[0].contacts: missing");
  }
  EXPECT_EQ(read(html), "old page");
  EXPECT_EQ(files(), (std::vector<std::string>{"bad.json", "plan.html"}));
}

TEST_F(ViewerPage, UnwritableOutputIsNamed) {
  const std::string html = (directory_ / "missing" / "plan.html").string();
  try {
    writeViewer(glassPlanPath(), html, options());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(html + ": cannot create a file", 0), 0u) << e.what();
  }
}

TEST_F(ViewerPage, UnknownRobotIsNamed) {
  const std::string plan = writeEditedPlan("robot.json", [](nlohmann::json& p) { p["robot"] = "asimo"; });
  try {
    viewerPageForPlan(plan, options());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), plan + ": robot: unknown robot 'asimo' (no " + robotsDirectory() +
                                         "/asimo/asimo.stance.yaml)");
  }
}

}  // namespace
}  // namespace stance::viewer
