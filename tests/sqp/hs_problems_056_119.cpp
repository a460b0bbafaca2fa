// Hock-Schittkowski problems 56-113, as published in the 1981 book.
// Book convention: inequalities g(x) >= 0; HsProblem negates them.
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "hs_problems.hpp"

namespace stance::sqp::hs {

namespace {

using X = const Eigen::Ref<const Vector>&;
const double sqrt2 = std::sqrt(2.0);

// H += w v v' (lower triangle), for the Hessians of functions of linear forms.
void addOuter(HessianOut H, double w, const std::array<double, 3>& v) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) H(i, j) += w * v[i] * v[j];
  }
}

// Bounds x >= 0 as in Vanderbei's AMPL transcription (hs56.mod); the last four
// components of the optimum are determined only up to the periodicity of sin^2.
HsDefinition hs056() {
  HsDefinition d = newDefinition("HS056", {7, 4, 0});
  const double a = std::asin(std::sqrt(1.0 / 4.2)), b = std::asin(std::sqrt(5.0 / 7.2));
  d.start = {1, 1, 1, a, a, a, b};
  d.lower = std::vector<double>(7, 0.0);
  d.startObjective = -1;
  d.optimalObjective = -3.456;
  d.optimalPoint = {2.4, 1.2, 1.2, std::asin(std::sqrt(4.0 / 7.0)), std::asin(std::sqrt(2.0 / 7.0)),
                    std::asin(std::sqrt(2.0 / 7.0)), std::numbers::pi / 2.0};
  d.optimalPointAccuracy = 1e-12;
  // h_i = x_i - 4.2 sin^2 x_{i+3} (i = 1..3), h4 = x1 + 2 x2 + 2 x3 - 7.2 sin^2 x7;
  // d/dt sin^2 t = sin 2t, d^2/dt^2 sin^2 t = 2 cos 2t.
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    auto sine2 = [&](int i) { return std::pow(std::sin(x[i]), 2); };
    e.objective = -x1 * x2 * x3;
    e.equalities << x1 - 4.2 * sine2(3), x2 - 4.2 * sine2(4), x3 - 4.2 * sine2(5),
        x1 + 2.0 * x2 + 2.0 * x3 - 7.2 * sine2(6);
    if (!derivatives) return;
    e.objectiveGradient.head<3>() << -x2 * x3, -x1 * x3, -x1 * x2;
    for (int i = 0; i < 3; ++i) {
      e.equalityJacobian(i, i) = 1.0;
      e.equalityJacobian(i, 3 + i) = -4.2 * std::sin(2.0 * x[3 + i]);
    }
    e.equalityJacobian.row(3).head<3>() << 1.0, 2.0, 2.0;
    e.equalityJacobian(3, 6) = -7.2 * std::sin(2.0 * x[6]);
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    H(1, 0) = -s * x[2];
    H(2, 0) = -s * x[1];
    H(2, 1) = -s * x[0];
    for (int i = 0; i < 3; ++i) H(3 + i, 3 + i) = -8.4 * lh[i] * std::cos(2.0 * x[3 + i]);
    H(6, 6) = -14.4 * lh[3] * std::cos(2.0 * x[6]);
  };
  return d;
}

HsDefinition hs060() {
  HsDefinition d = newDefinition("HS060", {3, 1, 0});
  d.start = {2, 2, 2};
  d.lower = {-10, -10, -10};
  d.upper = {10, 10, 10};
  d.startObjective = 1;
  d.optimalObjective = 0.03256820025;
  d.optimalPoint = {1.104859024, 1.196674194, 1.535262257};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = std::pow(x1 - 1.0, 2) + std::pow(x1 - x2, 2) + std::pow(x2 - x3, 4);
    e.equalities[0] = x1 * (1.0 + x2 * x2) + std::pow(x3, 4) - 4.0 - 3.0 * std::sqrt(2.0);
    if (!derivatives) return;
    const double d23 = 4.0 * std::pow(x2 - x3, 3);
    e.objectiveGradient << 2.0 * (x1 - 1.0) + 2.0 * (x1 - x2), -2.0 * (x1 - x2) + d23, -d23;
    e.equalityJacobian.row(0) << 1.0 + x2 * x2, 2.0 * x1 * x2, 4.0 * std::pow(x3, 3);
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double q = 12.0 * s * (x2 - x3) * (x2 - x3);
    H(0, 0) = 4.0 * s;
    H(1, 0) = -2.0 * s + 2.0 * lh[0] * x2;
    H(1, 1) = 2.0 * s + q + 2.0 * lh[0] * x1;
    H(2, 1) = -q;
    H(2, 2) = q + 12.0 * lh[0] * x3 * x3;
  };
  return d;
}

HsDefinition hs061() {
  HsDefinition d = newDefinition("HS061", {3, 2, 0});
  d.start = {0, 0, 0};
  d.startObjective = 0;
  d.optimalObjective = -143.6461422;
  d.optimalPoint = {5.32677015, -2.11899863, 3.21046423};
  d.optimalPointAccuracy = 1e-8;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = 4.0 * x1 * x1 + 2.0 * x2 * x2 + 2.0 * x3 * x3 - 33.0 * x1 + 16.0 * x2 - 24.0 * x3;
    e.equalities << 3.0 * x1 - 2.0 * x2 * x2 - 7.0, 4.0 * x1 - x3 * x3 - 11.0;
    if (!derivatives) return;
    e.objectiveGradient << 8.0 * x1 - 33.0, 4.0 * x2 + 16.0, 4.0 * x3 - 24.0;
    e.equalityJacobian.row(0) << 3.0, -4.0 * x2, 0.0;
    e.equalityJacobian.row(1) << 4.0, 0.0, -2.0 * x3;
  };
  d.hessian = [](X, double s, X lh, X, HessianOut H) {
    H(0, 0) = 8.0 * s;
    H(1, 1) = 4.0 * s - 4.0 * lh[0];
    H(2, 2) = 4.0 * s - 2.0 * lh[1];
  };
  return d;
}

HsDefinition hs062() {
  HsDefinition d = newDefinition("HS062", {3, 1, 0});
  d.start = {0.7, 0.2, 0.1};
  d.lower = {0, 0, 0};
  d.upper = {1, 1, 1};
  d.optimalObjective = -26272.51448;
  d.optimalPoint = {0.6178126908, 0.3282022140, 0.05398509521};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double a = x1 + x2 + x3 + 0.03, b = 0.09 * x1 + x2 + x3 + 0.03;
    const double c = x2 + x3 + 0.03, dd = 0.07 * x2 + x3 + 0.03;
    const double g = x3 + 0.03, h = 0.13 * x3 + 0.03;
    constexpr double k = -32.174;
    e.objective = k * (255.0 * std::log(a / b) + 280.0 * std::log(c / dd) + 290.0 * std::log(g / h));
    e.equalities[0] = x1 + x2 + x3 - 1.0;
    if (!derivatives) return;
    const double t1 = 255.0 * (1.0 / a - 1.0 / b), t2 = 280.0 * (1.0 / c - 1.0 / dd);
    e.objectiveGradient << k * 255.0 * (1.0 / a - 0.09 / b), k * (t1 + 280.0 * (1.0 / c - 0.07 / dd)),
        k * (t1 + t2 + 290.0 * (1.0 / g - 0.13 / h));
    e.equalityJacobian.row(0) << 1.0, 1.0, 1.0;
  };
  // f = k sum w (log u - log v) over linear u, v: grad^2 log u = -grad u grad u' / u^2.
  d.hessian = [](X x, double s, X, X, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double k = -32.174 * s;
    addOuter(H, -k * 255.0 / std::pow(x1 + x2 + x3 + 0.03, 2), {1.0, 1.0, 1.0});
    addOuter(H, k * 255.0 / std::pow(0.09 * x1 + x2 + x3 + 0.03, 2), {0.09, 1.0, 1.0});
    addOuter(H, -k * 280.0 / std::pow(x2 + x3 + 0.03, 2), {0.0, 1.0, 1.0});
    addOuter(H, k * 280.0 / std::pow(0.07 * x2 + x3 + 0.03, 2), {0.0, 0.07, 1.0});
    addOuter(H, -k * 290.0 / std::pow(x3 + 0.03, 2), {0.0, 0.0, 1.0});
    addOuter(H, k * 290.0 / std::pow(0.13 * x3 + 0.03, 2), {0.0, 0.0, 0.13});
  };
  return d;
}

HsDefinition hs063() {
  HsDefinition d = newDefinition("HS063", {3, 2, 0});
  d.start = {2, 2, 2};
  d.lower = {0, 0, 0};
  d.startObjective = 976;
  d.optimalObjective = 961.7151721;
  d.optimalPoint = {3.512118414, 0.2169881741, 3.552174034};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = 1000.0 - x1 * x1 - 2.0 * x2 * x2 - x3 * x3 - x1 * x2 - x1 * x3;
    e.equalities << 8.0 * x1 + 14.0 * x2 + 7.0 * x3 - 56.0, x1 * x1 + x2 * x2 + x3 * x3 - 25.0;
    if (!derivatives) return;
    e.objectiveGradient << -2.0 * x1 - x2 - x3, -4.0 * x2 - x1, -2.0 * x3 - x1;
    e.equalityJacobian.row(0) << 8.0, 14.0, 7.0;
    e.equalityJacobian.row(1) << 2.0 * x1, 2.0 * x2, 2.0 * x3;
  };
  d.hessian = [](X, double s, X lh, X, HessianOut H) {
    H(0, 0) = -2.0 * s + 2.0 * lh[1];
    H(1, 0) = H(2, 0) = -s;
    H(1, 1) = -4.0 * s + 2.0 * lh[1];
    H(2, 2) = -2.0 * s + 2.0 * lh[1];
  };
  return d;
}

HsDefinition hs064() {
  HsDefinition d = newDefinition("HS064", {3, 0, 1});
  d.start = {1, 1, 1};
  d.lower = {1e-5, 1e-5, 1e-5};
  d.startObjective = 266035;
  d.optimalObjective = 6299.842428;
  d.optimalPoint = {108.7347175, 85.12613942, 204.3247078};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    e.objective = 5.0 * x1 + 50000.0 / x1 + 20.0 * x2 + 72000.0 / x2 + 10.0 * x3 + 144000.0 / x3;
    e.inequalities[0] = 1.0 - 4.0 / x1 - 32.0 / x2 - 120.0 / x3;
    if (!derivatives) return;
    e.objectiveGradient << 5.0 - 50000.0 / (x1 * x1), 20.0 - 72000.0 / (x2 * x2), 10.0 - 144000.0 / (x3 * x3);
    e.inequalityJacobian.row(0) << 4.0 / (x1 * x1), 32.0 / (x2 * x2), 120.0 / (x3 * x3);
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    const double c1 = 1.0 / std::pow(x[0], 3), c2 = 1.0 / std::pow(x[1], 3), c3 = 1.0 / std::pow(x[2], 3);
    H(0, 0) = (100000.0 * s - 8.0 * lg[0]) * c1;
    H(1, 1) = (144000.0 * s - 64.0 * lg[0]) * c2;
    H(2, 2) = (288000.0 * s - 240.0 * lg[0]) * c3;
  };
  return d;
}

HsDefinition hs065() {
  HsDefinition d = newDefinition("HS065", {3, 0, 1});
  d.start = {-5, 5, 0};
  d.lower = {-4.5, -4.5, -5};
  d.upper = {4.5, 4.5, 5};
  d.startObjective = 100.0 + 100.0 / 9.0 + 25.0;
  d.optimalObjective = 0.9535288567;
  d.optimalPoint = {3.650461821, 3.650461821, 4.620417557};
  // The printed x1 = x2 is off in the eighth digit (the active constraint gives 3.6504617245).
  d.optimalPointAccuracy = 1e-7;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2];
    const double s = x1 + x2 - 10.0;
    e.objective = (x1 - x2) * (x1 - x2) + s * s / 9.0 + (x3 - 5.0) * (x3 - 5.0);
    e.inequalities[0] = 48.0 - x1 * x1 - x2 * x2 - x3 * x3;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - x2) + 2.0 * s / 9.0, -2.0 * (x1 - x2) + 2.0 * s / 9.0, 2.0 * (x3 - 5.0);
    e.inequalityJacobian.row(0) << -2.0 * x1, -2.0 * x2, -2.0 * x3;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    H(0, 0) = H(1, 1) = s * (2.0 + 2.0 / 9.0) - 2.0 * lg[0];
    H(1, 0) = s * (-2.0 + 2.0 / 9.0);
    H(2, 2) = 2.0 * s - 2.0 * lg[0];
  };
  return d;
}

HsDefinition hs066() {
  HsDefinition d = exponentialChainDefinition("HS066");
  d.startObjective = 0.58;
  d.optimalObjective = 0.5181632741;
  d.optimalPoint = {0.1841264879, 1.202167873, 3.327322322};
  d.optimalPointAccuracy = 1e-9;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    e.objective = 0.2 * x[2] - 0.8 * x[0];
    exponentialChainConstraints(x, derivatives, e);
    if (derivatives) e.objectiveGradient << -0.8, 0.0, 0.2;
  };
  d.hessian = [](X x, double, X, X lg, HessianOut H) { exponentialChainHessian(x, lg, H); };
  return d;
}

HsDefinition hs071() {
  HsDefinition d = newDefinition("HS071", {4, 1, 1});
  d.start = {1, 5, 5, 1};
  d.lower = {1, 1, 1, 1};
  d.upper = {5, 5, 5, 5};
  d.startObjective = 16;
  d.optimalObjective = 17.0140173;
  d.optimalPoint = {1, 4.7429994, 3.8211503, 1.3794082};
  d.optimalPointAccuracy = 1e-7;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    const double s = x1 + x2 + x3;
    e.objective = x1 * x4 * s + x3;
    e.equalities[0] = x1 * x1 + x2 * x2 + x3 * x3 + x4 * x4 - 40.0;
    e.inequalities[0] = x1 * x2 * x3 * x4 - 25.0;
    if (!derivatives) return;
    e.objectiveGradient << x4 * (s + x1), x1 * x4, x1 * x4 + 1.0, x1 * s;
    e.equalityJacobian.row(0) << 2.0 * x1, 2.0 * x2, 2.0 * x3, 2.0 * x4;
    e.inequalityJacobian.row(0) << x2 * x3 * x4, x1 * x3 * x4, x1 * x2 * x4, x1 * x2 * x3;
  };
  // sigma f'' + lambdaH h'' + lambdaG g''.
  d.hessian = [](X x, double sigma, X lambdaH, X lambdaG, HessianOut H) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    const double lh = lambdaH[0], lg = lambdaG[0];
    H(0, 0) = sigma * 2.0 * x4 + 2.0 * lh;
    H(1, 1) = 2.0 * lh;
    H(2, 2) = 2.0 * lh;
    H(3, 3) = 2.0 * lh;
    H(1, 0) = sigma * x4 + lg * x3 * x4;
    H(2, 0) = sigma * x4 + lg * x2 * x4;
    H(3, 0) = sigma * (2.0 * x1 + x2 + x3) + lg * x2 * x3;
    H(2, 1) = lg * x1 * x4;
    H(3, 1) = sigma * x1 + lg * x1 * x3;
    H(3, 2) = sigma * x1 + lg * x1 * x2;
  };
  return d;
}

HsDefinition hs072() {
  HsDefinition d = newDefinition("HS072", {4, 0, 2});
  d.start = {1, 1, 1, 1};
  d.lower = {0.001, 0.001, 0.001, 0.001};
  d.upper = {4e5, 3e5, 2e5, 1e5};
  d.startObjective = 5;
  d.optimalObjective = 727.67937;
  d.optimalPoint = {193.4071, 179.5475, 185.0186, 168.7062};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = 1.0 + x1 + x2 + x3 + x4;
    e.inequalities << 0.0401 - 4.0 / x1 - 2.25 / x2 - 1.0 / x3 - 0.25 / x4,
        0.010085 - 0.16 / x1 - 0.36 / x2 - 0.64 / x3 - 0.64 / x4;
    if (!derivatives) return;
    e.objectiveGradient << 1.0, 1.0, 1.0, 1.0;
    const double q1 = 1.0 / (x1 * x1), q2 = 1.0 / (x2 * x2), q3 = 1.0 / (x3 * x3), q4 = 1.0 / (x4 * x4);
    e.inequalityJacobian.row(0) << 4.0 * q1, 2.25 * q2, q3, 0.25 * q4;
    e.inequalityJacobian.row(1) << 0.16 * q1, 0.36 * q2, 0.64 * q3, 0.64 * q4;
  };
  d.hessian = [](X x, double, X, X lg, HessianOut H) {
    constexpr double a[4] = {4.0, 2.25, 1.0, 0.25}, b[4] = {0.16, 0.36, 0.64, 0.64};
    for (int i = 0; i < 4; ++i) H(i, i) = -2.0 * (lg[0] * a[i] + lg[1] * b[i]) / std::pow(x[i], 3);
  };
  return d;
}

HsDefinition hs073() {
  HsDefinition d = newDefinition("HS073", {4, 1, 2});
  d.start = {1, 1, 1, 1};
  d.lower = {0, 0, 0, 0};
  d.startObjective = 130.8;
  d.optimalObjective = 29.894378;
  d.optimalPoint = {0.6355216, -0.12e-11, 0.3127019, 0.05177655};
  d.optimalPointAccuracy = 1e-7;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = 24.55 * x1 + 26.75 * x2 + 39.0 * x3 + 40.5 * x4;
    const double s = std::sqrt(0.28 * x1 * x1 + 0.19 * x2 * x2 + 20.5 * x3 * x3 + 0.62 * x4 * x4);
    e.equalities[0] = x1 + x2 + x3 + x4 - 1.0;
    e.inequalities << 2.3 * x1 + 5.6 * x2 + 11.1 * x3 + 1.3 * x4 - 5.0,
        12.0 * x1 + 11.9 * x2 + 41.8 * x3 + 52.1 * x4 - 21.0 - 1.645 * s;
    if (!derivatives) return;
    e.objectiveGradient << 24.55, 26.75, 39.0, 40.5;
    e.equalityJacobian.row(0) << 1.0, 1.0, 1.0, 1.0;
    e.inequalityJacobian.row(0) << 2.3, 5.6, 11.1, 1.3;
    const double k = 1.645 / s;  // s > 0 wherever x is away from the origin, which x1+..+x4 = 1 keeps it
    e.inequalityJacobian.row(1) << 12.0 - k * 0.28 * x1, 11.9 - k * 0.19 * x2, 41.8 - k * 20.5 * x3,
        52.1 - k * 0.62 * x4;
  };
  // g2 = linear - 1.645 sqrt(q), q = sum a_i x_i^2:
  // grad^2 sqrt(q) = diag(a) / sqrt(q) - (a x)(a x)' / q^(3/2).
  d.hessian = [](X x, double, X, X lg, HessianOut H) {
    constexpr double a[4] = {0.28, 0.19, 20.5, 0.62};
    double q = 0.0;
    for (int i = 0; i < 4; ++i) q += a[i] * x[i] * x[i];
    const double root = std::sqrt(q), w = -1.645 * lg[1];
    for (int i = 0; i < 4; ++i) {
      H(i, i) = w * a[i] / root;
      for (int j = 0; j <= i; ++j) H(i, j) -= w * a[i] * x[i] * a[j] * x[j] / (q * root);
    }
  };
  return d;
}

// HS74 and HS75 differ only in the half-width a of the x3 - x4 band and the box on x3, x4.
template <int kHalfWidthThousandths>
void hs074Family(X x, bool derivatives, Evaluation& e) {
  constexpr double a = kHalfWidthThousandths / 1000.0;
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
  e.objective = 3.0 * x1 + 1e-6 * x1 * x1 * x1 + 2.0 * x2 + 2e-6 / 3.0 * x2 * x2 * x2;
  e.inequalities << x4 - x3 + a, x3 - x4 + a;
  e.equalities << 1000.0 * std::sin(-x3 - 0.25) + 1000.0 * std::sin(-x4 - 0.25) + 894.8 - x1,
      1000.0 * std::sin(x3 - 0.25) + 1000.0 * std::sin(x3 - x4 - 0.25) + 894.8 - x2,
      1000.0 * std::sin(x4 - 0.25) + 1000.0 * std::sin(x4 - x3 - 0.25) + 1294.8;
  if (!derivatives) return;
  e.objectiveGradient << 3.0 + 3e-6 * x1 * x1, 2.0 + 2e-6 * x2 * x2, 0.0, 0.0;
  e.inequalityJacobian.row(0) << 0.0, 0.0, -1.0, 1.0;
  e.inequalityJacobian.row(1) << 0.0, 0.0, 1.0, -1.0;
  const double c34 = 1000.0 * std::cos(x3 - x4 - 0.25), c43 = 1000.0 * std::cos(x4 - x3 - 0.25);
  e.equalityJacobian.row(0) << -1.0, 0.0, -1000.0 * std::cos(-x3 - 0.25), -1000.0 * std::cos(-x4 - 0.25);
  e.equalityJacobian.row(1) << 0.0, -1.0, 1000.0 * std::cos(x3 - 0.25) + c34, -c34;
  e.equalityJacobian.row(2) << 0.0, 0.0, -c43, 1000.0 * std::cos(x4 - 0.25) + c43;
}

// The Lagrangian's Hessian of HS74/75 (the inequalities are linear); (sin t)'' = -sin t.
void hs074FamilyHessian(X x, double s, X lh, X, HessianOut H) {
  const double x3 = x[2], x4 = x[3];
  const double s34 = 1000.0 * std::sin(x3 - x4 - 0.25), s43 = 1000.0 * std::sin(x4 - x3 - 0.25);
  H(0, 0) = 6e-6 * s * x[0];
  H(1, 1) = 4e-6 * s * x[1];
  H(2, 2) = -lh[0] * 1000.0 * std::sin(-x3 - 0.25) - lh[1] * (1000.0 * std::sin(x3 - 0.25) + s34) - lh[2] * s43;
  H(3, 3) = -lh[0] * 1000.0 * std::sin(-x4 - 0.25) - lh[1] * s34 - lh[2] * (1000.0 * std::sin(x4 - 0.25) + s43);
  H(3, 2) = lh[1] * s34 + lh[2] * s43;
}

template <int kHalfWidthThousandths>
HsDefinition hs074FamilyDefinition(const char* name, double optimalObjective, std::vector<double> optimalPoint) {
  constexpr double a = kHalfWidthThousandths / 1000.0;
  HsDefinition d = newDefinition(name, {4, 3, 2});
  d.start = {0, 0, 0, 0};
  d.lower = {0, 0, -a, -a};
  d.upper = {1200, 1200, a, a};
  d.startObjective = 0;
  d.optimalObjective = optimalObjective;
  d.optimalPoint = std::move(optimalPoint);
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = hs074Family<kHalfWidthThousandths>;
  d.hessian = hs074FamilyHessian;
  return d;
}

HsDefinition hs074() {
  return hs074FamilyDefinition<550>("HS074", 5126.4981, {679.9453, 1026.067, 0.1188764, -0.3962336});
}

HsDefinition hs075() {
  return hs074FamilyDefinition<480>("HS075", 5174.4129, {776.1592, 925.1949, 0.05110879, -0.4288911});
}

HsDefinition hs076() {
  HsDefinition d = newDefinition("HS076", {4, 0, 3});
  d.start = {0.5, 0.5, 0.5, 0.5};
  d.lower = {0, 0, 0, 0};
  d.startObjective = -1.25;
  d.optimalObjective = -4.681818181;
  d.optimalPoint = {0.2727273, 2.090909, -0.26e-10, 0.5454545};
  d.optimalPointAccuracy = 1e-7;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e.objective = x1 * x1 + 0.5 * x2 * x2 + x3 * x3 + 0.5 * x4 * x4 - x1 * x3 + x3 * x4 - x1 - 3.0 * x2 + x3 - x4;
    e.inequalities << 5.0 - x1 - 2.0 * x2 - x3 - x4, 4.0 - 3.0 * x1 - x2 - 2.0 * x3 + x4, x2 + 4.0 * x3 - 1.5;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1 - x3 - 1.0, x2 - 3.0, 2.0 * x3 - x1 + x4 + 1.0, x4 + x3 - 1.0;
    e.inequalityJacobian.row(0) << -1.0, -2.0, -1.0, -1.0;
    e.inequalityJacobian.row(1) << -3.0, -1.0, -2.0, 1.0;
    e.inequalityJacobian.row(2) << 0.0, 1.0, 4.0, 0.0;
  };
  d.hessian = [](X, double s, X, X, HessianOut H) {
    H(0, 0) = H(2, 2) = 2.0 * s;
    H(1, 1) = H(3, 3) = s;
    H(2, 0) = -s;
    H(3, 2) = s;
  };
  return d;
}

HsDefinition hs077() {
  HsDefinition d = newDefinition("HS077", {5, 2, 0});
  d.start = {2, 2, 2, 2, 2};
  d.optimalObjective = 0.24150513;
  d.optimalPoint = {1.166172, 1.182111, 1.380257, 1.506036, 0.6109203};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - 1.0, 2) + std::pow(x1 - x2, 2) + std::pow(x3 - 1.0, 2) + std::pow(x4 - 1.0, 4) +
                  std::pow(x5 - 1.0, 6);
    e.equalities << x1 * x1 * x4 + std::sin(x4 - x5) - 2.0 * std::sqrt(2.0),
        x2 + std::pow(x3, 4) * x4 * x4 - 8.0 - std::sqrt(2.0);
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 1.0) + 2.0 * (x1 - x2), -2.0 * (x1 - x2), 2.0 * (x3 - 1.0),
        4.0 * std::pow(x4 - 1.0, 3), 6.0 * std::pow(x5 - 1.0, 5);
    const double c = std::cos(x4 - x5);
    e.equalityJacobian.row(0) << 2.0 * x1 * x4, 0.0, 0.0, x1 * x1 + c, -c;
    e.equalityJacobian.row(1) << 0.0, 1.0, 4.0 * std::pow(x3, 3) * x4 * x4, 2.0 * std::pow(x3, 4) * x4, 0.0;
  };
  d.hessian = [](X x, double s, X lh, X lg, HessianOut H) {
    hs046Hessian(x, s, lh, lg, H);
    H(0, 0) += 2.0 * s;
  };
  return d;
}

// Constraints shared by HS78, HS80 and HS81.
void hs078Constraints(X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
  e.equalities << x.squaredNorm() - 10.0, x2 * x3 - 5.0 * x4 * x5, x1 * x1 * x1 + x2 * x2 * x2 + 1.0;
  if (!derivatives) return;
  e.equalityJacobian.row(0) = 2.0 * x.transpose();
  e.equalityJacobian.row(1) << 0.0, x3, x2, -5.0 * x5, -5.0 * x4;
  e.equalityJacobian.row(2) << 3.0 * x1 * x1, 3.0 * x2 * x2, 0.0, 0.0, 0.0;
}

// The constraints' part of the Lagrangian Hessian of HS78, HS80 and HS81.
void hs078ConstraintsHessian(X x, X lh, HessianOut H) {
  for (int i = 0; i < 5; ++i) H(i, i) += 2.0 * lh[0];
  H(2, 1) += lh[1];
  H(4, 3) += -5.0 * lh[1];
  H(0, 0) += 6.0 * lh[2] * x[0];
  H(1, 1) += 6.0 * lh[2] * x[1];
}

// The product of every x_j but x_i (and x_k): the derivatives of x1 ... xn.
double productWithout(X x, int i, int k = -1) {
  double product = 1.0;
  for (int j = 0; j < x.size(); ++j) {
    if (j != i && j != k) product *= x[j];
  }
  return product;
}

// Gradient of x1 x2 x3 x4 x5 scaled by `scale`, added to the objective gradient.
void addProductGradient(X x, double scale, Evaluation& e) {
  for (int i = 0; i < 5; ++i) e.objectiveGradient[i] += scale * productWithout(x, i);
}

// sigma times the Hessian of exp(p), p = x1 ... x5 (HS80, HS81):
// exp(p) (grad p grad p' + p'').
void addExpProductHessian(X x, double sigma, HessianOut H) {
  const double w = sigma * std::exp(x.prod());
  addProductHessian(x, w, H);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j <= i; ++j) H(i, j) += w * productWithout(x, i) * productWithout(x, j);
  }
}

const std::vector<double> kHs078Optimum = {-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450};

HsDefinition hs078() {
  HsDefinition d = newDefinition("HS078", {5, 3, 0});
  d.start = {-2, 1.5, 2, -1, -1};
  d.startObjective = -6;
  d.optimalObjective = -2.91970041;
  d.optimalPoint = kHs078Optimum;
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    e.objective = x.prod();
    hs078Constraints(x, derivatives, e);
    if (derivatives) addProductGradient(x, 1.0, e);
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    addProductHessian(x, s, H);
    hs078ConstraintsHessian(x, lh, H);
  };
  return d;
}

HsDefinition hs079() {
  HsDefinition d = newDefinition("HS079", {5, 3, 0});
  d.start = {2, 2, 2, 2, 2};
  d.startObjective = 1;
  d.optimalObjective = 0.0787768209;
  d.optimalPoint = {1.191127, 1.362603, 1.472818, 1.635017, 1.679081};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = std::pow(x1 - 1.0, 2) + std::pow(x1 - x2, 2) + std::pow(x2 - x3, 2) + std::pow(x3 - x4, 4) +
                  std::pow(x4 - x5, 4);
    e.equalities << x1 + x2 * x2 + x3 * x3 * x3 - 2.0 - 3.0 * sqrt2, x2 - x3 * x3 + x4 + 2.0 - 2.0 * sqrt2,
        x1 * x5 - 2.0;
    if (!derivatives) return;
    const double d12 = 2.0 * (x1 - x2), d23 = 2.0 * (x2 - x3), d34 = 4.0 * std::pow(x3 - x4, 3),
                 d45 = 4.0 * std::pow(x4 - x5, 3);
    e.objectiveGradient << 2.0 * (x1 - 1.0) + d12, -d12 + d23, -d23 + d34, -d34 + d45, -d45;
    e.equalityJacobian.row(0) << 1.0, 2.0 * x2, 3.0 * x3 * x3, 0.0, 0.0;
    e.equalityJacobian.row(1) << 0.0, 1.0, -2.0 * x3, 1.0, 0.0;
    e.equalityJacobian.row(2) << x5, 0.0, 0.0, 0.0, x1;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    const double q34 = 12.0 * s * std::pow(x[2] - x[3], 2), q45 = 12.0 * s * std::pow(x[3] - x[4], 2);
    H(0, 0) = 4.0 * s;
    H(1, 0) = H(2, 1) = -2.0 * s;
    H(1, 1) = 4.0 * s + 2.0 * lh[0];
    H(2, 2) = 2.0 * s + q34 + 6.0 * lh[0] * x[2] - 2.0 * lh[1];
    H(3, 2) = -q34;
    H(3, 3) = q34 + q45;
    H(4, 3) = -q45;
    H(4, 4) = q45;
    H(4, 0) = lh[2];
  };
  return d;
}

HsDefinition hs080() {
  HsDefinition d = newDefinition("HS080", {5, 3, 0});
  d.start = {-2, 2, 2, -1, -1};
  d.lower = {-2.3, -2.3, -3.2, -3.2, -3.2};
  d.upper = {2.3, 2.3, 3.2, 3.2, 3.2};
  d.startObjective = std::exp(-8.0);
  d.optimalObjective = 0.0539498478;
  d.optimalPoint = kHs078Optimum;
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double p = std::exp(x.prod());
    e.objective = p;
    hs078Constraints(x, derivatives, e);
    if (derivatives) addProductGradient(x, p, e);
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    addExpProductHessian(x, s, H);
    hs078ConstraintsHessian(x, lh, H);
  };
  return d;
}

HsDefinition hs081() {
  HsDefinition d = newDefinition("HS081", {5, 3, 0});
  d.start = {-2, 2, 2, -1, -1};
  d.lower = {-2.3, -2.3, -3.2, -3.2, -3.2};
  d.upper = {2.3, 2.3, 3.2, 3.2, 3.2};
  d.optimalObjective = 0.0539498478;
  d.optimalPoint = kHs078Optimum;
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1];
    const double p = std::exp(x.prod());
    const double r = x1 * x1 * x1 + x2 * x2 * x2 + 1.0;
    e.objective = p - 0.5 * r * r;
    hs078Constraints(x, derivatives, e);
    if (!derivatives) return;
    addProductGradient(x, p, e);
    e.objectiveGradient[0] -= r * 3.0 * x1 * x1;
    e.objectiveGradient[1] -= r * 3.0 * x2 * x2;
  };
  d.hessian = [](X x, double s, X lh, X, HessianOut H) {
    addExpProductHessian(x, s, H);
    // -r^2 / 2 with r = x1^3 + x2^3 + 1: -(grad r grad r' + r r'').
    const double x1 = x[0], x2 = x[1], r = x1 * x1 * x1 + x2 * x2 * x2 + 1.0;
    H(0, 0) -= s * (9.0 * std::pow(x1, 4) + 6.0 * r * x1);
    H(1, 0) -= s * 9.0 * x1 * x1 * x2 * x2;
    H(1, 1) -= s * (9.0 * std::pow(x2, 4) + 6.0 * r * x2);
    hs078ConstraintsHessian(x, lh, H);
  };
  return d;
}

// Colville's / Himmelblau's problem: three expressions each held inside a band.
HsDefinition hs083() {
  HsDefinition d = newDefinition("HS083", {5, 0, 6});
  d.start = {78, 33, 27, 27, 27};
  d.lower = {78, 33, 27, 27, 27};
  d.upper = {102, 45, 45, 45, 45};
  d.optimalObjective = -30665.53867;
  d.optimalPoint = {78, 33, 29.99526, 45, 36.77581};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4];
    e.objective = 5.3578547 * x3 * x3 + 0.8356891 * x1 * x5 + 37.293239 * x1 - 40792.141;
    const double c1 = 85.334407 + 0.0056858 * x2 * x5 + 0.0006262 * x1 * x4 - 0.0022053 * x3 * x5;
    const double c2 = 80.51249 + 0.0071317 * x2 * x5 + 0.0029955 * x1 * x2 + 0.0021813 * x3 * x3;
    const double c3 = 9.300961 + 0.0047026 * x3 * x5 + 0.0012547 * x1 * x3 + 0.0019085 * x3 * x4;
    e.inequalities << c1, 92.0 - c1, c2 - 90.0, 110.0 - c2, c3 - 20.0, 25.0 - c3;
    if (!derivatives) return;
    e.objectiveGradient << 0.8356891 * x5 + 37.293239, 0.0, 2.0 * 5.3578547 * x3, 0.0, 0.8356891 * x1;
    const Eigen::RowVector<double, 5> dc1(0.0006262 * x4, 0.0056858 * x5, -0.0022053 * x5, 0.0006262 * x1,
                                          0.0056858 * x2 - 0.0022053 * x3);
    const Eigen::RowVector<double, 5> dc2(0.0029955 * x2, 0.0071317 * x5 + 0.0029955 * x1, 2.0 * 0.0021813 * x3,
                                          0.0, 0.0071317 * x2);
    const Eigen::RowVector<double, 5> dc3(0.0012547 * x3, 0.0, 0.0047026 * x5 + 0.0012547 * x1 + 0.0019085 * x4,
                                          0.0019085 * x3, 0.0047026 * x3);
    e.inequalityJacobian.row(0) = dc1;
    e.inequalityJacobian.row(1) = -dc1;
    e.inequalityJacobian.row(2) = dc2;
    e.inequalityJacobian.row(3) = -dc2;
    e.inequalityJacobian.row(4) = dc3;
    e.inequalityJacobian.row(5) = -dc3;
  };
  // Bilinear and square terms only: constant second derivatives; c1, c2, c3 each enter
  // two rows (lower and upper side of their band) with opposite signs.
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    const double w1 = lg[0] - lg[1], w2 = lg[2] - lg[3], w3 = lg[4] - lg[5];
    H(2, 2) = 2.0 * 5.3578547 * s + 2.0 * 0.0021813 * w2;
    H(4, 0) = 0.8356891 * s;
    H(4, 1) = 0.0056858 * w1 + 0.0071317 * w2;
    H(3, 0) = 0.0006262 * w1;
    H(4, 2) = -0.0022053 * w1 + 0.0047026 * w3;
    H(1, 0) = 0.0029955 * w2;
    H(2, 0) = 0.0012547 * w3;
    H(3, 2) = 0.0019085 * w3;
  };
  return d;
}

// HS95-98: linear cost, four bilinear constraints g_i(x) >= b_i, 0 <= x <= u; the four
// problems differ only in b.
void hs095Family(const std::array<double, 4>& b, X x, bool derivatives, Evaluation& e) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4], x6 = x[5];
  e.objective = 4.3 * x1 + 31.8 * x2 + 63.3 * x3 + 15.8 * x4 + 68.5 * x5 + 4.7 * x6;
  e.inequalities << 17.1 * x1 + 38.2 * x2 + 204.2 * x3 + 212.3 * x4 + 623.4 * x5 + 1495.5 * x6 - 169.0 * x1 * x3 -
                        3580.0 * x3 * x5 - 3810.0 * x4 * x5 - 18500.0 * x4 * x6 - 24300.0 * x5 * x6 - b[0],
      17.9 * x1 + 36.8 * x2 + 113.9 * x3 + 169.7 * x4 + 337.8 * x5 + 1385.2 * x6 - 139.0 * x1 * x3 -
          2450.0 * x4 * x5 - 16600.0 * x4 * x6 - 17200.0 * x5 * x6 - b[1],
      -273.0 * x2 - 70.0 * x4 - 819.0 * x5 + 26000.0 * x4 * x5 - b[2],
      159.9 * x1 - 311.0 * x2 + 587.0 * x4 + 391.0 * x5 + 2198.0 * x6 - 14000.0 * x1 * x6 - b[3];
  if (!derivatives) return;
  e.objectiveGradient << 4.3, 31.8, 63.3, 15.8, 68.5, 4.7;
  e.inequalityJacobian.row(0) << 17.1 - 169.0 * x3, 38.2, 204.2 - 169.0 * x1 - 3580.0 * x5,
      212.3 - 3810.0 * x5 - 18500.0 * x6, 623.4 - 3580.0 * x3 - 3810.0 * x4 - 24300.0 * x6,
      1495.5 - 18500.0 * x4 - 24300.0 * x5;
  e.inequalityJacobian.row(1) << 17.9 - 139.0 * x3, 36.8, 113.9 - 139.0 * x1, 169.7 - 2450.0 * x5 - 16600.0 * x6,
      337.8 - 2450.0 * x4 - 17200.0 * x6, 1385.2 - 16600.0 * x4 - 17200.0 * x5;
  e.inequalityJacobian.row(2) << 0.0, -273.0, 0.0, -70.0 + 26000.0 * x5, -819.0 + 26000.0 * x4, 0.0;
  e.inequalityJacobian.row(3) << 159.9 - 14000.0 * x6, -311.0, 0.0, 587.0, 391.0, 2198.0 - 14000.0 * x1;
}

// The Lagrangian's Hessian is constant in x (bilinear constraints, linear cost).
void hs095FamilyHessian(X, double, X, X lg, HessianOut H) {
  H(2, 0) = -169.0 * lg[0] - 139.0 * lg[1];
  H(4, 2) = -3580.0 * lg[0];
  H(4, 3) = -3810.0 * lg[0] - 2450.0 * lg[1] + 26000.0 * lg[2];
  H(5, 3) = -18500.0 * lg[0] - 16600.0 * lg[1];
  H(5, 4) = -24300.0 * lg[0] - 17200.0 * lg[1];
  H(5, 0) = -14000.0 * lg[3];
}

template <int kProblem>
HsDefinition hs095FamilyDefinition() {
  // Right-hand sides b of HS95, 96, 97, 98.
  static constexpr std::array<std::array<double, 4>, 4> kRightHandSides = {{{4.97, -1.88, -29.08, -78.02},
                                                                          {4.97, -1.88, -69.08, -118.02},
                                                                          {32.97, 25.12, -29.08, -78.02},
                                                                          {32.97, 25.12, -124.08, -173.02}}};
  HsDefinition d = newDefinition("HS0" + std::to_string(95 + kProblem), {6, 0, 4});
  d.start = std::vector<double>(6, 0.0);
  d.lower = std::vector<double>(6, 0.0);
  d.upper = {0.31, 0.046, 0.068, 0.042, 0.028, 0.0134};
  d.startObjective = 0;
  if (kProblem < 2) {
    // Book: f* = 0.015619514, x* = (0, 0, 0, 0, 0, 0.00332331); with only g1 active,
    // x6 = 4.97 / 1495.5 and f* = 4.7 x6 (the printed f* is off in its eighth digit).
    d.optimalPoint = {0, 0, 0, 0, 0, 4.97 / 1495.5};
    d.optimalObjective = 4.7 * 4.97 / 1495.5;
  } else {
    // Book: f* = 3.1358091, x* = (0.268564, 0, 0, 0, 0.028, 0.0134): x5, x6 on their
    // upper bounds, x1 from the active g1.
    const double x1 = (32.97 - 623.4 * 0.028 - 1495.5 * 0.0134 + 24300.0 * 0.028 * 0.0134) / 17.1;
    d.optimalPoint = {x1, 0, 0, 0, 0.028, 0.0134};
    d.optimalObjective = 4.3 * x1 + 68.5 * 0.028 + 4.7 * 0.0134;
  }
  d.optimalPointAccuracy = 1e-12;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    hs095Family(kRightHandSides[kProblem], x, derivatives, e);
  };
  d.hessian = hs095FamilyHessian;
  return d;
}

HsDefinition hs100() {
  HsDefinition d = newDefinition("HS100", {7, 0, 4});
  d.start = {1, 2, 0, 4, 0, 1, 1};
  d.startObjective = 714;
  d.optimalObjective = 680.6300573;
  d.optimalPoint = {2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4], x6 = x[5], x7 = x[6];
    e.objective = std::pow(x1 - 10.0, 2) + 5.0 * std::pow(x2 - 12.0, 2) + std::pow(x3, 4) +
                  3.0 * std::pow(x4 - 11.0, 2) + 10.0 * std::pow(x5, 6) + 7.0 * x6 * x6 + std::pow(x7, 4) -
                  4.0 * x6 * x7 - 10.0 * x6 - 8.0 * x7;
    e.inequalities << 127.0 - 2.0 * x1 * x1 - 3.0 * std::pow(x2, 4) - x3 - 4.0 * x4 * x4 - 5.0 * x5,
        282.0 - 7.0 * x1 - 3.0 * x2 - 10.0 * x3 * x3 - x4 + x5, 196.0 - 23.0 * x1 - x2 * x2 - 6.0 * x6 * x6 + 8.0 * x7,
        -4.0 * x1 * x1 - x2 * x2 + 3.0 * x1 * x2 - 2.0 * x3 * x3 - 5.0 * x6 + 11.0 * x7;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * (x1 - 10.0), 10.0 * (x2 - 12.0), 4.0 * std::pow(x3, 3), 6.0 * (x4 - 11.0),
        60.0 * std::pow(x5, 5), 14.0 * x6 - 4.0 * x7 - 10.0, 4.0 * std::pow(x7, 3) - 4.0 * x6 - 8.0;
    e.inequalityJacobian.row(0) << -4.0 * x1, -12.0 * std::pow(x2, 3), -1.0, -8.0 * x4, -5.0, 0.0, 0.0;
    e.inequalityJacobian.row(1) << -7.0, -3.0, -20.0 * x3, -1.0, 1.0, 0.0, 0.0;
    e.inequalityJacobian.row(2) << -23.0, -2.0 * x2, 0.0, 0.0, 0.0, -12.0 * x6, 8.0;
    e.inequalityJacobian.row(3) << -8.0 * x1 + 3.0 * x2, -2.0 * x2 + 3.0 * x1, -4.0 * x3, 0.0, 0.0, -5.0, 11.0;
  };
  d.hessian = [](X x, double s, X, X lg, HessianOut H) {
    const double x2 = x[1], x3 = x[2], x5 = x[4], x7 = x[6];
    H(0, 0) = 2.0 * s - 4.0 * lg[0] - 8.0 * lg[3];
    H(1, 0) = 3.0 * lg[3];
    H(1, 1) = 10.0 * s - 36.0 * lg[0] * x2 * x2 - 2.0 * lg[2] - 2.0 * lg[3];
    H(2, 2) = 12.0 * s * x3 * x3 - 20.0 * lg[1] - 4.0 * lg[3];
    H(3, 3) = 6.0 * s - 8.0 * lg[0];
    H(4, 4) = 300.0 * s * std::pow(x5, 4);
    H(5, 5) = 14.0 * s - 12.0 * lg[2];
    H(6, 5) = -4.0 * s;
    H(6, 6) = 12.0 * s * x7 * x7;
  };
  return d;
}

HsDefinition hs104() {
  HsDefinition d = newDefinition("HS104", {8, 0, 6});
  d.start = {6, 3, 0.4, 0.2, 6, 6, 1, 0.5};
  d.lower = std::vector<double>(8, 0.1);
  d.upper = std::vector<double>(8, 10.0);
  d.optimalObjective = 3.9511634396;
  d.optimalPoint = {6.465114, 2.232709, 0.6673975, 0.5957564, 5.932676, 5.527235, 1.013322, 0.4006682};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4], x6 = x[5], x7 = x[6], x8 = x[7];
    const double f = 0.4 * std::pow(x1, 0.67) * std::pow(x7, -0.67) + 0.4 * std::pow(x2, 0.67) * std::pow(x8, -0.67) +
                     10.0 - x1 - x2;
    e.objective = f;
    e.inequalities << 1.0 - 0.0588 * x5 * x7 - 0.1 * x1, 1.0 - 0.0588 * x6 * x8 - 0.1 * x1 - 0.1 * x2,
        1.0 - 4.0 * x3 / x5 - 2.0 * std::pow(x3, -0.71) / x5 - 0.0588 * std::pow(x3, -1.3) * x7,
        1.0 - 4.0 * x4 / x6 - 2.0 * std::pow(x4, -0.71) / x6 - 0.0588 * std::pow(x4, -1.3) * x8, f - 1.0, 4.2 - f;
    if (!derivatives) return;
    auto& df = e.objectiveGradient;
    df[0] = 0.268 * std::pow(x1, -0.33) * std::pow(x7, -0.67) - 1.0;
    df[1] = 0.268 * std::pow(x2, -0.33) * std::pow(x8, -0.67) - 1.0;
    df[6] = -0.268 * std::pow(x1, 0.67) * std::pow(x7, -1.67);
    df[7] = -0.268 * std::pow(x2, 0.67) * std::pow(x8, -1.67);
    auto& J = e.inequalityJacobian;
    J.row(0) << -0.1, 0.0, 0.0, 0.0, -0.0588 * x7, 0.0, -0.0588 * x5, 0.0;
    J.row(1) << -0.1, -0.1, 0.0, 0.0, 0.0, -0.0588 * x8, 0.0, -0.0588 * x6;
    J(2, 2) = -4.0 / x5 + 1.42 * std::pow(x3, -1.71) / x5 + 0.0588 * 1.3 * std::pow(x3, -2.3) * x7;
    J(2, 4) = 4.0 * x3 / (x5 * x5) + 2.0 * std::pow(x3, -0.71) / (x5 * x5);
    J(2, 6) = -0.0588 * std::pow(x3, -1.3);
    J(3, 3) = -4.0 / x6 + 1.42 * std::pow(x4, -1.71) / x6 + 0.0588 * 1.3 * std::pow(x4, -2.3) * x8;
    J(3, 5) = 4.0 * x4 / (x6 * x6) + 2.0 * std::pow(x4, -0.71) / (x6 * x6);
    J(3, 7) = -0.0588 * std::pow(x4, -1.3);
    J.row(4) = df.transpose();
    J.row(5) = -df.transpose();
  };
  return d;
}

HsDefinition hs113() {
  HsDefinition d = newDefinition("HS113", {10, 0, 8});
  d.start = {2, 3, 5, 5, 1, 2, 7, 3, 6, 10};
  d.startObjective = 753;
  d.optimalObjective = 24.3062091;
  d.optimalPoint = {2.171996, 2.363683, 8.773926, 5.095984, 0.9906548,
                    1.430574, 1.321644, 9.828726, 8.280092, 8.375927};
  d.optimalPointAccuracy = 1e-6;
  d.evaluate = [](X x, bool derivatives, Evaluation& e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3], x5 = x[4], x6 = x[5], x7 = x[6], x8 = x[7],
                 x9 = x[8], x10 = x[9];
    e.objective = x1 * x1 + x2 * x2 + x1 * x2 - 14.0 * x1 - 16.0 * x2 + std::pow(x3 - 10.0, 2) +
                  4.0 * std::pow(x4 - 5.0, 2) + std::pow(x5 - 3.0, 2) + 2.0 * std::pow(x6 - 1.0, 2) + 5.0 * x7 * x7 +
                  7.0 * std::pow(x8 - 11.0, 2) + 2.0 * std::pow(x9 - 10.0, 2) + std::pow(x10 - 7.0, 2) + 45.0;
    e.inequalities << 105.0 - 4.0 * x1 - 5.0 * x2 + 3.0 * x7 - 9.0 * x8, -10.0 * x1 + 8.0 * x2 + 17.0 * x7 - 2.0 * x8,
        8.0 * x1 - 2.0 * x2 - 5.0 * x9 + 2.0 * x10 + 12.0,
        -3.0 * std::pow(x1 - 2.0, 2) - 4.0 * std::pow(x2 - 3.0, 2) - 2.0 * x3 * x3 + 7.0 * x4 + 120.0,
        -5.0 * x1 * x1 - 8.0 * x2 - std::pow(x3 - 6.0, 2) + 2.0 * x4 + 40.0,
        -0.5 * std::pow(x1 - 8.0, 2) - 2.0 * std::pow(x2 - 4.0, 2) - 3.0 * x5 * x5 + x6 + 30.0,
        -x1 * x1 - 2.0 * std::pow(x2 - 2.0, 2) + 2.0 * x1 * x2 - 14.0 * x5 + 6.0 * x6,
        3.0 * x1 - 6.0 * x2 - 12.0 * std::pow(x9 - 8.0, 2) + 7.0 * x10;
    if (!derivatives) return;
    e.objectiveGradient << 2.0 * x1 + x2 - 14.0, 2.0 * x2 + x1 - 16.0, 2.0 * (x3 - 10.0), 8.0 * (x4 - 5.0),
        2.0 * (x5 - 3.0), 4.0 * (x6 - 1.0), 10.0 * x7, 14.0 * (x8 - 11.0), 4.0 * (x9 - 10.0), 2.0 * (x10 - 7.0);
    auto& J = e.inequalityJacobian;
    J.row(0) << -4.0, -5.0, 0.0, 0.0, 0.0, 0.0, 3.0, -9.0, 0.0, 0.0;
    J.row(1) << -10.0, 8.0, 0.0, 0.0, 0.0, 0.0, 17.0, -2.0, 0.0, 0.0;
    J.row(2) << 8.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -5.0, 2.0;
    J.row(3) << -6.0 * (x1 - 2.0), -8.0 * (x2 - 3.0), -4.0 * x3, 7.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    J.row(4) << -10.0 * x1, -8.0, -2.0 * (x3 - 6.0), 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    J.row(5) << -(x1 - 8.0), -4.0 * (x2 - 4.0), 0.0, 0.0, -6.0 * x5, 1.0, 0.0, 0.0, 0.0, 0.0;
    J.row(6) << -2.0 * x1 + 2.0 * x2, -4.0 * (x2 - 2.0) + 2.0 * x1, 0.0, 0.0, -14.0, 6.0, 0.0, 0.0, 0.0, 0.0;
    J.row(7) << 3.0, -6.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -24.0 * (x9 - 8.0), 7.0;
  };
  d.hessian = [](X, double s, X, X lg, HessianOut H) {
    constexpr double objective[10] = {2.0, 2.0, 2.0, 8.0, 2.0, 4.0, 10.0, 14.0, 4.0, 2.0};
    for (int i = 0; i < 10; ++i) H(i, i) = objective[i] * s;
    H(1, 0) = s + 2.0 * lg[6];
    H(0, 0) += -6.0 * lg[3] - 10.0 * lg[4] - lg[5] - 2.0 * lg[6];
    H(1, 1) += -8.0 * lg[3] - 4.0 * lg[5] - 4.0 * lg[6];
    H(2, 2) += -4.0 * lg[3] - 2.0 * lg[4];
    H(4, 4) += -6.0 * lg[5];
    H(8, 8) += -24.0 * lg[7];
  };
  return d;
}

}  // namespace

void addProductHessian(X x, double scale, HessianOut H) {
  for (int i = 0; i < x.size(); ++i) {
    for (int j = 0; j < i; ++j) H(i, j) += scale * productWithout(x, i, j);
  }
}

void appendProblems056To119(std::vector<HsDefinition>& out) {
  for (auto make : {hs056, hs060, hs061, hs062, hs063, hs064, hs065, hs066, hs071, hs072, hs073, hs074, hs075,
                    hs076, hs077, hs078, hs079, hs080, hs081, hs083, hs095FamilyDefinition<0>,
                    hs095FamilyDefinition<1>, hs095FamilyDefinition<2>, hs095FamilyDefinition<3>, hs100, hs104,
                    hs113}) {
    out.push_back(make());
  }
}

}  // namespace stance::sqp::hs
