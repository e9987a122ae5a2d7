#include "framework/smoothing/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bboe {

namespace {

// Keeps every interval's travel time finite; a node this slow is practically a stop.
constexpr double kMinSpeed = 1e-4;

}  // namespace

double maxSquaredSpeed(const SpeedProblem& p, std::size_t node) {
  const double margin = p.scaleAt(node);
  double speed = p.max_speed[node];
  for (std::size_t c = 0; c < p.channels(); ++c) {
    const double jump = std::abs(p.rate_out[node][c] - p.rate_in[node][c]);
    if (jump > 0.0) speed = std::min(speed, margin * p.max_acceleration[c] * p.dt / jump);
  }
  speed = std::max(speed, kMinSpeed);
  return speed * speed;
}

double profileTravelTime(const SpeedProblem& p, const std::vector<double>& x) {
  double total = 0.0;
  for (std::size_t j = 0; j + 1 < p.nodes(); ++j) {
    total += 2.0 * (p.tau[j + 1] - p.tau[j]) / (std::sqrt(x[j]) + std::sqrt(x[j + 1]));
  }
  return total;
}

double worstAccelerationRatio(const SpeedProblem& p, const std::vector<double>& x) {
  double worst = 0.0;
  for (std::size_t j = 0; j + 1 < p.nodes(); ++j) {
    forEachAccelerationBound(p, j, [&](const AccelerationBound& b) {
      const double a = std::abs(b.alpha * x[j] + b.beta * x[j + 1]);
      worst = std::max(worst, b.limit > 0.0 ? a / b.limit : (a > 0.0 ? std::numeric_limits<double>::infinity() : 0.0));
    });
  }
  return worst;
}

}  // namespace bboe
