#include "systems/base_description.h"

#include <limits>
#include <numbers>
#include <utility>

namespace bboe {

SystemDescription baseDescription(std::string name, std::vector<std::string> state_names,
                                    std::vector<std::string> control_names, std::vector<int> angle_indices) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SystemDescription d;
  d.name = std::move(name);
  d.state_dim = static_cast<int>(state_names.size());
  d.control_dim = static_cast<int>(control_names.size());
  d.state_bounds.lower = State::Constant(d.state_dim, -kInf);
  d.state_bounds.upper = State::Constant(d.state_dim, kInf);
  d.control_bounds.lower = Control::Constant(d.control_dim, -kInf);
  d.control_bounds.upper = Control::Constant(d.control_dim, kInf);
  for (int a : angle_indices) {
    d.state_bounds.lower[a] = -std::numbers::pi;
    d.state_bounds.upper[a] = std::numbers::pi;
  }
  d.angle_indices = std::move(angle_indices);
  d.state_names = std::move(state_names);
  d.control_names = std::move(control_names);
  return d;
}

}  // namespace bboe
