#pragma once
// From a speed profile to controls for whole dt steps of the system.

#include <cstddef>
#include <vector>

#include "framework/smoothing/input_path.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/velocity_layout.h"

namespace bboe {

// The path parameter and speed at every new step boundary, k = 0..M.
struct StepTimes {
  std::vector<double> tau;
  std::vector<double> speed;
};

// Steps of the profile: each run of nodes [runs[r], runs[r+1]] (node indices, first 0, last the
// final node) takes a whole number of steps, its time stretched up to it (never faster than
// the profile), so that a step boundary falls on every run boundary. One run over the whole
// path is plain rounding of the travel time.
StepTimes sampleSteps(const std::vector<double>& node_tau, const std::vector<double>& node_speed, double dt,
                      const std::vector<std::size_t>& runs);

// The node indices where the input's constant-control runs begin, and the last node: the runs
// a first-order retiming keeps whole. Second-order paths get one run (their velocity is
// continuous, so no step needs to start at a node).
std::vector<std::size_t> controlRuns(const InputPath& path, const VelocityLayout& layout);

// One control per new step. First-order systems (velocities as controls, steps aligned with
// the input's runs) get the run's control with its velocities scaled by the stretch of path
// the step covers over dt: the path is the input's exactly, since their motions only scale
// with the velocity. Second-order ones get the acceleration between the retimed velocities at
// step boundaries, plus one last step to rest when needed.
std::vector<Control> retimedControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                     const StepTimes& times);

}  // namespace bboe
