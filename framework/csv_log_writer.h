#pragma once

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
/// Each row is formatted into one reused string, so logging allocates nothing per row.
/// A write error does not throw from OnRow (inside a simulation step): file().failed()
/// says so at once, and Commit() throws it naming the file.
class CsvLogWriter : public LogObserver {
 public:
  /// Creates the temporary file and writes the header; throws std::runtime_error naming
  /// `path` if it cannot be created.
  CsvLogWriter(const std::string& path, const std::vector<std::string>& column_names,
               std::size_t buffer_bytes = AtomicFileWriter::kDefaultBufferBytes);

  /// Appends the line "t,v_1,...,v_n"; throws std::invalid_argument if the row does not
  /// have one value per column (misuse, not I/O).
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override;
  /// Completes the file under its name (AtomicFileWriter::Commit).
  void Commit() { file_.Commit(); }

  const AtomicFileWriter& file() const { return file_; }

 private:
  AtomicFileWriter file_;
  int num_columns_;
  std::string line_;
};

}  // namespace iac
