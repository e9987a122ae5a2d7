// One RK4 step of each built-in system.
#include <string>

#include <benchmark/benchmark.h>

#include "systems/system_registry.h"

namespace bboe {
namespace {

void BM_Step(benchmark::State& bench, const std::string& name) {
  const auto system = systemRegistry().makeDefault(name);
  // A mid-range state and control: nothing degenerate (zero speed) for the compiler to exploit.
  State x = State::Constant(system->stateDim(), 0.1);
  const Control u = (system->controlBounds().lower + system->controlBounds().upper) / 2 +
                    (system->controlBounds().upper - system->controlBounds().lower) / 4;
  for (auto _ : bench) {
    x = system->step(x, u);
    benchmark::DoNotOptimize(x);
  }
}

BENCHMARK_CAPTURE(BM_Step, diff_drive, std::string("diff_drive"));
BENCHMARK_CAPTURE(BM_Step, unicycle, std::string("unicycle"));
BENCHMARK_CAPTURE(BM_Step, car_with_trailer, std::string("car_with_trailer"));

}  // namespace
}  // namespace bboe
