#pragma once
/// @file
/// The planner's potential (paper section IV): a descending valley along a rough
/// guide trajectory T of key postures,
///   f_T(q)  = d(q, T)^2 - k l(q)                         (eq. 11)
///   f_Ti(q) = d_i(q, T_i)^2 - k_i l_i(q)                  per body i
///   f'_T(q) = alpha f_T(q) + sum_i lambda_i f_Ti(q)       (eq. 12)
/// d is the distance to T and l the length travelled along T up to the closest point.
/// T is piecewise geodesic between key postures (kinematics::interpolate); T_i is the
/// path of body frame i along T, sampled by forward kinematics.
#include <vector>

#include "stance/planner/posture_generator.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner {

/// Distance to and progress along a polyline in configuration space.
class GuidePath {
 public:
  GuidePath(const kinematics::Model& model, std::vector<Eigen::VectorXd> keyPostures);

  struct Projection {
    int segment = 0;
    double t = 0.0;              ///< in [0, 1] along the segment
    double squaredDistance = 0.0;
    double progress = 0.0;       ///< arc length from the start of T
    bool interior = false;       ///< t strictly inside (0, 1)
  };
  /// The closest point of T to q, measured in the chart of each segment's start.
  Projection project(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// weight * (d^2 - k l), its gradient with respect to the tangent v (nv) added to
  /// `gradient`. Thread-safe and allocation-free for nv <= kMaxTangent.
  double addPotential(const Eigen::Ref<const Eigen::VectorXd>& q, double k, double weight,
                      Eigen::Ref<Eigen::RowVectorXd> gradient) const;
  double length() const { return cumulative_.back(); }
  const std::vector<Eigen::VectorXd>& keys() const { return keys_; }
  /// The point of T at arc length s.
  Eigen::VectorXd pointAt(double s) const;

 private:
  const kinematics::Model* model_;
  std::vector<Eigen::VectorXd> keys_;
  std::vector<Eigen::VectorXd> deltas_;  ///< keys_[i+1] (-) keys_[i]
  std::vector<double> cumulative_;       ///< arc length at each key
};

/// Stack storage for tangent vectors in the potential (no heap in the hot path).
inline constexpr int kMaxTangent = 256;
using TangentVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTangent, 1>;

/// The path of one body frame along T, as a polyline in the world.
class BodyPath {
 public:
  BodyPath(const kinematics::Model& model, const GuidePath& guide, Index frame, int samplesPerMetre = 20);
  /// f_i = d_i^2 - k_i l_i, gradient with respect to the tangent v added to `gradient`
  /// (scaled by `weight`), after forward kinematics.
  double addPotential(const kinematics::Model& model, const kinematics::Data& data, double k, double weight,
                      Eigen::Ref<Eigen::RowVectorXd> gradient) const;

 private:
  Index frame_;
  std::vector<Vector3> points_;
  std::vector<double> cumulative_;
  /// Per segment i (points_[i] to points_[i + 1]): unit direction and length, so the
  /// nearest-segment search needs neither a division nor a square root.
  std::vector<Vector3> directions_;
  std::vector<double> lengths_;
};

/// f'_T of eq. 12, usable as the posture generator's criterion.
class GuidePotential final : public PostureCriterion {
 public:
  GuidePotential(const kinematics::Model& model, const std::vector<Eigen::VectorXd>& guide,
                 const PotentialSettings& settings);
  double evaluate(const kinematics::Model& model, const kinematics::Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  Eigen::Ref<Eigen::RowVectorXd> gradient) const override;
  /// Value only (runs forward kinematics itself).
  double value(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  const GuidePath& path() const { return path_; }

 private:
  GuidePath path_;
  PotentialSettings settings_;
  std::vector<BodyPath> bodies_;
  const kinematics::Model* model_;
};

}  // namespace stance::planner
