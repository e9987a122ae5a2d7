#include "framework/bundle/bundle_query.h"

#include "framework/core/target_clones.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <numeric>

#include "framework/bundle/bundle_identity_check.h"
#include "framework/core/angles.h"

namespace bboe {
namespace {

// Both angles lie in [-pi, pi), so their difference needs at most one turn of correction.
// Written without branches: random yaws would mispredict them, and the masks vectorise.
// Adding or subtracting a zero turn leaves d's value as it is.
inline double wrappedDifference(double a, double b) {
  constexpr double kPi = std::numbers::pi;
  const double d = a - b;
  return d - 2.0 * kPi * static_cast<double>(d >= kPi) + 2.0 * kPi * static_cast<double>(d < -kPi);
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
  beginRanking(x, target, theta, direction, ws);
  computeAllDistances(ws);
  return ws.ranked;
}

void BundleQuery::beginRanking(const State& x, const State& target, double theta, EdgeDirection direction,
                               BundleQueryWorkspace& ws, const std::vector<std::uint32_t>* excluded,
                               const std::vector<std::uint32_t>* known_near) const {
  ws.direction = direction;
  ws.local_target = system_->inverseTransform(target, system_->poseOf(x));
  for (int c : system_->angleIndices()) ws.local_target[c] = wrapAngle(ws.local_target[c]);
  ws.every_edge = bundle_->nonPoseDim() == 0;
  ws.excluded = excluded && !excluded->empty() ? excluded : nullptr;
  if (!ws.every_edge) {
    if (known_near) {
      ws.near = *known_near;
    } else {
      nearEdges(x, theta, direction, ws);
    }
    if (ws.excluded) {
      const auto kept = std::set_difference(ws.near.begin(), ws.near.end(), ws.excluded->begin(), ws.excluded->end(), ws.near.begin());
      ws.near.erase(kept, ws.near.end());
    }
  }
  ws.distances_ready = false;
}

void BundleQuery::computeAllDistances(BundleQueryWorkspace& ws) const {
  if (ws.distances_ready) return;
  if (ws.every_edge && ws.excluded) {
    // Every edge but the excluded ones, listed once so that the subset loops apply.
    ws.near.clear();
    auto skip = ws.excluded->begin();
    for (std::uint32_t e = 0; e < bundle_->size(); ++e) {
      if (skip != ws.excluded->end() && *skip == e) ++skip;
      else ws.near.push_back(e);
    }
    ws.every_edge = false;
  }
  std::array<const double*, kMaxStateDim> columns{};
  for (int c = 0; c < system_->stateDim(); ++c) columns[c] = column(ws.direction, c);
  const std::size_t count = candidateCount(ws);
  ws.squared_distances.resize(count);
  squaredDistances(columns.data(), ws.local_target, ws.every_edge ? nullptr : ws.near.data(), count,
                   ws.squared_distances.data());
  ws.ranked.assign(ws.squared_distances.data(), ws.every_edge ? nullptr : ws.near.data(), count);
  ws.distances_ready = true;
}

RankedCandidate BundleQuery::rank(std::size_t k, BundleQueryWorkspace& ws, std::size_t stride) const {
  if (k == 0 && !ws.distances_ready) {
    if (auto best = indexedRankZero(ws)) return *best;
  }
  computeAllDistances(ws);
  return ws.ranked.rank(k, stride);
}

RankedCandidate BundleQuery::at(std::size_t i, const BundleQueryWorkspace& ws) const {
  auto edge = ws.every_edge ? static_cast<std::uint32_t>(i) : ws.near[i];
  if (ws.every_edge && ws.excluded) {
    for (const std::uint32_t x : *ws.excluded) edge += x <= edge ? 1 : 0;  // the i-th edge not excluded
  }
  return {squaredDistance(edge, ws.direction, ws.local_target), edge};
}

std::optional<RankedCandidate> BundleQuery::indexedRankZero(BundleQueryWorkspace& ws) const {
  const PoseRankIndex* index =
      ws.direction == EdgeDirection::kForward ? bundle_->forwardRankIndex() : bundle_->backwardRankIndex();
  if (index == nullptr || !ws.every_edge) return std::nullopt;
  // Two nearest points (the index holds each edge at both yaw images): the second proves the
  // first's float is the smallest, or (a tie after rounding, rare) sends the query to the full
  // pass.
  // Excluded edges are found and dropped like any other, so the query asks for that many more.
  constexpr std::size_t kNeighbours = 2;
  const std::size_t excluded = ws.excluded ? ws.excluded->size() : 0;
  // nanoflann's k-nearest result set inserts in order, O(k^2): past a few dozen excluded edges
  // (Db-RRT's and skip_tried's nodes that have tried thousands) one linear pass over the
  // distances is cheaper. Measured on hard (db_rrt, seed 1, 1 s): the index at any count spent
  // 81 % of the time in that search, and one ranking took up to 24 ms.
  constexpr std::size_t kMostExcludedForTheIndex = 64;
  if (excluded > kMostExcludedForTheIndex) return std::nullopt;
  ws.pose_matches.clear();
  double bound = 0.0;
  const double target[3] = {ws.local_target[0], ws.local_target[1], ws.local_target[2]};
  index->nearest(target, kNeighbours + excluded, ws.pose_matches, bound);
  std::uint64_t best_key = ~std::uint64_t{0};
  double best_distance = 0.0;
  for (const PoseIndexMatch& m : ws.pose_matches) {
    if (excluded > 0 && std::binary_search(ws.excluded->begin(), ws.excluded->end(), m.edge)) continue;
    const double d = squaredDistance(m.edge, ws.direction, ws.local_target);
    const std::uint64_t key = rankingKey(d, m.edge);
    if (key < best_key) {
      best_key = key;
      best_distance = d;
    }
  }
  // Every edge outside the matches is at least `bound` away (up to the tree's rounding, far
  // below the margin), so its float key is larger unless the bound rounds to the same float.
  if (best_key == ~std::uint64_t{0}) return std::nullopt;
  constexpr double kMargin = 1.0 - 1e-9;
  if (!(rankingKey(best_distance, 0) >> 32 < rankingKey(bound * kMargin, 0) >> 32)) return std::nullopt;
  return RankedCandidate{best_distance, static_cast<std::uint32_t>(best_key & 0xFFFFFFFFu)};
}

double BundleQuery::squaredDistance(std::uint32_t edge, EdgeDirection direction, const State& local_target) const {
  const State& weights = system_->distanceWeights();
  double out = 0.0;
  for (int c = 0; c < system_->stateDim(); ++c) {
    const double v = column(direction, c)[edge];
    const double t = local_target[c];
    const double d = is_angle_[static_cast<std::size_t>(c)] ? wrappedDifference(v, t) : v - t;
    out += weights[c] * weights[c] * d * d;
  }
  return out;
}

// AVX2 where the processor has it (no FMA, so the rounding is that of the scalar code).
BBOE_AVX2_CLONES void BundleQuery::squaredDistances(
    const double* const* columns, const State& local_target, const std::uint32_t* subset, std::size_t count,
    double* out) const {
  const State& weights = system_->distanceWeights();
  if (subset == nullptr && system_->stateDim() == kPoseDim && !is_angle_[0] && !is_angle_[1] && is_angle_[2]) {
    // A pose-only state over every edge (diff_drive): one fused pass. The sum runs in the
    // same order as below (0 + x term + y term + yaw term), so the distances are bit for bit
    // those of squaredDistance().
    const double tx = local_target[0], ty = local_target[1], tw = local_target[2];
    const double wx = weights[0] * weights[0], wy = weights[1] * weights[1], ww = weights[2] * weights[2];
    const double *cx = columns[0], *cy = columns[1], *cw = columns[2];
    for (std::size_t j = 0; j < count; ++j) {
      const double dx = cx[j] - tx, dy = cy[j] - ty, dw = wrappedDifference(cw[j], tw);
      out[j] = ((0.0 + wx * dx * dx) + wy * dy * dy) + ww * dw * dw;
    }
    return;
  }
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
