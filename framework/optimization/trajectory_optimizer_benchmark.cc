// Whole-trajectory optimisation of 100- and 1000-step diff_drive and unicycle motions (issue 29's
// bar: 1000 steps within 50 ms): random controls within the bounds, each held for 5-20 steps, as
// bundle edges are; the goal is where they lead.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "framework/optimization/trajectory_optimizer.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

std::vector<Control> randomControls(const System& system, int steps) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> hold(5, 20);
  const ControlBounds& bounds = system.controlBounds();
  std::vector<Control> controls;
  while (static_cast<int>(controls.size()) < steps) {
    Control u(system.controlDim());
    for (int j = 0; j < u.size(); ++j) u[j] = bounds.lower[j] + unit(rng) * (bounds.upper[j] - bounds.lower[j]);
    controls.insert(controls.end(), static_cast<std::size_t>(hold(rng)), u);
  }
  controls.resize(static_cast<std::size_t>(steps));
  return controls;
}

void BM_OptimizeTrajectory(benchmark::State& state, const std::string& system_name) {
  const auto system = systemRegistry().makeDefault(system_name);
  const std::vector<Control> controls = randomControls(*system, static_cast<int>(state.range(0)));
  const State start = State::Zero(system->stateDim());
  State goal = start;
  for (const Control& u : controls) goal = system->step(goal, u);
  OptimizedTrajectory result;
  for (auto _ : state) {
    result = optimizeTrajectory(*system, start, goal, controls, {});
    benchmark::DoNotOptimize(result.controls.data());
  }
  state.counters["steps_after"] = static_cast<double>(result.controls.size());
  state.counters["improved"] = result.improved ? 1.0 : 0.0;
  state.counters["solves"] = result.solves;
}

BENCHMARK_CAPTURE(BM_OptimizeTrajectory, diff_drive, std::string("diff_drive"))
    ->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimizeTrajectory, unicycle, std::string("unicycle"))
    ->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bboe
