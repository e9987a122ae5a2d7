// System::sweepDeviation is an upper bound, for every registered system and dynobench type: at
// every sub-step of every step of random motions (either way in time), each footprint vertex
// and sphere centre stays within the bound of the segment joining its positions at the step's
// two ends. The motion between steps is the flow under the step's control (50 RK4 sub-steps),
// or for an Euler model the states' linear interpolation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "systems/system_registry.h"

namespace bboe {
namespace {

constexpr int kSubSteps = 50;
constexpr int kMotions = 150;

double segmentDistance(double px, double py, double pz, const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  const double length2 = dx * dx + dy * dy + dz * dz;
  const double t = length2 > 0.0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy + (pz - a[2]) * dz) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (a[0] + t * dx), py - (a[1] + t * dy), pz - (a[2] + t * dz));
}

// Every vertex and sphere centre of the footprint at x, as (x, y, z) triples in a fixed order.
std::vector<double> footprintPoints(const System& system, const State& x) {
  Footprint f;
  system.footprint(x, f);
  std::vector<double> points;
  for (const Polygon& body : f.bodies) {
    for (const Point2& p : body.vertices) points.insert(points.end(), {p.x, p.y, 0.0});
  }
  for (const Sphere& s : f.spheres) points.insert(points.end(), {s.center.x, s.center.y, s.center.z});
  return points;
}

// The largest distance of a sub-step's footprint point from its chord over one step from x.
double stepDeviation(const System& system, const State& x, const Control& u) {
  const State end = system.step(x, u);
  const std::vector<double> from = footprintPoints(system, x);
  const std::vector<double> to = footprintPoints(system, end);
  const bool euler = system.description().integrator == Integrator::kEuler;
  const State delta = system.difference(end, x);
  double worst = 0.0;
  State y = x;
  for (int j = 1; j < kSubSteps; ++j) {
    y = euler ? State(x + (static_cast<double>(j) / kSubSteps) * delta) : system.stepBy(y, u, system.dt() / kSubSteps);
    const std::vector<double> at = footprintPoints(system, y);
    for (std::size_t p = 0; p < at.size(); p += 3) {
      worst = std::max(worst, segmentDistance(at[p], at[p + 1], at[p + 2], &from[p], &to[p]));
    }
  }
  return worst;
}

State randomState(const System& system, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const StateBounds& b = system.stateBounds();
  while (true) {
    State x(system.stateDim());
    for (int i = 0; i < system.stateDim(); ++i) {
      const bool position = i < 2 || (system.spatial() && i == 2);
      x[i] = position ? 10.0 * unit(rng) : b.lower[i] + (b.upper[i] - b.lower[i]) * unit(rng);
    }
    if (system.stateInBounds(x)) return x;
  }
}

// Half the draws at a corner of the control box, where the bounds are tightest.
Control randomControl(const System& system, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const ControlBounds& b = system.controlBounds();
  const bool corner = unit(rng) < 0.5;
  Control u(system.controlDim());
  for (int i = 0; i < system.controlDim(); ++i) {
    const double r = corner ? (unit(rng) < 0.5 ? 0.0 : 1.0) : unit(rng);
    u[i] = b.lower[i] + (b.upper[i] - b.lower[i]) * r;
  }
  return u;
}

class SweepDeviationTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SweepDeviationTest, BoundsEveryStepOfForwardAndBackwardMotions) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault(GetParam());
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> length(1, 10);
  double tightest = 0.0;  // the largest deviation / bound seen, for the report
  for (int m = 0; m < kMotions; ++m) {
    const State start = randomState(*system, rng);
    const Control u = randomControl(*system, rng);
    const int steps = length(rng);
    std::vector<State> states{start};
    for (int k = 0; k < steps; ++k) states.push_back(system->step(states.back(), u));
    const double duration = steps * system->dt();
    const double forward = system->sweepDeviation(start, u, duration);
    const double backward = system->sweepDeviation(states.back(), u, -duration);
    for (int k = 0; k < steps; ++k) {
      const double deviation = stepDeviation(*system, states[k], u);
      const double own = system->sweepDeviation(states[k], u, system->dt());
      EXPECT_LE(deviation, own) << GetParam() << " motion " << m << " step " << k;
      EXPECT_LE(deviation, forward) << GetParam() << " motion " << m << " step " << k << " (forward bound)";
      EXPECT_LE(deviation, backward) << GetParam() << " motion " << m << " step " << k << " (backward bound)";
      tightest = std::max(tightest, deviation / own);
    }
  }
  RecordProperty("tightest_ratio", std::to_string(tightest));
  std::printf("%s: the largest deviation reached %.2f of its step's bound\n", GetParam().c_str(), tightest);
}

std::vector<std::string> systemsAndDynobenchTypes() {
  std::vector<std::string> names = systemRegistry().names();
  for (const char* type : {"unicycle1_v0", "unicycle2_v0", "car1_v0"}) names.emplace_back(type);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllSystems, SweepDeviationTest, ::testing::ValuesIn(systemsAndDynobenchTypes()));

}  // namespace
}  // namespace bboe
