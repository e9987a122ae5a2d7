#include "experiments/slurm_job.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "framework/core/directories.h"
#include "framework/core/input_error.h"
#include "framework/solution/solution.h"

namespace bboe {

namespace {

namespace fs = std::filesystem;

// Single quotes for the shell: every path is passed through one.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string header(const SlurmJobOptions& o, const std::string& job_name, const std::string& log) {
  std::string text = fmt::format("#!/bin/bash\n#SBATCH --job-name={}\n#SBATCH --output={}\n", job_name, log);
  if (!o.partition.empty()) text += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (!o.time_limit.empty()) text += fmt::format("#SBATCH --time={}\n", o.time_limit);
  return text;
}

// Runs a command and returns what it printed; throws when it fails.
std::string run(const std::string& command) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get()) != nullptr) output += buffer.data();
  const int status = pclose(pipe.release());
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  if (status != 0) throw std::runtime_error(fmt::format("{} failed: {}", command, output));
  return output;
}

// " --plugin 'A.so' --plugin 'B.so'": the tasks load the plug-ins the submitting bboe loaded.
std::string pluginOptions(const SlurmJobOptions& o) {
  std::string text;
  for (const std::string& plugin : o.plugins) text += " --plugin " + quoted(plugin);
  return text;
}

// `sbatch --parsable` prints "jobid" or "jobid;cluster".
std::string jobId(const std::string& parsable) { return parsable.substr(0, parsable.find(';')); }

}  // namespace

std::string sweepArrayScript(const SlurmJobOptions& o) {
  const std::string array = o.only.empty() ? fmt::format("0-{}", o.shards - 1) : fmt::format("{}", fmt::join(o.only, ","));
  std::string text = header(o, "bboe-" + o.name, (fs::path(o.out) / "slurm" / "shard-%a.out").string());
  text += fmt::format("#SBATCH --array={}\n#SBATCH --cpus-per-task={}\n", array, o.cpus_per_task);
  text += "# One shard per task; a rerun of a task resumes its shard's database.\n";
  text += fmt::format("exec {}{} --threads \"${{SLURM_CPUS_PER_TASK:-1}}\" sweep {} --out {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{}\"\n",
                      quoted(o.bboe), pluginOptions(o), quoted(o.manifest), quoted(o.out), o.shards);
  return text;
}

std::string mergeScript(const SlurmJobOptions& o) {
  std::string text = header(o, "bboe-" + o.name + "-merge", (fs::path(o.out) / "slurm" / "merge.out").string());
  text += fmt::format("exec {}{} merge {}\n", quoted(o.bboe), pluginOptions(o), quoted(o.out));
  return text;
}

std::vector<int> parseShardList(const std::string& text, int shards, const std::string& source) {
  std::vector<int> list;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    int value = -1;
    const char* begin = text.data() + start;
    const char* end = text.data() + comma;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end || value < 0 || value >= shards) {
      throw InputError(source, "--only", fmt::format("expected shard indices 0..{} separated by commas, got '{}'", shards - 1, text));
    }
    list.push_back(value);
    start = comma + 1;
  }
  return list;
}

SubmittedJobs writeSlurmJobs(const SlurmJobOptions& o, bool submit) {
  const fs::path dir = fs::path(o.out) / "slurm";
  createDirectories(dir);
  const fs::path sweep = dir / "sweep.sbatch";
  const fs::path merge = dir / "merge.sbatch";
  writeFileAtomically(sweep.string(), sweepArrayScript(o));
  writeFileAtomically(merge.string(), mergeScript(o));
  SubmittedJobs jobs;
  if (!submit) return jobs;
  jobs.array_job = jobId(run("sbatch --parsable " + quoted(sweep.string())));
  jobs.merge_job = jobId(run(fmt::format("sbatch --parsable --dependency=afterok:{} {}", jobs.array_job, quoted(merge.string()))));
  return jobs;
}

}  // namespace bboe
