// stance export PLAN.json -o TRAJECTORY.csv: the motion's joint trajectory.
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "stance/formats/atomic_file.hpp"
#include "stance/formats/plan_file.hpp"

namespace stance::app {
namespace {

struct ExportOptions {
  std::string plan, output;
};

// The plan's motion as CSV: a header "t,<q_names>", then one row per sample.
int exportTrajectory(const ExportOptions& o) {
  const formats::PlanFile plan = formats::readPlanFile(o.plan);
  if (!plan.hasMotion) {
    std::cerr << "stance: " << o.plan << ": motion: missing (the plan was written with --no-motion); nothing written\n";
    return 1;
  }
  if (!plan.motion.empty() && plan.motion.front().q.size() != static_cast<Eigen::Index>(plan.qNames.size())) {
    std::cerr << "stance: " << o.plan << ": motion: samples of " << plan.motion.front().q.size() << " numbers for "
              << plan.qNames.size() << " q_names; nothing written\n";
    return 1;
  }
  std::string csv = "t";
  for (const std::string& name : plan.qNames) csv += "," + name;
  csv += "\n";
  char number[32];
  for (const formats::PlanMotionSample& s : plan.motion) {
    std::snprintf(number, sizeof number, "%.9g", s.time);
    csv += number;
    for (Eigen::Index i = 0; i < s.q.size(); ++i) {
      std::snprintf(number, sizeof number, ",%.17g", s.q[i]);
      csv += number;
    }
    csv += "\n";
  }
  formats::writeFileAtomically(o.output, csv);
  std::cerr << "trajectory of " << plan.motion.size() << " samples written to " << o.output
            << (plan.motionComplete ? "" : " (the motion is incomplete: it stops where a transition failed)") << "\n";
  return 0;
}

}  // namespace

void addExportCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* c = app.add_subcommand("export", "Write a plan's motion as a joint trajectory (CSV: t, then one column "
                                             "per q entry, named in the header)");
  c->add_option("plan", o->plan, "the plan file")->required();
  c->add_option("-o,--output", o->output, "the CSV file to write")->required();
  c->callback([o, &status] { status = exportTrajectory(*o); });
}

}  // namespace stance::app
