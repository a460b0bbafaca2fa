// Hock-Schittkowski problems 26-53 (three to five variables), as published in the 1981 book.
// Book convention: inequalities g(x) >= 0; HsProblem negates them.
#include <cmath>
#include <utility>

#include "hs_problems.hpp"

namespace stance::sqp::hs {

namespace {

using X = const Eigen::Ref<const Vector>&;
constexpr double inf = kInfinity;
const double sqrt2 = std::sqrt(2.0);

// sigma times the Hessian of (x1 - x2)^2 + (x2 - x3)^4, part of HS26's and HS60's objective.
void pairTermsHessian(X x, double sigma, HessianOut H) {
  const double q = 12.0 * sigma * (x[1] - x[2]) * (x[1] - x[2]);
  H(0, 0) += 2.0 * sigma;
  H(1, 0) += -2.0 * sigma;
  H(1, 1) += 2.0 * sigma + q;
  H(2, 1) += -q;
  H(2, 2) += q;
}

// sigma times the Hessian of -x1 x2 x3 (HS29, 36, 37, and 41's 2 - x1 x2 x3); off-diagonal only.
void negativeProduct3Hessian(X x, double sigma, HessianOut H) {
  H(1, 0) = -sigma * x[2];
  H(2, 0) = -sigma * x[1];
  H(2, 1) = -sigma * x[0];
}

HsDefinition hs026() {
  HsDefinition d = newDefinition("HS026", {3, 1, 0});
  d.start = {-2.6, 2, 2};
  d.startObjective = 21.16;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = std::pow(x1 - x2, 2) + std::pow(x2 - x3, 4);
    e.equalities[0] = (1.0 + x2 * x2) * x1 + std::pow(x3, 4) - 3.0;
    if (!derivatives) return;
    const double d23 = 4.0 * std::pow(x2 - x3, 3);
    e.objectiveGradient << 2.0 * (x1 - x2), -2.0 * (x1 - x2) + d23, -d23;
    e.equalityJacobian.row(0) << 1.0 + x2 * x2, 2.0 * x1 * x2, 4.0 * std::pow(x3, 3);
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    pairTermsHessian(x, s, H);
    H(1, 0) += 2.0 * lh[0] * x2;
    H(1, 1) += 2.0 * lh[0] * x1;
    H(2, 2) += 12.0 * lh[0] * x3 * x3;
  };
  return d;
}

HsDefinition hs027() {
  HsDefinition d = newDefinition("HS027", {3, 1, 0});
  d.start = {2, 2, 2};
  d.startObjective = 4.01;
  d.optimalObjective = 0.04;
  d.optimalPoint = {-1, 1, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double r = x2 - x1 * x1;
    e.objective = 0.01 * (x1 - 1.0) * (x1 - 1.0) + r * r;
    e.equalities[0] = x1 + x3 * x3 + 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 0.02 * (x1 - 1.0) - 4.0 * x1 * r, 2.0 * r, 0.0;
    e.equalityJacobian.row(0) << 1.0, 0.0, 2.0 * x3;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1];
    H(0, 0) = s * (0.02 - 4.0 * x2 + 12.0 * x1 * x1);
    H(1, 0) = -4.0 * s * x1;
    H(1, 1) = 2.0 * s;
    H(2, 2) = 2.0 * lh[0];
  };
  return d;
}

HsDefinition hs028() {
  HsDefinition d = newDefinition("HS028", {3, 1, 0});
  d.start = {-4, 1, 1};
  d.startObjective = 13;
  d.optimalObjective = 0;
  d.optimalPoint = {0.5, -0.5, 0.5};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = (x1 + x2) * (x1 + x2) + (x2 + x3) * (x2 + x3);
    e.equalities[0] = x1 + 2.0 * x2 + 3.0 * x3 - 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 + x2), 2.0 * (x1 + x2) + 2.0 * (x2 + x3), 2.0 * (x2 + x3);
    e.equalityJacobian.row(0) << 1.0, 2.0, 3.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = H(2, 2) = H(1, 0) = H(2, 1) = 2.0 * s;
    H(1, 1) = 4.0 * s;
  };
  return d;
}

HsDefinition hs029() {
  HsDefinition d = newDefinition("HS029", {3, 0, 1});
  d.start = {1, 1, 1};
  d.startObjective = -1;
  d.optimalObjective = -16.0 * sqrt2;
  d.optimalPoint = {4, 2.0 * sqrt2, 2};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = -x1 * x2 * x3;
    e.inequalities[0] = -x1 * x1 - 2.0 * x2 * x2 - 4.0 * x3 * x3 + 48.0;
    if (!derivatives) return;
    e.objectiveGradient << -x2 * x3, -x1 * x3, -x1 * x2;
    e.inequalityJacobian.row(0) << -2.0 * x1, -4.0 * x2, -8.0 * x3;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    negativeProduct3Hessian(x, s, H);
    H(0, 0) = -2.0 * lg[0];
    H(1, 1) = -4.0 * lg[0];
    H(2, 2) = -8.0 * lg[0];
  };
  return d;
}

HsDefinition hs030() {
  HsDefinition d = newDefinition("HS030", {3, 0, 1});
  d.start = {1, 1, 1};
  d.lower = {1, -10, -10};
  d.upper = {10, 10, 10};
  d.startObjective = 3;
  d.optimalObjective = 1;
  d.optimalPoint = {1, 0, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = x1 * x1 + x2 * x2 + x3 * x3;
    e.inequalities[0] = x1 * x1 + x2 * x2 - 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1, 2.0 * x2, 2.0 * x3;
    e.inequalityJacobian.row(0) << 2.0 * x1, 2.0 * x2, 0.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = H(1, 1) = 2.0 * s + 2.0 * lg[0];
    H(2, 2) = 2.0 * s;
  };
  return d;
}

HsDefinition hs031() {
  HsDefinition d = newDefinition("HS031", {3, 0, 1});
  d.start = {1, 1, 1};
  d.lower = {-10, 1, -10};
  d.upper = {10, 10, 1};
  d.startObjective = 19;
  d.optimalObjective = 6;
  d.optimalPoint = {1.0 / std::sqrt(3.0), std::sqrt(3.0), 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = 9.0 * x1 * x1 + x2 * x2 + 9.0 * x3 * x3;
    e.inequalities[0] = x1 * x2 - 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 18.0 * x1, 2.0 * x2, 18.0 * x3;
    e.inequalityJacobian.row(0) << x2, x1, 0.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = H(2, 2) = 18.0 * s;
    H(1, 1) = 2.0 * s;
    H(1, 0) = lg[0];
  };
  return d;
}

HsDefinition hs032() {
  HsDefinition d = newDefinition("HS032", {3, 1, 1});
  d.start = {0.1, 0.7, 0.2};
  d.lower = {0, 0, 0};
  d.startObjective = 7.2;
  d.optimalObjective = 1;
  d.optimalPoint = {0, 0, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double a = x1 + 3.0 * x2 + x3, b = x1 - x2;
    e.objective = a * a + 4.0 * b * b;
    e.equalities[0] = 1.0 - x1 - x2 - x3;
    e.inequalities[0] = 6.0 * x2 + 4.0 * x3 - x1 * x1 * x1 - 3.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * a + 8.0 * b, 6.0 * a - 8.0 * b, 2.0 * a;
    e.equalityJacobian.row(0) << -1.0, -1.0, -1.0;
    e.inequalityJacobian.row(0) << -3.0 * x1 * x1, 6.0, 4.0;
  };
  // f = a^2 + 4 b^2 with a, b linear: 2 grad a grad a' + 8 grad b grad b'.
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    H(0, 0) = 10.0 * s - 6.0 * lg[0] * x[0];
    H(1, 0) = -2.0 * s;
    H(2, 0) = 2.0 * s;
    H(1, 1) = 26.0 * s;
    H(2, 1) = 6.0 * s;
    H(2, 2) = 2.0 * s;
  };
  return d;
}

HsDefinition hs033() {
  HsDefinition d = newDefinition("HS033", {3, 0, 2});
  d.start = {0, 0, 3};
  d.lower = {0, 0, 0};
  d.upper = {inf, inf, 5};
  d.startObjective = -3;
  d.optimalObjective = sqrt2 - 6.0;
  d.optimalPoint = {0, sqrt2, sqrt2};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = (x1 - 1.0) * (x1 - 2.0) * (x1 - 3.0) + x3;
    e.inequalities << x3 * x3 - x1 * x1 - x2 * x2, x1 * x1 + x2 * x2 + x3 * x3 - 4.0;
    if (!derivatives) return;
    e.objectiveGradient << (x1 - 2.0) * (x1 - 3.0) + (x1 - 1.0) * (x1 - 3.0) + (x1 - 1.0) * (x1 - 2.0), 0.0, 1.0;
    e.inequalityJacobian.row(0) << -2.0 * x1, -2.0 * x2, 2.0 * x3;
    e.inequalityJacobian.row(1) << 2.0 * x1, 2.0 * x2, 2.0 * x3;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    H(0, 0) = s * (6.0 * x[0] - 12.0) + 2.0 * (lg[1] - lg[0]);
    H(1, 1) = 2.0 * (lg[1] - lg[0]);
    H(2, 2) = 2.0 * (lg[0] + lg[1]);
  };
  return d;
}

HsDefinition hs034() {
  HsDefinition d = exponentialChainDefinition("HS034");
  d.startObjective = 0;
  d.optimalObjective = -std::log(std::log(10.0));
  d.optimalPoint = {std::log(std::log(10.0)), std::log(10.0), 10};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    e.objective = -x[0];
    exponentialChainConstraints(x, derivatives, e);
    if (derivatives) e.objectiveGradient << -1.0, 0.0, 0.0;
  };
  d.hessian = [](X x, double, X, X lg, HessianOut H) { exponentialChainHessian(x, lg, H); };
  return d;
}

HsDefinition hs035() {
  HsDefinition d = newDefinition("HS035", {3, 0, 1});
  d.start = {0.5, 0.5, 0.5};
  d.lower = {0, 0, 0};
  d.startObjective = 2.25;
  d.optimalObjective = 1.0 / 9.0;
  d.optimalPoint = {4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = 9.0 - 8.0 * x1 - 6.0 * x2 - 4.0 * x3 + 2.0 * x1 * x1 + 2.0 * x2 * x2 + x3 * x3 +
                  2.0 * x1 * x2 + 2.0 * x1 * x3;
    e.inequalities[0] = 3.0 - x1 - x2 - 2.0 * x3;
    if (!derivatives) return;
    e.objectiveGradient << -8.0 + 4.0 * x1 + 2.0 * x2 + 2.0 * x3, -6.0 + 4.0 * x2 + 2.0 * x1,
        -4.0 + 2.0 * x3 + 2.0 * x1;
    e.inequalityJacobian.row(0) << -1.0, -1.0, -2.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = H(1, 1) = 4.0 * s;
    H(1, 0) = H(2, 0) = H(2, 2) = 2.0 * s;
  };
  return d;
}

// f = -x1 x2 x3, shared by HS36 and HS37.
void negativeProduct3(X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2];
  e.objective = -x1 * x2 * x3;
  if (derivatives) e.objectiveGradient << -x2 * x3, -x1 * x3, -x1 * x2;
}

HsDefinition hs036() {
  HsDefinition d = newDefinition("HS036", {3, 0, 1});
  d.start = {10, 10, 10};
  d.lower = {0, 0, 0};
  d.upper = {20, 11, 42};
  d.startObjective = -1000;
  d.optimalObjective = -3300;
  d.optimalPoint = {20, 11, 15};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    negativeProduct3(x, derivatives, e);
    e.inequalities[0] = 72.0 - x[0] - 2.0 * x[1] - 2.0 * x[2];
    if (derivatives) e.inequalityJacobian.row(0) << -1.0, -2.0, -2.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { negativeProduct3Hessian(x, s, H); };
  return d;
}

HsDefinition hs037() {
  HsDefinition d = newDefinition("HS037", {3, 0, 2});
  d.start = {10, 10, 10};
  d.lower = {0, 0, 0};
  d.upper = {42, 42, 42};
  d.startObjective = -1000;
  d.optimalObjective = -3456;
  d.optimalPoint = {24, 12, 12};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    negativeProduct3(x, derivatives, e);
    const double s = x[0] + 2.0 * x[1] + 2.0 * x[2];
    e.inequalities << 72.0 - s, s;
    if (!derivatives) return;
    e.inequalityJacobian.row(0) << -1.0, -2.0, -2.0;
    e.inequalityJacobian.row(1) << 1.0, 2.0, 2.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { negativeProduct3Hessian(x, s, H); };
  return d;
}

HsDefinition hs038() {
  HsDefinition d = newDefinition("HS038", {4, 0, 0});
  d.start = {-3, -1, -3, -1};
  d.lower = {-10, -10, -10, -10};
  d.upper = {10, 10, 10, 10};
  d.startObjective = 19192;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    const double r1 = x2 - x1 * x1, r3 = x4 - x3 * x3;
    e.objective = 100.0 * r1 * r1 + (1.0 - x1) * (1.0 - x1) + 90.0 * r3 * r3 + (1.0 - x3) * (1.0 - x3) +
                  10.1 * ((x2 - 1.0) * (x2 - 1.0) + (x4 - 1.0) * (x4 - 1.0)) + 19.8 * (x2 - 1.0) * (x4 - 1.0);
    if (!derivatives) return;
    e.objectiveGradient << -400.0 * x1 * r1 - 2.0 * (1.0 - x1),
        200.0 * r1 + 20.2 * (x2 - 1.0) + 19.8 * (x4 - 1.0), -360.0 * x3 * r3 - 2.0 * (1.0 - x3),
        180.0 * r3 + 20.2 * (x4 - 1.0) + 19.8 * (x2 - 1.0);
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    H(0, 0) = s * (1200.0 * x1 * x1 - 400.0 * x2 + 2.0);
    H(1, 0) = -400.0 * s * x1;
    H(1, 1) = 220.2 * s;
    H(2, 2) = s * (1080.0 * x3 * x3 - 360.0 * x4 + 2.0);
    H(3, 2) = -360.0 * s * x3;
    H(3, 3) = 200.2 * s;
    H(3, 1) = 19.8 * s;
  };
  return d;
}

HsDefinition hs039() {
  HsDefinition d = newDefinition("HS039", {4, 2, 0});
  d.start = {2, 2, 2, 2};
  d.startObjective = -2;
  d.optimalObjective = -1;
  d.optimalPoint = {1, 1, 0, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = -x1;
    e.equalities << x2 - x1 * x1 * x1 - x3 * x3, x1 * x1 - x2 - x4 * x4;
    if (!derivatives) return;
    e.objectiveGradient << -1.0, 0.0, 0.0, 0.0;
    e.equalityJacobian.row(0) << -3.0 * x1 * x1, 1.0, -2.0 * x3, 0.0;
    e.equalityJacobian.row(1) << 2.0 * x1, -1.0, 0.0, -2.0 * x4;
  };
  d.hessian = [](X x, double, X lh, X, HessianOut H) {
    H(0, 0) = -6.0 * lh[0] * x[0] + 2.0 * lh[1];
    H(2, 2) = -2.0 * lh[0];
    H(3, 3) = -2.0 * lh[1];
  };
  return d;
}

HsDefinition hs040() {
  HsDefinition d = newDefinition("HS040", {4, 3, 0});
  d.start = {0.8, 0.8, 0.8, 0.8};
  d.startObjective = -0.4096;
  d.optimalObjective = -0.25;
  d.optimalPoint = {std::pow(2.0, -1.0 / 3.0), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12.0),
                    std::pow(2.0, -0.25)};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = -x1 * x2 * x3 * x4;
    e.equalities << x1 * x1 * x1 + x2 * x2 - 1.0, x1 * x1 * x4 - x3, x4 * x4 - x2;
    if (!derivatives) return;
    e.objectiveGradient << -x2 * x3 * x4, -x1 * x3 * x4, -x1 * x2 * x4, -x1 * x2 * x3;
    e.equalityJacobian.row(0) << 3.0 * x1 * x1, 2.0 * x2, 0.0, 0.0;
    e.equalityJacobian.row(1) << 2.0 * x1 * x4, 0.0, -1.0, x1 * x1;
    e.equalityJacobian.row(2) << 0.0, -1.0, 0.0, 2.0 * x4;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    H(1, 0) = -s * x3 * x4;
    H(2, 0) = -s * x2 * x4;
    H(3, 0) = -s * x2 * x3 + 2.0 * lh[1] * x1;
    H(2, 1) = -s * x1 * x4;
    H(3, 1) = -s * x1 * x3;
    H(3, 2) = -s * x1 * x2;
    H(0, 0) = 6.0 * lh[0] * x1 + 2.0 * lh[1] * x4;
    H(1, 1) = 2.0 * lh[0];
    H(3, 3) = 2.0 * lh[2];
  };
  return d;
}

HsDefinition hs041() {
  HsDefinition d = newDefinition("HS041", {4, 1, 0});
  d.start = {2, 2, 2, 2};
  d.lower = {0, 0, 0, 0};
  d.upper = {1, 1, 1, 2};
  d.startObjective = -6;
  d.optimalObjective = 52.0 / 27.0;
  d.optimalPoint = {2.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 2};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = 2.0 - x1 * x2 * x3;
    e.equalities[0] = x1 + 2.0 * x2 + 2.0 * x3 - x4;
    if (!derivatives) return;
    e.objectiveGradient << -x2 * x3, -x1 * x3, -x1 * x2, 0.0;
    e.equalityJacobian.row(0) << 1.0, 2.0, 2.0, -1.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { negativeProduct3Hessian(x, s, H); };
  return d;
}

HsDefinition hs042() {
  HsDefinition d = newDefinition("HS042", {4, 2, 0});
  d.start = {1, 1, 1, 1};
  d.startObjective = 14;
  d.optimalObjective = 28.0 - 10.0 * sqrt2;
  d.optimalPoint = {2, 2, 0.6 * sqrt2, 0.8 * sqrt2};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = (x1 - 1.0) * (x1 - 1.0) + (x2 - 2.0) * (x2 - 2.0) + (x3 - 3.0) * (x3 - 3.0) +
                  (x4 - 4.0) * (x4 - 4.0);
    e.equalities << x1 - 2.0, x3 * x3 + x4 * x4 - 2.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 1.0), 2.0 * (x2 - 2.0), 2.0 * (x3 - 3.0), 2.0 * (x4 - 4.0);
    e.equalityJacobian.row(0) << 1.0, 0.0, 0.0, 0.0;
    e.equalityJacobian.row(1) << 0.0, 0.0, 2.0 * x3, 2.0 * x4;
  };
  d.hessian = [](X, double s, X lh, X, HessianOut H) {
    H(0, 0) = H(1, 1) = 2.0 * s;
    H(2, 2) = H(3, 3) = 2.0 * s + 2.0 * lh[1];
  };
  return d;
}

// Rosen-Suzuki.
HsDefinition hs043() {
  HsDefinition d = newDefinition("HS043", {4, 0, 3});
  d.start = {0, 0, 0, 0};
  d.startObjective = 0;
  d.optimalObjective = -44;
  d.optimalPoint = {0, 1, 2, -1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = x1 * x1 + x2 * x2 + 2.0 * x3 * x3 + x4 * x4 - 5.0 * x1 - 5.0 * x2 - 21.0 * x3 + 7.0 * x4;
    e.inequalities << 8.0 - x1 * x1 - x2 * x2 - x3 * x3 - x4 * x4 - x1 + x2 - x3 + x4,
        10.0 - x1 * x1 - 2.0 * x2 * x2 - x3 * x3 - 2.0 * x4 * x4 + x1 + x4,
        5.0 - 2.0 * x1 * x1 - x2 * x2 - x3 * x3 - 2.0 * x1 + x2 + x4;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1 - 5.0, 2.0 * x2 - 5.0, 4.0 * x3 - 21.0, 2.0 * x4 + 7.0;
    e.inequalityJacobian.row(0) << -2.0 * x1 - 1.0, -2.0 * x2 + 1.0, -2.0 * x3 - 1.0, -2.0 * x4 + 1.0;
    e.inequalityJacobian.row(1) << -2.0 * x1 + 1.0, -4.0 * x2, -2.0 * x3, -4.0 * x4 + 1.0;
    e.inequalityJacobian.row(2) << -4.0 * x1 - 2.0, -2.0 * x2 + 1.0, -2.0 * x3, 1.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 2.0 * s - 2.0 * lg[0] - 2.0 * lg[1] - 4.0 * lg[2];
    H(1, 1) = 2.0 * s - 2.0 * lg[0] - 4.0 * lg[1] - 2.0 * lg[2];
    H(2, 2) = 4.0 * s - 2.0 * lg[0] - 2.0 * lg[1] - 2.0 * lg[2];
    H(3, 3) = 2.0 * s - 2.0 * lg[0] - 4.0 * lg[1];
  };
  return d;
}

HsDefinition hs044() {
  HsDefinition d = newDefinition("HS044", {4, 0, 6});
  d.start = {0, 0, 0, 0};
  d.lower = {0, 0, 0, 0};
  d.startObjective = 0;
  d.optimalObjective = -15;
  d.optimalPoint = {0, 3, 0, 4};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = x1 - x2 - x3 - x1 * x3 + x1 * x4 + x2 * x3 - x2 * x4;
    e.inequalities << 8.0 - x1 - 2.0 * x2, 12.0 - 4.0 * x1 - x2, 12.0 - 3.0 * x1 - 4.0 * x2,
        8.0 - 2.0 * x3 - x4, 8.0 - x3 - 2.0 * x4, 5.0 - x3 - x4;
    if (!derivatives) return;
    e.objectiveGradient << 1.0 - x3 + x4, -1.0 + x3 - x4, -1.0 - x1 + x2, x1 - x2;
    e.inequalityJacobian.row(0) << -1.0, -2.0, 0.0, 0.0;
    e.inequalityJacobian.row(1) << -4.0, -1.0, 0.0, 0.0;
    e.inequalityJacobian.row(2) << -3.0, -4.0, 0.0, 0.0;
    e.inequalityJacobian.row(3) << 0.0, 0.0, -2.0, -1.0;
    e.inequalityJacobian.row(4) << 0.0, 0.0, -1.0, -2.0;
    e.inequalityJacobian.row(5) << 0.0, 0.0, -1.0, -1.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(2, 0) = H(3, 1) = -s;
    H(3, 0) = H(2, 1) = s;
  };
  return d;
}

HsDefinition hs045() {
  HsDefinition d = newDefinition("HS045", {5, 0, 0});
  d.start = {2, 2, 2, 2, 2};
  d.lower = {0, 0, 0, 0, 0};
  d.upper = {1, 2, 3, 4, 5};
  d.startObjective = 2.0 - 32.0 / 120.0;
  d.optimalObjective = 1;
  d.optimalPoint = {1, 2, 3, 4, 5};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double product = x.prod();
    e.objective = 2.0 - product / 120.0;
    if (!derivatives) return;
    for (int i = 0; i < 5; ++i) {
      double others = 1.0;
      for (int j = 0; j < 5; ++j) {
        if (j != i) others *= x[j];
      }
      e.objectiveGradient[i] = -others / 120.0;
    }
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { addProductHessian(x, -s / 120.0, H); };
  return d;
}

// sigma times the Hessian of (x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6 (HS46, HS49).
void hs046ObjectiveHessian(X x, double sigma, HessianOut H) {
  H(0, 0) += 2.0 * sigma;
  H(1, 0) += -2.0 * sigma;
  H(1, 1) += 2.0 * sigma;
  H(2, 2) += 2.0 * sigma;
  H(3, 3) += 12.0 * sigma * std::pow(x[3] - 1.0, 2);
  H(4, 4) += 30.0 * sigma * std::pow(x[4] - 1.0, 4);
}

HsDefinition hs046() {
  HsDefinition d = newDefinition("HS046", {5, 2, 0});
  d.start = {0.5 * sqrt2, 1.75, 0.5, 2, 2};
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - x2, 2) + std::pow(x3 - 1.0, 2) + std::pow(x4 - 1.0, 4) + std::pow(x5 - 1.0, 6);
    e.equalities << x1 * x1 * x4 + std::sin(x4 - x5) - 1.0, x2 + std::pow(x3, 4) * x4 * x4 - 2.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - x2), -2.0 * (x1 - x2), 2.0 * (x3 - 1.0), 4.0 * std::pow(x4 - 1.0, 3),
        6.0 * std::pow(x5 - 1.0, 5);
    const double c = std::cos(x4 - x5);
    e.equalityJacobian.row(0) << 2.0 * x1 * x4, 0.0, 0.0, x1 * x1 + c, -c;
    e.equalityJacobian.row(1) << 0.0, 1.0, 4.0 * std::pow(x3, 3) * x4 * x4, 2.0 * std::pow(x3, 4) * x4, 0.0;
  };
  d.hessian = hs046Hessian;
  return d;
}

HsDefinition hs047() {
  HsDefinition d = newDefinition("HS047", {5, 3, 0});
  d.start = {2, sqrt2, -1, 2.0 - sqrt2, 0.5};
  d.startObjective = 20.7381;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - x2, 2) + std::pow(x2 - x3, 3) + std::pow(x3 - x4, 4) + std::pow(x4 - x5, 4);
    e.equalities << x1 + x2 * x2 + x3 * x3 * x3 - 3.0, x2 - x3 * x3 + x4 - 1.0, x1 * x5 - 1.0;
    if (!derivatives) return;
    const double d12 = 2.0 * (x1 - x2), d23 = 3.0 * std::pow(x2 - x3, 2), d34 = 4.0 * std::pow(x3 - x4, 3),
                 d45 = 4.0 * std::pow(x4 - x5, 3);
    e.objectiveGradient << d12, -d12 + d23, -d23 + d34, -d34 + d45, -d45;
    e.equalityJacobian.row(0) << 1.0, 2.0 * x2, 3.0 * x3 * x3, 0.0, 0.0;
    e.equalityJacobian.row(1) << 0.0, 1.0, -2.0 * x3, 1.0, 0.0;
    e.equalityJacobian.row(2) << x5, 0.0, 0.0, 0.0, x1;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    const double d23 = 6.0 * (x2 - x3), d34 = 12.0 * (x3 - x4) * (x3 - x4), d45 = 12.0 * (x4 - x5) * (x4 - x5);
    H(0, 0) = 2.0 * s;
    H(1, 0) = -2.0 * s;
    H(1, 1) = s * (2.0 + d23) + 2.0 * lh[0];
    H(2, 1) = -s * d23;
    H(2, 2) = s * (d23 + d34) + 6.0 * lh[0] * x3 - 2.0 * lh[1];
    H(3, 2) = -s * d34;
    H(3, 3) = s * (d34 + d45);
    H(4, 3) = -s * d45;
    H(4, 4) = s * d45;
    H(4, 0) = lh[2];
  };
  return d;
}

HsDefinition hs048() {
  HsDefinition d = newDefinition("HS048", {5, 2, 0});
  d.start = {3, 5, -3, 2, -2};
  d.startObjective = 84;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - 1.0, 2) + std::pow(x2 - x3, 2) + std::pow(x4 - x5, 2);
    e.equalities << x1 + x2 + x3 + x4 + x5 - 5.0, x3 - 2.0 * (x4 + x5) + 3.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 1.0), 2.0 * (x2 - x3), -2.0 * (x2 - x3), 2.0 * (x4 - x5), -2.0 * (x4 - x5);
    e.equalityJacobian.row(0) << 1.0, 1.0, 1.0, 1.0, 1.0;
    e.equalityJacobian.row(1) << 0.0, 0.0, 1.0, -2.0, -2.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = H(1, 1) = H(2, 2) = H(3, 3) = H(4, 4) = 2.0 * s;
    H(2, 1) = H(4, 3) = -2.0 * s;
  };
  return d;
}

HsDefinition hs049() {
  HsDefinition d = newDefinition("HS049", {5, 2, 0});
  d.start = {10, 7, 2, -3, 0.8};
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - x2, 2) + std::pow(x3 - 1.0, 2) + std::pow(x4 - 1.0, 4) + std::pow(x5 - 1.0, 6);
    e.equalities << x1 + x2 + x3 + 4.0 * x4 - 7.0, x3 + 5.0 * x5 - 6.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - x2), -2.0 * (x1 - x2), 2.0 * (x3 - 1.0), 4.0 * std::pow(x4 - 1.0, 3),
        6.0 * std::pow(x5 - 1.0, 5);
    e.equalityJacobian.row(0) << 1.0, 1.0, 1.0, 4.0, 0.0;
    e.equalityJacobian.row(1) << 0.0, 0.0, 1.0, 0.0, 5.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { hs046ObjectiveHessian(x, s, H); };
  return d;
}

HsDefinition hs050() {
  HsDefinition d = newDefinition("HS050", {5, 3, 0});
  d.start = {35, -31, 11, 5, -5};
  d.startObjective = 7516;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - x2, 2) + std::pow(x2 - x3, 2) + std::pow(x3 - x4, 4) + std::pow(x4 - x5, 2);
    e.equalities << x1 + 2.0 * x2 + 3.0 * x3 - 6.0, x2 + 2.0 * x3 + 3.0 * x4 - 6.0, x3 + 2.0 * x4 + 3.0 * x5 - 6.0;
    if (!derivatives) return;
    const double d12 = 2.0 * (x1 - x2), d23 = 2.0 * (x2 - x3), d34 = 4.0 * std::pow(x3 - x4, 3),
                 d45 = 2.0 * (x4 - x5);
    e.objectiveGradient << d12, -d12 + d23, -d23 + d34, -d34 + d45, -d45;
    e.equalityJacobian.row(0) << 1.0, 2.0, 3.0, 0.0, 0.0;
    e.equalityJacobian.row(1) << 0.0, 1.0, 2.0, 3.0, 0.0;
    e.equalityJacobian.row(2) << 0.0, 0.0, 1.0, 2.0, 3.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    const double d34 = 12.0 * (x[2] - x[3]) * (x[2] - x[3]);
    H(0, 0) = H(4, 4) = 2.0 * s;
    H(1, 1) = 4.0 * s;
    H(2, 2) = s * (2.0 + d34);
    H(3, 3) = s * (d34 + 2.0);
    H(1, 0) = H(2, 1) = H(4, 3) = -2.0 * s;
    H(3, 2) = -s * d34;
  };
  return d;
}

// (a x1 - x2)^2 + (x2 + x3 - 2)^2 + (x4 - 1)^2 + (x5 - 1)^2: HS51 and HS53 have a = 1, HS52 a = 4.
void hs051Objective(double a, X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
  const double r1 = a * x1 - x2, r2 = x2 + x3 - 2.0;
  e.objective = r1 * r1 + r2 * r2 + (x4 - 1.0) * (x4 - 1.0) + (x5 - 1.0) * (x5 - 1.0);
  if (derivatives) e.objectiveGradient << 2.0 * a * r1, -2.0 * r1 + 2.0 * r2, 2.0 * r2, 2.0 * (x4 - 1.0), 2.0 * (x5 - 1.0);
}

void hs051ObjectiveHessian(double a, double sigma, HessianOut H) {
  H(0, 0) = 2.0 * a * a * sigma;
  H(1, 0) = -2.0 * a * sigma;
  H(1, 1) = 4.0 * sigma;
  H(2, 1) = H(2, 2) = H(3, 3) = H(4, 4) = 2.0 * sigma;
}

// x1 + 3 x2 = b, x3 + x4 - 2 x5 = 0, x2 - x5 = 0: HS51 has b = 4, HS52 and HS53 b = 0.
void hs051Constraints(double b, X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
  e.equalities << x1 + 3.0 * x2 - b, x3 + x4 - 2.0 * x5, x2 - x5;
  if (!derivatives) return;
  e.equalityJacobian.row(0) << 1.0, 3.0, 0.0, 0.0, 0.0;
  e.equalityJacobian.row(1) << 0.0, 0.0, 1.0, 1.0, -2.0;
  e.equalityJacobian.row(2) << 0.0, 1.0, 0.0, 0.0, -1.0;
}

HsDefinition hs051() {
  HsDefinition d = newDefinition("HS051", {5, 3, 0});
  d.start = {2.5, 0.5, 2, -1, 0.5};
  d.startObjective = 8.5;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1, 1, 1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    hs051Objective(1.0, x, derivatives, e);
    hs051Constraints(4.0, x, derivatives, e);
  };
  d.hessian = [](X, double s, X, X, HessianOut H) { hs051ObjectiveHessian(1.0, s, H); };
  return d;
}

HsDefinition hs052() {
  HsDefinition d = newDefinition("HS052", {5, 3, 0});
  d.start = {2, 2, 2, 2, 2};
  d.optimalObjective = 1859.0 / 349.0;
  d.optimalPoint = {-33.0 / 349.0, 11.0 / 349.0, 180.0 / 349.0, -158.0 / 349.0, 11.0 / 349.0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    hs051Objective(4.0, x, derivatives, e);
    hs051Constraints(0.0, x, derivatives, e);
  };
  d.hessian = [](X, double s, X, X, HessianOut H) { hs051ObjectiveHessian(4.0, s, H); };
  return d;
}

HsDefinition hs053() {
  HsDefinition d = newDefinition("HS053", {5, 3, 0});
  d.start = {2, 2, 2, 2, 2};
  d.lower = {-10, -10, -10, -10, -10};
  d.upper = {10, 10, 10, 10, 10};
  d.optimalObjective = 176.0 / 43.0;
  d.optimalPoint = {-33.0 / 43.0, 11.0 / 43.0, 27.0 / 43.0, -5.0 / 43.0, 11.0 / 43.0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    hs051Objective(1.0, x, derivatives, e);
    hs051Constraints(0.0, x, derivatives, e);
  };
  d.hessian = [](X, double s, X, X, HessianOut H) { hs051ObjectiveHessian(1.0, s, H); };
  return d;
}

}  // namespace

void exponentialChainConstraints(X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2];
  e.inequalities << x2 - std::exp(x1), x3 - std::exp(x2);
  if (!derivatives) return;
  e.inequalityJacobian.row(0) << -std::exp(x1), 1.0, 0.0;
  e.inequalityJacobian.row(1) << 0.0, -std::exp(x2), 1.0;
}

void hs046Hessian(X x, double s, X lh, X, HessianOut H) {
  const double x1 = x[0], x3 = x[2], x4 = x[3];
  hs046ObjectiveHessian(x, s, H);
  const double sine = std::sin(x4 - x[4]);
  H(0, 0) += 2.0 * lh[0] * x4;
  H(3, 0) += 2.0 * lh[0] * x1;
  H(3, 3) += -lh[0] * sine + 2.0 * lh[1] * std::pow(x3, 4);
  H(4, 3) += lh[0] * sine;
  H(4, 4) += -lh[0] * sine;
  H(2, 2) += 12.0 * lh[1] * x3 * x3 * x4 * x4;
  H(3, 2) += 8.0 * lh[1] * x3 * x3 * x3 * x4;
}

void exponentialChainHessian(X x, X lambdaG, HessianOut H) {
  H(0, 0) += -lambdaG[0] * std::exp(x[0]);
  H(1, 1) += -lambdaG[1] * std::exp(x[1]);
}

HsDefinition exponentialChainDefinition(std::string name) {
  HsDefinition d = newDefinition(std::move(name), {3, 0, 2});
  d.start = {0, 1.05, 2.9};
  d.lower = {0, 0, 0};
  d.upper = {100, 100, 10};
  return d;
}

void appendProblems026To053(std::vector<HsDefinition>& out) {
  for (auto make : {hs026, hs027, hs028, hs029, hs030, hs031, hs032, hs033, hs034, hs035, hs036, hs037, hs038, hs039,
                    hs040, hs041, hs042, hs043, hs044, hs045, hs046, hs047, hs048, hs049, hs050, hs051, hs052, hs053}) {
    out.push_back(make());
  }
}

}  // namespace stance::sqp::hs
