#pragma once
// Beyond the paper: beta_biased looked up instead of ranked. For a pose-only bundle the
// ranking of its edges toward a target depends only on the target's pose in the node's frame,
// so the skip ranks 0, s, 2s, ... are precomputed, exactly, at the centre of each cell of that
// relative pose (log radius x bearing x relative yaw), and a query is one cell lookup.
//
// The answer is approximate (the target is rarely at its cell's centre); bboe_table's rank
// error is measured in bundle_benchmark.cc. The table depends on the bundle, the weights of
// the system's distance, the skip and the number of ranks kept, so it is built for those at
// setup, in parallel (TBB), and never stored in the bundle file.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "framework/bundle/bundle_query.h"

namespace bboe {

class RankTable {
 public:
  static constexpr int kRadiusBins = 20;   // log-spaced over [kMinRadius, kMaxRadius]
  static constexpr int kBearingBins = 24;
  static constexpr int kYawBins = 12;
  static constexpr double kMinRadius = 0.02;
  static constexpr double kMaxRadius = 20.0;

  // Tables exist for bundles whose state is a pose only (every edge near every node).
  static bool supports(const EdgeBundle& bundle) { return bundle.forwardRankIndex() != nullptr; }

  // Ranks 0, skip, 2 skip, ... below |bundle|, at most `max_ranks` of them, per cell.
  RankTable(const BundleQuery& query, EdgeDirection direction, std::size_t skip, std::size_t max_ranks);
  // A table read back from a file (sharedRankTable's cache): entries cell after cell.
  RankTable(std::size_t skip, std::size_t per_cell, std::vector<std::uint32_t> entries)
      : skip_(skip), per_cell_(per_cell), entries_(std::move(entries)) {}
  const std::vector<std::uint32_t>& entries() const { return entries_; }

  // The precomputed skip ranks for a target at `local_target` (in the node's frame, angles
  // wrapped), best first.
  std::span<const std::uint32_t> lookup(const State& local_target) const;

  // Ranks 0, skip, 2 skip, ... below `edges`, at most `max_ranks`: the entries of one cell.
  static std::size_t ranksPerCell(std::size_t edges, std::size_t skip, std::size_t max_ranks);
  std::size_t skip() const { return skip_; }
  std::size_t ranksPerCell() const { return per_cell_; }
  std::size_t memoryBytes() const { return entries_.capacity() * sizeof(std::uint32_t); }
  static int cellCount() { return kRadiusBins * kBearingBins * kYawBins; }
  // The cell of a frame-local target, and the target at a cell's centre.
  static int cellOf(double x, double y, double yaw);
  static State cellCentre(int cell);

 private:

  std::size_t skip_;
  std::size_t per_cell_;
  std::vector<std::uint32_t> entries_;  // cell after cell
};

// The process's tables, built once per bundle content, direction, skip and rank count
// (thread-safe). The key hashes the columns the ranking reads and the distance weights, so a
// bundle reloaded at the same address is never served another's table. Built tables are also
// kept in the bundle cache folder (default_bundle.h) as "rank-table-<key>.bin" (written
// atomically, checksummed; a damaged or foreign file is rebuilt), so later processes only
// read them.
std::shared_ptr<const RankTable> sharedRankTable(const BundleQuery& query, EdgeDirection direction, std::size_t skip,
                                                 std::size_t max_ranks);

}  // namespace bboe
