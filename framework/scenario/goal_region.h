#pragma once
// The goal test every planner, the OMPL goal and the validator share: GoalRegion::contains.

#include <memory>
#include <string>
#include <vector>

#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

// dynobench's goal test is distance(x, goal) < 3e-2 over the whole state (Trajectory::check,
// Feasibility_thresholds::goal_tol).
inline constexpr double kDynobenchGoalTolerance = 3e-2;

// dynobench's distance for its unicycle and car models: a weighted SUM of per-part
// differences, w0 |(dx, dy)| + sum_i>=2 w_i |d_i| (angles as shortest rotations), with the
// model's distance_weights. System::distance is the Euclidean norm of the same weighted parts.
double dynobenchDistance(const System& system, const State& a, const State& b);

// A ball around the goal over the whole state.
enum class GoalDistance { kSystem, kDynobench };

struct GoalBall {
  GoalDistance metric = GoalDistance::kSystem;
  double radius = 0.0;
  std::shared_ptr<const System> system;

  double distance(const State& x, const State& goal) const;
  // The official BBoE goals use <= their radius, dynobench's strictly less.
  bool holds(const State& x, const State& goal) const;
};

// |x_i - goal_i| <= tolerance on one state component, angles compared as shortest rotations.
struct ComponentTolerance {
  std::string name;  // the system's name of the component, e.g. "v"
  int index = 0;
  double tolerance = 0.0;
  bool angle = false;
};

struct GoalRegion {
  State goal;
  double position_tolerance = 0.5;  // metres, on (x, y) or (x, y, z); infinite: only the other tests decide
  double yaw_tolerance = -1.0;      // radians on yaw; negative: yaw is free (always, when spatial)
  std::vector<ComponentTolerance> components;  // e.g. v and w near 0: "at rest"
  std::shared_ptr<const GoalBall> ball;        // none: no whole-state ball
  Placement placement = Placement::kPlanar;    // the system's: what a position is

  bool contains(const State& x) const;
  // The radius around the goal's position that holds every goal state's position.
  double positionRadius() const;
  // True when a component other than (x, y, yaw) is constrained, by a ball or a tolerance:
  // goal samplers then set those components to the goal's.
  bool constrainsBeyondPose() const { return ball != nullptr || !components.empty(); }
  // "within 0.5 m, yaw free", "dynobench's test: distance < 0.03 over the whole state"
  std::string describe() const;
};

// dynobench's own test for a problem of one of its robot types.
GoalRegion dynobenchGoal(State goal, std::shared_ptr<const System> system);

}  // namespace bboe
