#include "stance/kinematics/configuration.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "stance/kinematics/spatial.hpp"

namespace stance::kinematics {
namespace {

constexpr double kPi = std::numbers::pi;

inline Quaternion rootQuaternion(ConstVectorRef q) { return Quaternion(q[6], q[3], q[4], q[5]); }
inline void setRootQuaternion(VectorRef q, const Quaternion& quat) {
  q[3] = quat.x();
  q[4] = quat.y();
  q[5] = quat.z();
  q[6] = quat.w();
}

inline double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

// First joint coordinate index in q and v.
inline int jointQStart(const Model& model) { return model.hasFreeFlyer() ? 7 : 0; }

}  // namespace

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  if (model.hasFreeFlyer()) q[6] = 1.0;
  clampToLimits(model, q);
  return q;
}

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, VectorRef qOut) {
  detail::checkSize("integrate", "q", q.size(), model.nq);
  detail::checkSize("integrate", "v", v.size(), model.nv);
  detail::checkSize("integrate", "qOut", qOut.size(), model.nq);
  const int jq = jointQStart(model);
  const int jv = model.rootNv;
  if (model.hasFreeFlyer()) {
    const Quaternion rotated = (quaternionExp(v.segment<3>(3)) * rootQuaternion(q)).normalized();
    qOut.head<3>() = q.head<3>() + v.head<3>();
    setRootQuaternion(qOut, rotated);
  }
  const int joints = model.nq - jq;
  qOut.segment(jq, joints) = q.segment(jq, joints) + v.segment(jv, joints);
}

void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef vOut) {
  detail::checkSize("difference", "q0", q0.size(), model.nq);
  detail::checkSize("difference", "q1", q1.size(), model.nq);
  detail::checkSize("difference", "vOut", vOut.size(), model.nv);
  if (model.hasFreeFlyer()) {
    vOut.head<3>() = q1.head<3>() - q0.head<3>();
    vOut.segment<3>(3) = quaternionLog(rootQuaternion(q1) * rootQuaternion(q0).conjugate());
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const double delta = q1[model.qIndex[b]] - q0[model.qIndex[b]];
    vOut[model.vIndex[b]] = model.jointType[b] == JointType::Continuous ? wrapAngle(delta) : delta;
  }
}

double distance(const Model& model, ConstVectorRef q0, ConstVectorRef q1) {
  detail::checkSize("distance", "q0", q0.size(), model.nq);
  detail::checkSize("distance", "q1", q1.size(), model.nq);
  double sum = 0.0;
  if (model.hasFreeFlyer()) {
    sum += (q1.head<3>() - q0.head<3>()).squaredNorm();
    sum += quaternionLog(rootQuaternion(q1) * rootQuaternion(q0).conjugate()).squaredNorm();
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    double delta = q1[model.qIndex[b]] - q0[model.qIndex[b]];
    if (model.jointType[b] == JointType::Continuous) delta = wrapAngle(delta);
    sum += delta * delta;
  }
  return std::sqrt(sum);
}

void interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double t, VectorRef qOut) {
  detail::checkSize("interpolate", "q0", q0.size(), model.nq);
  detail::checkSize("interpolate", "q1", q1.size(), model.nq);
  detail::checkSize("interpolate", "qOut", qOut.size(), model.nq);
  if (model.hasFreeFlyer()) {
    const Quaternion a = rootQuaternion(q0);
    const Vector3 w = quaternionLog(rootQuaternion(q1) * a.conjugate());
    const Quaternion rotated = (quaternionExp(t * w) * a).normalized();
    qOut.head<3>() = q0.head<3>() + t * (q1.head<3>() - q0.head<3>());
    setRootQuaternion(qOut, rotated);
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index i = model.qIndex[b];
    double delta = q1[i] - q0[i];
    if (model.jointType[b] == JointType::Continuous) delta = wrapAngle(delta);
    qOut[i] = q0[i] + t * delta;
  }
}

void clampToLimits(const Model& model, VectorRef q) {
  detail::checkSize("clampToLimits", "q", q.size(), model.nq);
  if (model.hasFreeFlyer()) {
    for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i], model.lowerLimit[i], model.upperLimit[i]);
    const double norm = q.segment<4>(3).norm();
    if (norm > 1e-12 && std::isfinite(norm)) {
      q.segment<4>(3) /= norm;
    } else {
      q.segment<4>(3) << 0.0, 0.0, 0.0, 1.0;
    }
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index i = model.qIndex[b];
    q[i] = std::clamp(q[i], model.lowerLimit[i], model.upperLimit[i]);
  }
}

bool isWithinLimits(const Model& model, ConstVectorRef q, double tolerance) {
  detail::checkSize("isWithinLimits", "q", q.size(), model.nq);
  if (!q.allFinite()) return false;
  if (model.hasFreeFlyer()) {
    for (int i = 0; i < 3; ++i) {
      if (q[i] < model.lowerLimit[i] - tolerance || q[i] > model.upperLimit[i] + tolerance) return false;
    }
    if (std::abs(q.segment<4>(3).norm() - 1.0) > tolerance) return false;
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index i = model.qIndex[b];
    if (q[i] < model.lowerLimit[i] - tolerance || q[i] > model.upperLimit[i] + tolerance) return false;
  }
  return true;
}

void randomConfiguration(const Model& model, std::mt19937_64& random, VectorRef qOut) {
  detail::checkSize("randomConfiguration", "qOut", qOut.size(), model.nq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniformIn = [&](double lower, double upper, double fallback) {
    if (!std::isfinite(lower) || !std::isfinite(upper)) {
      lower = std::isfinite(lower) ? lower : -fallback;
      upper = std::isfinite(upper) ? upper : fallback;
      if (lower > upper) std::swap(lower, upper);
    }
    return lower + (upper - lower) * unit(random);
  };
  if (model.hasFreeFlyer()) {
    for (int i = 0; i < 3; ++i) qOut[i] = uniformIn(model.lowerLimit[i], model.upperLimit[i], 1.0);
    // Shoemake's method: uniform unit quaternion from three uniforms.
    const double u1 = unit(random), u2 = unit(random), u3 = unit(random);
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    setRootQuaternion(qOut, Quaternion(b * std::cos(2.0 * kPi * u3), a * std::sin(2.0 * kPi * u2),
                                       a * std::cos(2.0 * kPi * u2), b * std::sin(2.0 * kPi * u3)));
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index i = model.qIndex[b];
    qOut[i] = uniformIn(model.lowerLimit[i], model.upperLimit[i], kPi);
  }
}

}  // namespace stance::kinematics
