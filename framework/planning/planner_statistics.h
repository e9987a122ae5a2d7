#pragma once
// What every planner reports for every run, including where the time went.

#include <array>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace bboe {

struct PhaseTimes {
  double nearest_neighbour_s = 0.0;
  double selection_s = 0.0;    // choosing and ranking candidate edges or controls
  double propagation_s = 0.0;  // integrating / placing motions, collision checks excluded
  // Timed per motion (one edge or one Monte-Carlo control), never per integration step.
  double collision_s = 0.0;
};

struct CostSample {
  double time_s = 0.0;
  double cost = 0.0;
};

struct PlannerStatistics {
  double time_to_first_solution_s = -1.0;  // -1 when unsolved
  double first_solution_cost = -1.0;
  std::uint64_t iterations = 0;
  std::uint64_t propagation_attempts = 0;
  std::uint64_t collision_checks = 0;
  std::uint64_t forward_tree_size = 0;
  std::uint64_t reverse_tree_size = 0;
  // Alg. 1 steps by role (bidirectional searches), and how exploitation fared.
  std::uint64_t explore_steps = 0;
  std::uint64_t exploit_steps = 0;
  std::uint64_t random_steps = 0;
  std::uint64_t exploit_successes = 0;
  std::uint64_t exploit_failures = 0;
  // Ranked bundle expansions: the best edge (rank 0) valid, or tried and invalid; in total and
  // per kind of expansion (kRank0Roles).
  std::uint64_t first_rank_successes = 0;
  std::uint64_t rank0_failures = 0;
  static constexpr std::array<const char*, 4> kRank0Roles = {"forward_explore", "forward_exploit", "forward_random", "reverse"};
  std::array<std::uint64_t, 4> rank0_tries_by_role{};
  std::array<std::uint64_t, 4> rank0_failures_by_role{};
  // A connecting search (db_rrt_c): how often the trees met within delta_disc, how many of those
  // seams the steer closed into a valid path to the goal, and when the trees first met, which
  // the official Db-RRT-C counts as its solution, seam and all (-1: never).
  std::uint64_t seam_connections = 0;
  std::uint64_t seams_closed = 0;
  double time_to_first_connection_s = -1.0;
  PhaseTimes phases;
  std::vector<CostSample> cost_over_time;  // for planners that improve their solution

  nlohmann::json toJson() const;
  // The inverse of toJson (missing keys keep their defaults); for results read back from files.
  static PlannerStatistics fromJson(const nlohmann::json& j);
};

// Adds the scope's duration to one phase counter.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& accumulator) : accumulator_(accumulator), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { accumulator_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& accumulator_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bboe
