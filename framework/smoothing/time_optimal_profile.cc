#include "framework/smoothing/time_optimal_profile.h"

#include <algorithm>
#include <limits>

namespace bboe {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The limits of interval j, rewritten as bounds on the next squared speed y given this one, x:
// lower: y >= offset + slope * x, upper: y <= offset + slope * x. A bound with no y in it caps x
// directly.
struct IntervalBounds {
  struct Line {
    double offset, slope;
  };
  std::vector<Line> lower, upper;
  double max_x = kInfinity;

  void build(const SpeedProblem& p, std::size_t j, double max_y) {
    lower.assign(1, {0.0, 0.0});
    upper.assign(1, {max_y, 0.0});
    max_x = kInfinity;
    forEachAccelerationBound(p, j, [&](const AccelerationBound& b) {
      if (b.beta == 0.0) {
        if (b.alpha != 0.0) max_x = std::min(max_x, b.limit / std::abs(b.alpha));
        return;
      }
      // -limit <= alpha x + beta y <= limit
      const Line high{b.limit / b.beta, -b.alpha / b.beta};
      const Line low{-b.limit / b.beta, -b.alpha / b.beta};
      if (b.beta > 0.0) {
        upper.push_back(high);
        lower.push_back(low);
      } else {
        upper.push_back(low);
        lower.push_back(high);
      }
    });
  }

  // The largest x from which some y in [0, max_y] keeps every bound: every lower line must stay
  // below every upper one. x = 0, y = 0 always does, so the answer is >= 0.
  double largestStart(double cap) const {
    double x = std::min(cap, max_x);
    for (const Line& l : lower) {
      for (const Line& u : upper) {
        const double gap_slope = l.slope - u.slope;  // (l - u)(x) = l.offset - u.offset + gap_slope x <= 0
        if (gap_slope > 0.0) x = std::min(x, (u.offset - l.offset) / gap_slope);
      }
    }
    return std::max(x, 0.0);
  }

  // The largest y reachable from x.
  double largestEnd(double x) const {
    double y = kInfinity;
    for (const Line& u : upper) y = std::min(y, u.offset + u.slope * x);
    return std::max(y, 0.0);
  }
};

}  // namespace

SpeedProfile timeOptimalProfile(const SpeedProblem& p, const std::vector<double>& ceiling) {
  const std::size_t nodes = p.nodes();
  std::vector<double> cap(nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    cap[j] = maxSquaredSpeed(p, j);
    if (!ceiling.empty()) cap[j] = std::min(cap[j], ceiling[j]);
  }
  // Backward: cap[j] becomes the largest squared speed at j from which the end is reachable.
  IntervalBounds bounds;
  for (std::size_t j = nodes - 1; j-- > 0;) {
    bounds.build(p, j, cap[j + 1]);
    cap[j] = bounds.largestStart(cap[j]);
  }
  // Forward: as fast as the controllable caps allow.
  SpeedProfile profile;
  profile.squared_speed.resize(nodes);
  profile.squared_speed[0] = cap[0];
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    bounds.build(p, j, cap[j + 1]);
    profile.squared_speed[j + 1] = bounds.largestEnd(profile.squared_speed[j]);
  }
  profile.travel_time = profileTravelTime(p, profile.squared_speed);
  return profile;
}

}  // namespace bboe
