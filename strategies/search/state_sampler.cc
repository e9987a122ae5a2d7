#include "strategies/search/state_sampler.h"

namespace bboe {

void declareSampling(ParamSet& params, std::string* sampling) {
  params.declare("sampling", sampling, {"uniform", "free_at_rest"},
                 "random targets: every component uniform in its bounds, or (as the official code) a free (x, y) with "
                 "every other component 0");
}

StateSampler::StateSampler(const System& system, const World& world, const std::string& sampling)
    : system_(system), world_(world), free_at_rest_(sampling == "free_at_rest") {}

State StateSampler::operator()(Rng& rng) const {
  const Aabb& bounds = world_.bounds();
  State x(system_.stateDim());
  x[0] = rng.uniform(bounds.min_x, bounds.max_x);
  x[1] = rng.uniform(bounds.min_y, bounds.max_y);
  if (free_at_rest_) {
    // A scenario's start is free, so free points exist; the cap only bounds a degenerate world.
    constexpr int kMostRedraws = 100000;
    for (int i = 0; i < kMostRedraws && !world_.isFreePoint({x[0], x[1]}); ++i) {
      x[0] = rng.uniform(bounds.min_x, bounds.max_x);
      x[1] = rng.uniform(bounds.min_y, bounds.max_y);
    }
    for (int i = 2; i < system_.stateDim(); ++i) x[i] = 0.0;
    return x;
  }
  for (int i = 2; i < system_.stateDim(); ++i) x[i] = rng.uniform(system_.stateBounds().lower[i], system_.stateBounds().upper[i]);
  return x;
}

}  // namespace bboe
