#pragma once
// Randomized benchmark worlds: 20 m x 20 m, start and goal 15-20 m apart, disjoint random boxes
// and convex polygons covering the difficulty's share of the area, start and goal always
// connected for a disc holding the robot (see FreeSpaceGrid). Deterministic for a seed.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/scenario/scenario.h"

namespace bboe {

class SystemRegistry;

struct Difficulty {
  std::string name;
  double coverage;      // fraction of the world's area covered by obstacles
  double min_extent;    // obstacle sizes, metres
  double max_extent;
};

// easy, medium, hard, very_hard: 5 %, 15 %, 25 %, 35 % coverage.
const std::vector<Difficulty>& difficulties();
// Throws InputError(field "difficulty") for an unknown name.
const Difficulty& difficultyByName(const std::string& name);

inline constexpr double kRandomWorldSize = 20.0;
inline constexpr double kMinStartGoalDistance = 15.0;
inline constexpr double kMaxStartGoalDistance = 20.0;

Scenario generateRandomScenario(const std::string& difficulty, std::uint64_t seed, const SystemRegistry& systems,
                                const std::string& system = "diff_drive");

}  // namespace bboe
