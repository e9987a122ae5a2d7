#include "strategies/search/state_sampler.h"

namespace bboe {

void declareSampling(ParamSet& params, std::string* sampling) {
  params.declare("sampling", sampling, {"uniform", "free_at_rest", "free"},
                 "random targets: every component uniform in its bounds; or (as the official code) a free position with "
                 "every other component 0, or (its quadrotor) with every other component uniform");
}

StateSampler::StateSampler(const System& system, const World& world, const std::string& sampling)
    : system_(system), world_(world), free_position_(sampling != "uniform"), at_rest_(sampling == "free_at_rest") {}

void StateSampler::drawPosition(Rng& rng, State& x) const {
  const Aabb& bounds = world_.bounds();
  x[0] = rng.uniform(bounds.min_x, bounds.max_x);
  x[1] = rng.uniform(bounds.min_y, bounds.max_y);
  if (system_.spatial()) x[2] = rng.uniform(world_.spatialBounds().min_z, world_.spatialBounds().max_z);
}

bool StateSampler::isFreePosition(const State& x) const {
  return system_.spatial() ? world_.isFreeSpatialPoint({x[0], x[1], x[2]}) : world_.isFreePoint({x[0], x[1]});
}

State StateSampler::operator()(Rng& rng) const {
  State x(system_.stateDim());
  drawPosition(rng, x);
  const int first_other = system_.spatial() ? 3 : 2;
  if (free_position_) {
    // A scenario's start is free, so free points exist; the cap only bounds a degenerate world.
    constexpr int kMostRedraws = 100000;
    for (int i = 0; i < kMostRedraws && !isFreePosition(x); ++i) drawPosition(rng, x);
  }
  if (at_rest_) {
    for (int i = first_other; i < system_.stateDim(); ++i) x[i] = 0.0;
    return x;
  }
  for (int i = first_other; i < system_.stateDim(); ++i) x[i] = rng.uniform(system_.stateBounds().lower[i], system_.stateBounds().upper[i]);
  return x;
}

}  // namespace bboe
