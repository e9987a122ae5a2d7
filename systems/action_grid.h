#pragma once
// A discrete action set: one list of values per control component, every combination allowed
// (the official BBoE unicycle's 190 maneuvers: 10 speeds x 19 turn rates). Combination i
// varies the first control slowest.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "framework/core/types.h"

namespace bboe {

using ActionGrid = std::vector<std::vector<double>>;

inline std::size_t actionCount(const ActionGrid& grid) {
  std::size_t count = grid.empty() ? 0 : 1;
  for (const std::vector<double>& values : grid) count *= values.size();
  return count;
}

// Combination `index` modulo the count; `grid` must not be empty.
inline Control actionOf(const ActionGrid& grid, std::size_t index) {
  std::size_t rest = index % actionCount(grid);
  Control u(static_cast<Eigen::Index>(grid.size()));
  for (std::size_t c = grid.size(); c-- > 0;) {
    u[static_cast<Eigen::Index>(c)] = grid[c][rest % grid[c].size()];
    rest /= grid[c].size();
  }
  return u;
}

// What is wrong with `grid` as an action set of a system with these control bounds: a list per
// control, none empty, every value within its control's bounds (NaN is not); nullopt if nothing.
inline std::optional<std::string> actionGridProblem(const ActionGrid& grid, const ControlBounds& bounds) {
  if (grid.size() != static_cast<std::size_t>(bounds.lower.size())) {
    return fmt::format("{} lists for {} controls", grid.size(), bounds.lower.size());
  }
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    if (grid[c].empty()) return fmt::format("control {}: no values", c);
    for (const double v : grid[c]) {
      if (!(v >= bounds.lower[i] && v <= bounds.upper[i])) {
        return fmt::format("control {}: {} is outside [{}, {}]", c, v, bounds.lower[i], bounds.upper[i]);
      }
    }
  }
  return std::nullopt;
}

}  // namespace bboe
