#pragma once
// A speed profile rounded to whole dt steps, and the repair of what rounding breaks. A step
// that follows a node where the velocity jumps changes by that jump plus up to one step of
// acceleration. Where a step
// overshoots its limit (or, later, where the rounded path collides), the limits of the nodes
// that step covers are lowered and the profile solved again; elsewhere they stay full.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "framework/smoothing/input_path.h"
#include "framework/smoothing/retiming.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/velocity_layout.h"
#include "systems/system.h"

namespace bboe {

struct StepOvershoot {
  std::size_t instant = 0;  // between steps instant-1 and instant (velocity history index)
  double ratio = 1.0;       // |velocity change| / (limit * dt), > 1
};

struct RoundedProfile {
  SpeedProfile profile;
  StepTimes times;
  std::vector<Control> controls;  // one per new step
  std::vector<StepOvershoot> overshoots;
};

class StepRounding {
 public:
  StepRounding(const System& system, const InputPath& path, const VelocityLayout& layout)
      : system_(system), path_(path), layout_(layout), runs_(controlRuns(path, layout)) {}

  RoundedProfile round(const SpeedProblem& problem, SpeedProfile profile) const;

  // Solves (`solve` maps the problem, as lowered so far, to a profile), rounds, and lowers the
  // limits near every overshoot, until none is left or max_repairs rounds are spent; nullopt
  // then. `repairs` counts the rounds.
  std::optional<RoundedProfile> withoutOvershoot(SpeedProblem& problem,
                                                 const std::function<SpeedProfile(const SpeedProblem&)>& solve,
                                                 int max_repairs, int& repairs) const;

 private:
  const System& system_;
  const InputPath& path_;
  const VelocityLayout& layout_;
  std::vector<std::size_t> runs_;
};

// Multiplies limit_scale by `factor` at the nodes of the path stretch that the steps around
// `instant` cover (one step either side, and the nodes bracketing it).
void lowerLimitsNear(SpeedProblem& problem, const StepTimes& times, std::size_t instant, double factor);

}  // namespace bboe
