// Cost of one footprint check (place the footprint, then World::isValid) and of one swept step
// (SweptMotion::stepTo: state bounds, placement and World::isValidSweep) per built-in system, in
// the shipped hard scenario, at random states (fixed seed).
//   cmake --build <build> --target collision_benchmark && <build>/framework/world/collision_benchmark

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "framework/scenario/scenario.h"
#include "framework/world/state_validity_checker.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

constexpr double kSide = 20.0;
constexpr std::size_t kStates = 4096;  // cycled through, so branch history does not memorise answers

// The shipped hard scenario (20 x 20 m, 25 % covered, walls with 1.0-1.4 m gaps).
World benchmarkWorld() {
  Scenario scenario = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/hard.yaml", systemRegistry());
  return std::move(scenario.world);
}

// Positions anywhere in the world, every other component uniform within the state bounds (the
// built-in systems bound all components but x and y), redrawn until System::stateInBounds
// holds so that every check reaches the world.
std::vector<State> randomStates(const System& system) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const StateBounds& bounds = system.stateBounds();
  std::vector<State> states;
  while (states.size() < kStates) {
    State x(system.stateDim());
    x[0] = kSide * unit(rng);
    x[1] = kSide * unit(rng);
    for (int i = 2; i < system.stateDim(); ++i) x[i] = bounds.lower[i] + (bounds.upper[i] - bounds.lower[i]) * unit(rng);
    if (system.stateInBounds(x)) states.push_back(x);
  }
  return states;
}

// StateValidityChecker::isValid: state bounds, footprint placement and the world query.
void BM_FootprintCheck(benchmark::State& state, const std::string& system_name) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault(system_name);
  const World world = benchmarkWorld();
  const StateValidityChecker checker(*system, world);
  const std::vector<State> states = randomStates(*system);
  ValidityWorkspace ws;
  std::size_t k = 0;
  std::int64_t valid = 0;
  for (auto _ : state) {
    const bool ok = checker.isValid(states[k], ws);
    benchmark::DoNotOptimize(ok);
    valid += ok ? 1 : 0;
    k = (k + 1) % states.size();
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}

// World::isValid alone, on footprints placed beforehand.
void BM_WorldQuery(benchmark::State& state, const std::string& system_name) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault(system_name);
  const World world = benchmarkWorld();
  std::vector<Footprint> footprints(kStates);
  const std::vector<State> states = randomStates(*system);
  for (std::size_t k = 0; k < states.size(); ++k) system->footprint(states[k], footprints[k]);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.isValid(footprints[k]));
    k = (k + 1) % footprints.size();
  }
}

// One step of a motion at a mid-range control from each random state: the sweep between it and
// the state one step later, as every planner checks it.
void BM_SweptStep(benchmark::State& state, const std::string& system_name) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault(system_name);
  const World world = benchmarkWorld();
  const StateValidityChecker checker(*system, world);
  const std::vector<State> starts = randomStates(*system);
  const Control u = 0.5 * system->controlBounds().upper;
  std::vector<State> ends;
  for (const State& x : starts) ends.push_back(system->step(x, u));
  ValidityWorkspace ws;
  std::size_t k = 0;
  std::int64_t valid = 0;
  for (auto _ : state) {
    SweptMotion motion(checker, starts[k], u, system->dt(), ws);
    const bool ok = motion.stepTo(ends[k]);
    benchmark::DoNotOptimize(ok);
    valid += ok ? 1 : 0;
    k = (k + 1) % starts.size();
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(BM_FootprintCheck, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_FootprintCheck, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_FootprintCheck, car_with_trailer, std::string("car_with_trailer"));
BENCHMARK_CAPTURE(BM_WorldQuery, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_WorldQuery, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_WorldQuery, car_with_trailer, std::string("car_with_trailer"));
BENCHMARK_CAPTURE(BM_SweptStep, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_SweptStep, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_SweptStep, car_with_trailer, std::string("car_with_trailer"));

}  // namespace
}  // namespace bboe
