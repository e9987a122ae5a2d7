#include "framework/smoothing/input_path.h"

#include "framework/solution/solution_steps.h"

#include <algorithm>
#include <cmath>

namespace bboe {

namespace {

// Where the input stands still the speed is unconstrained; this keeps the problem bounded.
constexpr double kMaxSpeed = 20.0;
// Keeps the re-integrated velocities inside their bounds despite float rounding.
constexpr double kBoundSafety = 1.0 - 1e-9;

double speedAllowedBy(const VelocityLayout& layout, const std::vector<double>& rate) {
  double limit = kMaxSpeed;
  for (std::size_t c = 0; c < rate.size(); ++c) {
    const VelocityChannel& ch = layout.channels[c];
    if (rate[c] > 0.0) limit = std::min(limit, kBoundSafety * ch.upper / rate[c]);
    if (rate[c] < 0.0) limit = std::min(limit, kBoundSafety * ch.lower / rate[c]);
  }
  return limit;
}

}  // namespace

InputPath unrollSolution(const System& system, const Solution& solution) {
  InputPath path;
  path.dt = solution.dt;
  path.controls = stepControls(solution, system);
  path.states = stepStates(solution.start, path.controls, system);
  return path;
}

SpeedProblem speedProblemFor(const InputPath& path, const VelocityLayout& layout) {
  const std::size_t steps = path.controls.size();
  const std::size_t channels = layout.channels.size();
  auto velocity = [&](const auto& vector) {
    std::vector<double> rate(channels);
    for (std::size_t c = 0; c < channels; ++c) rate[c] = vector[layout.channels[c].index];
    return rate;
  };
  const std::vector<double> rest(channels, 0.0);

  SpeedProblem p;
  p.dt = path.dt;
  for (const VelocityChannel& ch : layout.channels) p.max_acceleration.push_back(ch.max_acceleration);
  for (std::size_t j = 0; j <= steps; ++j) {
    p.tau.push_back(static_cast<double>(j) * path.dt);
    if (layout.in_state) {
      // The velocity is continuous along the path; the robot is at rest before and after it.
      const std::vector<double> here = velocity(path.states[j]);
      p.rate_in.push_back(j == 0 ? rest : here);
      p.rate_out.push_back(j == steps ? rest : here);
    } else {
      p.rate_in.push_back(j == 0 ? rest : velocity(path.controls[j - 1]));
      p.rate_out.push_back(j == steps ? rest : velocity(path.controls[j]));
    }
    p.max_speed.push_back(std::min(speedAllowedBy(layout, p.rate_in.back()), speedAllowedBy(layout, p.rate_out.back())));
  }
  return p;
}

}  // namespace bboe
