#include "framework/bundle/bundle_query.h"

#include <array>
#include <numbers>
#include <numeric>

#include "framework/bundle/bundle_identity_check.h"
#include "framework/core/angles.h"

namespace bboe {
namespace {

// Both angles lie in [-pi, pi), so their difference needs at most one turn of correction;
// the selects vectorise where std::fmod would not.
inline double wrappedDifference(double a, double b) {
  constexpr double kPi = std::numbers::pi;
  const double d = a - b;
  return d >= kPi ? d - 2.0 * kPi : (d < -kPi ? d + 2.0 * kPi : d);
}

}  // namespace

BundleQuery::BundleQuery(const EdgeBundle& bundle, const System& system) : bundle_(&bundle), system_(&system) {
  requireBundleMatches(bundle.identity(), system, "<bundle>");
  is_angle_.assign(static_cast<std::size_t>(system.stateDim()), false);
  for (int c : system.angleIndices()) is_angle_[static_cast<std::size_t>(c)] = true;
}

void BundleQuery::nearEdges(const State& x, double theta, EdgeDirection direction, BundleQueryWorkspace& ws) const {
  const NonPosePointIndex* index =
      direction == EdgeDirection::kForward ? bundle_->startIndex() : bundle_->endIndex();
  if (index == nullptr) {
    ws.near.resize(bundle_->size());
    std::iota(ws.near.begin(), ws.near.end(), 0u);
    return;
  }
  std::array<double, kMaxStateDim> coordinates{};
  system_->nonPoseCoordinates(x, coordinates.data());
  index->within(coordinates.data(), theta, ws.index_matches, ws.near);
}

RankedEdges& BundleQuery::rankNearEdges(const State& x, const State& target, double theta, EdgeDirection direction,
                                        BundleQueryWorkspace& ws) const {
  const int dim = system_->stateDim();
  std::array<const double*, kMaxStateDim> columns{};
  for (int c = 0; c < dim; ++c) {
    columns[c] = direction == EdgeDirection::kForward ? bundle_->endColumn(c) : bundle_->startInEndFrameColumn(c);
  }
  State local_target = system_->inverseTransform(target, System::poseOf(x));
  for (int c : system_->angleIndices()) local_target[c] = wrapAngle(local_target[c]);

  const bool every_edge = bundle_->nonPoseDim() == 0;
  if (!every_edge) nearEdges(x, theta, direction, ws);
  const std::size_t count = every_edge ? bundle_->size() : ws.near.size();
  ws.squared_distances.resize(count);
  squaredDistances(columns.data(), local_target, every_edge ? nullptr : ws.near.data(), count,
                   ws.squared_distances.data());

  ws.ranked.assign(ws.squared_distances.data(), every_edge ? nullptr : ws.near.data(), count);
  return ws.ranked;
}

void BundleQuery::squaredDistances(const double* const* columns, const State& local_target,
                                   const std::uint32_t* subset, std::size_t count, double* out) const {
  const State& weights = system_->distanceWeights();
  std::fill(out, out + count, 0.0);
  // One pass per component keeps each inner loop a simple stream the compiler vectorises.
  for (int c = 0; c < system_->stateDim(); ++c) {
    const double* column = columns[c];
    const double t = local_target[c];
    const double w2 = weights[c] * weights[c];
    const bool angle = is_angle_[static_cast<std::size_t>(c)];
    if (subset == nullptr && !angle) {
      for (std::size_t j = 0; j < count; ++j) {
        const double d = column[j] - t;
        out[j] += w2 * d * d;
      }
    } else if (subset == nullptr) {
      for (std::size_t j = 0; j < count; ++j) {
        const double d = wrappedDifference(column[j], t);
        out[j] += w2 * d * d;
      }
    } else {
      for (std::size_t j = 0; j < count; ++j) {
        const double v = column[subset[j]];
        const double d = angle ? wrappedDifference(v, t) : v - t;
        out[j] += w2 * d * d;
      }
    }
  }
}

}  // namespace bboe
