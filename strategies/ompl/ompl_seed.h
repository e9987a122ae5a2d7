#pragma once
// OMPL's seeding policy for BBoE.
//
// OMPL has one process-wide seed generator: every ompl::RNG (in samplers, planners, goals)
// draws its own seed from it when it is constructed, in creation order. ompl::RNG::setSeed
// therefore only works before the first OMPL object exists, and only once per process.
//
// Policy: the first OMPL run of a process seeds OMPL with that run's seed (omplSeedOnce);
// later runs in the same process continue the same stream. A run is then reproducible from
// (process seed, index of the run within the process), both written into planner_params
// ("ompl_seed", "ompl_run_in_process"). To make every trial reproducible on its own, a sweep
// runs each OMPL trial in a child process of its own, so that each run is run 0 of its
// process and "ompl_seed" equals the requested seed.

#include <cstdint>

namespace bboe {

// Seeds OMPL with `seed` when no seed has been set in this process yet. Returns whether OMPL
// now runs with `seed`: false when an earlier call set a different one, when OMPL had already
// handed out seeds, or for seed 0 (OMPL replaces it by 1). Thread-safe.
bool omplSeedOnce(std::uint64_t seed);

// The seed OMPL runs with in this process (its own clock-based one before omplSeedOnce).
std::uint64_t omplProcessSeed();

}  // namespace bboe
