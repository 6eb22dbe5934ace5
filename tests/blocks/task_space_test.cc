#include "blocks/task_space.h"

#include <cmath>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(TaskSpace, SizesOfPosesAndVelocities) {
  static_assert(TaskPoseSize(TaskKind::kPlanarPosition) == 2);
  static_assert(TaskPoseSize(TaskKind::kPosition) == 3);
  static_assert(TaskPoseSize(TaskKind::kPose) == 7);
  static_assert(TaskDimension(TaskKind::kPlanarPosition) == 2);
  static_assert(TaskDimension(TaskKind::kPosition) == 3);
  static_assert(TaskDimension(TaskKind::kPose) == 6);
  for (TaskKind kind : {TaskKind::kPlanarPosition, TaskKind::kPosition, TaskKind::kPose}) {
    EXPECT_EQ(TaskDimension(kind), TaskDimension(kind));
  }
}

TEST(TaskSpace, RotationVectorIsTheLogMapTheShortWay) {
  const Eigen::Vector3d axis = Eigen::Vector3d(2, -3, 6) / 7.0;
  EXPECT_EQ(RotationVector(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, axis));
  EXPECT_LT((RotationVector(q) - 0.8 * axis).norm(), 1e-15);
  // Either sign, any positive scale.
  EXPECT_LT((RotationVector(Eigen::Quaterniond(-q.coeffs())) - 0.8 * axis).norm(), 1e-15);
  EXPECT_LT((RotationVector(Eigen::Quaterniond(3.0 * q.coeffs())) - 0.8 * axis).norm(), 1e-15);
  // 200 deg about axis is 160 deg about -axis.
  const double deg = M_PI / 180.0;
  const Eigen::Quaterniond far(Eigen::AngleAxisd(200.0 * deg, axis));
  EXPECT_LT((RotationVector(far) + 160.0 * deg * axis).norm(), 1e-14);
  // Tiny angles keep their full relative precision.
  EXPECT_LT(
      (RotationVector(Eigen::Quaterniond(Eigen::AngleAxisd(1e-12, axis))) - 1e-12 * axis).norm(),
      1e-27);
}

TEST(TaskSpace, AttitudeErrorIsExpressedInTheWorldFrame) {
  const Eigen::Quaterniond desired(Eigen::AngleAxisd(1.3, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  // actual = Rot_W(axis, 0.5) desired: the error is 0.5 about the world's z, not the body's.
  const Eigen::Quaterniond actual = Eigen::AngleAxisd(0.5, axis) * desired;
  EXPECT_LT((AttitudeError(actual, desired) - 0.5 * axis).norm(), 1e-15);
  EXPECT_LT((AttitudeError(desired, actual) + 0.5 * axis).norm(), 1e-15);
  EXPECT_EQ(AttitudeError(desired, desired), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace iac
