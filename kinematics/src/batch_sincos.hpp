#pragma once
// Sine and cosine of many angles at once, written so the compiler vectorises the
// loop (no calls, no branches): forward kinematics spends most of its time here
// when it calls std::sin/std::cos per joint.
namespace stance::kinematics::detail {

// sines[i] = sin(angles[i]), cosines[i] = cos(angles[i]); error below 2 ulp for
// |angle| < 1e5 rad, std::sin/std::cos beyond. Non-finite angles give NaN.
void batchSinCos(const double* angles, int count, double* sines, double* cosines);

}  // namespace stance::kinematics::detail
