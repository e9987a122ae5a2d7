#pragma once
// The random targets of the sampling tree searches (unidirectional, bidirectional, RRT*, SST).
// Each declares the choice with declareSampling, so it reads the same everywhere.

#include <string>

#include "framework/core/random.h"
#include "framework/core/types.h"
#include "framework/planning/param_set.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

// "uniform": the position ((x, y), or (x, y, z) for a spatial system) uniform in the world's
// bounds, every other component uniform in its bounds.
// "free_at_rest": the official BBoE code's get_random_point: (x, y) uniform in the bounds until
// the point lies outside every (buffered) obstacle, every other component 0, so that a target
// also asks the robot to come to rest.
// "free": the same free position, every other component uniform in its bounds (the official
// quadrotor's get_random_point).
void declareSampling(ParamSet& params, std::string* sampling);

class StateSampler {
 public:
  StateSampler(const System& system, const World& world, const std::string& sampling);
  State operator()(Rng& rng) const;

 private:
  // (x, y), and z for a spatial system, uniform in the world's bounds.
  void drawPosition(Rng& rng, State& x) const;
  bool isFreePosition(const State& x) const;

  const System& system_;
  const World& world_;
  bool free_position_;  // redrawn until outside every (buffered) obstacle
  bool at_rest_;        // every other component 0
};

}  // namespace bboe
