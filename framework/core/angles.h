#pragma once

#include <cmath>
#include <numbers>

namespace bboe {

// Wraps an angle into [-pi, pi).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(a + std::numbers::pi, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r - std::numbers::pi;
}

// The signed shortest rotation from b to a, in [-pi, pi).
inline double angleDifference(double a, double b) { return wrapAngle(a - b); }

}  // namespace bboe
