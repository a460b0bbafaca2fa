// Figures: both drawn by existing renderers (the viewer page in Chromium,
// matplotlib) from files prepared here in a temporary directory; the result is
// moved into place whole.
#include "stance/figures/figures.hpp"

#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "stance/formats/atomic_file.hpp"
#include "run_program.hpp"
#include "temporary_directory.hpp"

namespace stance::figures {
namespace {

std::string environmentOr(const char* variable, const std::string& fallback) {
  const char* value = std::getenv(variable);
  return value && *value ? value : fallback;
}

void requireProgram(const std::string& path, const std::string& what, const char* variable, const char* package) {
  if (!isExecutable(path)) {
    throw std::runtime_error(what + ": " + path + " not found; install Debian's " + package +
                             " (scripts/install-deps.sh) or set " + variable);
  }
}

// Tiles of the page's filmstrip mode (viewer/web/src/filmstrip.js): nodes 0, k,
// 2k, ... and the last.
int filmstripTiles(int nodes, int every) { return (nodes - 1) / every + 1 + ((nodes - 1) % every != 0 ? 1 : 0); }

void moveResult(const std::filesystem::path& from, const std::string& to, const std::string& what) {
  if (!std::filesystem::is_regular_file(from) || std::filesystem::file_size(from) == 0) {
    throw std::runtime_error(what + ": the renderer wrote no image");
  }
  formats::writeFileAtomically(to, readWholeFile(from));
}

}  // namespace

FigureTools figureToolsFromEnvironment(const std::string& sourceDirectory) {
  return {environmentOr("STANCE_CHROMIUM", "/usr/bin/chromium"), environmentOr("STANCE_PYTHON", "/usr/bin/python3"),
          sourceDirectory + "/tools/figures/exploration_scatter.py"};
}

void writeFilmstrip(const std::string& planPath, const std::string& pngPath, const FilmstripOptions& filmstrip,
                    const viewer::ViewOptions& view, const FigureTools& tools) {
  if (filmstrip.every < 1 || filmstrip.columns < 1 || filmstrip.tileWidth < 16 || filmstrip.tileHeight < 16) {
    throw std::invalid_argument(pngPath + ": filmstrip: every, columns and the tile size must be positive");
  }
  requireProgram(tools.chromium, pngPath, "STANCE_CHROMIUM", "chromium");
  const int nodes = static_cast<int>(formats::readPlanFile(planPath).nodes.size());
  const int tiles = filmstripTiles(nodes, filmstrip.every);
  const int columns = std::min(filmstrip.columns, tiles);
  const int rows = (tiles + columns - 1) / columns;

  TemporaryDirectory scratch;
  const std::filesystem::path page = scratch.path() / "filmstrip.html";
  formats::writeFileAtomically(page.string(), viewer::viewerPageForPlan(planPath, view));
  const std::filesystem::path shot = scratch.path() / "filmstrip.png";
  const std::string url = "file://" + page.string() + "#filmstrip=" + std::to_string(filmstrip.every) +
                          "&columns=" + std::to_string(columns) + "&tile_width=" + std::to_string(filmstrip.tileWidth) +
                          "&tile_height=" + std::to_string(filmstrip.tileHeight);
  // SwiftShader gives WebGL without a GPU; the profile directory keeps concurrent
  // runs apart; virtual time lets the page finish drawing before the shot.
  runProgram({tools.chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
              "--hide-scrollbars", "--force-device-scale-factor=1", "--no-first-run", "--disable-extensions",
              "--user-data-dir=" + (scratch.path() / "profile").string(),
              "--window-size=" + std::to_string(columns * filmstrip.tileWidth) + "," +
                  std::to_string(rows * filmstrip.tileHeight),
              "--virtual-time-budget=10000", "--screenshot=" + shot.string(), url},
             pngPath + ": chromium", (scratch.path() / "chromium.log").string());  // its stderr is noisy
  moveResult(shot, pngPath, pngPath + ": chromium");
}

void writeExplorationScatter(const std::string& title, const std::vector<ExplorationRun>& runs,
                             const std::vector<formats::PlanFileObject>& objects, const std::string& outputPath,
                             const FigureTools& tools) {
  requireProgram(tools.python, outputPath, "STANCE_PYTHON", "python3-matplotlib");
  nlohmann::json input{{"title", title}, {"runs", nlohmann::json::array()}, {"boxes", nlohmann::json::array()}};
  for (const ExplorationRun& run : runs) {
    nlohmann::json points = nlohmann::json::array();
    for (const formats::ExploredWaist& w : run.waists) points.push_back({w.waist.x(), w.waist.y(), w.waist.z(), w.kept});
    input["runs"].push_back({{"label", run.label}, {"points", points}});
  }
  for (const formats::PlanFileObject& object : objects) {
    if (object.floor) continue;
    // Axis-aligned extent of the box, enough for outlines in the two views.
    const Eigen::Vector3d half = object.worldFromObject.rotation.cwiseAbs() * (0.5 * object.size);
    const Eigen::Vector3d low = object.worldFromObject.translation - half;
    const Eigen::Vector3d high = object.worldFromObject.translation + half;
    input["boxes"].push_back({{"name", object.name}, {"min", {low.x(), low.y(), low.z()}}, {"max", {high.x(), high.y(), high.z()}}});
  }
  TemporaryDirectory scratch;
  const std::filesystem::path data = scratch.path() / "exploration.json";
  formats::writeFileAtomically(data.string(), input.dump());
  const std::filesystem::path image = scratch.path() / ("scatter" + std::filesystem::path(outputPath).extension().string());
  runProgram({tools.python, tools.scatterScript, data.string(), image.string()}, outputPath + ": matplotlib");
  moveResult(image, outputPath, outputPath + ": matplotlib");
}

}  // namespace stance::figures
