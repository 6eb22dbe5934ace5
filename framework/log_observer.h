#pragma once

#include <Eigen/Core>

namespace iac {

/// Receives a SignalLogger's rows as they are logged (SignalLogger::AddObserver): a CSV
/// writer (CsvLogWriter), a running summary, a test's recorder. OnRow is called from inside
/// a simulation step: it must not allocate per row, and it must not throw for an I/O error
/// (keep the error and report it when the run is over, as CsvLogWriter does).
class LogObserver {
 public:
  virtual ~LogObserver() = default;
  /// One row: the time t (s) and the logged values, in the logger's column order.
  virtual void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) = 0;
};

}  // namespace iac
