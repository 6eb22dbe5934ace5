#include "diagrams/paper_path.h"

#include <cmath>

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(PaperPathTest, GeometryMatchesTheReconstruction) {
  auto trajectory = PaperPath::MakeTrajectory("trajectory");
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  const Eigen::Vector2d u = PaperPath::Direction(), S = PaperPath::Start();
  trajectory->Evaluate(0.0, X, Xd, Xdd);
  EXPECT_NEAR((X - S).norm(), 0.0, 1e-12);
  EXPECT_NEAR(S.y(), std::sqrt(3.0), 1e-15);
  const Eigen::Vector2d A = S + 0.25 * u, C = A + 0.15 * u;
  trajectory->Evaluate(3.0, X, Xd, Xdd);
  EXPECT_NEAR((X - A).norm(), 0.0, 1e-12);
  // Halfway round the arc: to the right of u.
  const double t_mid = 3.0 + PaperPath::ArcDuration() / 2;
  trajectory->Evaluate(t_mid, X, Xd, Xdd);
  EXPECT_NEAR((X - (C + 0.15 * Eigen::Vector2d(u.y(), -u.x()))).norm(), 0.0, 1e-9);
  // The arc speed is 1.5 times line 1's cruise speed (0.25 m in 3 s at 50/25/25).
  const double cruise = 0.25 / (3.0 * (1.0 - 0.75 / 2));
  EXPECT_NEAR(Xd.norm(), 1.5 * cruise, 1e-12);
  trajectory->Evaluate(9.0, X, Xd, Xdd);
  EXPECT_NEAR((X - (S + 0.75 * u)).norm(), 0.0, 1e-12);
  EXPECT_EQ(Xd.norm(), 0.0);
  EXPECT_NEAR((PaperPath::ObstacleCenter() - C).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace iac
