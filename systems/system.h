#pragma once
// The robot model: dynamics, bounds, distance, footprint and pose transforms.
// One immutable System is shared by all threads; callers own their scratch memory.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/types.h"
#include "framework/geometry/polygon.h"
#include "systems/action_grid.h"

namespace bboe {

// Edges of a system's default bundle unless its model says otherwise.
inline constexpr std::size_t kDefaultBundleEdges = 10000;

// The model's numbers, as parsed from its YAML file. Derived systems fill the fields they use.
// How step() integrates: classic RK4, or explicit Euler as dynobench's models do.
enum class Integrator { kRk4, kEuler };
// What the first three state components are and how a bundle edge is placed at a state:
// planar (x, y, yaw), placed by a rotation and a translation in the plane; spatial (x, y, z),
// placed by a translation only (the official quadrotor's edges) in a world of cuboids.
enum class Placement { kPlanar, kSpatial };

struct SystemDescription {
  std::string name;                 // registry name, e.g. "diff_drive"
  int state_dim = 0;
  int control_dim = 0;
  StateBounds state_bounds;         // x and y are unbounded here: the world bounds them
  ControlBounds control_bounds;
  double dt = 0.1;
  int min_edge_steps = 1;           // bundle edge durations, in whole integration steps
  int max_edge_steps = 1;
  std::vector<int> angle_indices;   // components that wrap around (yaw first)
  State distance_weights;           // per component; x and y share one weight
  std::vector<std::string> state_names;
  std::vector<std::string> control_names;
  // How fast the linear (m/s^2) and angular (rad/s^2) velocities may change on a real robot;
  // infinite where the model sets none. Only the smoother honours them (the planners' dynamics
  // do not), so parameterHash leaves them out.
  double max_acceleration = std::numeric_limits<double>::infinity();
  double max_angular_acceleration = std::numeric_limits<double>::infinity();
  // State components held within their state bounds, as the official BBoE models saturate
  // their speeds: clamped in every RK4 stage and after every step, so a motion never leaves
  // the bounds through them. Empty for dynobench's models, which refuse such motions instead.
  std::vector<int> saturated_indices;
  // How many edges the default bundle samples (model key `bundle_edges`).
  std::size_t bundle_edges = kDefaultBundleEdges;
  // Per non-pose state component, the share of the default bundle's edge starts placed exactly
  // at one of its bounds (either, at even odds), the rest uniform (model key
  // `bundle_extreme_fractions`; the official bundles: 0.1 of each speed). Empty: all uniform.
  std::vector<double> bundle_extreme_fractions;
  // The robot's discrete action set, if it has one (model key `action_grid`): the Monte-Carlo
  // planners then draw controls from it, and the default bundle is the set itself, one edge
  // per action. Empty: any control within bounds.
  ActionGrid action_grid;
  // Model key `integrator: rk4 | euler`; dynobench's robot types integrate with Euler.
  Integrator integrator = Integrator::kRk4;
  Placement placement = Placement::kPlanar;
};

// Distance between the positions of a and b: (x, y), or (x, y, z) when spatial.
double positionDistance(const State& a, const State& b, Placement placement);

class System {
 public:
  explicit System(SystemDescription description);
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& name() const { return d_.name; }
  int stateDim() const { return d_.state_dim; }
  int controlDim() const { return d_.control_dim; }
  const StateBounds& stateBounds() const { return d_.state_bounds; }
  const ControlBounds& controlBounds() const { return d_.control_bounds; }
  double dt() const { return d_.dt; }
  int minEdgeSteps() const { return d_.min_edge_steps; }
  int maxEdgeSteps() const { return d_.max_edge_steps; }
  const std::vector<int>& angleIndices() const { return d_.angle_indices; }
  const State& distanceWeights() const { return d_.distance_weights; }
  const SystemDescription& description() const { return d_; }
  const ActionGrid& actionGrid() const { return d_.action_grid; }
  bool spatial() const { return d_.placement == Placement::kSpatial; }

  // The state's time derivative under a constant control.
  virtual void derivative(const State& x, const Control& u, State& x_dot) const = 0;

  // One step of length dt() (RK4, or Euler where the model says so); angle components are wrapped into [-pi, pi), and
  // saturated components clamped to their bounds (see SystemDescription::saturated_indices).
  State step(const State& x, const Control& u) const;
  // The same RK4 step with length h; a negative h integrates backward in time (the
  // Monte-Carlo reverse trees).
  State stepBy(const State& x, const Control& u, double h) const;

  // a - b, angle components as the shortest rotation from b to a.
  State difference(const State& a, const State& b) const;
  // x with its angle components in [-pi, pi).
  State wrapped(State x) const;
  // The least weight of a position component ((x, y), and z when spatial): a distance of d
  // bounds the positions' distance by d / leastPositionWeight().
  double leastPositionWeight() const {
    return spatial() ? std::min(d_.distance_weights[0], d_.distance_weights[2]) : d_.distance_weights[0];
  }
  // Weighted Euclidean distance with angle wrap-around: |w .* difference(a, b)|.
  double distance(const State& a, const State& b) const;
  // Distance between the positions only: (x, y), or (x, y, z) for a spatial system. Path
  // lengths are sums of it.
  double positionDistance(const State& a, const State& b) const;

  // Per-step controls that drive `from` to `to` exactly (up to float rounding), obstacles
  // ignored: a shortest motion where the system has a closed-form steer (turn-drive-turn for
  // diff_drive), nullopt where it has none. Shortcuts splice such motions into a path.
  virtual std::optional<std::vector<Control>> exactSteer(const State& /*from*/, const State& /*to*/) const {
    return std::nullopt;
  }

  // Pose-invariant coordinates (empty for diff_drive; v, w for the unicycle; the hitch angle
  // for the car with trailer). The bundle indexes edges by these.
  virtual int nonPoseDim() const = 0;
  virtual void nonPoseCoordinates(const State& x, double* out) const = 0;

  // The robot's bodies placed at x. `inflation` grows every body by that margin on each side
  // (used to make checks on float-rounded poses conservative). `out` keeps its capacity.
  virtual void footprint(const State& x, Footprint& out, double inflation = 0.0) const = 0;
  // Radius of the smallest disc centred on (x, y) holding every body, for broad phases.
  virtual double boundingRadius() const = 0;

  // How far the footprint may stray from straight lines between two integration steps: for
  // every dt step of the motion that applies u for |duration| seconds from x (duration < 0:
  // the motion that ends at x), every footprint point stays, at every instant of the step,
  // within this distance of the segment joining its positions at the step's two integrated
  // ends. The motion between two steps is the exact flow under u for an RK4 model, the linear
  // interpolation of the two states for an Euler one. The continuous collision check grows both ends' bodies by it and tests their convex
  // hull, so it must never be short; loose only costs clearance.
  virtual double sweepDeviation(const State& x, const Control& u, double duration) const = 0;

  // True when every component is finite and within bounds (x and y are checked by the world)
  // and the system's own constraints (satisfiesStateConstraints) hold.
  bool stateInBounds(const State& x) const;
  bool controlInBounds(const Control& u) const;

  // Express a state given relative to pose 0 at `pose`: rotate and translate (x, y), add the
  // pose's yaw to every angle component, and rotateNonPose the rest; a spatial system
  // translates (x, y, z) and nothing else. inverseTransform undoes it.
  //
  // The pose-equivariance contract, which every system must keep: the state starts with
  // (x, y, yaw), or (x, y, z) when spatial, and integrating from the zero pose and then transforming equals integrating
  // from the transformed start. A bundle's edges are generated at the zero pose and reused at
  // every pose through this transform, so a system that breaks it builds wrong bundles whose
  // plans still validate. Body-frame components (speeds, steering, hitch angles) keep it as
  // they are; world-frame ones (a velocity (vx, vy)) keep it only by overriding rotateNonPose.
  // systems/pose_transform_test.cc checks it for every registered system.
  State transform(const State& local, const Pose& pose) const;
  State inverseTransform(const State& world, const Pose& pose) const;
  Pose poseOf(const State& x) const {
    if (spatial()) return {.x = x[0], .y = x[1], .yaw = 0.0, .z = x[2]};
    return {x[0], x[1], x[2]};
  }

  // A hash of every model parameter; bundles made for other parameters are refused.
  std::uint64_t parameterHash() const;

 protected:
  // Rotates the components after the pose that are expressed in the world frame by `yaw`
  // (transform passes the pose's yaw, inverseTransform its negative); none by default.
  virtual void rotateNonPose(State& /*x*/, double /*yaw*/) const {}
  // Subclasses hash their own extra parameters into this (FNV-1a over the bytes).
  virtual void hashExtraParameters(std::uint64_t& hash) const = 0;
  static void hashBytes(std::uint64_t& hash, const void* data, std::size_t size);
  static void hashDouble(std::uint64_t& hash, double v) { hashBytes(hash, &v, sizeof v); }

  // x with its saturated components clamped to their state bounds.
  State saturated(State x) const;
  // Constraints that couple components, beyond the per-component bounds (e.g. a hitch angle
  // limit). Called by stateInBounds on a finite, in-bounds state.
  virtual bool satisfiesStateConstraints(const State& /*x*/) const { return true; }

  // sweepDeviation of a rigid body whose reference point accelerates by at most
  // `reference_acceleration` while the body turns at most at `yaw_rate` with at most
  // `yaw_acceleration`, every body point within `reach` of the reference point: dt^2/8 bounds a
  // point's distance from its chord by sup |p''| (the linear interpolation error), and
  // |p''| <= reference_acceleration + (yaw_acceleration + yaw_rate^2) reach. Between two steps
  // of an Euler model the state moves linearly (see system.cc), so only yaw_rate^2 reach counts.
  // A slack covers RK4's local error and the rounding of grown vertices.
  double rigidBodyDeviation(double reference_acceleration, double yaw_rate, double yaw_acceleration,
                            double reach) const;
  // x[state_index] after changing at the rate u[control_index] for `duration` seconds (either
  // sign), held within its state bounds: where a saturated velocity ends.
  double saturatedAfter(const State& x, const Control& u, int state_index, int control_index, double duration) const {
    return std::clamp(x[state_index] + u[control_index] * duration, d_.state_bounds.lower[state_index],
                      d_.state_bounds.upper[state_index]);
  }

  // A rectangle of the given length (along yaw) and width, centred at (cx, cy), grown by inflation.
  static Polygon orientedBox(double cx, double cy, double yaw, double length, double width, double inflation);
  // The same rectangle written into `out`, reusing its vertex storage (footprint's hot path).
  static void placeOrientedBox(Polygon& out, double cx, double cy, double yaw, double length, double width,
                               double inflation);

 private:
  SystemDescription d_;
};

}  // namespace bboe
