#include "reproduce_figures.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include "commands.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/figures/figures.hpp"

namespace stance::app {

struct ReproduceFigures::State {
  explicit State(std::string directory)
      : directory_(std::move(directory)), tools_(figures::figureToolsFromEnvironment(dataDirectory())) {
    std::filesystem::create_directories(directory_);
    view_.robotsDirectory = defaultRobotsDirectory();
  }

  void add(bool bodyFields, const planner::Scenario& scenario, const planner::Plan& plan) {
    const std::string stem = directory_ + "/" + scenario.name + (bodyFields ? "-body-fields" : "-no-body-fields");
    if (plan.statistics.success) {
      formats::writePlanJson(plan, scenario, stem + ".json");
      figures::FilmstripOptions filmstrip;
      filmstrip.every = std::max<int>(1, static_cast<int>(plan.nodes.size() + 10) / 11);  // about 12 tiles
      filmstrip.tileWidth = 240;
      filmstrip.tileHeight = 300;
      figures::writeFilmstrip(stem + ".json", stem + "-filmstrip.png", filmstrip, view_, tools_);
      std::cerr << "  filmstrip: " << stem << "-filmstrip.png\n";
    }
    Scatter& scatter = scatters_[scenario.name];
    if (scatter.objects.empty()) scatter.objects = objectsOf(scenario);
    std::vector<formats::ExploredWaist> waists;
    for (const planner::ExploredNode& node : plan.exploration) waists.push_back({node.waist, node.kept});
    scatter.runs.push_back({std::string(bodyFields ? "with" : "without") + " body fields, " +
                                (plan.statistics.success ? std::string("success") : std::string(toString(plan.statistics.stopReason))),
                            std::move(waists)});
  }

  void finish() const {
    for (const auto& [name, scatter] : scatters_) {
      const std::string path = directory_ + "/" + name + "-exploration.svg";
      figures::writeExplorationScatter(name + ": waist position of every generated node", scatter.runs,
                                      scatter.objects, path, tools_);
      std::cerr << "  exploration scatter: " << path << "\n";
    }
  }

  struct Scatter {
    std::vector<figures::ExplorationRun> runs;
    std::vector<formats::PlanFileObject> objects;
  };

  static std::vector<formats::PlanFileObject> objectsOf(const planner::Scenario& scenario) {
    std::vector<formats::PlanFileObject> objects;
    for (const planner::EnvironmentObject& o : scenario.scene.environment.objects()) {
      objects.push_back({o.name, o.kind == planner::ObjectKind::Floor, o.worldFromObject, o.size});
    }
    return objects;
  }

  std::string directory_;
  figures::FigureTools tools_;
  viewer::ViewOptions view_;
  std::map<std::string, Scatter> scatters_;
};

ReproduceFigures::ReproduceFigures(std::string directory) : state_(std::make_unique<State>(std::move(directory))) {}
ReproduceFigures::~ReproduceFigures() = default;
void ReproduceFigures::add(bool bodyFields, const planner::Scenario& scenario, const planner::Plan& plan) {
  state_->add(bodyFields, scenario, plan);
}
void ReproduceFigures::finish() const { state_->finish(); }

}  // namespace stance::app
