#include "framework/smoothing/time_optimal_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <limits>

namespace bboe {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Channels a problem may have (v and w, or v alone): fixed storage keeps the passes free of
// allocation.
constexpr std::size_t kMaxChannels = 4;

// The limits of interval j, rewritten as bounds on the next squared speed y given this one, x:
// lower: y >= offset + slope * x, upper: y <= offset + slope * x. A bound with no y in it caps x
// directly.
class IntervalBounds {
 public:
  IntervalBounds(const SpeedProblem& p, std::size_t j, double max_y) {
    add(lower_, lower_count_, {0.0, 0.0});
    add(upper_, upper_count_, {max_y, 0.0});
    forEachAccelerationBound(p, j, [&](const AccelerationBound& b) {
      if (b.beta == 0.0) {
        if (b.alpha != 0.0) max_x_ = std::min(max_x_, b.limit / std::abs(b.alpha));
        return;
      }
      // -limit <= alpha x + beta y <= limit
      const Line high{b.limit / b.beta, -b.alpha / b.beta};
      const Line low{-b.limit / b.beta, -b.alpha / b.beta};
      add(upper_, upper_count_, b.beta > 0.0 ? high : low);
      add(lower_, lower_count_, b.beta > 0.0 ? low : high);
    });
  }

  // The largest x from which some y in [0, max_y] keeps every bound: every lower line must stay
  // below every upper one. x = 0, y = 0 always does, so the answer is >= 0.
  double largestStart(double cap) const {
    double x = std::min(cap, max_x_);
    for (std::size_t l = 0; l < lower_count_; ++l) {
      for (std::size_t u = 0; u < upper_count_; ++u) {
        const double gap_slope = lower_[l].slope - upper_[u].slope;  // (l - u)(x) <= 0 needed
        if (gap_slope > 0.0) x = std::min(x, (upper_[u].offset - lower_[l].offset) / gap_slope);
      }
    }
    return std::max(x, 0.0);
  }

  // The largest y reachable from x.
  double largestEnd(double x) const {
    double y = kInfinity;
    for (std::size_t u = 0; u < upper_count_; ++u) y = std::min(y, upper_[u].offset + upper_[u].slope * x);
    return std::max(y, 0.0);
  }

 private:
  struct Line {
    double offset, slope;
  };
  static constexpr std::size_t kLines = 1 + 2 * kMaxChannels;
  static void add(std::array<Line, kLines>& lines, std::size_t& count, Line line) { lines[count++] = line; }

  std::array<Line, kLines> lower_{}, upper_{};
  std::size_t lower_count_ = 0, upper_count_ = 0;
  double max_x_ = kInfinity;
};

}  // namespace

SpeedProfile timeOptimalProfile(const SpeedProblem& p, const std::vector<double>& ceiling) {
  if (p.channels() > kMaxChannels) throw std::invalid_argument("timeOptimalProfile: more than 4 velocity channels");
  const std::size_t nodes = p.nodes();
  std::vector<double> cap(nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    cap[j] = maxSquaredSpeed(p, j);
    if (!ceiling.empty()) cap[j] = std::min(cap[j], ceiling[j]);
  }
  // Backward: cap[j] becomes the largest squared speed at j from which the end is reachable.
  for (std::size_t j = nodes - 1; j-- > 0;) cap[j] = IntervalBounds(p, j, cap[j + 1]).largestStart(cap[j]);
  // Forward: as fast as the controllable caps allow.
  SpeedProfile profile;
  profile.squared_speed.resize(nodes);
  profile.squared_speed[0] = cap[0];
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    profile.squared_speed[j + 1] = IntervalBounds(p, j, cap[j + 1]).largestEnd(profile.squared_speed[j]);
  }
  profile.travel_time = profileTravelTime(p, profile.squared_speed);
  return profile;
}

}  // namespace bboe
