// Result::briefReport(): one paragraph, like Ceres' Solver::Summary::BriefReport().
#include <stance/sqp/solver.hpp>

#include <cstdio>

namespace stance::sqp {

std::string Result::briefReport() const {
  char text[512];
  std::snprintf(text, sizeof text,
                "stance::sqp: %s after %d iterations (%d evaluations, %d QP iterations, "
                "%d second-order corrections, %d restoration steps), objective %.9g, "
                "stationarity %.2e, feasibility %.2e, complementarity %.2e, %.3f ms",
                toString(status), iterations, functionEvaluations, qpIterations,
                secondOrderCorrections, restorationIterations, objective, stationarity,
                feasibility, complementarity, seconds * 1e3);
  std::string report(text);
  if (acceptableLevel) report += " (at the acceptable level: the objective stalled)";
  if (exactHessianIterations > 0) {
    std::snprintf(text, sizeof text, "; exact Hessian in %d QPs (largest shift %.1e)", exactHessianIterations,
                  hessianShift);
    report += text;
  }
  if (!message.empty()) report += " (" + message + ")";
  return report;
}

}  // namespace stance::sqp
