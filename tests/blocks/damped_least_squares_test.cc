#include "blocks/damped_least_squares.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace iac {
namespace {

TEST(DampedLeastSquares, ExactInverseAwayFromSingularityDampedNearIt) {
  const Eigen::Matrix2d A = (Eigen::Matrix2d() << 2.0, 1.0, 0.5, 3.0).finished();
  const Eigen::Vector2d r(1.0, -2.0);
  Eigen::VectorXd y(2);
  EXPECT_FALSE(SolveDampedLeastSquares(A, r, 0.05, 0.1, false, y));
  EXPECT_LT((y - A.inverse() * r).norm(), 1e-14);
  // Redundant (2 x 3): the minimum-norm solution A^T (A A^T)^-1 r.
  Eigen::MatrixXd B(2, 3);
  B << 1, 0, 1, 0, 1, 1;
  Eigen::VectorXd w(3);
  EXPECT_FALSE(SolveDampedLeastSquares(B, r, 0.05, 0.1, false, w));
  EXPECT_LT((B * w - r).norm(), 1e-14);
  EXPECT_LT((w - B.transpose() * (B * B.transpose()).inverse() * r).norm(), 1e-14);
  // Singular: lambda^2 = (1 - (s_min / threshold)^2) max_damping^2.
  const Eigen::Matrix2d S = (Eigen::Matrix2d() << 1.0, 2.0, 0.5, 1.0 + 1e-4).finished();
  EXPECT_TRUE(SolveDampedLeastSquares(S, r, 0.05, 0.1, false, y));
  const double s_min = Eigen::JacobiSVD<Eigen::Matrix2d>(S).singularValues()(1);
  const double lambda2 = (1.0 - (s_min / 0.05) * (s_min / 0.05)) * 0.01;
  const Eigen::Vector2d expected =
      S.transpose() * (S * S.transpose() + lambda2 * Eigen::Matrix2d::Identity()).inverse() * r;
  EXPECT_LT((y - expected).norm(), 1e-12);
  // Relative settings are invariant to scaling A (y scales inversely).
  Eigen::VectorXd y1(2), y2(2);
  const bool f1 = SolveDampedLeastSquares(S, r, 1e-3, 1e-2, true, y1);
  const bool f2 = SolveDampedLeastSquares(1e-3 * S, r, 1e-3, 1e-2, true, y2);
  EXPECT_EQ(f1, f2);
  EXPECT_LT((1e-3 * y2 - y1).norm(), 1e-9 * y1.norm());
  EXPECT_THROW(SolveDampedLeastSquares(A, r, 0.0, 0.1, false, y), std::invalid_argument);
}

TEST(DampedLeastSquaresParameters, DeclaresBothNamesWithTheDefaultsAndRejectsNonPositive) {
  std::vector<std::string> names;
  std::vector<double> defaults;
  const DampedLeastSquaresParameters::Declare declare = [&](std::string name,
                                                            const Eigen::VectorXd& value) {
    names.push_back(std::move(name));
    defaults.push_back(value(0));
    return static_cast<int>(names.size()) - 1;
  };
  DampedLeastSquaresParameters(DampedLeastSquares::Absolute(), "law", declare);
  EXPECT_EQ(names, (std::vector<std::string>{"singular_threshold", "max_damping"}));
  EXPECT_EQ(defaults, (std::vector<double>{0.05, 0.1}));
  for (const DampedLeastSquares bad :
       {DampedLeastSquares{0.0, 0.1}, DampedLeastSquares{0.05, -1.0}}) {
    try {
      DampedLeastSquaresParameters(bad, "OperationalSpaceComputedTorque 'os'", declare);
      ADD_FAILURE() << "accepted " << bad.threshold << ", " << bad.max_damping;
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(),
                   "OperationalSpaceComputedTorque 'os': singular_threshold and max_damping "
                   "must be > 0");
    }
  }
  EXPECT_EQ(names.size(), 2u);  // nothing declared when rejected
}

}  // namespace
}  // namespace iac
