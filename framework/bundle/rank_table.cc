#include "framework/bundle/rank_table.h"

#include <fmt/core.h>
#include <tbb/enumerable_thread_specific.h>
#include "framework/core/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

#include "framework/bundle/checksum.h"
#include "framework/bundle/default_bundle.h"
#include "framework/solution/solution.h"

namespace bboe {
namespace {

int binOf(double value, double lower, double upper, int bins) {
  const int b = static_cast<int>(std::floor((value - lower) / (upper - lower) * bins));
  return std::clamp(b, 0, bins - 1);
}

double centreOf(int bin, double lower, double upper, int bins) { return lower + (bin + 0.5) * (upper - lower) / bins; }

constexpr char kTableMagic[8] = {'B', 'B', 'O', 'E', 'R', 'T', '1', '\n'};

// The file layout (host byte order, as written on this machine): magic, then key, edges,
// skip, ranks per cell and cells as 64-bit words, the entries, and their checksum.
struct TableHeader {
  char magic[8];
  std::uint64_t key, edges, skip, per_cell, cells;
};


std::shared_ptr<const RankTable> readTable(const std::filesystem::path& path, const TableHeader& expected) {
  std::ifstream in(path, std::ios::binary);
  TableHeader header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof(header))) return nullptr;
  if (std::memcmp(&header, &expected, sizeof(header)) != 0) return nullptr;
  std::vector<std::uint32_t> entries(header.per_cell * header.cells);
  std::uint64_t checksum = 0;
  if (!in.read(reinterpret_cast<char*>(entries.data()), static_cast<std::streamsize>(entries.size() * sizeof(std::uint32_t))) ||
      !in.read(reinterpret_cast<char*>(&checksum), sizeof(checksum))) {
    return nullptr;
  }
  if (checksum != bundleChecksum(entries.data(), entries.size() * sizeof(std::uint32_t))) return nullptr;
  for (const std::uint32_t e : entries) {
    if (e >= header.edges) return nullptr;
  }
  return std::make_shared<const RankTable>(header.skip, header.per_cell, std::move(entries));
}

void writeTable(const std::filesystem::path& path, const TableHeader& header, const RankTable& table) {
  std::string bytes(reinterpret_cast<const char*>(&header), sizeof(header));
  const std::vector<std::uint32_t>& entries = table.entries();
  bytes.append(reinterpret_cast<const char*>(entries.data()), entries.size() * sizeof(std::uint32_t));
  const std::uint64_t checksum = bundleChecksum(entries.data(), entries.size() * sizeof(std::uint32_t));
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  try {
    writeFileAtomically(path.string(), bytes);
  } catch (const std::exception&) {
    // An unwritable cache only costs the next process a rebuild.
  }
}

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
    : skip_(std::max<std::size_t>(skip, 1)), per_cell_(ranksPerCell(query.bundle().size(), skip, max_ranks)) {
  entries_.resize(static_cast<std::size_t>(cellCount()) * per_cell_);
  tbb::enumerable_thread_specific<BundleQueryWorkspace> workspaces;
  const State origin = State::Zero(3);
  parallelFor(0, cellCount(), [&](int cell) {
    BundleQueryWorkspace& ws = workspaces.local();
    query.beginRanking(origin, cellCentre(cell), 0.0, direction, ws);
    std::uint32_t* out = entries_.data() + static_cast<std::size_t>(cell) * per_cell_;
    for (std::size_t j = 0; j < per_cell_; ++j) out[j] = query.rank(j * skip_, ws, skip_).edge;
  });
}

std::shared_ptr<const RankTable> sharedRankTable(const BundleQuery& query, EdgeDirection direction, std::size_t skip,
                                                 std::size_t max_ranks) {
  const EdgeBundle& bundle = query.bundle();
  const std::size_t bytes = bundle.size() * static_cast<std::size_t>(bundle.stateDim()) * sizeof(double);
  const double* ranked = direction == EdgeDirection::kForward ? bundle.endColumn(0) : bundle.startInEndFrameColumn(0);
  const State& weights = query.system().distanceWeights();
  const std::uint64_t content[4] = {bundleChecksum(ranked, bytes), bundleChecksum(weights.data(), sizeof(double) * weights.size()),
                                    direction == EdgeDirection::kForward ? 0u : 1u,
                                    static_cast<std::uint64_t>(RankTable::cellCount())};
  TableHeader header{};
  std::memcpy(header.magic, kTableMagic, sizeof(kTableMagic));
  header.key = bundleChecksum(content, sizeof(content));
  header.edges = bundle.size();
  header.skip = std::max<std::size_t>(skip, 1);
  header.per_cell = RankTable::ranksPerCell(bundle.size(), skip, max_ranks);
  header.cells = static_cast<std::uint64_t>(RankTable::cellCount());

  static std::mutex mutex;
  static std::map<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t, std::uint64_t>, std::shared_ptr<const RankTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[{header.key, header.edges, header.skip, header.per_cell}];
  if (table) return table;
  const std::filesystem::path path =
      bundleCacheDirectory() / fmt::format("rank-table-{:016x}-n{}-s{}-r{}.bin", header.key, header.edges, header.skip, header.per_cell);
  table = readTable(path, header);
  if (!table) {
    table = std::make_shared<const RankTable>(query, direction, skip, max_ranks);
    writeTable(path, header, *table);
  }
  return table;
}

std::size_t RankTable::ranksPerCell(std::size_t edges, std::size_t skip, std::size_t max_ranks) {
  return edges == 0 ? 0 : std::min(max_ranks, (edges - 1) / std::max<std::size_t>(skip, 1) + 1);
}

std::span<const std::uint32_t> RankTable::lookup(const State& local_target) const {
  const std::size_t cell = static_cast<std::size_t>(cellOf(local_target[0], local_target[1], local_target[2]));
  return {entries_.data() + cell * per_cell_, per_cell_};
}

}  // namespace bboe
