#pragma once

#include <chrono>
#include <iosfwd>
#include <string>

#include "diagrams/sweep/sweep_row.h"

namespace iac::cli {

/// The progress line of `iac sweep` on stderr:
///
///   sweep payload: 17/52 done, 1 failed, 3 diverged, ETA 1 min 20 s
///
/// On a terminal it is rewritten in place after every run; otherwise a line is printed at
/// most every 10 s, and once at the end. The ETA is this session's wall time per finished
/// run (which counts the runs going at once) times the runs left.
class SweepProgress {
 public:
  /// `done`, `failed`, `diverged`: what the journal already holds (a resumed sweep).
  SweepProgress(std::string name, int total, int done, int failed, int diverged, std::ostream& out,
                bool terminal);

  /// Counts a finished run and prints the line when due.
  void Finished(const SweepRow& row);
  /// Prints the final line (and ends the terminal's line).
  void Finish();

 private:
  std::string Line() const;
  void Print();

  std::string name_;
  int total_, done_, failed_, diverged_;
  int ran_ = 0;  // in this session
  std::ostream& out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_print_ = start_;
};

}  // namespace iac::cli
