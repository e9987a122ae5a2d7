#include "framework/bundle/bundle_generator.h"

#include "framework/core/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "framework/core/random.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

// Fixed work units, independent of the thread count; each fills its own buffers.
constexpr std::size_t kChunkEdges = 512;
// A model whose edges leave the bounds this often is unusable, not unlucky.
constexpr int kMaxAttemptsPerEdge = 10000;

struct GeneratedChunk {
  std::vector<State> starts;
  std::vector<State> ends;
  std::vector<Control> controls;
  std::vector<std::uint32_t> steps;
  std::vector<float> trajectory;
};

void requireFiniteSamplingBounds(const System& system) {
  const StateBounds& sb = system.stateBounds();
  for (int c = kPoseDim; c < system.stateDim(); ++c) {
    if (!std::isfinite(sb.lower[c]) || !std::isfinite(sb.upper[c]) || sb.lower[c] > sb.upper[c]) {
      throw InputError(system.name(), "state_bounds." + std::to_string(c), "needs finite bounds to sample edges");
    }
  }
  const ControlBounds& cb = system.controlBounds();
  for (int c = 0; c < system.controlDim(); ++c) {
    if (!std::isfinite(cb.lower[c]) || !std::isfinite(cb.upper[c]) || cb.lower[c] > cb.upper[c]) {
      throw InputError(system.name(), "control_bounds." + std::to_string(c), "needs finite bounds to sample edges");
    }
  }
  if (system.minEdgeSteps() < 1 || system.maxEdgeSteps() < system.minEdgeSteps()) {
    throw InputError(system.name(), "edge_steps", "needs 1 <= min_edge_steps <= max_edge_steps");
  }
}

// A start component: uniform in [lower, upper], or, with the option's share, one of the bounds.
// Without extreme fractions it draws exactly as before they existed, so older bundles stay the same.
double startComponent(const BundleGenerationOptions& options, int component, double lower, double upper, SplitMix64& rng) {
  const double extreme = options.extreme_fractions.empty() ? 0.0 : options.extreme_fractions[static_cast<std::size_t>(component)];
  if (extreme > 0.0 && rng.uniform01() < extreme) return rng.uniform01() < 0.5 ? lower : upper;
  return rng.uniform(lower, upper);
}

// Samples edge `index` from its own stream until its motion stays within bounds, appending it.
void generateEdge(const System& system, const BundleGenerationOptions& options, std::size_t index, GeneratedChunk& out) {
  SplitMix64 rng = SplitMix64::forElement(options.seed, index);
  const StateBounds& sb = system.stateBounds();
  const ControlBounds& cb = system.controlBounds();
  const std::size_t trajectory_mark = out.trajectory.size();
  for (int attempt = 0; attempt < kMaxAttemptsPerEdge; ++attempt) {
    out.trajectory.resize(trajectory_mark);
    State x = State::Zero(system.stateDim());
    for (int c = kPoseDim; c < system.stateDim(); ++c) x[c] = startComponent(options, c - kPoseDim, sb.lower[c], sb.upper[c], rng);
    Control u(system.controlDim());
    if (options.control_grid.empty()) {
      for (int c = 0; c < system.controlDim(); ++c) u[c] = rng.uniform(cb.lower[c], cb.upper[c]);
    } else {
      u = actionOf(options.control_grid, index);
    }
    const int steps = options.min_steps > 0 ? rng.uniformInt(options.min_steps, options.max_steps)
                                            : rng.uniformInt(system.minEdgeSteps(), system.maxEdgeSteps());
    if (!system.stateInBounds(x)) continue;

    const State start = x;
    bool in_bounds = true;
    for (int k = 0; k < steps && in_bounds; ++k) {
      x = system.step(x, u);
      in_bounds = system.stateInBounds(x);
      for (int c = 0; c < system.stateDim(); ++c) out.trajectory.push_back(static_cast<float>(x[c]));
    }
    if (!in_bounds) continue;
    out.starts.push_back(start);
    out.ends.push_back(x);
    out.controls.push_back(u);
    out.steps.push_back(static_cast<std::uint32_t>(steps));
    return;
  }
  throw InputError(system.name(), "state_bounds",
                   "edge " + std::to_string(index) + ": no sampled motion stayed within the state bounds");
}

}  // namespace

BundleColumns generateBundleColumns(const System& system, const BundleGenerationOptions& options) {
  requireFiniteSamplingBounds(system);
  if (!options.extreme_fractions.empty() && options.extreme_fractions.size() != static_cast<std::size_t>(system.stateDim() - kPoseDim)) {
    throw InputError(system.name(), "bundle_extreme_fractions", "needs one share per non-pose state component");
  }
  if (options.min_steps != 0 || options.max_steps != 0) {
    if (options.min_steps < 1 || options.max_steps < options.min_steps) {
      throw InputError("--duration-steps", "", fmt::format("needs 1 <= min <= max, got {} {}", options.min_steps, options.max_steps));
    }
  }
  if (!options.control_grid.empty()) {
    if (const auto problem = actionGridProblem(options.control_grid, system.controlBounds())) {
      throw InputError("--control-grid", "", *problem);
    }
  }
  const std::size_t n = options.edges;
  const std::size_t chunk_count = (n + kChunkEdges - 1) / kChunkEdges;
  std::vector<GeneratedChunk> chunks(chunk_count);
  parallelFor(std::size_t{0}, chunk_count, [&](std::size_t chunk) {
    const std::size_t first = chunk * kChunkEdges;
    const std::size_t last = std::min(n, first + kChunkEdges);
    for (std::size_t i = first; i < last; ++i) generateEdge(system, options, i, chunks[chunk]);
  });

  const auto sd = static_cast<std::size_t>(system.stateDim());
  const auto cd = static_cast<std::size_t>(system.controlDim());
  std::vector<std::size_t> float_offset(chunk_count + 1, 0);
  for (std::size_t chunk = 0; chunk < chunk_count; ++chunk) {
    float_offset[chunk + 1] = float_offset[chunk] + chunks[chunk].trajectory.size();
  }
  BundleColumns columns;
  columns.edge_count = n;
  columns.start_free.resize((sd - kPoseDim) * n);
  columns.end.resize(sd * n);
  columns.control.resize(cd * n);
  columns.steps.resize(n);
  columns.trajectory.resize(float_offset[chunk_count]);
  parallelFor(std::size_t{0}, chunk_count, [&](std::size_t chunk) {
    const GeneratedChunk& g = chunks[chunk];
    const std::size_t first = chunk * kChunkEdges;
    for (std::size_t j = 0; j < g.steps.size(); ++j) {
      const std::size_t i = first + j;
      for (std::size_t c = kPoseDim; c < sd; ++c) columns.start_free[(c - kPoseDim) * n + i] = g.starts[j][c];
      for (std::size_t c = 0; c < sd; ++c) columns.end[c * n + i] = g.ends[j][c];
      for (std::size_t c = 0; c < cd; ++c) columns.control[c * n + i] = g.controls[j][c];
      columns.steps[i] = g.steps[j];
    }
    std::copy(g.trajectory.begin(), g.trajectory.end(),
              columns.trajectory.begin() + static_cast<std::ptrdiff_t>(float_offset[chunk]));
  });
  return columns;
}

EdgeBundle generateBundle(const System& system, const BundleGenerationOptions& options) {
  return EdgeBundle(system, generateBundleColumns(system, options), system.name() + " (generated)");
}

}  // namespace bboe
