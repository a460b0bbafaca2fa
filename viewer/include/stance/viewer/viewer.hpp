#pragma once
/// @file
/// `stance view PLAN.json -o PLAN.html`: one self-contained HTML page (three.js and
/// the scene inlined) that plays the plan in 3D.
#include <string>

namespace stance::viewer {

struct ViewOptions {
  std::string robotsDirectory;  ///< holds `<robot>/<robot>.stance.yaml`
  std::string title;            ///< empty: the scenario's name
};

/// The page for the plan file at planPath.
std::string viewerPageForPlan(const std::string& planPath, const ViewOptions& options);

/// The HTML text around a scene JSON.
std::string viewerPage(const std::string& sceneJson, const std::string& title);

/// Writes PLAN.html whole or not at all; throws std::runtime_error naming the file.
void writeViewer(const std::string& planPath, const std::string& htmlPath, const ViewOptions& options);

}  // namespace stance::viewer
