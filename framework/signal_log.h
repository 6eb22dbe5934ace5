#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/block_scratch.h"

namespace iac {

/// Samples of a vector signal: times and one row of values per sample. Storage grows by
/// doubling; reserve the expected number of rows to keep a simulation allocation-free.
class SignalLog : public BlockScratch {
 public:
  explicit SignalLog(int num_columns) : num_columns_(num_columns) {}

  int num_columns() const { return num_columns_; }
  int num_samples() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  /// Sample k's value of column c.
  double value(int k, int c) const { return values_[static_cast<size_t>(k) * num_columns_ + c]; }
  /// Column c over all samples.
  Eigen::VectorXd column(int c) const;

  void Reserve(int num_samples);
  void Append(double t, const Eigen::VectorXd& row);
  void Clear();
  /// CSV: header "t,<names...>", then one line per sample with 17 significant digits.
  void WriteCsv(std::ostream& out, const std::vector<std::string>& column_names) const;

 private:
  int num_columns_;
  std::vector<double> times_;
  std::vector<double> values_;
};

}  // namespace iac
