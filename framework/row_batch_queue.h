#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include <Eigen/Core>

namespace iac {

/// Hands logged rows (t, values) from one producer thread (the simulation) to one consumer
/// thread (a CSV formatter) in batches, with bounded memory and no allocation after
/// construction.
///
/// The queue owns `num_batches` batches of `rows_per_batch` rows, used in turn as a ring:
/// Push() copies a row into the batch being filled and hands the batch over when it is
/// full; Take() gives the consumer the oldest full batch and Release() returns it. The
/// producer waits only when every batch is full and not yet released, so the consumer is
/// never more than num_batches * rows_per_batch rows behind. Close() hands over the partial
/// batch; after it Take() returns the batches left, then nullptr.
class RowBatchQueue {
 public:
  /// Rows of (t, v_1, ..., v_width), row after row.
  struct Batch {
    std::vector<double> cells;
    int num_rows = 0;
  };

  /// Throws std::invalid_argument unless width >= 0, rows_per_batch >= 1, num_batches >= 1.
  RowBatchQueue(int width, int rows_per_batch, int num_batches);

  int width() const { return width_; }

  /// Producer: appends the row; waits while every batch is in the consumer's hands. The
  /// caller checks values.size() == width().
  void Push(double t, const Eigen::Ref<const Eigen::VectorXd>& values);
  /// Producer: hands over the partial batch and ends the stream. Call once, after the last
  /// Push().
  void Close();

  /// Consumer: waits for the oldest full batch; nullptr once the queue is closed and every
  /// batch has been taken. Release() it before the next Take().
  const Batch* Take();
  /// Consumer: gives the batch from Take() back to the producer.
  void Release();

 private:
  /// Hands the batch being filled to the consumer.
  void HandOver();

  int width_;
  int rows_per_batch_;
  std::vector<Batch> batches_;
  std::mutex mutex_;
  std::condition_variable batch_full_;
  std::condition_variable batch_free_;
  std::uint64_t handed_over_ = 0;  ///< batches handed to the consumer (guarded by mutex_)
  std::uint64_t released_ = 0;     ///< batches the consumer gave back (guarded by mutex_)
  bool closed_ = false;            ///< guarded by mutex_
  Batch* filling_;                 ///< the producer's batch: batches_[handed_over_ % size]
};

}  // namespace iac
