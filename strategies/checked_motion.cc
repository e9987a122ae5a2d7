#include "strategies/checked_motion.h"

#include <chrono>

namespace bboe {
namespace {

// Reading the clock costs about as much as one RK4 step, so only every kSampleEvery-th motion
// is timed step by step; the others are timed whole and split between propagation and
// collision in the proportion measured so far. Which motions are sampled depends only on the
// attempt count, so results never depend on timing.
constexpr std::uint64_t kSampleEvery = 16;

std::optional<Expansion> integrate(const StateValidityChecker& checker, ValidityWorkspace& ws, const State& x,
                                   const Control& u, int steps, double h, PlannerStatistics& stats, bool timed) {
  Expansion motion{x, u, steps, 0.0};
  SweptMotion sweep(checker, x, u, steps * h, ws);
  for (int s = 0; s < steps; ++s) {
    State next;
    {
      std::optional<PhaseTimer> t;
      if (timed) t.emplace(stats.phases.propagation_s);
      next = checker.system().stepBy(motion.new_state, u, h);
      motion.length += checker.system().positionDistance(motion.new_state, next);
    }
    std::optional<PhaseTimer> t;
    if (timed) t.emplace(stats.phases.collision_s);
    ++stats.collision_checks;
    if (!sweep.stepTo(next)) return std::nullopt;
    motion.new_state = next;
  }
  return motion;
}

}  // namespace

std::optional<Expansion> integrateChecked(const StateValidityChecker& checker, ValidityWorkspace& ws, const State& x,
                                          const Control& u, int steps, double h, PlannerStatistics& stats) {
  ++stats.propagation_attempts;
  if (stats.propagation_attempts % kSampleEvery == 1) return integrate(checker, ws, x, u, steps, h, stats, true);
  const auto start = std::chrono::steady_clock::now();
  std::optional<Expansion> motion = integrate(checker, ws, x, u, steps, h, stats, false);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PhaseTimes& p = stats.phases;
  const double measured = p.propagation_s + p.collision_s;
  const double propagation_share = measured > 0.0 ? p.propagation_s / measured : 0.5;
  p.propagation_s += elapsed * propagation_share;
  p.collision_s += elapsed * (1.0 - propagation_share);
  return motion;
}

}  // namespace bboe
