#pragma once
// Helpers shared by the systems' tests.

#include <cmath>
#include <initializer_list>

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "framework/core/angles.h"
#include "systems/system.h"

namespace bboe::testing {

// Writes a model file for one test. The process id keeps ctest's parallel test processes
// from overwriting each other's files.
inline std::string writeModelFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text << "\n";
  return path;
}


inline State makeState(std::initializer_list<double> values) {
  State x(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) x[i++] = v;
  return x;
}

inline Control makeControl(std::initializer_list<double> values) {
  Control u(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) u[i++] = v;
  return u;
}

// `steps` RK4 steps under a constant control.
inline State integrate(const System& system, State x, const Control& u, int steps) {
  for (int i = 0; i < steps; ++i) x = system.step(x, u);
  return x;
}

// On a planar arc (yaw linear in time, speed v, turn rate w) RK4 reduces to Simpson's rule on
// x' = v cos(yaw), y' = v sin(yaw), whose error after time t with step h is at most
// t h^4 max|f''''| / 2880 = t h^4 v w^4 / 2880.
inline double arcErrorBound(double t, double h, double v, double w) {
  return t * std::pow(h, 4) * std::abs(v) * std::pow(w, 4) / 2880.0 + 1e-12;
}

// Component-wise comparison; angle components compare by their shortest difference.
// actual - expected, with angle components wrapped to (-pi, pi].
inline State stateDelta(const System& system, const State& actual, const State& expected) {
  State delta = actual - expected;
  for (int a : system.angleIndices()) delta[a] = angleDifference(actual[a], expected[a]);
  return delta;
}

inline void expectStatesNear(const System& system, const State& actual, const State& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  const State delta = stateDelta(system, actual, expected);
  for (int i = 0; i < delta.size(); ++i) {
    EXPECT_NEAR(delta[i], 0.0, tolerance) << "component " << i << ": actual " << actual.transpose()
                                          << ", expected " << expected.transpose();
  }
}

}  // namespace bboe::testing
