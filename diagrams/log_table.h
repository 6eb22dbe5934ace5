#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace iac {

class SignalLog;

/// A logged run as a table: named columns ("t" first), one row per sample. Read from an
/// experiment's CSV, or made from a SignalLog, so that summaries are computed the same way
/// from either.
class LogTable {
 public:
  LogTable(std::vector<std::string> names, std::vector<std::vector<double>> rows);
  /// The table of a SignalLog whose columns are `names` (without "t").
  static LogTable FromLog(const SignalLog& log, const std::vector<std::string>& names);
  /// Reads a CSV written by SignalLog::WriteCsv; throws naming the file and line.
  static LogTable ReadCsv(const std::string& path);

  int num_rows() const { return static_cast<int>(rows_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& name) const;
  /// Index of a column; throws naming it if absent.
  int index(const std::string& name) const;
  double at(int row, int column) const { return rows_[row][column]; }
  double at(int row, const std::string& name) const { return rows_[row][index(name)]; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace iac
