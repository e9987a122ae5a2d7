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
      {"time_nearest_neighbour_s", phases.nearest_neighbour_s},
      {"time_selection_s", phases.selection_s},
      {"time_propagation_s", phases.propagation_s},
      {"time_collision_s", phases.collision_s},
  };
  if (!cost_over_time.empty()) {
    nlohmann::json samples = nlohmann::json::array();
    for (const CostSample& s : cost_over_time) samples.push_back({s.time_s, s.cost});
    j["cost_over_time"] = std::move(samples);
  }
  return j;
}

}  // namespace bboe
