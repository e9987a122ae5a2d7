#pragma once
// From a speed profile to controls for whole dt steps of the system.

#include <vector>

#include "framework/smoothing/input_path.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/velocity_layout.h"

namespace bboe {

// The path parameter and speed at every new step boundary, k = 0..M. The profile's travel
// time is stretched to a whole number M of steps (never faster than the profile).
struct StepTimes {
  std::vector<double> tau;
  std::vector<double> speed;
};

StepTimes sampleSteps(const std::vector<double>& node_tau, const std::vector<double>& node_speed, double dt);

// One control per new step. First-order systems get the input's velocity averaged over the
// stretch of path each step covers; second-order ones the acceleration between the retimed
// velocities at step boundaries, plus one last step to rest when needed.
std::vector<Control> retimedControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                     const StepTimes& times);

}  // namespace bboe
