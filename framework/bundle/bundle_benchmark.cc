// Bundle microbenchmarks. Goals (measured, never asserted): 10 000 edges generated < 1 s,
// a 1 000 000-edge file loaded < 1 s, distances over 10 000 edges < 20 us.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/bundle_query.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/bundle/edge_propagator.h"
#include "framework/bundle/rank_table.h"
#include "framework/core/random.h"

namespace bboe {
namespace {

const std::string& systemName(const benchmark::State& state) {
  return testing::builtinSystemNames()[static_cast<std::size_t>(state.range(0))];
}

// One run per registered system, so a new system is benched without an edit here.
void everySystem(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < testing::builtinSystemNames().size(); ++i) b->Arg(static_cast<std::int64_t>(i));
}

// One 10 000-edge bundle per system, generated once for all benchmarks.
const EdgeBundle& bundleOf(const std::string& name) {
  static std::map<std::string, EdgeBundle> bundles;
  auto it = bundles.find(name);
  if (it == bundles.end()) {
    it = bundles.emplace(name, generateBundle(*testing::builtinSystem(name), {10000, 1})).first;
  }
  return it->second;
}

// A tree state at a random pose with the non-pose part of a random edge's start.
State randomState(const System& system, SplitMix64& rng) {
  const EdgeBundle& bundle = bundleOf(system.name());
  const Pose pose{rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0), rng.uniform(-3.0, 3.0)};
  return system.transform(bundle.startState(rng.next() % bundle.size()), pose);
}

void BM_Generate10k(benchmark::State& state) {
  const auto system = testing::builtinSystem(systemName(state));
  for (auto _ : state) benchmark::DoNotOptimize(generateBundleColumns(*system, {10000, 1}));
  state.SetItemsProcessed(state.iterations() * 10000);
  state.SetLabel(systemName(state));
}
BENCHMARK(BM_Generate10k)->Apply(everySystem)->Unit(benchmark::kMillisecond);

void BM_LoadDiffDrive(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const auto edges = static_cast<std::size_t>(state.range(0));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("bboe_benchmark_" + std::to_string(edges) + ".bboe")).string();
  saveBundle(generateBundle(*system, {edges, 1}), path);
  for (auto _ : state) benchmark::DoNotOptimize(loadBundle(path, *system));
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadDiffDrive)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_NearQuery(benchmark::State& state) {
  const auto system = testing::builtinSystem(systemName(state));
  const BundleQuery query(bundleOf(system->name()), *system);
  BundleQueryWorkspace ws;
  SplitMix64 rng(2);
  std::size_t found = 0;
  for (auto _ : state) {
    query.nearEdges(randomState(*system, rng), 0.1, EdgeDirection::kForward, ws);
    found += ws.near.size();
  }
  state.counters["near_edges"] = static_cast<double>(found) / static_cast<double>(state.iterations());
  state.SetLabel(systemName(state));
}
BENCHMARK(BM_NearQuery)->Apply(everySystem);

// rankNearEdges (near query + distances) then the best edge (lazy) or a full sort.
template <bool kFullSort>
void BM_RankNear(benchmark::State& state) {
  const auto system = testing::builtinSystem(systemName(state));
  const BundleQuery query(bundleOf(system->name()), *system);
  BundleQueryWorkspace ws;
  SplitMix64 rng(3);
  const State x = randomState(*system, rng);
  const State target = randomState(*system, rng);
  for (auto _ : state) {
    RankedEdges& ranked = query.rankNearEdges(x, target, 0.1, EdgeDirection::kForward, ws);
    if (kFullSort) ranked.sortAll();
    benchmark::DoNotOptimize(ranked.rank(0));
  }
  state.counters["near_edges"] = static_cast<double>(ws.ranked.size());
  state.SetLabel(systemName(state));
}
BENCHMARK(BM_RankNear<false>)->Name("BM_RankNearBestLazy")->Apply(everySystem);
BENCHMARK(BM_RankNear<true>)->Name("BM_RankNearFullSort")->Apply(everySystem);

// Distances to a target over all 10 000 diff_drive edges, with the ranking keys and rank 0
// built in the same pass (BundleQuery::rankNearEdges).
void BM_DistancesAndKeys(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const BundleQuery query(bundleOf("diff_drive"), *system);
  BundleQueryWorkspace ws;
  const State x = State::Zero(3);
  State target(3);
  target << 1.0, 0.5, 0.3;
  for (auto _ : state) benchmark::DoNotOptimize(query.rankNearEdges(x, target, 0.0, EdgeDirection::kForward, ws));
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_DistancesAndKeys);

// diff_drive bundles of 10k, 100k and 1M edges, generated once.
const EdgeBundle& diffDriveBundle(std::size_t edges) {
  static std::map<std::size_t, EdgeBundle> bundles;
  auto it = bundles.find(edges);
  if (it == bundles.end()) it = bundles.emplace(edges, generateBundle(*testing::builtinSystem("diff_drive"), {edges, 1})).first;
  return it->second;
}

// One exact beta_biased query as bboe asks it: rank 0 alone (the common case), rank 0 then
// rank N, or rank 0 and every skip rank for M = 20 (a wall in front of the target), over random node-target
// pairs a few metres apart.
enum class AskedRanks { kRankZero, kFirstSkip, kAllSkips };
template <AskedRanks kAsked>
void BM_BiasedQuery(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle& bundle = diffDriveBundle(static_cast<std::size_t>(state.range(0)));
  const BundleQuery query(bundle, *system);
  BundleQueryWorkspace ws;
  SplitMix64 rng(8);
  std::vector<std::pair<State, State>> pairs;
  for (int i = 0; i < 256; ++i) {
    State x(3), target(3);
    x << rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0), rng.uniform(-3.1, 3.1);
    target << x[0] + rng.uniform(-2.0, 2.0), x[1] + rng.uniform(-2.0, 2.0), rng.uniform(-3.1, 3.1);
    pairs.emplace_back(x, target);
  }
  constexpr std::size_t kM = 20;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, target] = pairs[i++ % pairs.size()];
    query.beginRanking(x, target, 0.0, EdgeDirection::kForward, ws);
    benchmark::DoNotOptimize(query.rank(0, ws));
    const std::size_t skip = bundle.size() / kM;
    // The stride as beta_biased passes it, so that the first skip rank gathers them all.
    if (kAsked == AskedRanks::kFirstSkip) benchmark::DoNotOptimize(query.rank(skip, ws, skip));
    if (kAsked == AskedRanks::kAllSkips) {
      for (std::size_t k = skip; k < bundle.size(); k += skip) benchmark::DoNotOptimize(query.rank(k, ws, skip));
    }
  }
  state.counters["bytes_per_edge"] = static_cast<double>(bundle.memoryBytes()) / static_cast<double>(bundle.size());
}
BENCHMARK(BM_BiasedQuery<AskedRanks::kRankZero>)->Name("BM_BiasedQueryRankZero")->Arg(10000)->Arg(100000)->Arg(1000000);
// Rank 0 failed and rank N succeeded: the common failure path of an expansion.
BENCHMARK(BM_BiasedQuery<AskedRanks::kFirstSkip>)->Name("BM_BiasedQueryFirstSkipM20")->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BiasedQuery<AskedRanks::kAllSkips>)->Name("BM_BiasedQueryAllRanksM20")->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

// Building the two rank-0 indexes (forward and backward) of a bundle.
void BM_PoseRankIndexBuild(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle& bundle = diffDriveBundle(static_cast<std::size_t>(state.range(0)));
  const double* ends[3] = {bundle.endColumn(0), bundle.endColumn(1), bundle.endColumn(2)};
  for (auto _ : state) {
    for (int direction = 0; direction < 2; ++direction) benchmark::DoNotOptimize(PoseRankIndex(ends, bundle.size(), system->distanceWeights().data()));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(bundle.size()));
}
BENCHMARK(BM_PoseRankIndexBuild)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// One rank-table lookup, and the table's rank error: the exact rank of the edge it gives as
// best, over the same random node-target pairs (M = 20).
void BM_RankTableLookup(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle& bundle = diffDriveBundle(static_cast<std::size_t>(state.range(0)));
  const BundleQuery query(bundle, *system);
  const std::shared_ptr<const RankTable> table = sharedRankTable(query, EdgeDirection::kForward, bundle.size() / 20, 64);
  SplitMix64 rng(8);
  std::vector<State> targets;
  for (int i = 0; i < 256; ++i) {
    State target(3);
    target << rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-3.1, 3.1);
    targets.push_back(target);
  }
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(table->lookup(targets[i++ % targets.size()]));
  // Rank error, outside the timed loop: position of the table's best in the exact ranking.
  BundleQueryWorkspace ws;
  std::vector<double> ranks;
  for (const State& target : targets) {
    query.rankNearEdges(State::Zero(3), target, 0.0, EdgeDirection::kForward, ws).sortAll();
    const std::uint32_t best = table->lookup(target)[0];
    for (std::size_t k = 0; k < ws.ranked.size(); ++k) {
      if (ws.ranked.rank(k).edge == best) {
        ranks.push_back(static_cast<double>(k));
        break;
      }
    }
  }
  std::sort(ranks.begin(), ranks.end());
  state.counters["median_rank_of_best"] = ranks[ranks.size() / 2];
  state.counters["median_rank_per_mille"] = 1000.0 * ranks[ranks.size() / 2] / static_cast<double>(bundle.size());
  state.counters["table_MB"] = static_cast<double>(2 * table->memoryBytes()) / 1e6;
}
BENCHMARK(BM_RankTableLookup)->Arg(10000)->Arg(100000)->Arg(1000000);

// Building both directions' tables for M = 20 (what bboe_table's setup does).
void BM_RankTableBuild(benchmark::State& state) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle& bundle = diffDriveBundle(static_cast<std::size_t>(state.range(0)));
  const BundleQuery query(bundle, *system);
  for (auto _ : state) {
    for (EdgeDirection d : {EdgeDirection::kForward, EdgeDirection::kBackward}) benchmark::DoNotOptimize(RankTable(query, d, bundle.size() / 20, 64));
  }
}
BENCHMARK(BM_RankTableBuild)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

// One edge applied in a cluttered world: placed float check (diff_drive) or re-integration.
void BM_ExtendInClutter(benchmark::State& state) {
  const auto system = testing::builtinSystem(systemName(state));
  const EdgeBundle& bundle = bundleOf(system->name());
  const World world = testing::clutteredWorldFor(*system, 150, 99);
  const EdgePropagator propagator(*system, bundle, world);
  ValidityWorkspace ws;
  SplitMix64 rng(4);
  for (auto _ : state) {
    const std::size_t edge = rng.next() % bundle.size();
    benchmark::DoNotOptimize(propagator.extend(edge, randomState(*system, rng), ws));
  }
  state.SetLabel(systemName(state));
}
BENCHMARK(BM_ExtendInClutter)->Apply(everySystem);

}  // namespace
}  // namespace bboe
