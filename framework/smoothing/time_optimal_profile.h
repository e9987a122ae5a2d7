#pragma once
// The exact time-optimal speed profile of a SpeedProblem, by TOPP-RA's two passes (Pham & Pham,
// IEEE T-RO 2018): a backward pass finds, per node, the largest squared speed from which the
// rest of the path can still keep every limit; a forward pass then takes, node by node, the
// largest squared speed reachable from the previous one inside that set. Each interval's limits
// are linear in its two squared speeds (speed_profile.h), so every step is a two-variable linear
// program solved in closed form: O(nodes * channels^2) in all, with no iteration.

#include <vector>

#include "framework/smoothing/speed_profile.h"

namespace bboe {

// Rest to rest as the problem states it (its rates are zero before the first node and after
// the last), under every limit (scaled by the problem's limit_scale). A non-empty `ceiling` caps each node's
// squared speed further: the profile is then the fastest one below it (how a refined profile
// is made feasible again).
SpeedProfile timeOptimalProfile(const SpeedProblem& problem, const std::vector<double>& ceiling = {});

}  // namespace bboe
