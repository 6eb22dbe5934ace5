#include "blocks/trajectory/dwell.h"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(Dwell, HoldsItsPointWhileItsProgressRunsAtAConstantRate) {
  const Dwell dwell(Eigen::Vector3d(1, 2, 3), 4.0);
  EXPECT_EQ(dwell.dimension(), 3);
  EXPECT_EQ(dwell.duration(), 4.0);
  Eigen::VectorXd X(3), Xd = Eigen::VectorXd::Ones(3), Xdd = Eigen::VectorXd::Ones(3);
  dwell.Evaluate(1.5, X, Xd, Xdd);
  EXPECT_EQ(X, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(Xd.norm() + Xdd.norm(), 0.0);
  EXPECT_EQ(dwell.start_point(), dwell.end_point());
  for (double tau : {-1.0, 0.0, 1.0, 4.0, 9.0}) {
    const SegmentProgress p = dwell.Progress(tau);
    EXPECT_EQ(p.sigma, std::clamp(tau, 0.0, 4.0) / 4.0) << tau;
    EXPECT_EQ(p.sigma_dot, 0.25);
    EXPECT_EQ(p.sigma_ddot, 0.0);
  }
  EXPECT_EQ(dwell.Progress(4.0).sigma, 1.0);
}

TEST(Dwell, Validation) {
  EXPECT_THAT([] { Dwell(Eigen::Vector2d::Zero(), 0.0); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("Dwell: duration must be finite and > 0 s, got 0")));
  EXPECT_THAT([] { Dwell(Eigen::VectorXd(0), 1.0); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("nonempty")));
}

}  // namespace
}  // namespace iac
