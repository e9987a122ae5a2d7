#include "framework/scenario/goal_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "framework/core/angles.h"

namespace bboe {

double dynobenchDistance(const System& system, const State& a, const State& b) {
  const State& w = system.distanceWeights();
  const State delta = system.difference(a, b);
  double sum = w[0] * std::hypot(delta[0], delta[1]);
  for (int i = 2; i < system.stateDim(); ++i) sum += w[i] * std::abs(delta[i]);
  return sum;
}

double GoalBall::distance(const State& x, const State& goal) const {
  return metric == GoalDistance::kDynobench ? dynobenchDistance(*system, x, goal) : system->distance(x, goal);
}

bool GoalBall::holds(const State& x, const State& goal) const {
  const double d = distance(x, goal);
  return metric == GoalDistance::kDynobench ? d < radius : d <= radius;
}

bool GoalRegion::contains(const State& x) const {
  if (positionDistance(x, goal, placement) > position_tolerance) return false;
  if (ball && !ball->holds(x, goal)) return false;
  for (const ComponentTolerance& c : components) {
    const double delta = c.angle ? angleDifference(x[c.index], goal[c.index]) : x[c.index] - goal[c.index];
    if (std::abs(delta) > c.tolerance) return false;
  }
  return yaw_tolerance < 0.0 || placement == Placement::kSpatial || std::abs(angleDifference(x[2], goal[2])) <= yaw_tolerance;
}

double GoalRegion::positionRadius() const {
  // Both distances weigh |(dx, dy)| by w0 (and dz by w2, when spatial) and add non-negative
  // terms, so a ball of radius r holds positions within r / (the least of those weights) only.
  if (!ball) return position_tolerance;
  return std::min(position_tolerance, ball->radius / ball->system->leastPositionWeight());
}

std::string GoalRegion::describe() const {
  std::vector<std::string> parts;
  if (ball) {
    parts.push_back(ball->metric == GoalDistance::kDynobench
                        ? fmt::format("dynobench's test: distance < {} over the whole state", ball->radius)
                        : fmt::format("within {} in the system's distance", ball->radius));
  }
  if (std::isfinite(position_tolerance)) parts.push_back(fmt::format("within {} m", position_tolerance));
  for (const ComponentTolerance& c : components) parts.push_back(fmt::format("{} within {}", c.name, c.tolerance));
  parts.push_back(yaw_tolerance < 0.0 ? (ball || placement == Placement::kSpatial ? "" : "yaw free") : fmt::format("yaw within {} rad", yaw_tolerance));
  std::erase(parts, std::string());
  return fmt::format("{}", fmt::join(parts, ", "));
}

GoalRegion dynobenchGoal(State goal, std::shared_ptr<const System> system) {
  GoalRegion region{std::move(goal)};
  region.position_tolerance = std::numeric_limits<double>::infinity();
  region.ball = std::make_shared<const GoalBall>(GoalBall{GoalDistance::kDynobench, kDynobenchGoalTolerance, std::move(system)});
  return region;
}

}  // namespace bboe
