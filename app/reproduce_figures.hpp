#pragma once
// stance reproduce --figures DIR (built with the viewer): each successful plan (JSON)
// and its filmstrip, and per scenario the scatter of both runs' explorations (the
// paper's Fig. 6: without body fields above, with below).
#include <memory>
#include <string>

#include "stance/planner/plan.hpp"

namespace stance::app {

class ReproduceFigures {
 public:
  explicit ReproduceFigures(std::string directory);
  ~ReproduceFigures();
  void add(bool bodyFields, const planner::Scenario& scenario, const planner::Plan& plan);
  void finish() const;  // the scatters

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace stance::app
