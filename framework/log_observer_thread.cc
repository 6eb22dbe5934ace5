#include "framework/log_observer_thread.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace iac {

namespace {

/// Rows of `num_columns` values (and t) that fit in LogObserverThread::kBatchBytes.
int RowsPerBatch(int num_columns) {
  const std::size_t row_bytes = sizeof(double) * (static_cast<std::size_t>(num_columns) + 1);
  return static_cast<int>(std::max<std::size_t>(1, LogObserverThread::kBatchBytes / row_bytes));
}

/// `num_columns`, checked.
int CheckedColumns(int num_columns, const std::vector<LogObserver*>& observers) {
  if (num_columns < 0) {
    throw std::invalid_argument("LogObserverThread: " + std::to_string(num_columns) +
                                " columns; expected at least 0");
  }
  if (std::find(observers.begin(), observers.end(), nullptr) != observers.end()) {
    throw std::invalid_argument("LogObserverThread: an observer is null");
  }
  return num_columns;
}

}  // namespace

LogObserverThread::LogObserverThread(int num_columns, std::vector<LogObserver*> observers)
    : observers_(std::move(observers)),
      queue_(CheckedColumns(num_columns, observers_), RowsPerBatch(std::max(num_columns, 0)),
             kQueueBatches),
      thread_(&LogObserverThread::Deliver, this) {}

LogObserverThread::~LogObserverThread() { Stop(); }

void LogObserverThread::OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (!thread_.joinable()) {
    throw std::logic_error("LogObserverThread: a row after Finish() (no thread takes it)");
  }
  if (values.size() != queue_.width()) {
    throw std::invalid_argument("LogObserverThread: a row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(queue_.width()) + " columns");
  }
  queue_.Push(t, values);
}

void LogObserverThread::Finish() {
  if (!thread_.joinable()) return;
  Stop();
  if (failure_) std::rethrow_exception(failure_);
}

void LogObserverThread::Stop() {
  if (!thread_.joinable()) return;
  queue_.Close();
  thread_.join();
}

void LogObserverThread::Deliver() {
  const int width = queue_.width();
  while (const RowBatchQueue::Batch* batch = queue_.Take()) {
    for (int r = 0; r < batch->num_rows && !failure_; ++r) {
      const double* row = batch->cells.data() + static_cast<std::size_t>(r) * (width + 1);
      const Eigen::Map<const Eigen::VectorXd> values(row + 1, width);
      try {
        for (LogObserver* observer : observers_) observer->OnRow(row[0], values);
      } catch (...) {
        failure_ = std::current_exception();
      }
    }
    queue_.Release();
  }
}

}  // namespace iac
