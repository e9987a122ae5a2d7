// Time scaling alone, and with the jerk refinement, on diff_drive-like paths of 200, 2000 and
// 20000 steps: random controls within the bounds, each held for 5-20 steps, as bundle edges are.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "framework/solution/solution.h"
#include "systems/system_registry.h"

#include "framework/scenario/scenario.h"
#include "framework/smoothing/input_path.h"
#include "framework/smoothing/jerk_refinement.h"
#include "framework/smoothing/smoother.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/time_optimal_profile.h"

namespace bboe {
namespace {

SpeedProblem randomPath(int steps) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> rate(-0.5, 0.5);
  std::uniform_int_distribution<int> hold(5, 20);
  InputPath path;
  path.dt = 0.1;
  while (static_cast<int>(path.controls.size()) < steps) {
    Control u(2);
    u << rate(rng), rate(rng);
    path.controls.insert(path.controls.end(), static_cast<std::size_t>(hold(rng)), u);
  }
  path.controls.resize(static_cast<std::size_t>(steps));
  VelocityLayout layout;
  layout.channels = {{"v", 0, -0.5, 0.5, 0.25}, {"w", 1, -0.5, 0.5, 0.25}};
  return speedProblemFor(path, layout);
}

void BM_TimeOptimalProfile(benchmark::State& state) {
  const SpeedProblem p = randomPath(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(timeOptimalProfile(p).travel_time);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_TimeOptimalProfile)->Arg(200)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

void BM_TimeOptimalProfileAndJerkRefinement(benchmark::State& state) {
  const SpeedProblem p = randomPath(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const SpeedProfile optimal = timeOptimalProfile(p);
    benchmark::DoNotOptimize(refineProfile(p, optimal, JerkRefinementOptions{}).profile.travel_time);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_TimeOptimalProfileAndJerkRefinement)
    ->Arg(200)
    ->Arg(2000)
    ->Arg(20000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// The whole smoother (scaling, refinement, rounding, validation; no shortcuts) on the 20 saved
// bboe solutions of one shipped scenario, one per iteration in turn.
void BM_SmoothSavedSolutions(benchmark::State& state, const std::string& name) {
  const std::string root = BBOE_SOURCE_DIR;
  const Scenario scenario = loadScenario(root + "/experiments/scenarios/" + name + ".yaml", systemRegistry());
  std::vector<Solution> inputs;
  for (int seed = 1; seed <= 20; ++seed) {
    inputs.push_back(loadSolution(root + "/experiments/smoothing/inputs/" + name + "_seed" + std::to_string(seed) + ".json"));
  }
  std::size_t next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(smoothSolution(scenario, inputs[next]).report.smoothed);
    next = (next + 1) % inputs.size();
  }
}
BENCHMARK_CAPTURE(BM_SmoothSavedSolutions, hard, std::string("hard"))->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_CAPTURE(BM_SmoothSavedSolutions, very_hard, std::string("very_hard"))->Unit(benchmark::kMillisecond)->Iterations(40);

}  // namespace
}  // namespace bboe
