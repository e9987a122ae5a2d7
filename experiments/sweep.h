#pragma once
// `bboe sweep`: runs every unfinished trial of a manifest in parallel (TBB, as many threads as
// the global --threads allows) into DIR/results.db and DIR/solutions/. Rerunning the same
// command after an interruption runs only what is missing.

#include <cstdio>
#include <string>

#include "experiments/manifest.h"

namespace bboe {

class SystemRegistry;

struct SweepSummary {
  std::size_t total = 0;    // the manifest's trials
  std::size_t ran = 0;      // run by this call
  std::size_t solved = 0;   // over all trials in the database
};

SweepSummary runSweep(const Manifest& manifest, const std::string& out_dir, const SystemRegistry& systems, std::FILE* progress);

}  // namespace bboe
