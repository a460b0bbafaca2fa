#include "stance/planner/potential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stance/kinematics/kinematics.hpp"

namespace stance::planner {
namespace {

// d(q (-) a)/dv: identity except the root rotation block, J_left^-1 of log(R R_a').
template <typename Row>
void applyDifferenceJacobian(const kinematics::Model& model, const TangentVector& u, Row& row) {
  if (!model.hasFreeFlyer()) return;
  const Matrix3 inverse = kinematics::rotationLeftJacobianInverse(u.segment<3>(3));
  row.template segment<3>(3) = (row.template segment<3>(3).transpose() * inverse).transpose();
}

}  // namespace

GuidePath::GuidePath(const kinematics::Model& model, std::vector<Eigen::VectorXd> keyPostures)
    : model_(&model), keys_(std::move(keyPostures)) {
  if (keys_.empty()) throw std::invalid_argument("guide trajectory needs at least one key posture");
  if (model.nv > kMaxTangent) throw std::invalid_argument("guide potential supports at most 256 velocity coordinates");
  for (const Eigen::VectorXd& key : keys_) {
    if (key.size() != model.nq || !key.allFinite()) throw std::invalid_argument("guide key posture of the wrong size");
  }
  if (keys_.size() == 1) keys_.push_back(keys_.front());
  cumulative_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
    Eigen::VectorXd delta(model.nv);
    kinematics::difference(model, keys_[i], keys_[i + 1], delta);
    deltas_.push_back(delta);
    cumulative_.push_back(cumulative_.back() + delta.norm());
  }
}

GuidePath::Projection GuidePath::project(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Projection best;
  best.squaredDistance = std::numeric_limits<double>::infinity();
  TangentVector u(model_->nv);
  for (std::size_t i = 0; i < deltas_.size(); ++i) {
    kinematics::difference(*model_, keys_[i], q, u);
    const Eigen::VectorXd& delta = deltas_[i];
    const double length2 = delta.squaredNorm();
    const double raw = length2 > 1e-18 ? u.dot(delta) / length2 : 0.0;
    const double t = std::clamp(raw, 0.0, 1.0);
    const double d2 = (u - t * delta).squaredNorm();
    if (d2 < best.squaredDistance) {
      best = {static_cast<int>(i), t, d2, cumulative_[i] + t * std::sqrt(length2), raw > 0.0 && raw < 1.0};
    }
  }
  return best;
}

double GuidePath::addPotential(const Eigen::Ref<const Eigen::VectorXd>& q, double k, double weight,
                               Eigen::Ref<Eigen::RowVectorXd> gradient) const {
  const Projection p = project(q);
  const Eigen::VectorXd& delta = deltas_[p.segment];
  TangentVector u(model_->nv);
  kinematics::difference(*model_, keys_[p.segment], q, u);
  // Envelope theorem: t minimises |u - t delta|^2, so d(d^2)/du = 2 (u - t delta).
  TangentVector row = 2.0 * (u - p.t * delta);
  if (p.interior) row -= (k / delta.norm()) * delta;
  applyDifferenceJacobian(*model_, u, row);
  gradient += weight * row.transpose();
  return weight * (p.squaredDistance - k * p.progress);
}

Eigen::VectorXd GuidePath::pointAt(double s) const {
  s = std::clamp(s, 0.0, length());
  std::size_t i = 0;
  while (i + 1 < deltas_.size() && cumulative_[i + 1] < s) ++i;
  const double segment = cumulative_[i + 1] - cumulative_[i];
  const double t = segment > 1e-12 ? (s - cumulative_[i]) / segment : 0.0;
  Eigen::VectorXd q(model_->nq);
  kinematics::interpolate(*model_, keys_[i], keys_[i + 1], t, q);
  return q;
}

BodyPath::BodyPath(const kinematics::Model& model, const GuidePath& guide, Index frame, int samplesPerMetre)
    : frame_(frame) {
  kinematics::Data data(model);
  const int samples = std::max(2, static_cast<int>(guide.length() * samplesPerMetre) + 1);
  for (int i = 0; i < samples; ++i) {
    kinematics::forwardKinematics(model, data, guide.pointAt(guide.length() * i / (samples - 1)));
    const Vector3 p = kinematics::frameTransform(model, data, frame).translation;
    if (!points_.empty() && (p - points_.back()).norm() < 1e-9) continue;
    cumulative_.push_back(points_.empty() ? 0.0 : cumulative_.back() + (p - points_.back()).norm());
    points_.push_back(p);
  }
  if (points_.size() == 1) {
    points_.push_back(points_.front());
    cumulative_.push_back(0.0);
  }
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vector3 segment = points_[i + 1] - points_[i];
    lengths_.push_back(segment.norm());
    directions_.push_back(lengths_.back() > 1e-9 ? Vector3(segment / lengths_.back()) : Vector3::Zero());
  }
}

double BodyPath::addPotential(const kinematics::Model& model, const kinematics::Data& data, double k, double weight,
                              Eigen::Ref<Eigen::RowVectorXd> gradient) const {
  const kinematics::Frame& frame = model.frames[frame_];
  const Vector3 x = data.worldFromBody[frame.body].act(frame.bodyFromFrame.translation);
  double best = std::numeric_limits<double>::infinity(), along = 0.0;
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < lengths_.size(); ++i) {
    const double s = std::clamp((x - points_[i]).dot(directions_[i]), 0.0, lengths_[i]);
    const double d2 = (x - points_[i] - s * directions_[i]).squaredNorm();
    if (d2 < best) {
      best = d2;
      along = s;
      nearest = i;
    }
  }
  // d^2 - k l: gradient 2 offset - k tangent (tangent only while inside the segment).
  const Vector3 offset = x - points_[nearest] - along * directions_[nearest];
  const double field = best - k * (cumulative_[nearest] + along);
  Vector3 direction = 2.0 * offset;
  if (along > 0.0 && along < lengths_[nearest]) direction -= k * directions_[nearest];
  kinematics::addPointJacobianProjection(model, data, frame.body, x, direction, weight, gradient);
  return weight * field;
}

GuidePotential::GuidePotential(const kinematics::Model& model, const std::vector<Eigen::VectorXd>& guide,
                               const PotentialSettings& settings)
    : path_(model, guide), settings_(settings), model_(&model) {
  if (settings.useBodyFields) {
    for (const BodyField& field : settings.bodyFields) bodies_.emplace_back(model, path_, field.frameIndex);
  }
}

double GuidePotential::evaluate(const kinematics::Model& model, const kinematics::Data& data,
                                const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::RowVectorXd> gradient) const {
  double value = path_.addPotential(q, settings_.progressGain, settings_.alpha, gradient);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodyField& field = settings_.bodyFields[i];
    value += bodies_[i].addPotential(model, data, field.progressGain, field.lambda, gradient);
  }
  return value;
}

double GuidePotential::value(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  kinematics::Data data(*model_);
  kinematics::forwardKinematics(*model_, data, q);
  Eigen::RowVectorXd scratch = Eigen::RowVectorXd::Zero(model_->nv);
  return evaluate(*model_, data, q, scratch);
}

}  // namespace stance::planner
