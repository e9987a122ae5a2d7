#include "framework/bundle/rank_table.h"

#include "framework/bundle/checksum.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <tuple>
#include <cmath>
#include <numbers>

namespace bboe {
namespace {


int binOf(double value, double lower, double upper, int bins) {
  const int b = static_cast<int>(std::floor((value - lower) / (upper - lower) * bins));
  return std::clamp(b, 0, bins - 1);
}

double centreOf(int bin, double lower, double upper, int bins) { return lower + (bin + 0.5) * (upper - lower) / bins; }

}  // namespace

int RankTable::cellOf(double x, double y, double yaw) {
  const double log_min = std::log(kMinRadius), log_max = std::log(kMaxRadius);
  const double r = std::hypot(x, y);
  const int radius = binOf(std::log(std::max(r, kMinRadius)), log_min, log_max, kRadiusBins);
  const int bearing = binOf(std::atan2(y, x), -std::numbers::pi, std::numbers::pi, kBearingBins);
  const int turn = binOf(yaw, -std::numbers::pi, std::numbers::pi, kYawBins);
  return (radius * kBearingBins + bearing) * kYawBins + turn;
}

State RankTable::cellCentre(int cell) {
  const int turn = cell % kYawBins;
  const int bearing = (cell / kYawBins) % kBearingBins;
  const int radius = cell / (kYawBins * kBearingBins);
  const double r = std::exp(centreOf(radius, std::log(kMinRadius), std::log(kMaxRadius), kRadiusBins));
  const double phi = centreOf(bearing, -std::numbers::pi, std::numbers::pi, kBearingBins);
  State centre(3);
  centre << r * std::cos(phi), r * std::sin(phi), centreOf(turn, -std::numbers::pi, std::numbers::pi, kYawBins);
  return centre;
}

RankTable::RankTable(const BundleQuery& query, EdgeDirection direction, std::size_t skip, std::size_t max_ranks)
    : skip_(std::max<std::size_t>(skip, 1)) {
  const std::size_t n = query.bundle().size();
  per_cell_ = std::min(max_ranks, n == 0 ? 0 : (n - 1) / skip_ + 1);
  entries_.resize(static_cast<std::size_t>(cellCount()) * per_cell_);
  tbb::enumerable_thread_specific<BundleQueryWorkspace> workspaces;
  const State origin = State::Zero(3);
  tbb::parallel_for(0, cellCount(), [&](int cell) {
    BundleQueryWorkspace& ws = workspaces.local();
    query.beginRanking(origin, cellCentre(cell), 0.0, direction, ws);
    std::uint32_t* out = entries_.data() + static_cast<std::size_t>(cell) * per_cell_;
    for (std::size_t j = 0; j < per_cell_; ++j) out[j] = query.rank(j * skip_, ws).edge;
  });
}

std::shared_ptr<const RankTable> sharedRankTable(const BundleQuery& query, EdgeDirection direction, std::size_t skip,
                                                 std::size_t max_ranks) {
  const EdgeBundle& bundle = query.bundle();
  const std::size_t bytes = bundle.size() * static_cast<std::size_t>(bundle.stateDim()) * sizeof(double);
  const double* ranked = direction == EdgeDirection::kForward ? bundle.endColumn(0) : bundle.startInEndFrameColumn(0);
  const auto key = std::make_tuple(bundleChecksum(ranked, bytes), bundle.size(), direction, skip, max_ranks);
  static std::mutex mutex;
  static std::map<decltype(key), std::shared_ptr<const RankTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[key];
  if (!table) table = std::make_shared<const RankTable>(query, direction, skip, max_ranks);
  return table;
}

std::span<const std::uint32_t> RankTable::lookup(const State& local_target) const {
  const std::size_t cell = static_cast<std::size_t>(cellOf(local_target[0], local_target[1], local_target[2]));
  return {entries_.data() + cell * per_cell_, per_cell_};
}

}  // namespace bboe
