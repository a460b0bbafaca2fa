#pragma once
/// @file
/// The schedule of the shift delta in H + delta I that makes an exact Lagrangian
/// Hessian usable by the convex QP: IPOPT's inertia correction (Waechter & Biegler
/// 2006, Algorithm IC, its delta_w part). First H itself; if the QP's reduced
/// Hessian does not factorise, start from a third of the last shift that worked (or
/// kFirst when none has), grow by 8 (by 100 while no shift has worked yet: the scale
/// is still unknown) until it factorises. Remembering the last shift saves trials on
/// the next iteration, where the curvature is usually alike.
///
/// Shifts are relative to scale = max(1, max |H_ij|): the HS problems and the
/// posture generator are not scaled the way IPOPT scales its NLPs, and an absolute
/// 1e-4 is nothing on a Hessian of 1e6 and everything on one of 1e-6.

#include <algorithm>

namespace stance::sqp {

class HessianShift {
 public:
  static constexpr double kMinimum = 1e-20;
  static constexpr double kFirst = 1e-4;
  /// Beyond this the model is a multiple of the identity (steepest descent) and
  /// the quasi-Newton model is the better one: the caller falls back to it.
  static constexpr double kMaximum = 1e6;

  void reset() { last_ = 0.0; }
  /// The first nonzero shift to try after H alone failed.
  double first() const { return last_ > 0.0 ? std::max(kMinimum, last_ / 3.0) : kFirst; }
  /// The shift after `shift` failed.
  double grow(double shift) const { return shift * (last_ > 0.0 ? 8.0 : 100.0); }
  /// Remembers a shift that worked (IPOPT keeps the last nonzero one).
  void accept(double shift) {
    if (shift > 0.0) last_ = shift;
  }
  double last() const { return last_; }

 private:
  double last_ = 0.0;
};

}  // namespace stance::sqp
