#pragma once
// `bboe slurm`: a manifest's sweep as a SLURM job array, one shard per task, and a merge job
// that runs once every task has succeeded. We write sbatch scripts; SLURM schedules.

#include <string>
#include <vector>

namespace bboe {

struct SlurmJobOptions {
  std::string bboe;        // absolute path of the bboe executable the tasks run
  std::vector<std::string> plugins;  // absolute paths the tasks load with --plugin
  std::string manifest;    // absolute
  std::string out;         // absolute results folder
  std::string name;        // the manifest's name, for the job name
  int shards = 1;
  std::vector<int> only;   // the shards to (re)submit; empty: all
  std::string partition;   // empty: the cluster's default
  std::string time_limit;  // HH:MM:SS per task; empty: the partition's default
  int cpus_per_task = 1;
};

// The job-array script: task $SLURM_ARRAY_TASK_ID runs
// `bboe --threads $SLURM_CPUS_PER_TASK sweep MANIFEST --out DIR --shard I/N`.
std::string sweepArrayScript(const SlurmJobOptions& options);
// The merge script: `bboe merge DIR`.
std::string mergeScript(const SlurmJobOptions& options);

// "3,7" -> {3, 7}, each in [0, shards); throws InputError(source, "--only") otherwise.
std::vector<int> parseShardList(const std::string& text, int shards, const std::string& source);

struct SubmittedJobs {
  std::string array_job;
  std::string merge_job;
};

// Writes both scripts into DIR/slurm/ and, when `submit`, submits them with sbatch (the merge
// with --dependency=afterok on the array). Throws std::runtime_error when sbatch fails.
SubmittedJobs writeSlurmJobs(const SlurmJobOptions& options, bool submit);

}  // namespace bboe
