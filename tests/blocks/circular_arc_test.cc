#include "blocks/circular_arc.h"

#include <cmath>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(CircularArc, ClosedForm) {
  // Quarter circle, counterclockwise, radius 2 about (1, 1), from angle 0, in 2 s.
  const CircularArc arc(Eigen::Vector2d(1, 1), 2.0, 0.0, M_PI / 2, 2.0);
  const double omega = M_PI / 4;
  EXPECT_DOUBLE_EQ(arc.speed(), 2.0 * omega);
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  arc.Evaluate(1.0, X, Xd, Xdd);
  const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  EXPECT_LT((X - Eigen::Vector2d(1 + 2 * c, 1 + 2 * s)).norm(), 1e-14);
  EXPECT_LT((Xd - 2.0 * omega * Eigen::Vector2d(-s, c)).norm(), 1e-14);
  EXPECT_LT((Xdd + 2.0 * omega * omega * Eigen::Vector2d(c, s)).norm(), 1e-14);
  arc.Evaluate(2.0, X, Xd, Xdd);
  EXPECT_LT((X - Eigen::Vector2d(1, 3)).norm(), 1e-14);
  // FromStart recovers radius and start angle; the clockwise arc mirrors the velocity.
  const CircularArc back =
      CircularArc::FromStart(Eigen::Vector2d(1, 3), Eigen::Vector2d(1, 1), -M_PI / 2, 2.0);
  EXPECT_DOUBLE_EQ(back.radius(), 2.0);
  EXPECT_DOUBLE_EQ(back.start_angle(), M_PI / 2);
  back.Evaluate(2.0, X, Xd, Xdd);
  EXPECT_LT((X - Eigen::Vector2d(3, 1)).norm(), 1e-14);
  EXPECT_LT((Xd - Eigen::Vector2d(0, -2.0 * omega)).norm(), 1e-14);
}

}  // namespace
}  // namespace iac
