#include "framework/planning/planner_statistics.h"

namespace bboe {

nlohmann::json PlannerStatistics::toJson() const {
  nlohmann::json j = {
      {"time_to_first_solution_s", time_to_first_solution_s},
      {"first_solution_cost", first_solution_cost},
      {"iterations", iterations},
      {"propagation_attempts", propagation_attempts},
      {"collision_checks", collision_checks},
      {"forward_tree_size", forward_tree_size},
      {"reverse_tree_size", reverse_tree_size},
      {"explore_steps", explore_steps},
      {"exploit_steps", exploit_steps},
      {"random_steps", random_steps},
      {"exploit_successes", exploit_successes},
      {"exploit_failures", exploit_failures},
      {"first_rank_successes", first_rank_successes},
      {"rank0_failures", rank0_failures},
      {"time_nearest_neighbour_s", phases.nearest_neighbour_s},
      {"time_selection_s", phases.selection_s},
      {"time_propagation_s", phases.propagation_s},
      {"time_collision_s", phases.collision_s},
  };
  nlohmann::json by_role = nlohmann::json::object();
  for (std::size_t r = 0; r < kRank0Roles.size(); ++r) {
    if (rank0_tries_by_role[r] > 0) by_role[kRank0Roles[r]] = {{"tries", rank0_tries_by_role[r]}, {"failures", rank0_failures_by_role[r]}};
  }
  if (!by_role.empty()) j["rank0_by_role"] = std::move(by_role);
  // Only for connecting searches, so that every other planner's files stay as they were.
  if (seam_connections > 0) {
    j["seam_connections"] = seam_connections;
    j["seams_closed"] = seams_closed;
    j["time_to_first_connection_s"] = time_to_first_connection_s;
  }
  if (!cost_over_time.empty()) {
    nlohmann::json samples = nlohmann::json::array();
    for (const CostSample& s : cost_over_time) samples.push_back({s.time_s, s.cost});
    j["cost_over_time"] = std::move(samples);
  }
  return j;
}

PlannerStatistics PlannerStatistics::fromJson(const nlohmann::json& j) {
  PlannerStatistics s;
  const auto read = [&j](const char* key, auto& field) {
    if (j.contains(key) && j[key].is_number()) field = j[key].get<std::remove_reference_t<decltype(field)>>();
  };
  read("time_to_first_solution_s", s.time_to_first_solution_s);
  read("first_solution_cost", s.first_solution_cost);
  read("iterations", s.iterations);
  read("propagation_attempts", s.propagation_attempts);
  read("collision_checks", s.collision_checks);
  read("forward_tree_size", s.forward_tree_size);
  read("reverse_tree_size", s.reverse_tree_size);
  read("explore_steps", s.explore_steps);
  read("exploit_steps", s.exploit_steps);
  read("random_steps", s.random_steps);
  read("exploit_successes", s.exploit_successes);
  read("exploit_failures", s.exploit_failures);
  read("first_rank_successes", s.first_rank_successes);
  read("rank0_failures", s.rank0_failures);
  read("time_nearest_neighbour_s", s.phases.nearest_neighbour_s);
  read("time_selection_s", s.phases.selection_s);
  read("time_propagation_s", s.phases.propagation_s);
  read("time_collision_s", s.phases.collision_s);
  read("seam_connections", s.seam_connections);
  read("seams_closed", s.seams_closed);
  read("time_to_first_connection_s", s.time_to_first_connection_s);
  if (j.contains("rank0_by_role") && j["rank0_by_role"].is_object()) {
    for (std::size_t r = 0; r < kRank0Roles.size(); ++r) {
      const auto it = j["rank0_by_role"].find(kRank0Roles[r]);
      if (it == j["rank0_by_role"].end() || !it->is_object()) continue;
      if (it->contains("tries") && (*it)["tries"].is_number()) s.rank0_tries_by_role[r] = (*it)["tries"].get<std::uint64_t>();
      if (it->contains("failures") && (*it)["failures"].is_number()) s.rank0_failures_by_role[r] = (*it)["failures"].get<std::uint64_t>();
    }
  }
  if (j.contains("cost_over_time") && j["cost_over_time"].is_array()) {
    for (const auto& sample : j["cost_over_time"]) s.cost_over_time.push_back({sample.at(0).get<double>(), sample.at(1).get<double>()});
  }
  return s;
}

}  // namespace bboe
