#pragma once
// Shortcuts: stretches of a solution's path replaced by shorter motions, before time scaling:
// the system's exact steer where it has one (System::exactSteer), a short trajectory
// optimisation (optimized_steer.h) elsewhere. A replacement is checked after every
// integration step, as the planners check theirs; once accepted, the rest of the path is
// re-integrated open-loop from where the replacement ends and re-checked, goal included, since
// the validator replays controls and a replacement ends on a path state only up to rounding.

#include <cstdint>
#include <string>

#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"

namespace bboe {

struct ShortcutOptions {
  std::uint64_t seed = 1;
  // A hard stop. Within it the result depends on the seed only; when it stops the attempts
  // early, the report says so (and the result then depends on the machine's speed). Infinite:
  // the attempt counts alone end the search (iteration-bound sweeps set it so).
  double time_budget_s = 0.05;
  int max_attempts = 1000;          // with an exact steer (20-30 us each on hard and very_hard)
  // With an optimised steer (about 10 ms each on the shipped unicycle and car scenes, so that
  // the default stays within the default budget).
  int max_optimized_attempts = 4;

  // Throws InputError(source, field) for a non-finite or non-positive budget.
  void check(const std::string& source) const;
};

struct ShortcutReport {
  bool applied = false;       // at least one shortcut taken, and the result validated
  std::string message;        // one line
  int attempts = 0;
  int accepted = 0;
  bool budget_exhausted = false;
  double path_length_before = 0.0;
  double path_length_after = 0.0;
  double time_s = 0.0;        // wall time (not written to the solution)
};

struct ShortcutResult {
  Solution solution;  // shortened, or the input unchanged
  ShortcutReport report;
};

// The input must pass validateSolution; the result always does.
ShortcutResult shortcutSolution(const Scenario& scenario, const Solution& input, const ShortcutOptions& options);

}  // namespace bboe
