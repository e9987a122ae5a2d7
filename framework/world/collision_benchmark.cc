// Cost of one footprint check (place the footprint, then World::isValid) per built-in system.
// The world is built here: ~40 random boxes in 20 x 20 m, fixed seed, since the shipped
// scenarios (experiments/scenarios/) had not landed when this was written.
//   cmake --build <build> --target collision_benchmark && <build>/framework/world/collision_benchmark

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "framework/world/state_validity_checker.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

constexpr double kSide = 20.0;
constexpr int kBoxes = 40;
constexpr std::size_t kStates = 4096;  // cycled through, so branch history does not memorise answers

World benchmarkWorld() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> centre(0.0, kSide);
  std::uniform_real_distribution<double> size(0.5, 2.0);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Polygon> boxes;
  for (int i = 0; i < kBoxes; ++i) {
    const double cx = centre(rng);
    const double cy = centre(rng);
    const double half_length = 0.5 * size(rng);
    const double half_width = 0.5 * size(rng);
    const double angle = yaw(rng);
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    Polygon box;
    for (const auto& [u, v] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
      box.vertices.push_back({cx + c * u * half_length - s * v * half_width, cy + s * u * half_length + c * v * half_width});
    }
    boxes.push_back(std::move(box));
  }
  return World(Aabb{0.0, 0.0, kSide, kSide}, std::move(boxes));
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
  const std::shared_ptr<const System> system = builtinSystems().makeDefault(system_name);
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
  const std::shared_ptr<const System> system = builtinSystems().makeDefault(system_name);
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

BENCHMARK_CAPTURE(BM_FootprintCheck, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_FootprintCheck, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_FootprintCheck, car_with_trailer, std::string("car_with_trailer"));
BENCHMARK_CAPTURE(BM_WorldQuery, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_WorldQuery, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_WorldQuery, car_with_trailer, std::string("car_with_trailer"));

}  // namespace
}  // namespace bboe
