#include "framework/row_batch_queue.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(RowBatchQueueTest, AFullBatchIsHandedOverWithItsRowsInOrder) {
  RowBatchQueue queue(2, 3, 2);
  for (int k = 0; k < 3; ++k) queue.Push(k, Eigen::Vector2d(10 * k, 10 * k + 1));
  const RowBatchQueue::Batch* batch = queue.Take();
  ASSERT_NE(batch, nullptr);
  ASSERT_EQ(batch->num_rows, 3);
  EXPECT_EQ(batch->cells, (std::vector<double>{0, 0, 1, 1, 10, 11, 2, 20, 21}));
  queue.Release();
}

TEST(RowBatchQueueTest, CloseHandsOverThePartialBatchThenEndsTheStream) {
  RowBatchQueue queue(1, 4, 3);
  for (int k = 0; k < 6; ++k) queue.Push(0.5 * k, Eigen::VectorXd::Constant(1, -k));
  queue.Close();
  const RowBatchQueue::Batch* first = queue.Take();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->num_rows, 4);
  queue.Release();
  const RowBatchQueue::Batch* second = queue.Take();
  ASSERT_NE(second, nullptr);
  ASSERT_EQ(second->num_rows, 2);
  EXPECT_EQ(second->cells[0], 2.0);
  EXPECT_EQ(second->cells[1], -4.0);
  EXPECT_EQ(second->cells[2], 2.5);
  EXPECT_EQ(second->cells[3], -5.0);
  queue.Release();
  EXPECT_EQ(queue.Take(), nullptr);
}

TEST(RowBatchQueueTest, AnEmptyPartialBatchIsNotHandedOver) {
  RowBatchQueue queue(1, 2, 2);
  queue.Push(0.0, Eigen::VectorXd::Zero(1));
  queue.Push(1.0, Eigen::VectorXd::Zero(1));
  queue.Close();
  ASSERT_NE(queue.Take(), nullptr);
  queue.Release();
  EXPECT_EQ(queue.Take(), nullptr);
}

TEST(RowBatchQueueTest, TheBatchesAreReusedInTurn) {
  RowBatchQueue queue(0, 1, 2);  // rows of t alone
  for (int k = 0; k < 5; ++k) {
    queue.Push(k, Eigen::VectorXd(0));
    const RowBatchQueue::Batch* batch = queue.Take();
    ASSERT_NE(batch, nullptr);
    EXPECT_EQ(batch->num_rows, 1);
    EXPECT_EQ(batch->cells[0], k);
    queue.Release();
  }
}

TEST(RowBatchQueueTest, AShapeWithoutRowsOrBatchesIsRejected) {
  EXPECT_THROW(RowBatchQueue(-1, 1, 1), std::invalid_argument);
  EXPECT_THROW(RowBatchQueue(1, 0, 1), std::invalid_argument);
  EXPECT_THROW(RowBatchQueue(1, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace iac
