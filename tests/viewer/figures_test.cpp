// The exploration scatter through matplotlib (Debian's python3-matplotlib): an SVG
// with one row per run, written whole; a missing renderer is a clear error.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "stance/formats/plan_file.hpp"
#include "stance/figures/figures.hpp"
#include "viewer_test_support.hpp"

namespace stance::figures {
namespace {

namespace fs = std::filesystem;

class Figures : public viewer::testing::ScratchDirectory {};

TEST_F(Figures, ScatterIsAnSvgOfEveryRun) {
  const FigureTools tools = figureToolsFromEnvironment(STANCE_SOURCE_DIR);
  const formats::PlanFile plan = formats::readPlanFile(viewer::testing::glassPlanPath());
  const std::string svg = (directory_ / "scatter.svg").string();
  writeExplorationScatter("glass", {{"first run", plan.exploration}, {"second run", plan.exploration}}, plan.objects,
                          svg, tools);
  std::ifstream file(svg);
  std::ostringstream text;
  text << file.rdbuf();
  const std::string image = text.str();
  EXPECT_NE(image.find("<svg"), std::string::npos);
  EXPECT_NE(image.find("first run: 3 nodes, 2 kept"), std::string::npos);
  EXPECT_NE(image.find("second run"), std::string::npos);
  EXPECT_NE(image.find("chair"), std::string::npos);  // the environment is outlined
}

TEST_F(Figures, MissingRendererIsNamed) {
  FigureTools tools = figureToolsFromEnvironment(STANCE_SOURCE_DIR);
  tools.python = "/nonexistent/python3";
  const std::string svg = (directory_ / "scatter.svg").string();
  try {
    writeExplorationScatter("x", {{"run", {}}}, {}, svg, tools);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/python3 not found"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(svg));
}

TEST_F(Figures, FailingRendererLeavesNoImage) {
  FigureTools tools = figureToolsFromEnvironment(STANCE_SOURCE_DIR);
  tools.scatterScript = "/nonexistent/script.py";
  const std::string svg = (directory_ / "scatter.svg").string();
  EXPECT_THROW(writeExplorationScatter("x", {{"run", {}}}, {}, svg, tools), std::runtime_error);
  EXPECT_FALSE(fs::exists(svg));
  EXPECT_EQ(std::distance(fs::directory_iterator(directory_), fs::directory_iterator()), 0);
}

}  // namespace
}  // namespace stance::figures
