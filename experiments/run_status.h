#pragma once
// The outcome of a run as OMPL's benchmark "status" enum (ompl::base::PlannerStatus, in its
// order), plus one value of ours for a solution the independent validator rejected.

#include <array>
#include <string_view>

namespace bboe {

enum class RunStatus : int {
  kUnknown = 0,
  kTimeout = 4,
  kExactSolution = 6,
  kCrash = 7,
  kInvalidSolution = 10,
};

// Indexed by value; written to the `enums` table and to OMPL logs as enum "status".
inline constexpr std::array<std::string_view, 11> kRunStatusNames = {
    "Unknown status",   "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout", "Approximate solution",
    "Exact solution",   "Crash",         "Abort",        "Infeasible",             "Invalid solution (rejected by the validator)"};

}  // namespace bboe
