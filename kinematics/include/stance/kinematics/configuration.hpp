#pragma once
/// @file
/// Configuration-space operations on the layout documented in model.hpp.
/// None allocates except neutralConfiguration(). Outputs may alias inputs.
#include <random>

#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

using ConstVectorRef = const Eigen::Ref<const Eigen::VectorXd>&;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

/// Root at the origin with identity orientation, joints at 0 clamped into their limits.
Eigen::VectorXd neutralConfiguration(const Model& model);

/// qOut = q (+) v: root position + v[0..2], root orientation exp(v[3..5]) * R (world
/// side), joints + v. The result's quaternion is renormalised.
void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, VectorRef qOut);

/// vOut = q1 (-) q0, the tangent with integrate(q0, vOut) == q1. Continuous joints take
/// the shorter way round (result within [-pi, pi]).
void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef vOut);

/// Euclidean norm of difference(q0, q1) (metres and radians mixed, unweighted).
double distance(const Model& model, ConstVectorRef q0, ConstVectorRef q1);

/// Geodesic interpolation: q0 (+) t (q1 (-) q0), t in [0, 1].
void interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double t, VectorRef qOut);

/// Joint coordinates clamped to their limits, root quaternion renormalised.
void clampToLimits(const Model& model, VectorRef q);

/// True when every joint coordinate is within its limits (+ tolerance) and the root
/// quaternion has unit norm (within tolerance).
bool isWithinLimits(const Model& model, ConstVectorRef q, double tolerance = 1e-9);

/// Uniform random configuration: joints uniform within their limits (continuous and
/// unbounded joints within [-pi, pi]), root orientation uniform on SO(3), root position
/// uniform within its limits, or within [-1, 1] m where unbounded.
void randomConfiguration(const Model& model, std::mt19937_64& random, VectorRef qOut);

}  // namespace stance::kinematics
