#pragma once

#include <exception>
#include <thread>
#include <vector>

#include "framework/log_observer.h"
#include "framework/row_batch_queue.h"

namespace iac {

/// Gives a logger's rows to other observers on a thread of its own, so that their work (a
/// CsvLogWriter's formatting, a running summary) leaves the simulation's thread: OnRow only
/// copies the row into a RowBatchQueue (no allocation), and the thread calls each
/// observer's OnRow with it, in order, row after row, exactly as if they were attached to
/// the logger themselves.
///
/// Memory is bounded (kQueueBatches batches of about kBatchBytes) and OnRow waits only when
/// the thread is that far behind. The observers are not owned; they must outlive this
/// object, and must not be read (a summary, a CSV's Commit) before Finish(). Anything they
/// share with the simulation's thread while rows come must be thread-safe (as
/// CsvLogWriter::failed() is).
class LogObserverThread : public LogObserver {
 public:
  /// Bytes of rows per queued batch, and the number of batches.
  static constexpr std::size_t kBatchBytes = 256 * 1024;
  static constexpr int kQueueBatches = 4;

  /// Starts the thread for rows of `num_columns` values; throws std::invalid_argument if
  /// num_columns < 0 or an observer is null.
  LogObserverThread(int num_columns, std::vector<LogObserver*> observers);
  /// Finishes (a failure of an observer is dropped here; call Finish() to see it).
  ~LogObserverThread() override;
  LogObserverThread(const LogObserverThread&) = delete;
  LogObserverThread& operator=(const LogObserverThread&) = delete;

  /// Queues the row; throws std::invalid_argument unless it has num_columns values, and
  /// std::logic_error after Finish().
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override;
  /// Waits until every row has been given to every observer and stops the thread; then
  /// rethrows the first exception an observer threw (the rows after it were not given).
  /// Call after the last row; later calls do nothing.
  void Finish();

 private:
  /// The thread's loop: each queued row to each observer, until the queue is closed.
  void Deliver();
  /// Closes the queue and joins the thread, if it runs.
  void Stop();

  std::vector<LogObserver*> observers_;
  RowBatchQueue queue_;
  std::exception_ptr failure_;  ///< the thread's until it is joined
  std::thread thread_;
};

}  // namespace iac
