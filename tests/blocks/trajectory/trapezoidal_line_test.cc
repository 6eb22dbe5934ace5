#include "blocks/trajectory/trapezoidal_line.h"

#include <utility>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(TrapezoidalLine, ClosedFormProfile) {
  // L = 5 m in T = 4 s, accelerate 25 %, decelerate 50 %: v = L / (T (1 - 0.375)) = 2 m/s,
  // a = v / 1 s, d = v / 2 s.
  const Eigen::Vector2d from(1.0, 1.0), to(4.0, 5.0);
  const TrapezoidalLine line(from, to, 4.0, 0.25, 0.5);
  const Eigen::Vector2d u = (to - from) / 5.0;
  EXPECT_DOUBLE_EQ(line.length(), 5.0);
  EXPECT_DOUBLE_EQ(line.peak_speed(), 2.0);
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  line.Evaluate(0.5, X, Xd, Xdd);  // accelerating: s = a t^2 / 2
  EXPECT_LT((X - (from + 0.5 * 2.0 * 0.25 * u)).norm(), 1e-14);
  EXPECT_LT((Xd - 1.0 * u).norm(), 1e-14);
  EXPECT_LT((Xdd - 2.0 * u).norm(), 1e-14);
  line.Evaluate(1.5, X, Xd, Xdd);  // cruising: s = v Ta / 2 + v (t - Ta)
  EXPECT_LT((X - (from + (1.0 + 1.0) * u)).norm(), 1e-14);
  EXPECT_LT((Xd - 2.0 * u).norm(), 1e-14);
  EXPECT_EQ(Xdd.norm(), 0.0);
  line.Evaluate(3.0, X, Xd, Xdd);  // decelerating: s = L - d (T - t)^2 / 2
  EXPECT_LT((X - (to - 0.5 * 1.0 * 1.0 * u)).norm(), 1e-14);
  EXPECT_LT((Xd - 1.0 * u).norm(), 1e-14);
  EXPECT_LT((Xdd + 1.0 * u).norm(), 1e-14);
  line.Evaluate(4.0, X, Xd, Xdd);
  EXPECT_LT((X - to).norm(), 1e-14);
  EXPECT_EQ(Xd.norm(), 0.0);
}

TEST(TrapezoidalLine, ZeroFractionsStartAtSpeedAndDwellsStayPut) {
  const TrapezoidalLine line(Eigen::Vector2d::Zero(), Eigen::Vector2d(3.0, 0.0), 2.0, 0.0, 0.0);
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  line.Evaluate(0.0, X, Xd, Xdd);
  EXPECT_DOUBLE_EQ(Xd(0), 1.5);  // a velocity step at the start
  line.Evaluate(2.0, X, Xd, Xdd);
  EXPECT_DOUBLE_EQ(X(0), 3.0);
  const TrapezoidalLine dwell(Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 2), 1.0);
  dwell.Evaluate(0.5, X, Xd, Xdd);
  EXPECT_EQ(X, Eigen::Vector2d(1, 2));
  EXPECT_EQ(Xd.norm() + Xdd.norm(), 0.0);
  EXPECT_THROW(TrapezoidalLine(Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), 1.0),
               std::invalid_argument);
}

TEST(TrapezoidalLine, ProgressIsTheNormalizedArcLength) {
  const Eigen::Vector3d from(1.0, 1.0, 0.0), to(4.0, 5.0, 2.0);
  for (const auto& [fa, fd] : {std::pair{0.25, 0.5}, std::pair{0.0, 0.3}, std::pair{0.4, 0.0}}) {
    const TrapezoidalLine line(from, to, 4.0, fa, fd);
    const double L = line.length();
    Eigen::VectorXd X(3), Xd(3), Xdd(3);
    for (double tau = 0.0; tau <= 4.0; tau += 0.01) {
      line.Evaluate(tau, X, Xd, Xdd);
      const SegmentProgress p = line.Progress(tau);
      EXPECT_NEAR(p.sigma, (X - from).norm() / L, 1e-15) << "tau = " << tau;
      EXPECT_NEAR(p.sigma_dot, Xd.norm() / L, 1e-15) << "tau = " << tau;
      EXPECT_NEAR(p.sigma_ddot * L, Xdd.dot(line.to() - line.from()) / L, 1e-14);
    }
    EXPECT_EQ(line.Progress(0.0).sigma, 0.0);
    EXPECT_NEAR(line.Progress(4.0).sigma, 1.0, 1e-15);
    EXPECT_EQ(line.Progress(-3.0).sigma, 0.0);
  }
  // A dwell (from == to) keeps the trapezoidal law: a rest-to-rest progress.
  const TrapezoidalLine dwell(from, from, 2.0);
  EXPECT_NEAR(dwell.Progress(1.0).sigma, 0.5, 1e-15);
  EXPECT_EQ(dwell.Progress(0.0).sigma_dot, 0.0);
  EXPECT_EQ(dwell.Progress(2.0).sigma_dot, 0.0);
  EXPECT_EQ(dwell.Progress(2.0).sigma, 1.0);
  EXPECT_NEAR(dwell.Progress(1.0).sigma_dot, 1.0 / (2.0 * 0.75), 1e-15);
}

}  // namespace
}  // namespace iac
