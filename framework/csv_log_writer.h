#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "framework/atomic_file_writer.h"
#include "framework/log_observer.h"

namespace iac {

/// Streams a SignalLogger's rows to a CSV file as the run goes: the header "t,<names>",
/// then one line per row, every number written by AppendNumber (the shortest text that
/// reads back as exactly the logged double). The file is an AtomicFileWriter: it appears
/// under its name, complete, only at Commit(); until then it is PATH.partial-<pid>-<k>.
/// Each row is formatted into one reused string, so logging allocates nothing per row, and
/// the data is synced to disk every kSyncBytes as it goes, so Commit() waits only for the
/// last of it.
///
/// Formatting is most of a row's cost: give the rows through a LogObserverThread to take it
/// off the simulation's thread (Finish() that thread before Commit()).
///
/// A write error does not throw from OnRow (inside a simulation step): failed() says so at
/// once, from any thread, and Commit() throws it naming the file.
class CsvLogWriter : public LogObserver {
 public:
  /// AtomicFileWriter's sync_bytes for the CSV.
  static constexpr std::size_t kSyncBytes = 1024 * 1024;

  /// Creates the temporary file and writes the header; throws std::runtime_error naming
  /// `path` if it cannot be created.
  CsvLogWriter(const std::string& path, const std::vector<std::string>& column_names,
               std::size_t buffer_bytes = AtomicFileWriter::kDefaultBufferBytes);

  /// Appends the line "t,v_1,...,v_n"; throws std::invalid_argument if the row does not
  /// have one value per column (misuse, not I/O).
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override;
  /// Completes the file under its name (AtomicFileWriter::Commit). Call once, after the
  /// last row.
  void Commit() { file_.Commit(); }

  const std::string& path() const { return file_.path(); }
  const std::string& temporary_path() const { return file_.temporary_path(); }
  /// True once a write has failed; safe to call while another thread gives the rows.
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  /// The first I/O error (e.g. "write: File too large"); read it once failed() is true.
  const std::string& error() const { return file_.error(); }

 private:
  AtomicFileWriter file_;
  int num_columns_;
  std::string line_;
  std::atomic<bool> failed_{false};
};

}  // namespace iac
