#include "stance/formats/robot_file.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/viewer/viewer.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "stance/formats/atomic_file.hpp"
#include "stance/formats/markup.hpp"
#include "stance/collision/collision_model.hpp"
#include "stance/planner/robot.hpp"
#include "stance/viewer/view_scene.hpp"
#include "web_assets.hpp"

namespace stance::viewer {

namespace {

// Inside <script type="application/json"> a "</script" or "<!--" would end or
// confuse the element; '<' occurs only inside JSON strings, where \u003c is valid.
std::string escapeScriptData(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

// Fills the template's markers. Positions are found in the template alone and
// replaced from the last to the first, so inserted text (a plan's names, the
// script) is never searched for markers and earlier positions stay valid.
std::string fillTemplate(std::string_view page, std::vector<std::pair<std::string, std::string>> markers) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // (position, marker index)
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const std::size_t position = page.find(markers[m].first);
    if (position == std::string_view::npos) throw std::logic_error("viewer page template lacks " + markers[m].first);
    at.emplace_back(position, m);
  }
  std::sort(at.rbegin(), at.rend());
  std::string out(page);
  for (const auto& [position, m] : at) out.replace(position, markers[m].first.size(), markers[m].second);
  return out;
}

}  // namespace

std::string viewerPage(const std::string& sceneJson, const std::string& title) {
  return fillTemplate(pageTemplate(), {{"@STANCE_TITLE@", formats::escapeMarkup(title)},
                                       {"@STANCE_SCENE@", escapeScriptData(sceneJson)},
                                       {"@STANCE_SCRIPT@", std::string(viewerScript())}});
}

std::string viewerPageForPlan(const std::string& planPath, const ViewOptions& options) {
  const formats::PlanFile plan = formats::readPlanFile(planPath);
  const planner::Robot robot = formats::loadRobot(formats::robotSidecarPath(options.robotsDirectory, plan.robot, planPath));
  const collision::CollisionModel& collision = robot.collision;
  const ViewScene scene = buildViewScene(plan, robot, collision);
  return viewerPage(viewSceneJson(scene), options.title.empty() ? "stance: " + plan.scenario : options.title);
}

void writeViewer(const std::string& planPath, const std::string& htmlPath, const ViewOptions& options) {
  formats::writeFileAtomically(htmlPath, viewerPageForPlan(planPath, options));
}

}  // namespace stance::viewer
