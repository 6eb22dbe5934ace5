#include "cli/sweep_progress.h"

#include <cmath>
#include <ostream>

namespace iac::cli {

namespace {

/// "45 s", "3 min 20 s", "2 h 5 min".
std::string Duration(double seconds) {
  const long long s = std::llround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

}  // namespace

SweepProgress::SweepProgress(std::string name, int total, int done, int failed, int diverged,
                             std::ostream& out, bool terminal)
    : name_(std::move(name)),
      total_(total),
      done_(done),
      failed_(failed),
      diverged_(diverged),
      out_(out),
      terminal_(terminal) {}

std::string SweepProgress::Line() const {
  std::string line = "sweep " + name_ + ": " + std::to_string(done_) + "/" +
                     std::to_string(total_) + " done, " + std::to_string(failed_) + " failed, " +
                     std::to_string(diverged_) + " diverged";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (ran_ > 0 && done_ < total_) {
    line += ", ETA " + Duration(elapsed / ran_ * (total_ - done_));
  } else if (done_ == total_) {
    line += " in " + Duration(elapsed);
  }
  return line;
}

void SweepProgress::Print() {
  last_print_ = std::chrono::steady_clock::now();
  if (terminal_) {
    out_ << "\r" << Line() << "\033[K" << std::flush;  // \033[K: clear the rest of the line
  } else {
    out_ << Line() << std::endl;
  }
}

void SweepProgress::Finished(const SweepRow& row) {
  ++done_;
  ++ran_;
  failed_ += row.status == SweepStatus::kFailed ? 1 : 0;
  diverged_ += row.status == SweepStatus::kDiverged ? 1 : 0;
  const auto since = std::chrono::steady_clock::now() - last_print_;
  if (terminal_ || since >= std::chrono::seconds(10)) Print();
}

void SweepProgress::Finish() {
  Print();
  if (terminal_) out_ << "\n" << std::flush;
}

}  // namespace iac::cli
