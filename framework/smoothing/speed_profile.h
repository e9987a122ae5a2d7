#pragma once
// A speed profile along a path under velocity and acceleration limits. The path parameter tau
// is the input solution's own time; a profile chooses the squared speed x = (dtau/dt)^2 at nodes
// along it, so the robot's velocity there is rate * sqrt(x).
//
// Between two nodes the rate is linear in tau (constant for first-order systems, whose controls
// are velocities; linear for second-order ones, whose velocities are states integrated under a
// constant acceleration) and dx/dtau is constant. A channel's acceleration
//   d(rate * s)/dt = rate' * x + rate * (dx/dtau) / 2
// is then linear along the interval, so its extremes are at the two ends, and each is linear in
// (x_j, x_{j+1}): the limits are exactly a few linear inequalities per interval.

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace bboe {

struct SpeedProblem {
  std::vector<double> tau;                     // node positions, strictly increasing
  // Per node and velocity channel: the path's velocity per unit speed arriving at the node
  // and leaving it (they differ where the input's control jumps; at rest before the start
  // and after the end).
  std::vector<std::vector<double>> rate_in;
  std::vector<std::vector<double>> rate_out;
  std::vector<double> max_speed;               // per node, from the velocity bounds
  std::vector<double> max_acceleration;        // per channel
  double dt = 0.1;                             // a velocity jump at a node is taken within one step
  // Per node, the fraction of the limits in force there (its jump allowance, and the
  // acceleration of the intervals beside it); empty: the full limits everywhere. Retiming into
  // whole steps lowers it where the steps' averaging would overshoot.
  std::vector<double> limit_scale;

  std::size_t nodes() const { return tau.size(); }
  double scaleAt(std::size_t node) const { return limit_scale.empty() ? 1.0 : limit_scale[node]; }
  std::size_t channels() const { return max_acceleration.size(); }
};

// |alpha * x_j + beta * x_{j+1}| <= limit: one channel's acceleration at one end of interval j.
struct AccelerationBound {
  double alpha = 0.0;
  double beta = 0.0;
  double limit = 0.0;
};

// Calls visit(AccelerationBound) for both ends of interval j and every channel, with the
// limits scaled as limit_scale says.
template <typename Visit>
void forEachAccelerationBound(const SpeedProblem& p, std::size_t j, Visit visit) {
  const double dtau = p.tau[j + 1] - p.tau[j];
  const double margin = std::min(p.scaleAt(j), p.scaleAt(j + 1));
  for (std::size_t c = 0; c < p.channels(); ++c) {
    const double r0 = p.rate_out[j][c], r1 = p.rate_in[j + 1][c];
    const double limit = margin * p.max_acceleration[c];
    visit(AccelerationBound{(r1 - 1.5 * r0) / dtau, 0.5 * r0 / dtau, limit});
    visit(AccelerationBound{-0.5 * r1 / dtau, (1.5 * r1 - r0) / dtau, limit});
  }
}

// The largest squared speed at a node: its velocity bounds, and the one-step allowance for the
// jump rate_out - rate_in there (scaled by limit_scale). Never below a crawl, so that every
// interval's travel time stays finite.
double maxSquaredSpeed(const SpeedProblem& p, std::size_t node);

// The time to travel the path at the nodes' squared speeds (constant dx/dtau per interval).
double profileTravelTime(const SpeedProblem& p, const std::vector<double>& squared_speed);

// The largest |acceleration| / limit over every channel and interval: at most 1 when the profile
// keeps every limit (scaled by limit_scale).
double worstAccelerationRatio(const SpeedProblem& p, const std::vector<double>& squared_speed);

struct SpeedProfile {
  std::vector<double> squared_speed;  // per node
  double travel_time = 0.0;           // profileTravelTime of it
};

}  // namespace bboe
