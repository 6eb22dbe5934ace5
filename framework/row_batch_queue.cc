#include "framework/row_batch_queue.h"

#include <stdexcept>
#include <string>

namespace iac {

RowBatchQueue::RowBatchQueue(int width, int rows_per_batch, int num_batches)
    : width_(width), rows_per_batch_(rows_per_batch) {
  if (width < 0 || rows_per_batch < 1 || num_batches < 1) {
    throw std::invalid_argument("RowBatchQueue: width " + std::to_string(width) +
                                ", rows_per_batch " + std::to_string(rows_per_batch) +
                                ", num_batches " + std::to_string(num_batches) +
                                ": expected width >= 0 and at least one row and one batch");
  }
  batches_.resize(static_cast<std::size_t>(num_batches));
  for (Batch& batch : batches_) {
    batch.cells.resize(static_cast<std::size_t>(rows_per_batch) * (width + 1));
  }
  filling_ = &batches_[0];
}

void RowBatchQueue::Push(double t, const Eigen::Ref<const Eigen::VectorXd>& values) {
  double* row =
      filling_->cells.data() + static_cast<std::size_t>(filling_->num_rows) * (width_ + 1);
  row[0] = t;
  Eigen::Map<Eigen::VectorXd>(row + 1, width_) = values;
  if (++filling_->num_rows == rows_per_batch_) HandOver();
}

void RowBatchQueue::Close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (filling_->num_rows > 0) ++handed_over_;
    closed_ = true;
  }
  batch_full_.notify_one();
}

void RowBatchQueue::HandOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++handed_over_;
  batch_full_.notify_one();
  const std::uint64_t size = batches_.size();
  batch_free_.wait(lock, [&] { return handed_over_ - released_ < size; });
  filling_ = &batches_[handed_over_ % size];
  filling_->num_rows = 0;
}

const RowBatchQueue::Batch* RowBatchQueue::Take() {
  std::unique_lock<std::mutex> lock(mutex_);
  batch_full_.wait(lock, [&] { return released_ < handed_over_ || closed_; });
  if (released_ == handed_over_) return nullptr;
  return &batches_[released_ % batches_.size()];
}

void RowBatchQueue::Release() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++released_;
  }
  batch_free_.notify_one();
}

}  // namespace iac
