#pragma once
// When a planner must stop: a wall-clock budget and an iteration budget, whichever comes first.

#include <chrono>
#include <cstdint>
#include <limits>

namespace bboe {

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  Termination(double time_limit_s, std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max())
      : start_(Clock::now()), deadline_(deadlineAfter(start_, time_limit_s)), max_iterations_(max_iterations) {}

  bool shouldStop(std::uint64_t iteration) const { return iteration >= max_iterations_ || Clock::now() >= deadline_; }
  double elapsedSeconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double remainingSeconds() const { return std::chrono::duration<double>(deadline_ - Clock::now()).count(); }
  std::uint64_t maxIterations() const { return max_iterations_; }
  Clock::time_point start() const { return start_; }
  Clock::time_point deadline() const { return deadline_; }

 private:
  // A budget of 1e9 s or more (or infinity) never ends: converting it to clock ticks would
  // overflow into a deadline in the past.
  static Clock::time_point deadlineAfter(Clock::time_point start, double seconds) {
    if (!(seconds < 1e9)) return Clock::time_point::max();
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  Clock::time_point start_;
  Clock::time_point deadline_;
  std::uint64_t max_iterations_;
};

}  // namespace bboe
