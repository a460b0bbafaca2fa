#pragma once
// `stance simulate PLAN.json`: the plan played in MuJoCo (physics/plan_simulation.hpp).
#include <string>
#include <vector>

namespace stance::app {

int simulate(const std::vector<std::string>& args);

}  // namespace stance::app
