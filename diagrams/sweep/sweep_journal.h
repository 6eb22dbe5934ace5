#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "diagrams/sweep/sweep_row.h"

namespace iac {

/// The durable record of a sweep's finished runs, DIR/journal.csv, from which the table is
/// made and a sweep resumed:
///
///   # iac sweep journal 1, fingerprint 0123456789abcdef
///   wall_time_s,<the table's header>
///   0.73,<the row of a finished run>            one line per finished run, as it finished
///
/// Each row is appended with one write(2) and synced (fdatasync) before Append returns, so
/// a sweep killed at any moment keeps every run that finished. Killed mid-write, the file
/// ends in a partial line (without its newline): opening it to resume drops that line, and
/// its run runs again. A run is never recorded twice: a resumed sweep runs only what the
/// journal lacks. Memory is a few bytes per run (the rows stay on disk).
class SweepJournal {
 public:
  /// Opens `path` for the sweep with `fingerprint` (SweepPlan::fingerprint), table header
  /// `header` and `run_count` runs. Without `resume` the file must not exist: it is created
  /// with its two header lines. With `resume` an existing file is read (its fingerprint and
  /// header must match; a partial last line is cut off) and a missing one created. Throws
  /// std::invalid_argument for a journal that exists without `resume` or belongs to another
  /// sweep, std::runtime_error naming the file and line for I/O errors and corrupt lines.
  SweepJournal(std::string path, std::uint64_t fingerprint, std::string header, int run_count,
               bool resume);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  const std::string& path() const { return path_; }
  bool finished(int index) const { return lines_[index].offset >= 0; }
  int finished_count() const { return finished_; }
  /// How many finished runs have `status`.
  int count(SweepStatus status) const;

  /// Records a finished run (not an interrupted one) durably; throws std::runtime_error
  /// naming the file if it cannot.
  void Append(const SweepRow& row);

  /// Writes the table (header, then every run's row by index) to `table_path` and the wall
  /// times (`index,wall_time_s`) to `times_path`, each under a temporary name renamed when
  /// complete. Every run must have finished.
  void WriteTable(const std::string& table_path, const std::string& times_path) const;

 private:
  struct Line {
    long long offset = -1;  // of the row in the file; -1: not finished
    int length = 0;         // without the newline
    SweepStatus status = SweepStatus::kOk;
  };

  std::string FirstLine() const;
  void Create();
  void Load();
  void Record(const std::string& row, long long offset, int line_number);
  void WriteAll(const std::string& text);

  std::string path_;
  std::uint64_t fingerprint_;
  std::string header_;  // "wall_time_s," + the table's header
  std::vector<Line> lines_;
  int finished_ = 0;
  long long size_ = 0;  // bytes in the file
  int fd_ = -1;
};

}  // namespace iac
