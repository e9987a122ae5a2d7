#include "experiments/sweep_progress.h"

#include <fmt/format.h>
#include <unistd.h>

namespace bboe {
namespace {

std::string durationText(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

}  // namespace

SweepProgress::SweepProgress(std::FILE* out, std::size_t total, std::size_t done, std::size_t solved)
    : out_(out),
      terminal_(isatty(fileno(out)) == 1),
      total_(total),
      done_(done),
      solved_(solved),
      done_at_start_(done),
      start_(std::chrono::steady_clock::now()) {
  if (done > 0) fmt::print(out_, "resuming: {} of {} trials already done\n", done, total);
}

std::string SweepProgress::summary() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t done_now = done_ - done_at_start_;
  const std::string eta = done_now == 0 ? "?" : durationText(elapsed / static_cast<double>(done_now) * static_cast<double>(total_ - done_));
  const double success = done_ == 0 ? 0.0 : 100.0 * static_cast<double>(solved_) / static_cast<double>(done_);
  return fmt::format("{}/{} trials, {} solved ({:.0f} %), ETA {}", done_, total_, solved_, success, eta);
}

void SweepProgress::trialFinished(const TrialOutcome& outcome) {
  ++done_;
  if (outcome.solved) ++solved_;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done_ / std::max<std::size_t>(total_, 1));
    fmt::print(out_, "\r[{}{}] {}\033[K", std::string(filled, '#'), std::string(kWidth - filled, '.'), summary());
  } else {
    fmt::print(out_, "{}: {} in {:.3f} s ({}) | {}\n", outcome.spec.key, outcome.solved ? "solved" : "unsolved", outcome.wall_time_s,
               outcome.verdict, summary());
  }
  std::fflush(out_);
}

void SweepProgress::finish() {
  if (terminal_) fmt::print(out_, "\n");
  fmt::print(out_, "done: {}\n", summary());
  std::fflush(out_);
}

}  // namespace bboe
