#pragma once

#include <string>
#include <vector>

namespace iac {

/// A logged run as a table: named columns ("t" first), one row per sample, stored row by
/// row in one array. Read from an experiment's CSV (CsvLogWriter's format).
class LogTable {
 public:
  /// `values` holds the rows one after another, names.size() values each.
  LogTable(std::vector<std::string> names, std::vector<double> values);
  /// Reads a CSV of a header line and rows of numbers (any text strtod reads exactly:
  /// CsvLogWriter's shortest round-trip digits, or 17 significant digits); throws naming
  /// the file and line for a bad number or a row of the wrong length.
  static LogTable ReadCsv(const std::string& path);

  int num_rows() const { return num_rows_; }
  int num_columns() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& name) const;
  /// Index of a column; throws naming it if absent.
  int index(const std::string& name) const;
  /// Row k's values, num_columns() of them.
  const double* row(int k) const { return values_.data() + static_cast<size_t>(k) * names_.size(); }
  double at(int row, int column) const { return this->row(row)[column]; }
  double at(int row, const std::string& name) const { return this->row(row)[index(name)]; }

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
  int num_rows_;
};

}  // namespace iac
