// Hock-Schittkowski problems 1-24 (two variables), as published in the 1981 book.
// Book convention: inequalities g(x) >= 0; HsProblem negates them.
#include <cmath>
#include <numbers>

#include "hs_problems.hpp"

namespace stance::sqp::hs {

namespace {

using X = const Eigen::Ref<const Vector>&;
constexpr double inf = kInfinity;
const double sqrt3 = std::sqrt(3.0);

// Rosenbrock's function 100 (x2 - x1^2)^2 + (1 - x1)^2, the objective of HS1, 2, 15-17, 20.
void rosenbrock(X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1];
  const double r = x2 - x1 * x1;
  e.objective = 100.0 * r * r + (1.0 - x1) * (1.0 - x1);
  if (derivatives) e.objectiveGradient << -400.0 * x1 * r - 2.0 * (1.0 - x1), 200.0 * r;
}

// sigma times its Hessian (lower triangle).
void rosenbrockHessian(X x, double sigma, HessianOut H) {
  const double x1 = x[0], x2 = x[1];
  H(0, 0) = sigma * (1200.0 * x1 * x1 - 400.0 * x2 + 2.0);
  H(1, 0) = -400.0 * sigma * x1;
  H(1, 1) = 200.0 * sigma;
}

HsDefinition hs001() {
  HsDefinition d = newDefinition("HS001", {2, 0, 0});
  d.start = {-2, 1};
  d.lower = {-inf, -1.5};
  d.startObjective = 909;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1};
  d.evaluate = rosenbrock;
  d.hessian = [](X x, double s, X, X, HessianOut H) { rosenbrockHessian(x, s, H); };
  return d;
}

HsDefinition hs002() {
  HsDefinition d = newDefinition("HS002", {2, 0, 0});
  d.start = {-2, 1};
  d.lower = {-inf, 1.5};
  d.startObjective = 909;
  d.optimalObjective = 0.0504261879;
  d.optimalPoint = {1.224370749, 1.5};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = rosenbrock;
  d.hessian = [](X x, double s, X, X, HessianOut H) { rosenbrockHessian(x, s, H); };
  return d;
}

HsDefinition hs003() {
  HsDefinition d = newDefinition("HS003", {2, 0, 0});
  d.start = {10, 1};
  d.lower = {-inf, 0};
  d.startObjective = 1.00081;
  d.optimalObjective = 0;
  d.optimalPoint = {0, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = x2 + 1e-5 * (x2 - x1) * (x2 - x1);
    if (derivatives) e.objectiveGradient << -2e-5 * (x2 - x1), 1.0 + 2e-5 * (x2 - x1);
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = H(1, 1) = 2e-5 * s;
    H(1, 0) = -2e-5 * s;
  };
  return d;
}

HsDefinition hs004() {
  HsDefinition d = newDefinition("HS004", {2, 0, 0});
  d.start = {1.125, 0.125};
  d.lower = {1, 0};
  d.startObjective = 3.32356770;
  d.optimalObjective = 8.0 / 3.0;
  d.optimalPoint = {1, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = std::pow(x1 + 1.0, 3) / 3.0 + x2;
    if (derivatives) e.objectiveGradient << (x1 + 1.0) * (x1 + 1.0), 1.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) { H(0, 0) = 2.0 * s * (x[0] + 1.0); };
  return d;
}

HsDefinition hs005() {
  using std::numbers::pi;
  HsDefinition d = newDefinition("HS005", {2, 0, 0});
  d.start = {0, 0};
  d.lower = {-1.5, -3};
  d.upper = {4, 3};
  d.startObjective = 1;
  d.optimalObjective = -0.5 * sqrt3 - pi / 3.0;
  d.optimalPoint = {0.5 - pi / 3.0, -0.5 - pi / 3.0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = std::sin(x1 + x2) + (x1 - x2) * (x1 - x2) - 1.5 * x1 + 2.5 * x2 + 1.0;
    if (!derivatives) return;
    const double c = std::cos(x1 + x2);
    e.objectiveGradient << c + 2.0 * (x1 - x2) - 1.5, c - 2.0 * (x1 - x2) + 2.5;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    const double sine = std::sin(x[0] + x[1]);
    H(0, 0) = H(1, 1) = s * (2.0 - sine);
    H(1, 0) = s * (-2.0 - sine);
  };
  return d;
}

HsDefinition hs006() {
  HsDefinition d = newDefinition("HS006", {2, 1, 0});
  d.start = {-1.2, 1};
  d.startObjective = 4.84;
  d.optimalObjective = 0;
  d.optimalPoint = {1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = (1.0 - x1) * (1.0 - x1);
    e.equalities[0] = 10.0 * (x2 - x1 * x1);
    if (!derivatives) return;
    e.objectiveGradient << -2.0 * (1.0 - x1), 0.0;
    e.equalityJacobian.row(0) << -20.0 * x1, 10.0;
  };
  d.hessian = [](X, double s, X lh, X, HessianOut H) { H(0, 0) = 2.0 * s - 20.0 * lh[0]; };
  return d;
}

HsDefinition hs007() {
  HsDefinition d = newDefinition("HS007", {2, 1, 0});
  d.start = {2, 2};
  d.startObjective = std::log(5.0) - 2.0;
  d.optimalObjective = -sqrt3;
  d.optimalPoint = {0, sqrt3};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    const double s = 1.0 + x1 * x1;
    e.objective = std::log(s) - x2;
    e.equalities[0] = s * s + x2 * x2 - 4.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1 / s, -1.0;
    e.equalityJacobian.row(0) << 4.0 * x1 * s, 2.0 * x2;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x1 = x[0], q = 1.0 + x1 * x1;
    H(0, 0) = s * 2.0 * (1.0 - x1 * x1) / (q * q) + lh[0] * (4.0 + 12.0 * x1 * x1);
    H(1, 1) = 2.0 * lh[0];
  };
  return d;
}

HsDefinition hs008() {
  HsDefinition d = newDefinition("HS008", {2, 2, 0});
  d.start = {2, 1};
  d.startObjective = -1;
  d.optimalObjective = -1;
  const double x1Star = std::sqrt((25.0 + std::sqrt(301.0)) / 2.0);
  d.optimalPoint = {x1Star, 9.0 / x1Star};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = -1.0;
    e.equalities[0] = x1 * x1 + x2 * x2 - 25.0;
    e.equalities[1] = x1 * x2 - 9.0;
    if (!derivatives) return;
    e.equalityJacobian.row(0) << 2.0 * x1, 2.0 * x2;
    e.equalityJacobian.row(1) << x2, x1;
  };
  d.hessian = [](X, double, X lh, X, HessianOut H) {
    H(0, 0) = H(1, 1) = 2.0 * lh[0];
    H(1, 0) = lh[1];
  };
  return d;
}

HsDefinition hs009() {
  HsDefinition d = newDefinition("HS009", {2, 1, 0});
  d.start = {0, 0};
  d.startObjective = 0;
  d.optimalObjective = -0.5;
  d.optimalPoint = {-3, -4};  // one of the minima (12k - 3, 16k - 4)
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    using std::numbers::pi;
    const double x1 = x[0], x2 = x[1];
    const double a = pi * x1 / 12.0, b = pi * x2 / 16.0;
    e.objective = std::sin(a) * std::cos(b);
    e.equalities[0] = 4.0 * x1 - 3.0 * x2;
    if (!derivatives) return;
    e.objectiveGradient << pi / 12.0 * std::cos(a) * std::cos(b), -pi / 16.0 * std::sin(a) * std::sin(b);
    e.equalityJacobian.row(0) << 4.0, -3.0;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    using std::numbers::pi;
    const double a = pi * x[0] / 12.0, b = pi * x[1] / 16.0;
    H(0, 0) = -s * (pi / 12.0) * (pi / 12.0) * std::sin(a) * std::cos(b);
    H(1, 0) = -s * (pi / 12.0) * (pi / 16.0) * std::cos(a) * std::sin(b);
    H(1, 1) = -s * (pi / 16.0) * (pi / 16.0) * std::sin(a) * std::cos(b);
  };
  return d;
}

HsDefinition hs010() {
  HsDefinition d = newDefinition("HS010", {2, 0, 1});
  d.start = {-10, 10};
  d.startObjective = -20;
  d.optimalObjective = -1;
  d.optimalPoint = {0, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = x1 - x2;
    e.inequalities[0] = -3.0 * x1 * x1 + 2.0 * x1 * x2 - x2 * x2 + 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 1.0, -1.0;
    e.inequalityJacobian.row(0) << -6.0 * x1 + 2.0 * x2, 2.0 * x1 - 2.0 * x2;
  };
  d.hessian = [](X, double, X, X lg, HessianOut H) {
    H(0, 0) = -6.0 * lg[0];
    H(1, 0) = 2.0 * lg[0];
    H(1, 1) = -2.0 * lg[0];
  };
  return d;
}

HsDefinition hs011() {
  HsDefinition d = newDefinition("HS011", {2, 0, 1});
  d.start = {4.9, 0.1};
  d.startObjective = -24.98;
  d.optimalObjective = -8.498464223;
  // Book: (1.23477, 1.52466); refined from the active constraint x2 = x1^2, 2 x1^3 + x1 = 5.
  d.optimalPoint = {1.2347728250532972, 1.5246639294901005};
  d.optimalPointAccuracy = 1e-12;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = (x1 - 5.0) * (x1 - 5.0) + x2 * x2 - 25.0;
    e.inequalities[0] = -x1 * x1 + x2;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 5.0), 2.0 * x2;
    e.inequalityJacobian.row(0) << -2.0 * x1, 1.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 2.0 * s - 2.0 * lg[0];
    H(1, 1) = 2.0 * s;
  };
  return d;
}

HsDefinition hs012() {
  HsDefinition d = newDefinition("HS012", {2, 0, 1});
  d.start = {0, 0};
  d.startObjective = 0;
  d.optimalObjective = -30;
  d.optimalPoint = {2, 3};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = 0.5 * x1 * x1 + x2 * x2 - x1 * x2 - 7.0 * x1 - 7.0 * x2;
    e.inequalities[0] = 25.0 - 4.0 * x1 * x1 - x2 * x2;
    if (!derivatives) return;
    e.objectiveGradient << x1 - x2 - 7.0, 2.0 * x2 - x1 - 7.0;
    e.inequalityJacobian.row(0) << -8.0 * x1, -2.0 * x2;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = s - 8.0 * lg[0];
    H(1, 0) = -s;
    H(1, 1) = 2.0 * s - 2.0 * lg[0];
  };
  return d;
}

// HS13 is left out on purpose: its optimum violates the constraint qualification,
// so no KKT point exists there and no solver can be asked to certify it.

HsDefinition hs014() {
  HsDefinition d = newDefinition("HS014", {2, 1, 1});
  const double sqrt7 = std::sqrt(7.0);
  d.start = {2, 2};
  d.startObjective = 1;
  d.optimalObjective = 9.0 - 2.875 * sqrt7;
  d.optimalPoint = {0.5 * (sqrt7 - 1.0), 0.25 * (sqrt7 + 1.0)};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = (x1 - 2.0) * (x1 - 2.0) + (x2 - 1.0) * (x2 - 1.0);
    e.equalities[0] = x1 - 2.0 * x2 + 1.0;
    e.inequalities[0] = -0.25 * x1 * x1 - x2 * x2 + 1.0;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 2.0), 2.0 * (x2 - 1.0);
    e.equalityJacobian.row(0) << 1.0, -2.0;
    e.inequalityJacobian.row(0) << -0.5 * x1, -2.0 * x2;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 2.0 * s - 0.5 * lg[0];
    H(1, 1) = 2.0 * s - 2.0 * lg[0];
  };
  return d;
}

HsDefinition hs015() {
  HsDefinition d = newDefinition("HS015", {2, 0, 2});
  d.start = {-2, 1};
  d.upper = {0.5, inf};
  d.startObjective = 909;
  d.optimalObjective = 306.5;
  d.optimalPoint = {0.5, 2};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    rosenbrock(x, derivatives, e);
    const double x1 = x[0], x2 = x[1];
    e.inequalities << x1 * x2 - 1.0, x1 + x2 * x2;
    if (!derivatives) return;
    e.inequalityJacobian.row(0) << x2, x1;
    e.inequalityJacobian.row(1) << 1.0, 2.0 * x2;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    rosenbrockHessian(x, s, H);
    H(1, 0) += lg[0];
    H(1, 1) += 2.0 * lg[1];
  };
  return d;
}

HsDefinition hs016() {
  HsDefinition d = newDefinition("HS016", {2, 0, 2});
  d.start = {-2, 1};
  d.lower = {-0.5, -inf};
  d.upper = {0.5, 1};
  d.startObjective = 909;
  d.optimalObjective = 0.25;
  d.optimalPoint = {0.5, 0.25};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    rosenbrock(x, derivatives, e);
    const double x1 = x[0], x2 = x[1];
    e.inequalities << x1 + x2 * x2, x1 * x1 + x2;
    if (!derivatives) return;
    e.inequalityJacobian.row(0) << 1.0, 2.0 * x2;
    e.inequalityJacobian.row(1) << 2.0 * x1, 1.0;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    rosenbrockHessian(x, s, H);
    H(1, 1) += 2.0 * lg[0];
    H(0, 0) += 2.0 * lg[1];
  };
  return d;
}

HsDefinition hs017() {
  HsDefinition d = newDefinition("HS017", {2, 0, 2});
  d.start = {-2, 1};
  d.lower = {-0.5, -inf};
  d.upper = {0.5, 1};
  d.startObjective = 909;
  d.optimalObjective = 1;
  d.optimalPoint = {0, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    rosenbrock(x, derivatives, e);
    const double x1 = x[0], x2 = x[1];
    e.inequalities << x2 * x2 - x1, x1 * x1 - x2;
    if (!derivatives) return;
    e.inequalityJacobian.row(0) << -1.0, 2.0 * x2;
    e.inequalityJacobian.row(1) << 2.0 * x1, -1.0;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    rosenbrockHessian(x, s, H);
    H(1, 1) += 2.0 * lg[0];
    H(0, 0) += 2.0 * lg[1];
  };
  return d;
}

HsDefinition hs018() {
  HsDefinition d = newDefinition("HS018", {2, 0, 2});
  d.start = {2, 2};
  d.lower = {2, 0};
  d.upper = {50, 50};
  d.startObjective = 4.04;
  d.optimalObjective = 5;
  d.optimalPoint = {std::sqrt(250.0), std::sqrt(2.5)};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = 0.01 * x1 * x1 + x2 * x2;
    e.inequalities << x1 * x2 - 25.0, x1 * x1 + x2 * x2 - 25.0;
    if (!derivatives) return;
    e.objectiveGradient << 0.02 * x1, 2.0 * x2;
    e.inequalityJacobian.row(0) << x2, x1;
    e.inequalityJacobian.row(1) << 2.0 * x1, 2.0 * x2;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 0.02 * s + 2.0 * lg[1];
    H(1, 0) = lg[0];
    H(1, 1) = 2.0 * s + 2.0 * lg[1];
  };
  return d;
}

HsDefinition hs019() {
  HsDefinition d = newDefinition("HS019", {2, 0, 2});
  d.start = {20.1, 5.84};
  d.lower = {13, 0};
  d.upper = {100, 100};
  d.optimalObjective = -6961.81381;
  // Both constraints active: subtracting them gives x1 = 14.095 exactly.
  d.optimalPoint = {14.095, 5.0 - std::sqrt(100.0 - 9.095 * 9.095)};
  d.optimalPointAccuracy = 1e-12;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = std::pow(x1 - 10.0, 3) + std::pow(x2 - 20.0, 3);
    e.inequalities << (x1 - 5.0) * (x1 - 5.0) + (x2 - 5.0) * (x2 - 5.0) - 100.0,
        -(x2 - 5.0) * (x2 - 5.0) - (x1 - 6.0) * (x1 - 6.0) + 82.81;
    if (!derivatives) return;
    e.objectiveGradient << 3.0 * (x1 - 10.0) * (x1 - 10.0), 3.0 * (x2 - 20.0) * (x2 - 20.0);
    e.inequalityJacobian.row(0) << 2.0 * (x1 - 5.0), 2.0 * (x2 - 5.0);
    e.inequalityJacobian.row(1) << -2.0 * (x1 - 6.0), -2.0 * (x2 - 5.0);
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    H(0, 0) = 6.0 * s * (x[0] - 10.0) + 2.0 * (lg[0] - lg[1]);
    H(1, 1) = 6.0 * s * (x[1] - 20.0) + 2.0 * (lg[0] - lg[1]);
  };
  return d;
}

HsDefinition hs020() {
  HsDefinition d = newDefinition("HS020", {2, 0, 3});
  d.start = {-2, 1};
  d.lower = {-0.5, -inf};
  d.upper = {0.5, inf};
  d.startObjective = 909;
  d.optimalObjective = 81.5 - 25.0 * sqrt3;
  d.optimalPoint = {0.5, 0.5 * sqrt3};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    rosenbrock(x, derivatives, e);
    const double x1 = x[0], x2 = x[1];
    e.inequalities << x1 + x2 * x2, x1 * x1 + x2, x1 * x1 + x2 * x2 - 1.0;
    if (!derivatives) return;
    e.inequalityJacobian.row(0) << 1.0, 2.0 * x2;
    e.inequalityJacobian.row(1) << 2.0 * x1, 1.0;
    e.inequalityJacobian.row(2) << 2.0 * x1, 2.0 * x2;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    rosenbrockHessian(x, s, H);
    H(0, 0) += 2.0 * (lg[1] + lg[2]);
    H(1, 1) += 2.0 * (lg[0] + lg[2]);
  };
  return d;
}

HsDefinition hs021() {
  HsDefinition d = newDefinition("HS021", {2, 0, 1});
  d.start = {-1, -1};
  d.lower = {2, -50};
  d.upper = {50, 50};
  d.startObjective = -98.99;
  d.optimalObjective = -99.96;
  d.optimalPoint = {2, 0};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = 0.01 * x1 * x1 + x2 * x2 - 100.0;
    e.inequalities[0] = 10.0 * x1 - x2 - 10.0;
    if (!derivatives) return;
    e.objectiveGradient << 0.02 * x1, 2.0 * x2;
    e.inequalityJacobian.row(0) << 10.0, -1.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = 0.02 * s;
    H(1, 1) = 2.0 * s;
  };
  return d;
}

HsDefinition hs022() {
  HsDefinition d = newDefinition("HS022", {2, 0, 2});
  d.start = {2, 2};
  d.startObjective = 1;
  d.optimalObjective = 1;
  d.optimalPoint = {1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = (x1 - 2.0) * (x1 - 2.0) + (x2 - 1.0) * (x2 - 1.0);
    e.inequalities << -x1 - x2 + 2.0, -x1 * x1 + x2;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 2.0), 2.0 * (x2 - 1.0);
    e.inequalityJacobian.row(0) << -1.0, -1.0;
    e.inequalityJacobian.row(1) << -2.0 * x1, 1.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 2.0 * s - 2.0 * lg[1];
    H(1, 1) = 2.0 * s;
  };
  return d;
}

HsDefinition hs023() {
  HsDefinition d = newDefinition("HS023", {2, 0, 5});
  d.start = {3, 1};
  d.lower = {-50, -50};
  d.upper = {50, 50};
  d.startObjective = 10;
  d.optimalObjective = 2;
  d.optimalPoint = {1, 1};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    e.objective = x1 * x1 + x2 * x2;
    e.inequalities << x1 + x2 - 1.0, x1 * x1 + x2 * x2 - 1.0, 9.0 * x1 * x1 + x2 * x2 - 9.0, x1 * x1 - x2,
        x2 * x2 - x1;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1, 2.0 * x2;
    e.inequalityJacobian.row(0) << 1.0, 1.0;
    e.inequalityJacobian.row(1) << 2.0 * x1, 2.0 * x2;
    e.inequalityJacobian.row(2) << 18.0 * x1, 2.0 * x2;
    e.inequalityJacobian.row(3) << 2.0 * x1, -1.0;
    e.inequalityJacobian.row(4) << -1.0, 2.0 * x2;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = 2.0 * s + 2.0 * lg[1] + 18.0 * lg[2] + 2.0 * lg[3];
    H(1, 1) = 2.0 * s + 2.0 * lg[1] + 2.0 * lg[2] + 2.0 * lg[4];
  };
  return d;
}

HsDefinition hs024() {
  HsDefinition d = newDefinition("HS024", {2, 0, 3});
  d.start = {1, 0.5};
  d.lower = {0, 0};
  d.startObjective = -0.01336459;
  d.optimalObjective = -1;
  d.optimalPoint = {3, sqrt3};
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    const double scale = 1.0 / (27.0 * std::sqrt(3.0));
    const double a = (x1 - 3.0) * (x1 - 3.0) - 9.0;
    e.objective = scale * a * x2 * x2 * x2;
    const double s3 = std::sqrt(3.0);
    e.inequalities << x1 / s3 - x2, x1 + s3 * x2, -x1 - s3 * x2 + 6.0;
    if (!derivatives) return;
    e.objectiveGradient << scale * 2.0 * (x1 - 3.0) * x2 * x2 * x2, scale * a * 3.0 * x2 * x2;
    e.inequalityJacobian.row(0) << 1.0 / s3, -1.0;
    e.inequalityJacobian.row(1) << 1.0, s3;
    e.inequalityJacobian.row(2) << -1.0, -s3;
  };
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1];
    const double c = s / (27.0 * std::sqrt(3.0));
    H(0, 0) = 2.0 * c * x2 * x2 * x2;
    H(1, 0) = 6.0 * c * (x1 - 3.0) * x2 * x2;
    H(1, 1) = 6.0 * c * ((x1 - 3.0) * (x1 - 3.0) - 9.0) * x2;
  };
  return d;
}

}  // namespace

void appendProblems001To024(std::vector<HsDefinition>& out) {
  for (auto make : {hs001, hs002, hs003, hs004, hs005, hs006, hs007, hs008, hs009, hs010, hs011, hs012, hs014,
                    hs015, hs016, hs017, hs018, hs019, hs020, hs021, hs022, hs023, hs024}) {
    out.push_back(make());
  }
}

}  // namespace stance::sqp::hs
