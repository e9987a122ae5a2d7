#pragma once
// `bboe merge DIR`: the shard databases DIR/shards/*.db of one manifest into DIR/results.db,
// run ids renumbered, each trial once (by its run key), so merging again adds nothing new.

#include <cstddef>
#include <string>
#include <vector>

namespace bboe {

struct ShardState {
  int index = 0;
  std::size_t planned = 0;   // the shard's trials
  std::size_t finished = 0;  // recorded in its database
  std::size_t crashed = 0;   // of those, trials whose planner threw or whose process failed
};

struct MergeReport {
  int shard_count = 0;
  std::vector<int> missing;          // shard indices with no database
  std::vector<ShardState> shards;    // the databases found, by index
  std::size_t runs = 0;              // in DIR/results.db after the merge
  std::size_t added = 0;             // by this merge
  bool complete() const;             // every shard present and finished
};

// Throws InputError(shard database, "manifest") for shards of different manifests (or of a
// manifest other than DIR/results.db's), InputError(DIR, "shards") when there are none.
MergeReport mergeShards(const std::string& dir);

}  // namespace bboe
