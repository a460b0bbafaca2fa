#pragma once
/// @file
/// The paper's figures from plans: a filmstrip of every k-th node (Figs. 5 and 7),
/// drawn by the viewer page itself in headless Chromium, and the scatter of the
/// waist position of every generated node, with and without per-body fields
/// (Fig. 6), drawn with matplotlib.
#include <string>
#include <vector>

#include "stance/formats/plan_file.hpp"
#include "stance/viewer/viewer.hpp"

namespace stance::figures {

/// The external programs; defaults /usr/bin/chromium and /usr/bin/python3 (Debian's,
/// which has python3-matplotlib), overridden by STANCE_CHROMIUM and STANCE_PYTHON.
struct FigureTools {
  std::string chromium;
  std::string python;
  std::string scatterScript;  ///< tools/figures/exploration_scatter.py
};
FigureTools figureToolsFromEnvironment(const std::string& sourceDirectory);

struct FilmstripOptions {
  int every = 5;     ///< one tile per `every` nodes, plus the last node
  int columns = 6;
  int tileWidth = 300;
  int tileHeight = 380;
};

/// Writes the filmstrip of the plan at planPath as PNG. Throws std::runtime_error
/// naming the file when Chromium is missing or fails; no partial image is left.
void writeFilmstrip(const std::string& planPath, const std::string& pngPath, const FilmstripOptions& filmstrip,
                    const viewer::ViewOptions& view, const FigureTools& tools);

/// One search for the scatter: its label and every generated node's waist.
struct ExplorationRun {
  std::string label;
  std::vector<formats::ExploredWaist> waists;
};

/// Writes the scatter (top and side views, one row per run, the environment's boxes
/// outlined) as SVG or PNG, by the output's extension.
void writeExplorationScatter(const std::string& title, const std::vector<ExplorationRun>& runs,
                             const std::vector<formats::PlanFileObject>& objects, const std::string& outputPath,
                             const FigureTools& tools);

}  // namespace stance::figures
