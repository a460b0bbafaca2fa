// stance view and stance figures: a plan in 3D in one page, the paper's figures.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "stance/figures/figures.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/viewer/viewer.hpp"

namespace stance::app {

namespace {

struct ViewOptions {
  std::string plan, output;
  viewer::ViewOptions view;
};

struct FiguresOptions {
  std::vector<std::string> plans;
  std::string directory, format = "svg";
  figures::FilmstripOptions filmstrip;
  viewer::ViewOptions view;
};

int view(const ViewOptions& o) {
  viewer::writeViewer(o.plan, o.output, o.view);
  std::cerr << "viewer written to " << o.output << "\n";
  return 0;
}

// Filmstrip of the first plan; scatter of the waists of every plan that recorded
// its exploration (run them with and without --no-body-fields for Fig. 6).
int figures(const FiguresOptions& o) {
  std::filesystem::create_directories(o.directory);
  const figures::FigureTools tools = figures::figureToolsFromEnvironment(dataDirectory());
  const std::string stem = o.directory + "/" + std::filesystem::path(o.plans.front()).stem().string();
  figures::writeFilmstrip(o.plans.front(), stem + "-filmstrip.png", o.filmstrip, o.view, tools);
  std::cerr << "filmstrip written to " << stem << "-filmstrip.png\n";

  std::vector<figures::ExplorationRun> runs;
  std::vector<formats::PlanFileObject> objects;
  std::string title;
  for (const std::string& path : o.plans) {
    const formats::PlanFile plan = formats::readPlanFile(path);
    if (plan.exploration.empty()) continue;
    if (runs.empty()) {
      objects = plan.objects;
      title = plan.scenario + ": waist position of every generated node";
    }
    runs.push_back({std::string(plan.bodyFields ? "with" : "without") + " body fields (" +
                        std::filesystem::path(path).filename().string() + ")",
                    plan.exploration});
  }
  if (runs.empty()) {
    std::cerr << "no exploration scatter: no plan recorded one (stance plan --record-exploration)\n";
    return 0;
  }
  figures::writeExplorationScatter(title, runs, objects, stem + "-exploration." + o.format, tools);
  std::cerr << "exploration scatter written to " << stem << "-exploration." << o.format << "\n";
  return 0;
}

}  // namespace

void addViewCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<ViewOptions>();
  o->view.robotsDirectory = defaultRobotsDirectory();
  CLI::App* c = app.add_subcommand("view", "Write one self-contained HTML page that plays a plan in 3D (contacts, "
                                           "support polygon, CoM; the motion on a time slider)");
  c->add_option("plan", o->plan, "the plan file")->required();
  c->add_option("-o,--output", o->output, "the page to write")->required();
  c->add_option("--robots", o->view.robotsDirectory, "where the plan's robot is looked for")->capture_default_str();
  c->callback([o, &status] { status = view(*o); });
}

void addFiguresCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<FiguresOptions>();
  o->view.robotsDirectory = defaultRobotsDirectory();
  CLI::App* c = app.add_subcommand("figures", "Draw the paper's figures: a filmstrip of the first plan, the "
                                              "exploration scatter of every plan that recorded one");
  c->add_option("plans", o->plans, "plan files")->required();
  c->add_option("-o,--output", o->directory, "the directory to write into")->required();
  c->add_option("--every", o->filmstrip.every, "every K-th node in the filmstrip")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--columns", o->filmstrip.columns, "filmstrip columns")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--format", o->format, "the scatter's format")->check(CLI::IsMember({"svg", "png"}))->capture_default_str();
  c->add_option("--robots", o->view.robotsDirectory, "where the plans' robot is looked for")->capture_default_str();
  c->callback([o, &status] { status = figures(*o); });
}

}  // namespace stance::app
