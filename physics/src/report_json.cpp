// The simulation report as JSON (`stance simulate -o REPORT.json`), for scripts.
#include <nlohmann/json.hpp>

#include "stance/physics/plan_simulation.hpp"

namespace stance::physics {
namespace {

nlohmann::json runJson(const RunReport& run, const SimulationSettings& settings) {
  nlohmann::json out = {{"within_tolerances", withinTolerances(run, settings)},
                        {"duration", run.duration},
                        {"fell", run.fell},
                        {"unstable", run.unstable},
                        {"max_waist_error", run.maxWaistError},
                        {"final_waist_error", run.finalWaistError},
                        {"max_tilt", run.maxTilt},
                        {"max_slip", run.maxSlip},
                        {"slip_contact", run.slipContact},
                        {"unplanned_contacts", run.unplannedContacts},
                        {"first_unplanned", run.firstUnplanned},
                        {"max_unplanned_force", run.maxUnplannedForce}};
  if (run.fell) out["fall_time"] = run.fallTime;
  return out;
}

}  // namespace

std::string reportJson(const SimulationReport& report, const SimulationSettings& settings) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const NodeReport& node : report.nodes) {
    nlohmann::json pushes = nlohmann::json::array();
    for (const RunReport& run : node.pushes) pushes.push_back(runJson(run, settings));
    nodes.push_back({{"node", node.node},
                     {"holds", node.holds},
                     {"held_unpushed", node.heldUnpushed},
                     {"settle", runJson(node.settle, settings)},
                     {"pushes", pushes}});
  }
  nlohmann::json motion = {{"played", report.motionPlayed},
                           {"complete", report.motionComplete},
                           {"followed", report.motionFollowed}};
  if (report.motionPlayed) motion["run"] = runJson(report.motion, settings);
  const nlohmann::json out = {{"format", "stance-simulation"},
                              {"version", 1},
                              {"passed", report.passed()},
                              {"weight", report.weight},
                              {"push_force", report.pushForce},
                              {"push_directions", {"+x", "-x", "+y", "-y"}},
                              {"tolerances",
                               {{"waist", settings.waistTolerance},
                                {"slip", settings.slipTolerance},
                                {"unplanned_force", settings.unplannedForce * report.weight}}},
                              {"motion", motion},
                              {"nodes_holding", report.nodesHolding},
                              {"nodes", nodes},
                              {"seconds", report.seconds}};
  return out.dump(1) + "\n";
}

}  // namespace stance::physics
