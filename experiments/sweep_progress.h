#pragma once
// What a sweep shows while it runs: on a terminal one redrawn line with a bar, the counts, the
// success so far and an ETA; otherwise (a log file, a pipe, CI) one plain line per trial.

#include <chrono>
#include <cstdio>
#include <string>

#include "experiments/trial_runner.h"

namespace bboe {

class SweepProgress {
 public:
  // `done` and `solved` count trials finished by earlier, interrupted runs of the same sweep.
  SweepProgress(std::FILE* out, std::size_t total, std::size_t done, std::size_t solved);
  void trialFinished(const TrialOutcome& outcome);
  void finish();

 private:
  std::string summary() const;

  std::FILE* out_;
  bool terminal_;
  std::size_t total_;
  std::size_t done_;
  std::size_t solved_;
  std::size_t done_at_start_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bboe
