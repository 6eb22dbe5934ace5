#include "blocks/control/damped_least_squares.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "framework/leaf_block.h"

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

/// A block whose only content is the two damped-least-squares parameters.
class DampedLaw : public LeafBlock {
 public:
  DampedLaw(std::string name, const DampedLeastSquares& defaults) : LeafBlock(std::move(name)) {
    dls_ = DampedLeastSquaresParameters(
        defaults, [this](std::string parameter, double value) -> const Parameter& {
          return DeclareScalarParameter(std::move(parameter), value, ParameterSign::kPositive);
        });
  }
  DampedLeastSquaresParameters dls_;
};

TEST(DampedLeastSquaresParameters, DeclaresBothNamesWithTheDefaultsAndRejectsNonPositive) {
  DampedLaw law("law", DampedLeastSquares::Absolute());
  ASSERT_EQ(law.num_parameters(), 2);
  EXPECT_EQ(law.parameter(0).name(), "singular_threshold");
  EXPECT_EQ(law.parameter(0).default_value()[0], 0.05);
  EXPECT_EQ(law.parameter(1).name(), "max_damping");
  EXPECT_EQ(law.parameter(1).default_value()[0], 0.1);
  EXPECT_THAT(
      [] {
        DampedLaw("os", DampedLeastSquares{0.0, 0.1});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::StrEq("parameter 'singular_threshold' of block 'os' must be > 0, got 0")));
  EXPECT_THAT(
      [] {
        DampedLaw("os", DampedLeastSquares{0.05, -1.0});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::StrEq("parameter 'max_damping' of block 'os' must be > 0, got -1")));
  // A context rejects a bad value before any solve sees it.
  auto context = law.CreateDefaultContext();
  EXPECT_THROW(context->SetParameter(law, "max_damping", Eigen::VectorXd::Zero(1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace iac
